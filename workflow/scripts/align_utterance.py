"""Rule align_utterance: words and phones of one utterance, and its per-frame phone stream."""

from speechmorph.phonetic.stage import align_utterance, load_aligner
from speechmorph.logs import start_job

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
record = align_utterance(sm.input.utterance, out_dir=sm.output.aligned, aligner=load_aligner(sm.params.extra),
                         on_error=sm.params.on_error)
log.info("%s: %s", sm.wildcards.uid, record.get("reason") or f"aligned ({record['source']}) in {record['align_s']} s")
