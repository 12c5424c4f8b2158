"""The weighted per-pixel median of a stack of images.

For K images (K, H, W, C) and weights w (K,) >= 0, each pixel and channel takes the smallest
value v of the K at that pixel whose images with values <= v carry at least half the total
weight: the weighted median, which keeps an edge that most of the stack agrees on where a mean
would blur it (Suwajanakorn et al. 2017 combine their candidate mouth textures this way).
"""

from __future__ import annotations

import numpy as np


def weighted_median(stack: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """The weighted median over axis 0 of ``stack`` (K, ...) with ``weights`` (K,); (...) float32."""
    stack = np.asarray(stack, np.float32)
    w = np.asarray(weights, np.float64)
    if stack.shape[0] != len(w) or not len(w):
        raise ValueError(f"weighted median: {stack.shape[0]} images for {len(w)} weights")
    if (w < 0).any() or w.sum() <= 0:
        raise ValueError("weighted median: weights must be non-negative and not all zero")
    order = np.argsort(stack, axis=0, kind="stable")
    values = np.take_along_axis(stack, order, axis=0)
    cumulative = np.cumsum(w[order], axis=0)
    first = (cumulative >= 0.5 * w.sum() - 1e-12).argmax(axis=0)
    return np.take_along_axis(values, first[None], axis=0)[0]
