"""Benchmark of the preprocessing stages on real GRID clips; prints the figures.

    .venv/bin/python benchmarks/preprocessing.py [--clips 10] [--grid ../shared/corpora/grid_s1]

- alignment: pocketsphinx forced alignment, real-time factor (aligner time / audio time);
- stabilization, one core (OpenCV limited to one thread): frames per second of the
  head tracking (grid correspondences + robust homography fit) + warp, with the dense DIS flow,
  the sparse Lucas-Kanade points (``stabilize.correspondences``) and the dense ILK flow (one
  clip), and plain decoding of the same frames as the baseline measured in the same run.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import cv2
import numpy as np

from speechmorph import media
from speechmorph.alignment import read_grid_align, words_of
from speechmorph.artifacts import CorpusMasks
from speechmorph.masks import auto
from speechmorph.align.aligner import ForcedAligner
from speechmorph.stabilize import warp
from speechmorph.flow import FlowEstimator, to_grey
from speechmorph.stabilize.stage import head_box
from speechmorph.stabilize.track import HeadTracker, matcher

REPO = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--grid", type=Path, default=REPO.parent / "shared" / "corpora" / "grid_s1")
    ap.add_argument("--clips", type=int, default=10)
    args = ap.parse_args()
    cv2.setNumThreads(1)
    clips = sorted((args.grid / "video").glob("*.mpg"))[: args.clips]

    aligner = ForcedAligner()
    align_s = audio_s = 0.0
    for clip in clips:
        audio = media.to_mono_16k(clip)
        words = words_of(read_grid_align(args.grid / "align" / f"{clip.stem}.align"))
        t0 = time.perf_counter()
        aligner.align(audio, words)
        align_s += time.perf_counter() - t0
        audio_s += len(audio) / 16000
    print(f"alignment: {len(clips)} clips, {audio_s:.1f} s of audio in {align_s:.2f} s: real-time factor {align_s / audio_s:.4f}")

    frames = [media.read_frames(c) for c in clips]
    n = sum(len(f) for f in frames)
    t0 = time.perf_counter()
    for c in clips:
        for _ in media.iter_frames(c):
            pass
    decode_fps = n / (time.perf_counter() - t0)
    reference = frames[0][0]
    masks_npz = CorpusMasks.of(REPO / "results" / "grid_s1").path
    if masks_npz.exists():
        m = np.load(masks_npz)
        region, reference = m["head"] & ~m["mouth"] & ~m["eyes"], m["reference"]
    else:
        region = auto.head_mask(auto.background_mask(reference))
    ref = to_grey(reference)
    print(f"decoding (baseline): {n} frames at {decode_fps:.0f} frames/s")
    for kind, backend, subset in (("dense", "dis", frames), ("sparse", "dis", frames), ("dense", "ilk", frames[:1])):
        est = FlowEstimator(backend)
        count = sum(len(f) for f in subset)
        t0 = time.perf_counter()
        for clip_frames in subset:
            own = to_grey(clip_frames[0])              # tracked against its own first frame, as the stage does
            tracker = HeadTracker(matcher(kind, est, own, region), head_box(region), 1, 0.05 * min(ref.shape))
            for frame in clip_frames:
                warp.to_reference(frame, tracker(to_grey(frame)).h)
        fps = count / (time.perf_counter() - t0)
        what = "sparse Lucas-Kanade" if kind == "sparse" else f"dense {backend}"
        print(f"stabilization (tracking + warp), {what}: {count} frames at {fps:.1f} frames/s on one core "
              f"({decode_fps / fps:.0f}x the decoding time)")


if __name__ == "__main__":
    main()
