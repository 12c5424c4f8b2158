"""Registration of an utterance's first frame to the corpus reference, across sessions.

A corpus may be recorded in several sessions (GRID's speaker 1: different days, zoom,
lighting, clothes and hair), where dense flow from the reference frame fails. The
*face core* of the reference (the box from above the eyes down to the top of the mouth,
a little wider than the eyes: eyes, brows, nose, cheeks; no hair, no lips) is searched
for in the frame by normalised cross-correlation (insensitive to gain and offset) over
a grid of scales and in-plane rotations, coarse then fine, with a sub-pixel peak. The
grids are searched at full resolution in a window around where a half-resolution pass of the
coarse grid puts the face (:data:`WINDOW_PAD_PX` either side; the whole frame costs 3x as much and
gave the same picks on the 300 GRID utterances: ``benchmarks/registration.py``). The
result is a similarity transform (translation, rotation, uniform scale: what a zoom
and a head shift produce). Within an utterance the tracker (:mod:`.track`) then
refines the full perspective warp from frames of the same session.
"""

from __future__ import annotations

import cv2
import numpy as np

COARSE_SCALES = np.arange(0.80, 1.2501, 0.02)
COARSE_ROTATIONS_DEG = (-3.0, 0.0, 3.0)
FINE_SCALE_STEP, FINE_ROTATION_STEP_DEG = 0.005, 0.75
#: The full-resolution searches look this far (px) around the half-resolution pass's peak.
WINDOW_PAD_PX = 24


def face_core(eyes: np.ndarray, mouth: np.ndarray) -> tuple[int, int, int, int]:
    """(y0, y1, x0, x1) of the face core box from the eye and mouth masks (reference frame)."""
    ey, ex = np.nonzero(eyes)
    my, _ = np.nonzero(mouth)
    if not ey.size or not my.size:
        raise ValueError("registration: the eye or mouth mask is empty")
    pad = int(ey.max() - ey.min() + 1)
    y1 = int(my.min())
    y0 = max(0, int(ey.min()) - pad)
    if y1 - y0 < 8:
        raise ValueError("registration: the mouth mask is not below the eyes")
    return y0, y1, max(0, int(ex.min()) - pad), min(eyes.shape[1], int(ex.max()) + 1 + pad)


def _subpixel(res: np.ndarray, loc: tuple[int, int]) -> tuple[float, float]:
    x, y = loc

    def vertex(a, b, c):
        d = a - 2 * b + c
        return 0.0 if d >= 0 else 0.5 * (a - c) / d

    dx = vertex(res[y, x - 1], res[y, x], res[y, x + 1]) if 0 < x < res.shape[1] - 1 else 0.0
    dy = vertex(res[y - 1, x], res[y, x], res[y + 1, x]) if 0 < y < res.shape[0] - 1 else 0.0
    return x + dx, y + dy


class Registrar:
    """Registers grey frames to a grey ``reference`` by its face core (see the module text)."""

    def __init__(self, reference: np.ndarray, eyes: np.ndarray, mouth: np.ndarray):
        self.y0, self.y1, self.x0, self.x1 = face_core(eyes, mouth)
        self.template = reference[self.y0:self.y1, self.x0:self.x1].astype(np.float32)
        self.centre = ((self.x0 + self.x1) / 2, (self.y0 + self.y1) / 2)
        self.small_template = cv2.resize(self.template, None, fx=0.5, fy=0.5, interpolation=cv2.INTER_AREA)

    def _match(self, image: np.ndarray, scale: float, rot: float, template: np.ndarray, centre, window):
        """NCC of ``template`` over ``image`` rotated by ``rot`` and scaled by 1 / ``scale`` about
        ``centre``, in ``window`` (x0, y0, x1, y1) of the moved image's template positions (None:
        all): (score, m frame -> moved image, response, peak (x, y) in the response, window's x0, y0)."""
        m = cv2.getRotationMatrix2D(centre, rot, 1 / scale)
        th, tw = template.shape
        x0, y0, x1, y1 = window or (0, 0, image.shape[1] - tw + 1, image.shape[0] - th + 1)
        shifted = m - np.array([[0, 0, x0], [0, 0, y0]])
        moved = cv2.warpAffine(image, shifted, (x1 - x0 + tw - 1, y1 - y0 + th - 1), flags=cv2.INTER_LINEAR)
        res = cv2.matchTemplate(moved, template, cv2.TM_CCOEFF_NORMED)
        _, score, _, loc = cv2.minMaxLoc(res)
        return score, m, res, loc, x0, y0

    def _search(self, image, scales, rotations, template=None, centre=None, window=None):
        template = self.template if template is None else template
        centre = self.centre if centre is None else centre
        return max((self._match(image, s, r, template, centre, window) + (s, r) for s in scales for r in rotations),
                   key=lambda t: t[0])

    def _window(self, image: np.ndarray, x: float, y: float) -> tuple[int, int, int, int]:
        """Template positions within :data:`WINDOW_PAD_PX` of (x, y), inside ``image``."""
        th, tw = self.template.shape
        x0, y0 = max(0, int(round(x)) - WINDOW_PAD_PX), max(0, int(round(y)) - WINDOW_PAD_PX)
        x1 = min(image.shape[1] - tw + 1, int(round(x)) + WINDOW_PAD_PX + 1)
        y1 = min(image.shape[0] - th + 1, int(round(y)) + WINDOW_PAD_PX + 1)
        return x0, y0, max(x1, x0 + 1), max(y1, y0 + 1)

    def __call__(self, grey: np.ndarray, whole_frame: bool = False) -> tuple[np.ndarray, float]:
        """Similarity (3, 3) reference -> ``grey``, and its correlation score in [-1, 1];
        ``whole_frame``: both grids searched over the whole frame (no half-resolution pass)."""
        image = grey.astype(np.float32)
        window = None
        if not whole_frame:
            small = cv2.resize(image, None, fx=0.5, fy=0.5, interpolation=cv2.INTER_AREA)
            half_centre = (self.centre[0] / 2, self.centre[1] / 2)
            *_, loc, _, _, _, _ = self._search(small, COARSE_SCALES, COARSE_ROTATIONS_DEG, self.small_template,
                                               half_centre)
            window = self._window(image, 2 * loc[0], 2 * loc[1])
        _, _, _, loc, wx, wy, s, r = self._search(image, COARSE_SCALES, COARSE_ROTATIONS_DEG, window=window)
        window = None if whole_frame else self._window(image, wx + loc[0], wy + loc[1])
        fine_s = np.arange(s - 4 * FINE_SCALE_STEP, s + 4.5 * FINE_SCALE_STEP, FINE_SCALE_STEP)
        fine_r = np.arange(r - 2 * FINE_ROTATION_STEP_DEG, r + 2.5 * FINE_ROTATION_STEP_DEG, FINE_ROTATION_STEP_DEG)
        score, m, res, loc, wx, wy, *_ = self._search(image, fine_s, fine_r, window=window)
        x, y = _subpixel(res, loc)
        to_search = np.vstack([m, [0, 0, 1]])
        ref_to_search = np.array([[1, 0, wx + x - self.x0], [0, 1, wy + y - self.y0], [0, 0, 1.0]])
        h = np.linalg.inv(to_search) @ ref_to_search
        return h / h[2, 2], float(score)
