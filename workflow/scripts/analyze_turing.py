"""Rule analyze_turing: Table 10.1 and the intelligibility table (a simulated chance-level run, or a
real experiment's CSVs), sample sizes, and the objective observer of each method on the encoded clips
of every held-out utterance rendered."""

from speechmorph.logs import start_job
from speechmorph.turing import stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
metrics = stage.analysis_job(sm.input, sm.params, sm.output)
log.info("excluded by the attention checks: %d of %d", len(metrics["exclusion"]["excluded"]),
         metrics["exclusion"]["subjects"])
