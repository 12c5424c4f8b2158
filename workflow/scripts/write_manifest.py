"""Rule write_manifest: the corpus manifest and metrics."""

from speechmorph.corpus import manifest
from speechmorph.logs import start_job

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
out = sm.output
summary = manifest.write_outputs(sm.params.corpus["name"], records=manifest.read_records(sm.input.utterances),
                                 on_error=sm.params.corpus["on_error"], manifest=out.manifest, metrics=out.metrics)
log.info("manifest: %d ok, %d skipped, %d frames", summary["ok"], summary["skipped"], summary["frames"])
