"""Rule encode_real_clip: a real utterance re-encoded exactly as the synthetic clips are (H.264 +
AAC, the same settings), so that compression gives no cue in the Turing tests."""

from speechmorph.logs import start_job
from speechmorph.render.real_clip import encode_real_clip

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = start_job(sm)
log.info("%s: %d frames", sm.wildcards.uid, encode_real_clip(sm.input.utterance, sm.output.video))
