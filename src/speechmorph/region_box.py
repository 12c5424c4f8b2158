"""The box of the image the MMM models, in stabilized (cropped) frame coordinates.

Shared by the stabilize stage, which keeps only the stabilized pixels inside it, and the mmm
stage (:mod:`speechmorph.mmm.region`), which models them. A box is a dict ``x``, ``y``,
``width``, ``height`` (px, stabilized coordinates) and ``margin_px`` (the crop margin: add it for
reference-frame coordinates).
"""

from __future__ import annotations

import numpy as np


def box_of(mask: np.ndarray, grow: float, margin: int) -> dict:
    """Box around ``mask`` (reference-frame (H, W) bool), grown and moved into the coordinates of
    frames cropped by ``margin`` px; even width and height."""
    if not mask.any():
        raise ValueError("region: the mask is empty")
    ys, xs = np.nonzero(mask)
    h, w = mask.shape[0] - 2 * margin, mask.shape[1] - 2 * margin
    gx, gy = grow * (xs.max() - xs.min() + 1), grow * (ys.max() - ys.min() + 1)
    x0 = max(0, int(np.floor(xs.min() - gx)) - margin)
    y0 = max(0, int(np.floor(ys.min() - gy)) - margin)
    x1 = min(w, int(np.ceil(xs.max() + 1 + gx)) - margin)
    y1 = min(h, int(np.ceil(ys.max() + 1 + gy)) - margin)
    x1 -= (x1 - x0) % 2
    y1 -= (y1 - y0) % 2
    return {"x": x0, "y": y0, "width": x1 - x0, "height": y1 - y0, "margin_px": margin}


def box_for(masks: dict, cfg: dict, margin: int) -> dict:
    """The region box of the ``mmm`` params block ``cfg`` (``region``: ``mouth`` or ``face``,
    ``region_grow``) around the reference-frame ``masks``, for frames cropped by ``margin`` px."""
    return box_of(masks["mouth"] if cfg["region"] == "mouth" else masks["head"], cfg["region_grow"], margin)


def cut(image: np.ndarray, box: dict) -> np.ndarray:
    """``image`` (H, W, ...) in stabilized coordinates cut to ``box``."""
    return image[box["y"]: box["y"] + box["height"], box["x"]: box["x"] + box["width"]]


def cut_reference(image: np.ndarray, box: dict) -> np.ndarray:
    """A reference-frame (uncropped) image cut to ``box``."""
    m = box["margin_px"]
    return cut(image[m: image.shape[0] - m, m: image.shape[1] - m] if m else image, box)
