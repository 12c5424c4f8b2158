"""Rule summarize_alignment: alignment metrics and the boundary-error histogram."""

from speechmorph.atomic import write_json
from speechmorph.align.summary import summarize
from speechmorph.report.alignment_errors import plot_boundary_errors
from speechmorph.logs import start_job

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
metrics, errors = summarize(sm.input.aligned, sm.input.utterances, sm.params.fps)
write_json(sm.output.metrics, metrics)
plot_boundary_errors(errors, out=sm.output.histogram, corpus_name=sm.params.corpus_name, fps=sm.params.fps)
log.info("alignment: %s", metrics)
