"""Per-frame head pose by tracking: each frame's homography starts from the previous frame's.

A frame is warped onto the reference with the starting homography H0, correspondences are
found from the tracker's reference image to that warped frame (small motions, since the head
moves little between frames), and the residual homography R fitted to them on the rigid region
gives H = H0 @ R (reference -> frame); ``iterations`` repeats the refinement. The
correspondences are those of a grid of points (every 4 px) inside the rigid region, in a
window around it (:class:`Window`), found by one of two matchers:

- :class:`DenseMatches` (``stabilize.correspondences: dense``, the default and the thesis'
  way): the dense optical flow of the whole window, read at the grid points;
- :class:`SparseMatches` (``sparse``): the grid points alone, tracked by pyramidal
  Lucas-Kanade (OpenCV), which skips the dense flow: tracking and warping run at 120 frames/s
  on one core instead of 55 on GRID clips (``benchmarks/preprocessing.py``), at a small cost
  in accuracy (README "Preprocessing").

A fit is *implausible* when fewer than :data:`MIN_INLIER_SHARE` of the grid points agree with
it, or when it moves the head box by more than ``max_jump_px`` from the previous pose; the
tracker then retries from its start pose, and if that fails too it keeps the previous pose
(the frame is counted as *held*).

:func:`track_frames` tracks every ``every``-th frame (and the last) and interpolates the poses of
the frames between two tracked ones, unless the head moved more than a threshold between them;
then those frames are tracked too (``stabilize.track_every``, ``stabilize.retrack_above_px``).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from . import homography, warp
from ..flow import FlowEstimator, match_brightness

MIN_INLIER_SHARE = 0.5
WINDOW_PAD_PX = 16
MATCHERS = ("dense", "sparse")
LK_WINDOW_PX, LK_LEVELS = 15, 3                 # SparseMatches: Lucas-Kanade window, pyramid levels above the image
LK_STOP = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 30, 0.01)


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

    def corners(self) -> np.ndarray:
        """The box's corners (4, 2), x then y (px)."""
        return np.array([[self.x0, self.y0], [self.x1, self.y0], [self.x0, self.y1], [self.x1, self.y1]], float)


def window_flow(est: FlowEstimator, ref: np.ndarray, grey: np.ndarray, *, region: np.ndarray,
                window: Window) -> np.ndarray:
    """Flow (2, h, w) from ``ref`` to ``grey`` (brightness-matched inside ``region``, which the
    window holds), in the window."""
    ref, region = window.cut(ref), window.cut(region)
    return est(ref, match_brightness(window.cut(grey), ref, region))


def median_motion(flow: np.ndarray, region: np.ndarray, window: Window) -> float:
    """Median flow magnitude (px) over ``region`` of a window flow."""
    r = window.cut(region)
    return float(np.median(np.hypot(flow[0][r], flow[1][r])))


class DenseMatches:
    """Grid points of ``region`` in the reference ``ref`` and where the dense flow (``est``) of
    the window sends them in a frame: ``matches(grey) -> (src, dst, points)``, window
    coordinates, ``points`` the size of the grid."""

    def __init__(self, est: FlowEstimator, ref: np.ndarray, region: np.ndarray, window: Window):
        self.est, self.ref, self.region, self.window = est, ref, region, window

    def __call__(self, grey: np.ndarray) -> tuple[np.ndarray, np.ndarray, int]:
        flow = window_flow(self.est, self.ref, grey, region=self.region, window=self.window)
        src, dst = homography.correspondences(flow, self.window.cut(self.region))
        return src, dst, len(src)


class SparseMatches:
    """The same grid points tracked from ``ref`` into a frame (brightness-matched inside
    ``region``) by pyramidal Lucas-Kanade; points it loses are left out (and count against the
    inlier share)."""

    def __init__(self, ref: np.ndarray, region: np.ndarray, window: Window):
        self.window = window
        self.ref_window, self.region_window = window.cut(ref), window.cut(region)
        self.points = homography.grid_points(self.region_window)

    def __call__(self, grey: np.ndarray) -> tuple[np.ndarray, np.ndarray, int]:
        image = match_brightness(self.window.cut(grey), self.ref_window, self.region_window)
        found, status, _ = cv2.calcOpticalFlowPyrLK(self.ref_window, image, self.points[:, None], None,
                                                    winSize=(LK_WINDOW_PX, LK_WINDOW_PX), maxLevel=LK_LEVELS,
                                                    criteria=LK_STOP)
        ok = status.ravel() == 1
        return self.points[ok], found.reshape(-1, 2)[ok], len(self.points)


def matcher(kind: str, est: FlowEstimator, ref: np.ndarray, region: np.ndarray) -> DenseMatches | SparseMatches:
    """The ``stabilize.correspondences`` matcher ``kind`` against ``ref`` (grey) on ``region``."""
    if kind not in MATCHERS:
        raise ValueError(f"stabilize.correspondences: unknown matcher {kind!r}; expected one of {MATCHERS}")
    window = Window.around(region)
    return DenseMatches(est, ref, region, window) if kind == "dense" else SparseMatches(ref, region, window)


def refine(matches: DenseMatches | SparseMatches, grey: np.ndarray, start: np.ndarray, *,
           iterations: int) -> tuple[np.ndarray, float]:
    """Homography (3, 3) reference -> ``grey`` refined from ``start``; and its inlier share
    (0 when the matcher kept too few points to fit: an implausible fit)."""
    h, share = start, 0.0
    offset = np.float32([matches.window.x0, matches.window.y0])
    for _ in range(iterations):
        src, dst, points = matches(warp.to_reference(grey, h))
        if len(src) < homography.MIN_POINTS:
            return h, 0.0
        residual, inliers = homography.fit(src + offset, dst + offset)
        h = h @ residual
        h = h / h[2, 2]
        share = float(inliers.sum() / points)
    return h, share


@dataclass
class Pose:
    """One frame's fit: ``h`` (3, 3) reference -> frame, the share of inlier correspondences,
    and how it was obtained: ``tracked``, ``restarted`` (from the start pose) or ``held``."""

    h: np.ndarray
    inlier_share: float
    how: str


class HeadTracker:
    """Tracks the head pose through grey frames against the reference image of ``matches``
    (call once per frame, in order), starting from the pose ``start``; ``box`` (4, 2): the head
    box corners whose jumps are checked."""

    def __init__(self, matches: DenseMatches | SparseMatches, box: np.ndarray, iterations: int,
                 max_jump_px: float, start: np.ndarray | None = None):
        self.matches, self.box = matches, box
        self.iterations, self.max_jump_px = iterations, max_jump_px
        self.start = np.eye(3) if start is None else start
        self.previous = self.start

    def _jump(self, h: np.ndarray) -> float:
        return float(np.linalg.norm(homography.apply(h, self.box) - homography.apply(self.previous, self.box),
                                    axis=1).max())

    def _plausible(self, h: np.ndarray, share: float) -> bool:
        return share >= MIN_INLIER_SHARE and self._jump(h) <= self.max_jump_px

    def __call__(self, grey: np.ndarray) -> Pose:
        h, share = refine(self.matches, grey, self.previous, iterations=self.iterations)
        pose = Pose(h, share, "tracked")
        if not self._plausible(h, share) and self.previous is not self.start:
            h, share = refine(self.matches, grey, self.start, iterations=self.iterations)
            pose = Pose(h, share, "restarted")
        if not self._plausible(h, share):
            pose = Pose(self.previous.copy(), share, "held")
        self.previous = pose.h
        return pose


def interpolated(a: np.ndarray, b: np.ndarray, share: float) -> np.ndarray:
    """The homography a fraction ``share`` of the way from ``a`` to ``b`` (both (3, 3), H[2, 2] = 1):
    the entries interpolated linearly, renormalised."""
    h = (1 - share) * a + share * b
    return h / h[2, 2]


def track_frames(tracker: HeadTracker, greys: list[np.ndarray], *, every: int, retrack_above_px: float,
                 points: np.ndarray) -> list[Pose]:
    """The pose of every grey frame. Frames 0, ``every``, 2 ``every``, ... and the last are tracked
    in order, each from the previous tracked one; the frames between two tracked ones get
    :func:`interpolated` poses (``how`` ``interpolated``, inlier share NaN) unless the two tracked
    poses send some of ``points`` (N, 2), reference coordinates, more than ``retrack_above_px``
    apart: then they are tracked too, in order from the first. ``every`` 1 tracks every frame."""
    if not greys:
        return []
    poses: list[Pose | None] = [None] * len(greys)
    poses[0] = tracker(greys[0])
    anchors = sorted(set(range(0, len(greys), every)) | {len(greys) - 1})
    for a, b in zip(anchors, anchors[1:]):
        tracker.previous = poses[a].h
        poses[b] = tracker(greys[b])
        if b - a == 1:
            continue
        moved = float(np.linalg.norm(homography.apply(poses[b].h, points) - homography.apply(poses[a].h, points),
                                     axis=1).max())
        if moved > retrack_above_px:
            tracker.previous = poses[a].h
            for i in range(a + 1, b):
                poses[i] = tracker(greys[i])
        else:
            for i in range(a + 1, b):
                poses[i] = Pose(interpolated(poses[a].h, poses[b].h, (i - a) / (b - a)), float("nan"), "interpolated")
    return poses
