"""Compositing a synthetic mouth onto a background sequence (thesis 8.2).

The synthetic mouth region lives in stabilized (reference-frame) coordinates. Each
background frame has its homography H_t (reference -> frame) from the stabilize stage,
which is the perspective warp that puts the reference's head onto that frame: the thesis
estimates it from flow between the background and synthetic frames inside the head mask;
the stabilize stage has already done exactly that (robustly, across sessions), so its
homography is reused. The region's colour is matched to the background's (one per-channel
gain and offset per utterance, from the ring of the region outside the mouth mask, where
both show skin), the region and the feathered mouth mask are warped by H_t, and the mouth
is blended in through the warped feathered mask.
"""

from __future__ import annotations

import cv2
import numpy as np


def corner_of(box: dict) -> tuple[int, int]:
    """The MMM region's top-left corner (x, y) in reference-frame (uncropped) coordinates."""
    return box["x"] + box["margin_px"], box["y"] + box["margin_px"]


def _at(corner: tuple[int, int]) -> np.ndarray:
    """The translation (3, 3) from region to reference-frame coordinates."""
    return np.array([[1, 0, corner[0]], [0, 1, corner[1]], [0, 0, 1]], float)


def warp_region(image: np.ndarray, *, corner: tuple[int, int], h: np.ndarray, size: tuple[int, int],
                interpolation: int = cv2.INTER_LINEAR) -> np.ndarray:
    """``image`` (h, w, C) placed at ``corner`` (x, y) of the reference frame, warped by the
    homography ``h`` (reference -> frame) into a frame of (height, width) ``size`` with OpenCV's
    ``interpolation`` kernel; float32."""
    out = cv2.warpPerspective(image.astype(np.float32), h @ _at(corner), (size[1], size[0]), flags=interpolation,
                              borderMode=cv2.BORDER_CONSTANT, borderValue=0)
    return out if out.ndim == 3 else out[..., None]


def background_region(background: np.ndarray, *, corner: tuple[int, int], h: np.ndarray,
                      shape: tuple[int, int]) -> np.ndarray:
    """The background frame's own MMM region ((h, w) ``shape``), resampled into reference
    coordinates through ``h``; float32 [0, 1]."""
    return cv2.warpPerspective(background.astype(np.float32) / 255, h @ _at(corner), (shape[1], shape[0]),
                               flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP, borderMode=cv2.BORDER_REPLICATE)


def colour_transform(synthetic: np.ndarray, background: np.ndarray, ring: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-channel gain and offset (3,) mapping the synthetic regions' colour on ``ring`` to the
    backgrounds' (mean and standard deviation over all frames at once: one transform per
    utterance, so that the mouth does not flicker). Both (T, h, w, 3) float."""
    s, b = synthetic[:, ring], background[:, ring]
    gain = b.std((0, 1)) / np.maximum(s.std((0, 1)), 1e-6)
    return gain.astype(np.float32), (b.mean((0, 1)) - gain * s.mean((0, 1))).astype(np.float32)


def composite(background: np.ndarray, synthetic: np.ndarray, mouth_soft: np.ndarray,
              *, corner: tuple[int, int], h: np.ndarray, interpolation: int = cv2.INTER_LINEAR) -> np.ndarray:
    """One composite frame (H, W, 3) uint8: ``synthetic`` (h, w, 3) float [0, 1] region in
    reference coordinates (colour already matched) warped by ``h`` (reference -> frame) with the
    ``interpolation`` kernel (the mask always bilinearly) onto the ``background`` (H, W, 3) uint8
    frame through the warped feathered ``mouth_soft`` (h, w)."""
    size = background.shape[:2]
    warped = np.clip(warp_region(synthetic, corner=corner, h=h, size=size, interpolation=interpolation), 0, 1)
    alpha = warp_region(mouth_soft.astype(np.float32), corner=corner, h=h, size=size)
    out = background.astype(np.float32) / 255 * (1 - alpha) + warped * alpha
    return np.clip(np.round(out * 255), 0, 255).astype(np.uint8)
