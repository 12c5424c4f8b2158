"""Plain-numpy reference implementations of the warping kernels in :mod:`.warping`.

Slow and obviously correct; the tests compare the numba kernels against these.
Conventions as in :mod:`.warping`: images (H, W, C) float32, flows (2, H, W)
float32 (dx, dy), source pixel p goes to p + flow(p).
"""

from __future__ import annotations

import numpy as np

from .warping import HOLE_WEIGHT


def backward_warp(image: np.ndarray, flow: np.ndarray) -> np.ndarray:
    """Figure A-1: out(p) = BILINEAR(image, p + flow(p)), coordinates clamped to the image."""
    h, w = image.shape[:2]
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float64)
    x = np.clip(xs + flow[0], 0, w - 1)
    y = np.clip(ys + flow[1], 0, h - 1)
    x0 = np.minimum(np.floor(x).astype(int), w - 2) if w > 1 else np.zeros_like(x, int)
    y0 = np.minimum(np.floor(y).astype(int), h - 2) if h > 1 else np.zeros_like(y, int)
    fx, fy = (x - x0)[..., None], (y - y0)[..., None]
    x1, y1 = np.minimum(x0 + 1, w - 1), np.minimum(y0 + 1, h - 1)
    out = (image[y0, x0] * (1 - fx) * (1 - fy) + image[y0, x1] * fx * (1 - fy)
           + image[y1, x0] * (1 - fx) * fy + image[y1, x1] * fx * fy)
    return out.astype(np.float32)


def splat(image: np.ndarray, flow: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Bilinear forward splat: (weighted sums (H, W, C), weights (H, W)), both float64."""
    h, w, c = image.shape
    acc = np.zeros((h, w, c))
    weight = np.zeros((h, w))
    for j in range(h):
        for i in range(w):
            x, y = i + float(flow[0, j, i]), j + float(flow[1, j, i])
            x0, y0 = int(np.floor(x)), int(np.floor(y))
            fx, fy = x - x0, y - y0
            for dy, wy in ((0, 1 - fy), (1, fy)):
                for dx, wx in ((0, 1 - fx), (1, fx)):
                    xx, yy = x0 + dx, y0 + dy
                    if 0 <= xx < w and 0 <= yy < h and wx * wy > 0:
                        acc[yy, xx] += wx * wy * image[j, i]
                        weight[yy, xx] += wx * wy
    return acc, weight


def forward_warp(image: np.ndarray, flow: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Forward warp with holes marked: (warped (H, W, C) float32, hole (H, W) bool)."""
    acc, weight = splat(image, flow)
    hole = weight <= HOLE_WEIGHT
    out = np.where(hole[..., None], 0.0, acc / np.maximum(weight, HOLE_WEIGHT)[..., None])
    return out.astype(np.float32), hole


def _fill_line(values: np.ndarray, hole: np.ndarray) -> bool:
    known = np.flatnonzero(~hole)
    if known.size == 0:
        return False
    idx = np.arange(len(hole))
    for ch in range(values.shape[1]):
        values[:, ch] = np.interp(idx, known, values[known, ch])
    return True


def fill_holes(image: np.ndarray, hole: np.ndarray) -> np.ndarray:
    """Appendix C: each row's holes linearly interpolated between their non-hole endpoints (the
    nearest endpoint at a row's ends); rows with no non-hole pixel are then filled by columns."""
    out = image.astype(np.float32).copy()
    done = np.ones(hole.shape[0], bool)
    for j in range(hole.shape[0]):
        done[j] = _fill_line(out[j], hole[j])
    if not done.all():
        for i in range(hole.shape[1]):
            _fill_line(out[:, i], ~done)
    return out
