"""Rule encode_real_clip: a real utterance re-encoded exactly as the synthetic clips are (H.264 +
AAC, the same settings), so that compression gives no cue in the Turing tests."""

import json
from pathlib import Path

from speechmorph import media
from speechmorph.render.encode import write_mp4
from speechmorph.render.stage import audio_of
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
ingest = Path(sm.input.utterance)
record = json.loads((ingest / "record.json").read_text())
if record["status"] != "ok":
    raise ValueError(f"{ingest}: utterance {sm.wildcards.uid} was skipped at ingest, it has no real clip")
frames = media.read_frames(ingest / "frames.mkv")
n = write_mp4(sm.output.video, iter(frames), record["fps"], frames.shape[1:3], *audio_of(ingest))
log.info("%s: %d frames", sm.wildcards.uid, n)
