"""Per-frame head pose by tracking: each frame's homography starts from the previous frame's.

A frame is warped onto the reference with the starting homography H0, flow is computed
from the tracker's reference image to that warped frame (small, since the head moves
little between frames), and the residual homography R fitted to it on the rigid region
gives H = H0 @ R (reference -> frame); ``iterations`` repeats the refinement. Flows are
computed only in a window around the rigid region (:class:`Window`), which is where the
correspondences are.

A fit is *implausible* when fewer than :data:`MIN_INLIER_SHARE` of the correspondences
agree with it, or when it moves the head box by more than ``max_jump_px`` from the
previous pose; the tracker then retries from its start pose, and if that fails too it
keeps the previous pose (the frame is counted as *held*).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import homography, warp
from ..flow import FlowEstimator, match_brightness

MIN_INLIER_SHARE = 0.5
WINDOW_PAD_PX = 16


@dataclass(frozen=True)
class Window:
    """A box ``[y0:y1, x0:x1]`` of the frame (px)."""

    y0: int
    y1: int
    x0: int
    x1: int

    @classmethod
    def around(cls, mask: np.ndarray, pad: int = WINDOW_PAD_PX) -> "Window":
        ys, xs = np.nonzero(mask)
        h, w = mask.shape
        return cls(max(0, ys.min() - pad), min(h, ys.max() + 1 + pad), max(0, xs.min() - pad), min(w, xs.max() + 1 + pad))

    def cut(self, image: np.ndarray) -> np.ndarray:
        return np.ascontiguousarray(image[self.y0:self.y1, self.x0:self.x1])


def window_flow(est: FlowEstimator, ref: np.ndarray, grey: np.ndarray, *, region: np.ndarray,
                window: Window) -> np.ndarray:
    """Flow (2, h, w) from ``ref`` to ``grey`` (brightness-matched inside ``region``), in the window."""
    return est(window.cut(ref), window.cut(match_brightness(grey, ref, region)))


def median_motion(flow: np.ndarray, region: np.ndarray, window: Window) -> float:
    """Median flow magnitude (px) over ``region`` of a window flow."""
    r = window.cut(region)
    return float(np.median(np.hypot(flow[0][r], flow[1][r])))


def refine(est: FlowEstimator, ref: np.ndarray, grey: np.ndarray, region: np.ndarray, window: Window,
           start: np.ndarray, *, iterations: int) -> tuple[np.ndarray, float]:
    """Homography (3, 3) reference -> ``grey`` refined from ``start``; and its inlier share."""
    h, share = start, 0.0
    for _ in range(iterations):
        flow = window_flow(est, ref, warp.to_reference(grey, h), region=region, window=window)
        src, dst = homography.correspondences(flow, window.cut(region))
        offset = np.float32([window.x0, window.y0])
        residual, inliers = homography.fit(src + offset, dst + offset)
        h = h @ residual
        h = h / h[2, 2]
        share = float(inliers.mean())
    return h, share


@dataclass
class Pose:
    """One frame's fit: ``h`` (3, 3) reference -> frame, the share of inlier correspondences,
    and how it was obtained: ``tracked``, ``restarted`` (from the start pose) or ``held``."""

    h: np.ndarray
    inlier_share: float
    how: str


class HeadTracker:
    """Tracks the head pose through grey frames against a grey ``ref`` image (call once per frame,
    in order), starting from the pose ``start``."""

    def __init__(self, est: FlowEstimator, ref: np.ndarray, region: np.ndarray, box: np.ndarray,
                 iterations: int, max_jump_px: float, start: np.ndarray | None = None):
        self.est, self.ref, self.region, self.box = est, ref, region, box
        self.window = Window.around(region)
        self.iterations, self.max_jump_px = iterations, max_jump_px
        self.start = np.eye(3) if start is None else start
        self.previous = self.start

    def _jump(self, h: np.ndarray) -> float:
        return float(np.linalg.norm(homography.apply(h, self.box) - homography.apply(self.previous, self.box),
                                    axis=1).max())

    def _plausible(self, h: np.ndarray, share: float) -> bool:
        return share >= MIN_INLIER_SHARE and self._jump(h) <= self.max_jump_px

    def __call__(self, grey: np.ndarray) -> Pose:
        h, share = refine(self.est, self.ref, grey, self.region, self.window, self.previous, iterations=self.iterations)
        pose = Pose(h, share, "tracked")
        if not self._plausible(h, share) and self.previous is not self.start:
            h, share = refine(self.est, self.ref, grey, self.region, self.window, self.start,
                              iterations=self.iterations)
            pose = Pose(h, share, "restarted")
        if not self._plausible(h, share):
            pose = Pose(self.previous.copy(), share, "held")
        self.previous = pose.h
        return pose
