"""Benchmark of rendering on one core; prints the figures.

    .venv/bin/python benchmarks/render.py [--results results/grid_s1] [--utterances 3]

Renders held-out utterances as the render stage does, by both articulation methods
(thesis-exact: trajectory 7.6 on α and β; default: context-dependent models in the session-
normalised space, variance compensation, β from the nearest training frames; then MMM
synthesis with the top-K β, camera noise, compositing onto the utterance's own frames,
H.264 + AAC encoding; and the default by sample selection, ``render.synthesis: selection``) and
reports frames per second; the baseline measured in the same run
is encoding the same real frames to the same mp4 settings (no synthesis, no compositing).
Target: real time, 25 frames/s, at GRID resolution.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

from speechmorph import media  # noqa: E402
from speechmorph.artifacts import Alignment, Analysis, Flows, IngestedUtterance, Motion, Region  # noqa: E402
from speechmorph.render import selection  # noqa: E402
from speechmorph.render.encode import write_mp4  # noqa: E402
from speechmorph.render.stage import MouthModel, audio_of, render  # noqa: E402
from speechmorph.trajectory import articulator  # noqa: E402
from speechmorph.trajectory.data import read_frame_phones  # noqa: E402

REPO = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", type=Path, default=REPO / "results" / "grid_s1")
    ap.add_argument("--utterances", type=int, default=3)
    args = ap.parse_args()
    cv2.setNumThreads(1)
    top_k = yaml.safe_load((REPO / "params.yaml").read_text())["synthesis"]["top_k_beta"]
    r = args.results
    index = Region.of(r).index()
    uids = sorted(set(index["utterance"][index["holdout"]].tolist()))[: args.utterances]
    work = []
    for uid in uids:
        ingest = IngestedUtterance.of(r, uid=uid)
        work.append((uid, read_frame_phones(Alignment.of(r, uid=uid).frame_phones), media.read_frames(ingest.frames),
                     np.load(Motion.of(r, uid=uid).homographies), audio_of(ingest.path)))
    frames = sum(len(w[1]) for w in work)
    methods = {"thesis": ("thesis", r / "trajectory" / "models.npz", False),
               "default": ("default", r / "trajectory" / "articulator.npz", False),
               "default, sample selection": ("default", r / "trajectory" / "articulator.npz", True)}
    rates = {}
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        for w in work:
            write_mp4(Path(tmp) / f"{w[0]}_real.mp4", iter(w[2]), fps=25, size=w[2].shape[1:3], audio=w[4][0],
                      audio_rate=w[4][1])
        base = frames / (time.perf_counter() - t0)
        for name, (method, path, selected) in methods.items():
            mouth = MouthModel.load(Region.of(r).path, Flows.of(r).path, r / "render" / "noise.npz", method=method)
            art = articulator.load(path)
            t0 = time.perf_counter()
            selector = (selection.Selector(selection.SampleBank.of(art, index, Analysis.of(r).alpha()),
                                           Region.of(r).frames(), mouth.mmm, selection.Costs()) if selected else None)
            setup = time.perf_counter() - t0
            _render(work[0], art, mouth, Path(tmp) / "warm.mp4", top_k, selector)                # compile
            t0 = time.perf_counter()
            for w in work:
                _render(w, art, mouth, Path(tmp) / f"{w[0]}_{method}.mp4", top_k, selector)
            rates[name] = frames / (time.perf_counter() - t0)
            if selected:
                print(f"sample selection: the bank of {len(selector.bank.z)} training frames built in {setup:.2f} s")
    h, w_ = work[0][2].shape[1:3]
    print(f"{len(work)} held-out utterances, {frames} frames at {w_}x{h}")
    print(f"baseline, encoding the real frames (H.264 + AAC): {base:.1f} frames/s on one core")
    for method, rate in rates.items():
        work_done = "selection and warp" if "selection" in method else "synthesis, noise"
        print(f"rendering, {method} (trajectory, {work_done}, compositing, encoding): {rate:.1f} frames/s "
              f"on one core ({base / rate:.1f}x the baseline time; real time is 25 frames/s)")


def _render(work, art, mouth, out, top_k, selector=None):
    """Render one (uid, phones, frames, homographies, audio) onto its own frames."""
    uid, phones, frames, homs, audio = work
    render(phones, art, mouth, frames, homs, out=out, fps=25, top_k=top_k, seed=0, audio=audio, session=uid,
           selector=selector)


if __name__ == "__main__":
    main()
