"""Warping frames onto the reference, cropping, and pasting the reference eyes."""

from __future__ import annotations

import cv2
import numpy as np


def to_reference(frame: np.ndarray, h: np.ndarray) -> np.ndarray:
    """Resample ``frame`` (H, W, C) at H(p) for every reference pixel p (H maps reference -> frame)."""
    hgt, wid = frame.shape[:2]
    return cv2.warpPerspective(frame, h, (wid, hgt), flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP,
                               borderMode=cv2.BORDER_REPLICATE)


def box_to_reference(frame: np.ndarray, h: np.ndarray, *, x0: int, y0: int, width: int, height: int) -> np.ndarray:
    """``to_reference(frame, h)[y0:y0 + height, x0:x0 + width]``, resampling only that box
    (the warp of the box's pixel q is that of the reference pixel q + (x0, y0))."""
    shifted = h @ np.array([[1.0, 0.0, x0], [0.0, 1.0, y0], [0.0, 0.0, 1.0]])
    return cv2.warpPerspective(frame, shifted, (width, height), flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP,
                               borderMode=cv2.BORDER_REPLICATE)


def paste(image: np.ndarray, source: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    """Blend ``source`` into ``image`` through the feathered mask ``alpha`` (H, W) in [0, 1]; uint8 out.

    Only the bounding box of ``alpha > 0`` is blended: outside it the blend is ``image`` itself.
    """
    ys, xs = np.nonzero(alpha > 0)
    out = image.copy()
    if len(ys) == 0:
        return out
    box = (slice(ys.min(), ys.max() + 1), slice(xs.min(), xs.max() + 1))
    a = alpha[box][..., None].astype(np.float32)
    blend = image[box].astype(np.float32) * (1 - a) + source[box].astype(np.float32) * a
    out[box] = np.clip(np.round(blend), 0, 255).astype(np.uint8)
    return out


def crop(image: np.ndarray, margin: int) -> np.ndarray:
    """Remove ``margin`` pixels on every side."""
    return image[margin: image.shape[0] - margin, margin: image.shape[1] - margin] if margin else image
