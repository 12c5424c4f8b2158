"""What the footage costs the landmarks, and what moving its chin gives back (render/jaw.py).

    .venv/bin/python benchmarks/jaw.py --configfile configs/grid_s1.yaml [--background UID ...]
        [--gain 0 1 1.5 ...] [--utterances 15]

Each validation utterance's *real* mouth (every 10th training utterance; its frames' Lanczos
regions, as the texture bank resamples them) is composited onto its own frames and onto each
``--background`` utterance (default: the run's; ping-ponged as renders from audio are), with the
background's chin moved by each ``--gain`` (the real mouth's analysed α against the background
frame's), through the renders' encoder; dlib landmarks of the composite against those of the real
clip give the opening correlation, LMD (% IOD) and amplitude ratio, as the lip-sync table measures
them (:func:`speechmorph.lipsync.evaluation.rows_for`).
The rows onto its own frames are the ceiling; the distance from them is what the footage costs.
Needs a finished run under ``--results`` (default ``results/<corpus.name>``).
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
from pathlib import Path  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from mouth import encoded  # noqa: E402
from speechmorph import config, media  # noqa: E402
from speechmorph.artifacts import Analysis, Background, CorpusMasks, IngestedUtterance, Motion, Region  # noqa: E402
from speechmorph.lipsync.evaluation import rows_for  # noqa: E402
from speechmorph.lipsync.landmarks import LandmarkDetector  # noqa: E402
from speechmorph.render import texture  # noqa: E402
from speechmorph.render.composite import corner_of  # noqa: E402
from speechmorph.render.jaw import Jaw, follow, footage_alpha  # noqa: E402
from speechmorph.render.novel import ping_pong  # noqa: E402
from speechmorph.render.renderer import MouthModel, colour_matched, composited  # noqa: E402

REPO = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--configfile", action="append", default=[], help="overlays on params.yaml, as for snakemake")
    ap.add_argument("--results", type=Path, default=None)
    ap.add_argument("--background", action="append", help="footage utterance (default: the run's background)")
    ap.add_argument("--gain", type=float, nargs="+", default=[0.0, 1.0, 1.5, 2.0])
    ap.add_argument("--utterances", type=int, default=15)
    args = ap.parse_args()
    cv2.setNumThreads(1)
    params = config.load([REPO / "params.yaml", *args.configfile], root=REPO)
    r = args.results or REPO / "results" / params["corpus"]["name"]
    region = Region.of(r)
    index, box = region.index(), region.box()
    mouth, masks, alpha = MouthModel.of_run(r, params["render"]), CorpusMasks.of(r).arrays(), Analysis.of(r).alpha()
    training = sorted({u for u, held in zip(index["utterance"], index["holdout"]) if not held})
    detector = LandmarkDetector()

    def footage(uid: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """An utterance's frames (those of its region rows), homographies and analysed α."""
        frames = media.read_frames(IngestedUtterance.of(r, uid=uid).frames)[: int((index["utterance"] == uid).sum())]
        homographies = np.load(Motion.of(r, uid=uid).homographies)[: len(frames)]
        return frames, homographies, footage_alpha(index, alpha, uid, len(frames))

    real = {}
    for uid in training[::10][: args.utterances]:
        frames, homs, own = footage(uid)
        regions = texture.texture_regions(frames, homs, masks, box).astype(np.float32) / 255
        real[uid] = frames, homs, own, regions, detector.clip(frames)
    print(f"{len(real)} validation utterances' real mouths")
    print(f"{'footage':10s} {'gain':>5s} {'r':>6s} {'LMD':>5s} {'ampl.':>5s}")
    for onto in ["own", *(args.background or [Background.of(r).utterance()])]:
        clips = None if onto == "own" else footage(onto)
        for gain in args.gain:
            jaw = Jaw.of(mouth.masks["mouth"], corner_of(mouth.box), gain) if gain else None
            got = {}
            for uid, (frames, homs, own, regions, landmarks) in real.items():
                if clips is not None:
                    order = ping_pong(len(clips[0]), len(regions))
                    frames, homs, back = clips[0][order], clips[1][order], clips[2][order]
                else:
                    back = own
                shown = colour_matched(regions, frames, homs, mouth)
                moved = follow(jaw, mouth.mmm, frames, homs, own, back) if jaw else frames
                got[uid] = detector.clip(encoded(list(composited(shown, moved, homs, mouth, cv2.INTER_LANCZOS4)),
                                                 params["corpus"]["fps"]))
            rows = rows_for({uid: clip[4] for uid, clip in real.items()}, got)
            print(f"{onto:10s} {gain:5.1f} {np.nanmean([x['opening_r'] for x in rows]):6.3f} "
                  f"{np.nanmean([x['lmd'] for x in rows]):5.2f} {np.nanmean([x['amplitude_ratio'] for x in rows]):5.2f}",
                  flush=True)


if __name__ == "__main__":
    main()
