"""Rule render_from_audio: every held-out utterance rendered by one articulation method from its
audio and transcript alone (force-aligned as a new input is), onto the background sequence."""

import json
from pathlib import Path

import cv2
import numpy as np

from speechmorph import media
from speechmorph.atomic import atomic_dir, write_json
from speechmorph.phonetic.aligner import AlignmentFailed
from speechmorph.phonetic.stage import load_aligner
from speechmorph.render.novel import phones_from_audio, ping_pong
from speechmorph.render.stage import MouthModel, audio_of, render
from speechmorph.trajectory import articulator
from speechmorph.workflow_tools.logs import Progress, log_to

cv2.setNumThreads(1)
sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
background = media.read_frames(Path(sm.input.background[0]) / "frames.mkv")
homs = np.load(Path(sm.input.background_motion[0]) / "homographies.npy")
mouth = MouthModel.load(Path(sm.input.region), Path(sm.input.flows), Path(sm.input.noise), sm.wildcards.method)
art = articulator.load(sm.input.articulator)
aligner = load_aligner(sm.params.dictionary_extra)
rendered, failed = [], {}
progress = Progress(log, f"renders from audio ({sm.wildcards.method})", len(sm.input.utterances))
with atomic_dir(Path(sm.output.renders)) as tmp:
    for ingest in map(Path, sm.input.utterances):
        record = json.loads((ingest / "record.json").read_text())
        try:
            phones = phones_from_audio(ingest / "audio_16k.wav", record["transcript"], sm.params.fps, aligner=aligner)
        except AlignmentFailed as err:
            failed[ingest.name] = str(err)
            log.warning("%s: the aligner failed (%s); not rendered", ingest, err)
            continue
        order = ping_pong(len(background), len(phones))
        render(phones, art, mouth, background[order], homs[order], tmp / f"{ingest.name}.mp4", fps=sm.params.fps,
               top_k=sm.params.top_k, seed=sm.params.seed, audio=audio_of(ingest),
               session=Path(sm.input.background[0]).name)
        rendered.append(ingest.name)
        progress.step()
    write_json(tmp / "renders.json", {"method": sm.wildcards.method, "background": Path(sm.input.background[0]).name,
                                      "rendered": rendered, "alignment_failed": failed})
