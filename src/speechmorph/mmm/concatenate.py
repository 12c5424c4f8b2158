"""Flow concatenation (thesis Appendix A).

Given C_01 (image 0 -> image 1) and C_12 (image 1 -> image 2), both (2, H, W) float32 in
the package convention, the flow from image 0 to image 2 is

    C_02(p) = C_01(p) + C_12(p + C_01(p)),

i.e. C_12 warped *backwards* along C_01 (Figure A-1), then added (A.1).
"""

from __future__ import annotations

import numpy as np

from .warping import backward_warp


def concatenate(first: np.ndarray, second: np.ndarray) -> np.ndarray:
    """C_02 from C_01 = ``first`` and C_12 = ``second``; (2, H, W) float32."""
    warped = backward_warp(np.moveaxis(second, 0, -1), first)
    return (first + np.moveaxis(warped, -1, 0)).astype(np.float32)
