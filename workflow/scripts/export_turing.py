"""Rule export_turing: stimuli, trial lists, the jsPsych experiment folder and its JATOS archive,
the answer key and the transcripts."""

from speechmorph.logs import start_job
from speechmorph.turing import stage

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
log.info("Turing export: %s", stage.export_job(sm.input, sm.params, sm.output.export))
