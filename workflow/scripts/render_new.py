"""Rules render_utterance and render_novel: a corpus utterance's alignment, or a new input
(TextGrid, or audio + transcript), rendered onto the background sequence."""

import json
from pathlib import Path

import cv2
import numpy as np

from speechmorph import media
from speechmorph.mmm.stage import load_model
from speechmorph.render import noise
from speechmorph.render.novel import phones_of, ping_pong
from speechmorph.render.stage import audio_of, render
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
region_dir = Path(sm.input.region)
result = render(phones, Path(sm.input.models), load_model(Path(sm.input.flows)), noise.load(sm.input.noise),
                dict(np.load(region_dir / "masks.npz")), json.loads((region_dir / "region.json").read_text()),
                frames[order], homs[order], sm.params.fps, Path(sm.output.video), sm.params.top_k, sm.params.seed,
                audio)
log.info("%s: %d frames onto %s in %.2f s", what, result["frames"], background_dir.name, result["seconds"])
