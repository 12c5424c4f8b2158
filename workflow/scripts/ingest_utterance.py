"""Rule ingest_utterance: decode and check one utterance into the frame cache."""

from speechmorph.corpus.ingest import ingest_or_skip
from speechmorph.corpus.sources import scan
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
corpus = sm.params.corpus
kind = "folder" if corpus["kind"] == "synthetic" else corpus["kind"]
by_id = {u.uid: u for u in scan(kind, sm.params.source_root)}
source = by_id.get(sm.wildcards.uid)
if source is None:
    raise SystemExit(f"{sm.params.source_root}: no utterance {sm.wildcards.uid!r} in the corpus folder")
record = ingest_or_skip(source, corpus["fps"], sm.output.utterance, corpus["on_error"])
log.info("%s: %s", sm.wildcards.uid, record.get("reason") or f"{record['frames']} frames, {record['duration_s']} s")
