"""How much of a trajectory space the phones explain.

- :func:`phone_r2`: the one-way ANOVA R² of frame values against their phone labels, pooled
  over dimensions: 1 - Σ_d within-phone sum of squares / Σ_d total sum of squares.
- :func:`lag1_autocorrelation`: the median over utterances and dimensions of the lag-1
  autocorrelation within utterances (how smooth the analysed trajectories are).
"""

from __future__ import annotations

import numpy as np


def phone_r2(values: np.ndarray, labels) -> float:
    """R² (pooled over the d dimensions) of ``values`` (S, d) explained by ``labels`` (S,)."""
    values = np.asarray(values, np.float64)
    labels = np.asarray(labels)
    total = float(((values - values.mean(0)) ** 2).sum())
    within = 0.0
    for p in np.unique(labels):
        v = values[labels == p]
        within += float(((v - v.mean(0)) ** 2).sum())
    return 1 - within / max(total, 1e-300)


def lag1_autocorrelation(trajectories: list[np.ndarray]) -> float:
    """Median lag-1 autocorrelation over utterances (T, d) and dimensions with variance."""
    values = []
    for z in trajectories:
        z = z - z.mean(0)
        den = (z ** 2).sum(0)
        ok = den > 1e-12
        if len(z) > 2 and ok.any():
            values.extend(((z[1:] * z[:-1]).sum(0)[ok] / den[ok]).tolist())
    return float(np.median(values)) if values else float("nan")
