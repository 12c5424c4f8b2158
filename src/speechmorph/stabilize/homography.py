"""Robust least-squares planar perspective warps from flow correspondences.

A homography H (3x3, H[2, 2] = 1, 8 free parameters) maps reference coordinates
to frame coordinates. It is fitted to the correspondences p -> p + flow(p) at a
grid of reference pixels inside a mask: RANSAC finds the rigid majority (lips and
blinks move non-rigidly and are outliers), then least squares over the inliers.
"""

from __future__ import annotations

import cv2
import numpy as np

GRID_STEP_PX = 4
RANSAC_PX = 1.0
MIN_POINTS = 8                  # fewer correspondences than this give no fit


def grid_points(mask: np.ndarray, step: int = GRID_STEP_PX) -> np.ndarray:
    """(x, y) points (N, 2) float32 of a grid of spacing ``step`` px inside ``mask``."""
    ys, xs = np.mgrid[0:mask.shape[0]:step, 0:mask.shape[1]:step]
    keep = mask[ys, xs]
    return np.stack([xs[keep], ys[keep]], axis=1).astype(np.float32)


def correspondences(flow: np.ndarray, mask: np.ndarray, step: int = GRID_STEP_PX) -> tuple[np.ndarray, np.ndarray]:
    """Reference points (N, 2) on a grid inside ``mask`` and where the flow sends them (N, 2), float32."""
    src = grid_points(mask, step)
    xs, ys = src[:, 0].astype(int), src[:, 1].astype(int)
    dst = src + np.stack([flow[0, ys, xs], flow[1, ys, xs]], axis=1)
    return src, dst.astype(np.float32)


def fit(src: np.ndarray, dst: np.ndarray, ransac_px: float = RANSAC_PX) -> tuple[np.ndarray, np.ndarray]:
    """Homography with dst ~ H(src): RANSAC inliers, then least squares on them.

    Returns (H (3, 3) float64, inlier mask (N,) bool).
    """
    if len(src) < MIN_POINTS:
        raise ValueError(f"too few correspondences ({len(src)}) to fit a homography")
    _, inliers = cv2.findHomography(src, dst, cv2.RANSAC, ransac_px, maxIters=2000, confidence=0.999)
    inliers = inliers.ravel().astype(bool)
    h, _ = cv2.findHomography(src[inliers], dst[inliers], 0)
    return h / h[2, 2], inliers


def apply(h: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Map (N, 2) points through homography ``h``."""
    p = np.c_[points, np.ones(len(points))] @ h.T
    return p[:, :2] / p[:, 2:]


def corner_error(h_est: np.ndarray, h_true: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """Distances (4,) in px between where two homographies send the corners of a (height, width) frame."""
    hgt, wid = size
    corners = np.array([[0, 0], [wid - 1, 0], [0, hgt - 1], [wid - 1, hgt - 1]], float)
    return np.linalg.norm(apply(h_est, corners) - apply(h_true, corners), axis=1)


def corner_shift(h: np.ndarray, size: tuple[int, int]) -> float:
    """Largest displacement (px) of a frame corner under ``h``."""
    return float(corner_error(h, np.eye(3), size).max())
