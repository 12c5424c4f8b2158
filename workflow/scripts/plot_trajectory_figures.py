"""Rule plot_trajectory_figures: figure 7-1 (alpha_2 histograms per phone), 7-2 (trajectories)."""

from speechmorph.logs import start_job
from speechmorph.report.trajectory_figures import plot_figures

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
shown = plot_figures(sm.input.region, sm.input.analysis, sm.input.aligned, sm.input.examples,
                     histograms=sm.output.histograms, trajectories=sm.output.trajectories,
                     corpus_name=sm.params.corpus_name)
log.info("figures written; phones shown: %s", shown)
