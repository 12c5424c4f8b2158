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
        """z (T, d) of a frame label stream (T,): the weights of its active columns summed (the
        same as ``features(labels) @ weights``)."""
        with_zero = np.vstack([self.weights, np.zeros((1, self.weights.shape[1]))])
        return with_zero[active_columns(labels, self.labels, self.half_width)].sum(1)   # -1 (unseen): the zero row

    def to_arrays(self, prefix: str) -> dict:
        return {f"{prefix}labels": np.array(self.labels), f"{prefix}half_width": self.half_width,
                f"{prefix}weights": self.weights}

    @classmethod
    def from_arrays(cls, arrays, prefix: str) -> "WindowRegression":
        return cls([str(p) for p in arrays[f"{prefix}labels"]], int(arrays[f"{prefix}half_width"]),
                   np.asarray(arrays[f"{prefix}weights"]))


def active_columns(labels, vocabulary: list[str], half_width: int) -> np.ndarray:
    """(T, 2w + 2) int: per frame the column of X set to 1 at each offset -w .. w (-1 where the
    label is not in ``vocabulary``), then the constant's column."""
    index = {p: i for i, p in enumerate(vocabulary)}
    t, w, size = len(labels), half_width, len(vocabulary)
    padded = [labels[0]] * w + list(labels) + [labels[-1]] * w
    code = np.array([index.get(p, -1) for p in padded], dtype=np.int64)
    cols = [np.where(code[k: k + t] >= 0, code[k: k + t] + k * size, -1) for k in range(2 * w + 1)]
    return np.stack(cols + [np.full(t, (2 * w + 1) * size)], axis=1)


def features(labels, vocabulary: list[str], half_width: int) -> np.ndarray:
    """X (T, (2w + 1) P + 1): one-hot codes of the labels at offsets -w .. w of every frame, and a
    constant 1."""
    cols = active_columns(labels, vocabulary, half_width)
    x = np.zeros((len(cols), (2 * half_width + 1) * len(vocabulary) + 1))
    rows = np.repeat(np.arange(len(cols)), cols.shape[1])
    keep = cols.ravel() >= 0
    x[rows[keep], cols.ravel()[keep]] = 1.0
    return x


def fit(pairs: list[tuple[list[str], np.ndarray]], *, half_width: int, ridge: float) -> WindowRegression:
    """The regression from (frame labels (T,), trajectory (T, d)) training pairs. X is one-hot, so
    X'X and X'Z are accumulated from each frame's 2w + 2 active columns (counts and sums of z)
    without forming X (GRID's 282 context labels make it ~2,000 columns of 20,000 frames)."""
    vocabulary = sorted({p for labels, _ in pairs for p in labels})
    width = (2 * half_width + 1) * len(vocabulary) + 1
    gram = np.zeros((width, width))
    cross = np.zeros((width, np.asarray(pairs[0][1]).shape[1]))
    for labels, traj in pairs:
        cols = active_columns(labels, vocabulary, half_width)     # every training label is known: no -1
        np.add.at(gram, (np.repeat(cols, cols.shape[1], axis=1), np.tile(cols, (1, cols.shape[1]))), 1.0)
        np.add.at(cross, cols, np.asarray(traj, np.float64)[:, None, :])
    weights = np.linalg.solve(gram + ridge * np.eye(width), cross)
    return WindowRegression(vocabulary, half_width, weights)
