"""Rule align_utterance_<shard>: words and phones of the shard's utterances, and their per-frame phone streams."""

from speechmorph.phonetic.stage import align_utterance, check_shard_vocabulary, load_aligner
from speechmorph.logs import start_job

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
aligner = load_aligner(sm.params.extra)
check_shard_vocabulary(sm.input.utterances, aligner)
for uid, utterance, out_dir in zip(sm.params.ids, sm.input.utterances, sm.output.aligned):
    record = align_utterance(utterance, out_dir=out_dir, aligner=aligner, on_error=sm.params.on_error)
    log.info("%s: %s", uid, record.get("reason") or f"aligned ({record['source']}) in {record['align_s']} s")
