"""Rule timing_table: the chapter-9 timing table of the run (rules' time and memory, per-frame speeds)."""

from speechmorph.atomic import write_text
from speechmorph.logs import start_job
from speechmorph.report.timing import markdown, rule_costs, speeds

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
text = markdown(rule_costs(sm.input.benchmarks), speeds(sm.input.timings))
write_text(sm.output.table, f"Timing of the run on {sm.params.corpus_name} (thesis chapter 9)\n\n" + text)
log.info("\n%s", text)
