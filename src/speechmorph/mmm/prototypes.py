"""Prototype selection (thesis 6.2.2): k-means in the Mahalanobis metric of 6.2.

With PCA coefficients p (S, D) and eigenvalues Σ (D,), the Mahalanobis distance
(p_m - p_n)ᵀ Σ⁻¹ (p_m - p_n) is the squared Euclidean distance between whitened
coefficients z = p / sqrt(Σ), so k-means runs on z. The prototypes are the real frames
nearest to the N cluster centres (distinct frames). The reference image I_1 is the
prototype nearest to the stabilization reference frame (a neutral, closed-mouth
silence frame; see :mod:`speechmorph.masks.reference`): a closed mouth is visible
in every other mouth shape, so flows from it are well defined.
"""

from __future__ import annotations

import numpy as np


def whiten(coefficients: np.ndarray, variances: np.ndarray) -> np.ndarray:
    """z (S, D) float64 = p / sqrt(Σ): Euclidean distances on z are Mahalanobis distances on p."""
    return np.asarray(coefficients, np.float64) / np.sqrt(np.asarray(variances, np.float64))


def squared_distances(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(len(a), len(b)) squared Euclidean distances, clipped at 0."""
    d = (a * a).sum(1)[:, None] - 2 * a @ b.T + (b * b).sum(1)[None, :]
    return np.maximum(d, 0)


def _plus_plus(points: np.ndarray, k: int, rng: np.random.Generator) -> np.ndarray:
    centres = [points[rng.integers(len(points))]]
    nearest = squared_distances(points, centres[0][None])[:, 0]
    for _ in range(1, k):
        total = nearest.sum()
        idx = rng.choice(len(points), p=nearest / total) if total > 0 else rng.integers(len(points))
        centres.append(points[idx])
        nearest = np.minimum(nearest, squared_distances(points, points[idx][None])[:, 0])
    return np.array(centres)


def kmeans(points: np.ndarray, *, k: int, seed: int, max_iter: int = 300) -> tuple[np.ndarray, np.ndarray]:
    """Lloyd's k-means with k-means++ seeding; (centres (k, D), labels (S,)). An emptied cluster
    is re-seeded at the point farthest from its centre."""
    if k > len(points):
        raise ValueError(f"k-means: {k} clusters asked for {len(points)} frames")
    rng = np.random.default_rng(seed)
    centres = _plus_plus(points, k, rng)
    labels = np.full(len(points), -1)
    for _ in range(max_iter):
        dist = squared_distances(points, centres)
        new = dist.argmin(1)
        if (new == labels).all():
            break
        labels = new
        for c in range(k):
            members = labels == c
            if members.any():
                centres[c] = points[members].mean(0)
            else:
                far = int(dist[np.arange(len(points)), labels].argmax())
                centres[c], labels[far] = points[far], c
    return centres, labels


def nearest_frames(points: np.ndarray, centres: np.ndarray) -> np.ndarray:
    """Indices (k,) of distinct frames nearest to each centre (centres served in order)."""
    dist = squared_distances(centres, points)
    chosen: list[int] = []
    for row in dist:
        for idx in np.argsort(row):
            if idx not in chosen:
                chosen.append(int(idx))
                break
    return np.array(chosen)


def choose(points: np.ndarray, candidates: np.ndarray, *, count: int, reference_row: int, seed: int) -> dict:
    """Prototype rows into ``points`` (S, D whitened), reference I_1 first.

    ``candidates`` (bool (S,)) marks the frames that may become prototypes (the training
    utterances); ``reference_row`` is the stabilization reference frame's row.
    Returns {"rows": (N,) int, "centres": (N, D), "labels": (S_candidates,)}.
    """
    pool = np.flatnonzero(candidates)
    centres, labels = kmeans(points[pool], k=count, seed=seed)
    rows = pool[nearest_frames(points[pool], centres)]
    first = int(squared_distances(points[reference_row][None], points[rows])[0].argmin())
    order = np.r_[first, np.delete(np.arange(count), first)]
    return {"rows": rows[order], "centres": centres[order], "labels": np.argsort(order)[labels]}
