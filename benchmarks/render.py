"""Benchmark of rendering on one core; prints the figures.

    .venv/bin/python benchmarks/render.py [--results results/grid_s1] [--utterances 3]

Renders held-out utterances as the render stage does (:class:`speechmorph.render.stage.Renderer`),
by both articulation methods (thesis-exact: trajectory 7.6 on α and β, MMM synthesis with the
top-K β, camera noise; default: the window regression in the session-normalised space, variance
compensation, its mouths by MMM synthesis, by sample selection (``render.synthesis: selection``)
or by the texture of real frames (``samples``, the default, with the settings of params.yaml and
the run's texture bank, Lanczos compositing)); compositing onto the utterance's own frames,
H.264 + AAC encoding; and reports frames per second. The baseline measured in the same run is
encoding the same real frames to the same mp4 settings (no synthesis, no compositing). Target:
real time, 25 frames/s, at GRID resolution.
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
from speechmorph.artifacts import (Alignment, Analysis, Articulator, Flows, IngestedUtterance, Motion, NoiseModel, Region,  # noqa: E402
                                   TextureBank)
from speechmorph.render.encode import write_mp4  # noqa: E402
from speechmorph.render.stage import Renderer  # noqa: E402
from speechmorph.render.real_clip import audio_of  # noqa: E402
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
    params = yaml.safe_load((REPO / "params.yaml").read_text())["render"]
    common = dict(fps=25, top_k=top_k, seed=0, analysis=Analysis.of(r).path, selection_costs=params["selection"],
                  samples=params["samples"], texture_bank=TextureBank.of(r).path, noise_level=params["noise_level"],
                  temporal_contrast=params["temporal_contrast"])
    methods = {"thesis": ("thesis", "mmm", "linear"), "default, MMM synthesis": ("default", "mmm", "linear"),
               "default, sample selection": ("default", "selection", "linear"),
               "default, samples (the default)": ("default", "samples", "lanczos")}
    rates = {}
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        for w in work:
            write_mp4(Path(tmp) / f"{w[0]}_real.mp4", iter(w[2]), fps=25, size=w[2].shape[1:3], audio=w[4][0],
                      audio_rate=w[4][1])
        base = frames / (time.perf_counter() - t0)
        for name, (method, synthesis, kernel) in methods.items():
            t0 = time.perf_counter()
            path = Articulator.for_method(r, method).path
            renderer = Renderer(Region.of(r).path, Flows.of(r).path, NoiseModel.of(r).path, path, method,
                                synthesis=synthesis, compositing=kernel, **common)
            setup = time.perf_counter() - t0
            _render(work[0], renderer, Path(tmp) / "warm.mp4")                # compile
            t0 = time.perf_counter()
            for w in work:
                _render(w, renderer, Path(tmp) / f"{w[0]}_{method}.mp4")
            rates[name] = (frames / (time.perf_counter() - t0), setup)
    h, w_ = work[0][2].shape[1:3]
    print(f"{len(work)} held-out utterances, {frames} frames at {w_}x{h}")
    print(f"baseline, encoding the real frames (H.264 + AAC): {base:.1f} frames/s on one core")
    for method, (rate, setup) in rates.items():
        print(f"rendering, {method} (trajectory, mouths, compositing, encoding): {rate:.1f} frames/s on one core "
              f"({base / rate:.1f}x the baseline time; real time is 25 frames/s; set-up {setup:.2f} s)")


def _render(work, renderer: Renderer, out: Path) -> None:
    """Render one (uid, phones, frames, homographies, audio) onto its own frames."""
    uid, phones, frames, homs, audio = work
    renderer.onto(phones, frames, homs, out, audio=audio, session=uid)


if __name__ == "__main__":
    main()
