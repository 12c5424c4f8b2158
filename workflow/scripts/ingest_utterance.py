"""Rule ingest_utterance_<shard>: decode and check the shard's utterances into the frame cache."""

from speechmorph.corpus.ingest import ingest_from_folder
from speechmorph.logs import start_job

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
corpus = sm.params.corpus
for uid, out_dir in zip(sm.params.ids, sm.output.utterances):
    record = ingest_from_folder(uid, kind=corpus["kind"], root=sm.params.source_root, fps=corpus["fps"],
                                out_dir=out_dir, on_error=corpus["on_error"], min_frames=corpus["min_frames"])
    log.info("%s: %s", uid, record.get("reason") or f"{record['frames']} frames, {record['duration_s']} s")
