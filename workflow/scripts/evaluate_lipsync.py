"""Rule evaluate_lipsync: the lip-sync and mouth-appearance table, metrics/lipsync.json, the openings figure."""

from speechmorph.atomic import read_json
from speechmorph.lipsync.stage import evaluate_sets
from speechmorph.logs import start_job
from speechmorph.report.lipsync_figures import plot_sets
from speechmorph.trajectory import METHODS

sm = snakemake  # noqa: F821 (injected by Snakemake)
start_job(sm)
i, sets = sm.input, sm.params.sets
real, shown = evaluate_sets({k: i[k] for k in sets}, {k: i[f"{k}_appearance"] for k in sets}, METHODS,
                            max_lag=sm.params.max_lag, background=read_json(i.background)["id"],
                            table_out=sm.output.table, metrics_out=sm.output.metrics)
plot_sets(real, shown, out=sm.output.figure, corpus_name=sm.params.corpus_name)
