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


class FlowEstimator:
    """Reusable flow estimator for one backend (the DIS object is built once)."""

    def __init__(self, backend: str = "dis"):
        if backend not in BACKENDS:
            raise ValueError(f"unknown flow backend {backend!r}; expected one of {BACKENDS}")
        self.backend = backend
        if backend == "dis":
            self.dis = cv2.DISOpticalFlow_create(cv2.DISOPTICAL_FLOW_PRESET_MEDIUM)
            self.dis.setFinestScale(0)

    def __call__(self, reference: np.ndarray, image: np.ndarray) -> np.ndarray:
        """Flow from ``reference`` to ``image``, both (H, W) uint8 grey; (2, H, W) float32."""
        if self.backend == "dis":
            f = self.dis.calc(reference, image, None)
            return np.ascontiguousarray(np.moveaxis(f, 2, 0))
        from skimage.registration import optical_flow_ilk

        v, u = optical_flow_ilk(reference.astype(np.float32), image.astype(np.float32), radius=7)
        return np.stack([u, v]).astype(np.float32)
