"""Rule plot_mmm_figures: figures 6-1 (prototypes), 6-3 (original and synthetic), 6-4 (alpha, beta)."""

from speechmorph.atomic import read_json
from speechmorph.logs import start_job
from speechmorph.report.mmm_figures import plot_figures

sm = snakemake  # noqa: F821 (injected by Snakemake)
start_job(sm)
out = sm.output
plot_figures(sm.input.flows, sm.input.prototypes, sm.input.examples, read_json(sm.input.metrics),
             prototypes_out=out.prototypes, reconstructions_out=out.reconstructions, parameters_out=out.parameters,
             corpus_name=sm.params.corpus_name)
