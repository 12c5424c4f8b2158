"""Synthetic corpus only: trajectory error in articulatory units (jaw, width, protrusion).

The MMM parameters are mapped to the true articulation by a linear regression fitted on
the training frames' analysed (α, β); a synthesised trajectory's error is then the RMS
difference between its mapped articulation and the true one. The analysed trajectory,
mapped the same way, gives the floor that the mapping itself allows.
"""

from __future__ import annotations

import numpy as np


def _design(alpha: np.ndarray, beta: np.ndarray) -> np.ndarray:
    return np.hstack([alpha, beta, np.ones((len(alpha), 1))])


def fit_map(alpha: np.ndarray, beta: np.ndarray, articulation: np.ndarray) -> np.ndarray:
    """Weights ((2N + 1), 3) of articulation ≈ [α, β, 1] W, by ridge-stabilized least squares."""
    x = _design(alpha, beta)
    ridge = 1e-6 * np.trace(x.T @ x) / x.shape[1]
    return np.linalg.solve(x.T @ x + ridge * np.eye(x.shape[1]), x.T @ articulation)


def apply_map(weights: np.ndarray, alpha: np.ndarray, beta: np.ndarray) -> np.ndarray:
    """Articulation (T, 3) predicted from (α, β) (T, N) each."""
    return _design(alpha, beta) @ weights


def rms(a: np.ndarray, b: np.ndarray) -> float:
    """RMS over frames of the Euclidean distance between (T, 3) articulations."""
    return float(np.sqrt(np.mean(np.sum((a - b) ** 2, axis=1))))


def heldout_errors(train, test, synth: dict, truth: dict[str, np.ndarray]) -> dict[str, float]:
    """Articulation RMS against the truth on the ``test`` utterances, per method.

    ``train``, ``test``: :class:`~speechmorph.trajectory.data.Utterance` lists; ``synth``:
    ``{utterance id: {method: {"alpha": (T, N), "beta": (T, N)}}}`` (as
    :func:`speechmorph.trajectory.final.fit_and_test` returns); ``truth``: id -> (T, 3). The
    analysed trajectories are scored too (``analysed``: the floor the mapping allows).
    """
    weights = fit_map(np.concatenate([u.alpha for u in train]), np.concatenate([u.beta for u in train]),
                      np.concatenate([truth[u.id] for u in train]))
    true = np.concatenate([truth[u.id] for u in test])
    sources = {"analysed": {u.id: {"alpha": u.alpha, "beta": u.beta} for u in test}}
    sources |= {m: {u.id: synth[u.id][m] for u in test} for m in next(iter(synth.values()))}
    return {m: round(rms(apply_map(weights, np.concatenate([s[u.id]["alpha"] for u in test]),
                                   np.concatenate([s[u.id]["beta"] for u in test])), true), 5)
            for m, s in sources.items()}
