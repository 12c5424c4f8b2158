"""The background's chin moved with the synthetic mouth (beyond the thesis; the default method's
``render.jaw_gain``).

The mouth mask (figure 5-1) ends just below the lower lip, so a composite (8.2) keeps the
background's own chin: it stays put, or moves with the background's own speech, while the
synthetic mouth opens and closes. Landmark fits see the conflict (on GRID, 15 validation
utterances' *real* mouths composited onto the background utterance: opening r 0.906 and amplitude
0.84, against 0.968 and 0.95 on their own frames; 0.943 and 0.97 with the chin moved at gain 1.5:
``benchmarks/jaw.py``), and so does a viewer. Here each background frame's lower face is moved by the difference between the synthetic
mouth's displacement and the background frame's own, both read from the MMM flows (6.3) on a
band of the region just below the mouth mask:

    d_t = gain * mean over the band of (C(α_t) - C(α_background(t)))        (2,) reference px

and the frame is resampled backwards, a reference point p taking the background at p - k(p) d_t,
where k(p) rises from 0 at the region's middle row to 1 at its bottom row, falls back to 0
:data:`FALL` region heights below it, and across x is a Gaussian of :data:`WIDTH` region widths
about the region's centre. The band: the rows from the mask's last row to the region's bottom,
the middle half of the mask's columns. Frame and reference are related by the background's
homography H_t (reference -> frame), as in :mod:`.composite`. Re-synthesis onto an utterance's
own frames keeps their chin, which already moves with this speech (on GRID's validation split the
chin moved there cost the landmarks: opening r 0.842 -> 0.838, LMD 1.88 -> 1.96, ``benchmarks/mouth.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

#: How far below the region's bottom row the chin's displacement fades to 0, in region heights.
FALL = 0.43
#: The standard deviation across x of the moved area, in region widths.
WIDTH = 0.33


@dataclass(frozen=True)
class Jaw:
    """The chin's displacement model for a region at ``corner`` (x, y) of the reference frame, of
    ``shape`` (h, w), its flows read on ``rows`` x ``cols`` (slices of the region), times ``gain``."""

    corner: tuple[int, int]
    shape: tuple[int, int]
    rows: slice
    cols: slice
    gain: float

    @classmethod
    def of(cls, mouth: np.ndarray, corner: tuple[int, int], gain: float) -> "Jaw":
        """The model of the region's ``mouth`` mask (h, w) bool (see the module text)."""
        ys, xs = np.nonzero(mouth)
        if not len(ys):
            raise ValueError("jaw: the mouth mask is empty")
        left, right = xs.min(), xs.max() + 1
        quarter = (right - left) // 4
        return cls(tuple(corner), mouth.shape, slice(int(ys.max()), mouth.shape[0]),
                   slice(int(left + quarter), int(right - quarter)), float(gain))

    def displacement(self, synthetic: np.ndarray, background: np.ndarray) -> np.ndarray:
        """d (2,) (dx, dy) in reference px: ``gain`` times the band's mean of the synthetic flow
        minus the background frame's (both (2, h, w), :meth:`speechmorph.mmm.model.MMM.synth_flow`)."""
        band = (slice(None), self.rows, self.cols)
        return self.gain * (synthetic[band] - background[band]).mean((1, 2)).astype(np.float64)

    def weight(self, px: np.ndarray, py: np.ndarray) -> np.ndarray:
        """k (module text) at reference points (px, py), arrays of one shape."""
        (x0, y0), (h, w) = self.corner, self.shape
        middle, bottom = y0 + 0.5 * h, y0 + h
        along = np.clip((py - middle) / (bottom - middle), 0, 1) * np.clip(1 - (py - bottom) / (FALL * h), 0, 1)
        return along * np.exp(-0.5 * ((px - (x0 + 0.5 * w)) / (WIDTH * w)) ** 2)

    def moved(self, frame: np.ndarray, h: np.ndarray, d: np.ndarray) -> np.ndarray:
        """``frame`` (H, W, 3) uint8 with its chin moved by ``d`` (2,) reference px (module text);
        ``h`` (3, 3) its homography reference -> frame. Lanczos-4 where k > 0; elsewhere, and when
        d is 0, the frame's own pixels."""
        if not np.any(d):
            return frame
        yf, xf = np.mgrid[0:frame.shape[0], 0:frame.shape[1]].astype(np.float64)
        px, py = _apply(np.linalg.inv(h), xf, yf)
        k = self.weight(px, py)
        ys, xs = np.nonzero(k > 0)
        if not len(ys):
            return frame
        window = (slice(ys.min(), ys.max() + 1), slice(xs.min(), xs.max() + 1))
        mx, my = _apply(h, px[window] - k[window] * d[0], py[window] - k[window] * d[1])
        out = frame.copy()
        out[window] = cv2.remap(frame, mx.astype(np.float32), my.astype(np.float32), cv2.INTER_LANCZOS4,
                                borderMode=cv2.BORDER_REPLICATE)
        return out


def _apply(h: np.ndarray, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The homography ``h`` (3, 3) applied to points (x, y) (arrays of one shape)."""
    den = h[2, 0] * x + h[2, 1] * y + h[2, 2]
    return (h[0, 0] * x + h[0, 1] * y + h[0, 2]) / den, (h[1, 0] * x + h[1, 1] * y + h[1, 2]) / den


def footage_alpha(index: dict, alpha: np.ndarray, uid: str, frames: int) -> np.ndarray:
    """The analysed α (frames, N) of the first ``frames`` frames of corpus utterance ``uid``, by
    frame number, from the region's ``index`` (its ``utterance``, ``frame`` and ``valid`` columns)
    and the analysis' ``alpha`` (rows as the index's); NaN rows: frames not analysed, or blank
    (a blank frame's α means nothing)."""
    rows = np.flatnonzero((index["utterance"] == uid) & index["valid"])
    at = index["frame"][rows]
    out = np.full((frames, alpha.shape[1]), np.nan)
    out[at[at < frames]] = alpha[rows[at < frames]]
    return out


def follow(jaw: Jaw, mmm, frames: np.ndarray, homographies: np.ndarray, alpha: np.ndarray,
           background_alpha: np.ndarray) -> np.ndarray:
    """The first T background ``frames`` (>= T, H, W, 3) uint8 (``homographies`` (>= T, 3, 3))
    with their chins moved to the synthetic shapes ``alpha`` (T, N), from the frames' own analysed
    ``background_alpha`` (>= T, N; a NaN row: a frame not analysed, left as it is); ``mmm``: the
    model whose ``synth_flow`` gives the flows. (T, H, W, 3) uint8."""
    out = []
    for t in range(len(alpha)):
        own = background_alpha[t]
        if np.isnan(own).any():
            out.append(frames[t])
            continue
        d = jaw.displacement(mmm.synth_flow(alpha[t]), mmm.synth_flow(own))
        out.append(jaw.moved(frames[t], homographies[t], d))
    return np.stack(out)
