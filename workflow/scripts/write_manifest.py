"""Rule write_manifest: the corpus manifest, validation report and metrics."""

from pathlib import Path

from speechmorph.corpus import manifest
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
records = manifest.read_records([Path(d) / "record.json" for d in sm.input.utterances])
out = sm.output
summary = manifest.write_outputs(sm.params.corpus["name"], records, sm.params.corpus["on_error"],
                                 out.manifest, out.validation, out.validation_md, out.metrics)
log.info("manifest: %d ok, %d skipped, %d frames", summary["ok"], summary["skipped"], summary["frames"])
