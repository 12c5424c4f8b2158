"""Dense optical flow between grey images, in the package convention.

``flow(reference, image)`` is (2, H, W) float32 (dx, dy): the reference pixel at p
corresponds to p + flow[:, p] in ``image``.

Backends: ``dis`` (OpenCV's DIS, medium preset refined to full resolution: the fast
default) and ``ilk`` (scikit-image's iterative Lucas-Kanade, coarse to fine, a
gradient method in the spirit of Bergen et al., the thesis' choice; slower).
"""

from __future__ import annotations

import cv2
import numpy as np

BACKENDS = ("dis", "ilk")


def to_grey(frame: np.ndarray) -> np.ndarray:
    """(H, W, 3) uint8 RGB -> (H, W) uint8 grey, C-contiguous."""
    return np.ascontiguousarray(cv2.cvtColor(frame, cv2.COLOR_RGB2GRAY))


def match_brightness(grey: np.ndarray, reference: np.ndarray, region: np.ndarray) -> np.ndarray:
    """``grey`` (uint8) with gain and offset set so that its mean and standard deviation inside
    ``region`` equal the reference's: flow assumes constant brightness, and lighting differs
    between recording sessions."""
    g, r = grey[region].astype(np.float32), reference[region].astype(np.float32)
    gain = r.std() / max(float(g.std()), 1e-6)
    out = (grey.astype(np.float32) - g.mean()) * gain + r.mean()
    return np.clip(np.round(out), 0, 255).astype(np.uint8)


class FlowEstimator:
    """Reusable flow estimator for one backend (the DIS object is built once); ``finest_scale``:
    DIS's finest pyramid level (0: refined to full resolution; 1: half resolution, upsampled)."""

    def __init__(self, backend: str = "dis", finest_scale: int = 0):
        if backend not in BACKENDS:
            raise ValueError(f"unknown flow backend {backend!r}; expected one of {BACKENDS}")
        self.backend = backend
        if backend == "dis":
            self.dis = cv2.DISOpticalFlow_create(cv2.DISOPTICAL_FLOW_PRESET_MEDIUM)
            self.dis.setFinestScale(finest_scale)

    def __call__(self, reference: np.ndarray, image: np.ndarray) -> np.ndarray:
        """Flow from ``reference`` to ``image``, both (H, W) uint8 grey; (2, H, W) float32."""
        if self.backend == "dis":
            f = self.dis.calc(reference, image, None)
            return np.ascontiguousarray(np.moveaxis(f, 2, 0))
        from skimage.registration import optical_flow_ilk

        v, u = optical_flow_ilk(reference.astype(np.float32), image.astype(np.float32), radius=7)
        return np.stack([u, v]).astype(np.float32)
