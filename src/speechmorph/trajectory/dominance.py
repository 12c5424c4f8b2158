"""Baseline: the Cohen-Massaro coarticulation model (thesis 2.2), fitted to the same data.

Each phone segment s (phone p_s, centre c_s in frames) has a target T_{p_s} (d,) and a
dominance function D_s(t) = exp(-θ |t - c_s|^c); the trajectory is the dominance-weighted
average of the targets, y(t) = Σ_s D_s(t) T_{p_s} / Σ_s D_s(t). The rate θ and the power
c are chosen from a grid by training error; for each choice the targets are the least-
squares solution over all training frames (y is linear in the targets), with a small
ridge pull towards the phones' sample means (:data:`RIDGE` of the mean diagonal of the
normal matrix): phones that always occur together make the plain solution ill-posed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .synthesis import segments

RATES = (0.02, 0.05, 0.1, 0.2, 0.4, 0.8, 1.6)
RIDGE = 1e-2
POWERS = (1.0, 2.0)


def mixing(phones, names: dict[str, int], *, rate: float, power: float) -> np.ndarray:
    """(T, P) normalised dominance of each phone at each frame."""
    t = np.arange(len(phones), dtype=float)
    out = np.zeros((len(phones), len(names)))
    for p, a, b in segments(phones):
        out[:, names[p]] += np.exp(-rate * np.abs(t - (a + b - 1) / 2) ** power)
    return out / np.maximum(out.sum(1, keepdims=True), 1e-300)


@dataclass
class DominanceModel:
    """``targets`` (P, d) per phone of ``names``, the fitted ``rate`` and ``power``; ``fallback``
    (d,), the mean of the training frames, is the target of a phone never seen in training."""

    names: dict[str, int]
    targets: np.ndarray
    rate: float
    power: float
    fallback: np.ndarray

    def synthesize(self, phones) -> np.ndarray:
        """The trajectory (T, d) of a phone stream."""
        unseen = sorted({p for p in phones if p not in self.names})
        names = self.names | {p: len(self.names) + i for i, p in enumerate(unseen)}
        targets = np.vstack([self.targets, np.tile(self.fallback, (len(unseen), 1))])
        return mixing(phones, names, rate=self.rate, power=self.power) @ targets


def fit(utterances: list[tuple[list[str], np.ndarray]]) -> DominanceModel:
    """Grid search over (θ, c), least-squares targets for each; the lowest training error wins."""
    names = {p: i for i, p in enumerate(sorted({p for ph, _ in utterances for p in ph}))}
    z = np.concatenate([z for _, z in utterances])
    phones = np.concatenate([np.asarray(ph) for ph, _ in utterances])
    means = np.stack([z[phones == p].mean(0) for p in names])
    best = None
    for rate in RATES:
        for power in POWERS:
            m = np.concatenate([mixing(ph, names, rate=rate, power=power) for ph, _ in utterances])
            normal = m.T @ m
            rho = RIDGE * np.trace(normal) / len(names)
            targets = np.linalg.solve(normal + rho * np.eye(len(names)), m.T @ z + rho * means)
            err = float(((m @ targets - z) ** 2).sum())
            if best is None or err < best[0]:
                best = (err, DominanceModel(names, targets, rate, power, z.mean(0)))
    return best[1]
