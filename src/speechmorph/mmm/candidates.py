"""Fewer warps per frame in the corpus analysis (6.4): the β QP over a candidate subset.

The thesis solves the QP 6.11 over all N prototypes warped to each frame's shape (6.10), and
those N warps are most of the analysis' time. Its solutions are sparse and change little from
one frame to the next, so with ``analysis.candidates: k`` a frame warps, and solves the QP over,
only the prototypes in the previous frame's β support (within the same utterance; none at an
utterance's first frame, which uses all N) and the k of largest α; every other β is 0. With
``null`` (the default) every frame solves the thesis' full QP.
"""

from __future__ import annotations

import numpy as np

#: A β above this is in the support carried to the next frame.
SUPPORT_MIN = 1e-9


class Candidates:
    """The rows of the prototypes a frame's QP runs over (``analysis.candidates`` k; None: all, the
    thesis' QP, as for every utterance's first frame). Per frame, in order: :meth:`next_frame` with
    its utterance, the call with its α (N,), :meth:`solved` with its β (N,)."""

    def __init__(self, count: int, k: int | None):
        self.count, self.k = count, k
        self.utterance, self.support = None, None

    def next_frame(self, utterance: str) -> None:
        if utterance != self.utterance:
            self.utterance, self.support = utterance, None

    def __call__(self, alpha: np.ndarray) -> np.ndarray | None:
        """Sorted rows (M,) into the N prototypes, or None: all of them."""
        if self.k is None or self.k >= self.count or self.support is None:
            return None
        return np.union1d(self.support, np.argsort(-np.asarray(alpha))[:self.k])

    def solved(self, beta: np.ndarray) -> None:
        self.support = np.flatnonzero(np.asarray(beta) > SUPPORT_MIN)
