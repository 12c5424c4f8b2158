"""Frame labels to a trajectory by sliding-window regression (beyond the thesis; an alternative to
7.6 over per-label Gaussians).

The trajectory at frame t is a linear function of the labels of frames t - w .. t + w (a
one-hot code of each, the utterance's first and last label repeated past its ends), fitted by
ridge regression on the training frames:

    z(t) = [onehot(l_{t-w}), ..., onehot(l_{t+w}), 1] B,   B = (X'X + ridge I)^-1 X'Z

Unlike per-label Gaussians smoothed by 7.6, the window sees how far the frame is from the
neighbouring labels and learns the lag and overshoot of coarticulation from the data (the
sliding-window idea of Taylor et al. 2017, here linear). The labels are plain phones or the
context-dependent labels of :mod:`.context` (the default method uses those). Labels unseen in
training contribute nothing (their code is all zeros).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class WindowRegression:
    """``labels`` (P,) the training vocabulary, ``half_width`` w (frames), ``weights``
    ((2w + 1) P + 1, d)."""

    labels: list[str]
    half_width: int
    weights: np.ndarray

    def features(self, labels) -> np.ndarray:
        """X (T, (2w + 1) P + 1) of a frame label stream (T,)."""
        return features(labels, self.labels, self.half_width)

    def trajectory(self, labels) -> np.ndarray:
        """z (T, d) of a frame label stream (T,)."""
        return self.features(labels) @ self.weights

    def to_arrays(self, prefix: str) -> dict:
        return {f"{prefix}labels": np.array(self.labels), f"{prefix}half_width": self.half_width,
                f"{prefix}weights": self.weights}

    @classmethod
    def from_arrays(cls, arrays, prefix: str) -> "WindowRegression":
        return cls([str(p) for p in arrays[f"{prefix}labels"]], int(arrays[f"{prefix}half_width"]),
                   np.asarray(arrays[f"{prefix}weights"]))


def features(labels, vocabulary: list[str], half_width: int) -> np.ndarray:
    """One-hot codes of the labels at offsets -w .. w of every frame, and a constant 1."""
    index = {p: i for i, p in enumerate(vocabulary)}
    t, w = len(labels), half_width
    code = np.zeros((t + 2 * w, len(vocabulary)))
    padded = [labels[0]] * w + list(labels) + [labels[-1]] * w
    for row, p in enumerate(padded):
        if p in index:
            code[row, index[p]] = 1.0
    return np.hstack([code[k: k + t] for k in range(2 * w + 1)] + [np.ones((t, 1))])


def fit(pairs: list[tuple[list[str], np.ndarray]], *, half_width: int, ridge: float) -> WindowRegression:
    """The regression from (frame labels (T,), trajectory (T, d)) training pairs; X'X and X'Z are
    summed utterance by utterance (X of the whole corpus is not held: GRID's 282 context labels
    make it ~2,000 columns of 20,000 frames)."""
    vocabulary = sorted({p for labels, _ in pairs for p in labels})
    gram, cross = 0.0, 0.0
    for labels, traj in pairs:
        x = features(labels, vocabulary, half_width)
        gram, cross = gram + x.T @ x, cross + x.T @ traj
    weights = np.linalg.solve(gram + ridge * np.eye(len(gram)), cross)
    return WindowRegression(vocabulary, half_width, weights)
