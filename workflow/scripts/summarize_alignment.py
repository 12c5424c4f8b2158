"""Rule summarize_alignment: alignment metrics and the boundary-error histogram."""

from speechmorph.atomic import write_json
from speechmorph.phonetic.summary import summarize
from speechmorph.report.alignment_errors import plot_boundary_errors
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
metrics, errors = summarize(sm.input.aligned, sm.input.utterances, sm.params.fps)
write_json(sm.output.metrics, metrics)
plot_boundary_errors(errors, sm.output.histogram, sm.params.corpus_name, sm.params.fps)
log.info("alignment: %s", metrics)
