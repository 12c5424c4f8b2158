"""Rule evaluate_lipsync: the landmark lip-sync table (render/lipsync_table.md), metrics/lipsync.json
and the figure of real against synthetic lip openings."""

from speechmorph.lipsync.stage import evaluate_sets
from speechmorph.logs import start_job
from speechmorph.report.lipsync_figures import plot_sets
from speechmorph.trajectory import METHODS

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
renders = {k: v for k, v in sm.input.items() if k.startswith(("heldout_", "from_audio_"))}
real, sets = evaluate_sets(sm.input.real, sm.input.reencoded, renders, METHODS, max_lag=sm.params.max_lag,
                           table_out=sm.output.table, metrics_out=sm.output.metrics)
plot_sets(real, sets, out=sm.output.figure, corpus_name=sm.params.corpus_name)
