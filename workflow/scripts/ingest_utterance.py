"""Rule ingest_utterance: decode and check one utterance into the frame cache."""

from speechmorph.corpus.ingest import ingest_from_folder
from speechmorph.logs import start_job

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
corpus = sm.params.corpus
record = ingest_from_folder(sm.wildcards.uid, kind=corpus["kind"], root=sm.params.source_root, fps=corpus["fps"],
                            out_dir=sm.output.utterance, on_error=corpus["on_error"])
log.info("%s: %s", sm.wildcards.uid, record.get("reason") or f"{record['frames']} frames, {record['duration_s']} s")
