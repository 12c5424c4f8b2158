"""Rule summarize_run: metrics/summary.json and report/summary.md, the run's headline figures."""

from pathlib import Path

from speechmorph.atomic import write_json, write_text
from speechmorph.logs import start_job
from speechmorph.report.summary import markdown, summarize

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
figures = summarize(Path(sm.output.summary).parent)
write_json(sm.output.summary, {"corpus": sm.params.corpus_name, "figures": figures})
write_text(sm.output.table, markdown(figures, f"Headline figures of the run on {sm.params.corpus_name}"))
log.info("%d headline figures", len(figures))
