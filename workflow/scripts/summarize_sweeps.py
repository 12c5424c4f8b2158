"""Rule summarize_sweeps: metrics/sweeps.json and report/sweep_<sweep>.{md,png} (speechmorph.sweeps.report)."""

from speechmorph.atomic import read_json, write_json, write_text
from speechmorph.logs import start_job
from speechmorph.report.sweep_tables import markdown
from speechmorph.sweeps.report import figure, sweep_summary

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
summaries = {s: sweep_summary(s, [read_json(p) for p in sm.input[s]]) for s in sm.params.sweeps}
write_json(sm.output.metrics, {"corpus": sm.params.corpus_name, "sweeps": summaries})
for sweep, summary in summaries.items():
    write_text(sm.output[f"{sweep}_md"], markdown(summary, sm.params.corpus_name))
    figure(summary, sm.output[f"{sweep}_png"], sm.params.corpus_name)
    log.info("%s: %d points", sweep, len(summary["points"]))
