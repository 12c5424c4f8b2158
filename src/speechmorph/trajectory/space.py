"""The shape space of the default articulation method: principal components of the mouth's
flow field.

The thesis trains phone models on α (N,) directly. With N = 46 nearly collinear prototype
flows C_i, least squares 6.9 leaves α poorly determined along directions that hardly change
the flow, and that noise dominates α's variance. Here the coordinates are those of the flow
field itself: with F (N, P) the prototype flows as rows and FᵀF's column space given an
orthonormal basis by the QR factorisation Fᵀ = Q R (R (N, N)), the flow of α is
C(α) = αF = (αRᵀ)Qᵀ, so c = αRᵀ (N,) are the flow's coordinates in an orthonormal basis
(in px). The space keeps the first ``dims`` principal components of c over the training
frames, each scaled to unit variance (whitened), so that the Euclidean error of 7.7 weighs
them equally.

- :meth:`ShapeSpace.encode`: α (T, N) -> u (T, dims).
- :meth:`ShapeSpace.decode`: u (T, dims) -> the minimum-norm α (T, N) with that flow.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class ShapeSpace:
    """``r`` (N, N) with Fᵀ = QR; ``mean`` (N,) of c; ``axes`` (dims, N) orthonormal principal
    directions of c; ``scale`` (dims,) their standard deviations (px)."""

    r: np.ndarray
    mean: np.ndarray
    axes: np.ndarray
    scale: np.ndarray

    @property
    def dims(self) -> int:
        return len(self.scale)

    def encode(self, alpha: np.ndarray) -> np.ndarray:
        """Whitened shape coordinates u (T, dims) of α (T, N)."""
        return ((np.asarray(alpha, np.float64) @ self.r.T - self.mean) @ self.axes.T) / self.scale

    def decode(self, u: np.ndarray) -> np.ndarray:
        """The minimum-norm α (T, N) whose flow has coordinates ``mean + (u * scale) @ axes``."""
        c = self.mean + (np.asarray(u, np.float64) * self.scale) @ self.axes
        return np.linalg.lstsq(self.r, c.T, rcond=None)[0].T

    def explained(self, alpha: np.ndarray) -> float:
        """Share of the flow variance of α (T, N) (in px²) that the kept components hold."""
        c = np.asarray(alpha, np.float64) @ self.r.T
        total = float(((c - c.mean(0)) ** 2).sum())
        kept = float((((c - self.mean) @ self.axes.T) ** 2).sum())
        return kept / max(total, 1e-300)

    def save(self, prefix: str) -> dict:
        return {f"{prefix}r": self.r, f"{prefix}mean": self.mean, f"{prefix}axes": self.axes,
                f"{prefix}scale": self.scale}

    @classmethod
    def load(cls, arrays, prefix: str) -> "ShapeSpace":
        return cls(*(np.asarray(arrays[f"{prefix}{k}"], np.float64) for k in ("r", "mean", "axes", "scale")))


def fit(flows: np.ndarray, alpha: np.ndarray, dims: int) -> ShapeSpace:
    """The space of the first ``dims`` principal components of the flows of ``alpha`` (S, N)
    (training frames), for prototype ``flows`` (N, 2, H, W)."""
    f = np.asarray(flows, np.float64).reshape(len(flows), -1)
    r = np.linalg.qr(f.T, mode="r")                       # Fᵀ = QR, R (N, N)
    c = np.asarray(alpha, np.float64) @ r.T
    mean = c.mean(0)
    _, sig, vt = np.linalg.svd(c - mean, full_matrices=False)
    dims = min(dims, len(sig))
    scale = sig[:dims] / np.sqrt(max(len(c) - 1, 1))
    return ShapeSpace(r, mean, vt[:dims], np.maximum(scale, 1e-12))
