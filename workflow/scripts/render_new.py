"""Rules render_utterance and render_novel: a corpus utterance's alignment, or a new input
(TextGrid, or audio + transcript), rendered onto the background sequence by the chosen
articulation method."""

from pathlib import Path

import cv2
import numpy as np

from speechmorph import media
from speechmorph.render.novel import phones_of, ping_pong
from speechmorph.render.stage import MouthModel, audio_of, render
from speechmorph.trajectory import articulator
from speechmorph.trajectory.data import read_frame_phones
from speechmorph.workflow_tools.logs import log_to

cv2.setNumThreads(1)
sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
if "uid" in sm.wildcards.keys():
    phones = read_frame_phones(Path(sm.input.aligned) / "frame_phones.tsv")
    audio = audio_of(Path(sm.input.utterance))
    what = f"utterance {sm.wildcards.uid}"
else:
    phones, audio = phones_of(Path(sm.params.inputs), sm.wildcards.name, sm.params.fps, sm.params.dictionary_extra)
    what = f"input {sm.wildcards.name}"
background_dir = Path(sm.input.background[0])
frames = media.read_frames(background_dir / "frames.mkv")
homs = np.load(Path(sm.input.background_motion[0]) / "homographies.npy")
order = ping_pong(len(frames), len(phones))
mouth = MouthModel.load(Path(sm.input.region), Path(sm.input.flows), Path(sm.input.noise), sm.params.method)
result = render(phones, articulator.load(sm.input.articulator), mouth, frames[order], homs[order],
                Path(sm.output.video), fps=sm.params.fps, top_k=sm.params.top_k, seed=sm.params.seed, audio=audio,
                session=background_dir.name)
log.info("%s: %d frames onto %s in %.2f s", what, result["frames"], background_dir.name, result["seconds"])
