"""Benchmark of the registration's windowed search against the whole-frame search; prints the figures.

    .venv/bin/python benchmarks/registration.py [--results results/grid_s1] [--utterances 300]

For every ingested utterance of a run (its masks and reference from ``masks/``), the first
non-blank frame is registered twice, one core: by :class:`~speechmorph.stabilize.register.Registrar`
(a half-resolution pass, then the full-resolution grids in a window around its peak) and by the
same grids searched over the whole frame (``whole_frame=True``, the search before the window). Printed: the largest
difference of the best correlation, the corner distances between the two similarities (px, at
the reference frame's size; the same pick gives ~1e-4 px, from the response's float sums), and
the time per utterance of each.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import cv2
import numpy as np

from speechmorph import media
from speechmorph.artifacts import CorpusMasks, IngestedUtterance
from speechmorph.flow import to_grey
from speechmorph.stabilize import homography
from speechmorph.stabilize.register import Registrar
from speechmorph.stabilize.stage import own_reference_frame, rigid_region
from speechmorph.stabilize.track import Window

REPO = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", type=Path, default=REPO / "results" / "grid_s1")
    ap.add_argument("--utterances", type=int, default=300)
    args = ap.parse_args()
    cv2.setNumThreads(1)
    masks = CorpusMasks.of(args.results).arrays()
    ref = to_grey(masks["reference"])
    reg = Registrar(ref, masks["eyes"], masks["mouth"])
    window = Window.around(rigid_region(masks))
    ingests = IngestedUtterance.every(args.results)[: args.utterances]
    n = 0
    corner, score_diff, t_window, t_whole = [], [], 0.0, 0.0
    for ingest in ingests:
        if not ingest.ok:
            continue
        greys = [to_grey(f) for f in media.iter_frames(ingest.frames)]
        first = greys[own_reference_frame(greys, ref, window)]
        t0 = time.perf_counter()
        h_window, score_window = reg(first)
        t1 = time.perf_counter()
        h_whole, score_whole = reg(first, whole_frame=True)
        t2 = time.perf_counter()
        t_window, t_whole = t_window + t1 - t0, t_whole + t2 - t1
        n += 1
        score_diff.append(abs(score_window - score_whole))
        corner.append(float(homography.corner_error(h_window, h_whole, ref.shape).max()))
    corner = np.array(corner)
    print(f"{n} utterances of {args.results}")
    print(f"best correlation, largest difference: {max(score_diff):.1e}")
    print(f"corner distance between the two similarities (px): median {np.median(corner):.2e}, "
          f"max {corner.max():.2e}; above 0.01 px: {(corner > 0.01).sum()}")
    print(f"time per utterance, one core: windowed {1000 * t_window / n:.1f} ms, whole frame "
          f"{1000 * t_whole / n:.1f} ms: {t_whole / t_window:.2f}x")


if __name__ == "__main__":
    main()
