"""EM-PCA (Roweis 1998; thesis 6.2.1), streamed over chunks of images.

Data: S images, each flattened to a row of d floats (uint8 pixels / 255). The model
keeps D basis vectors C (d, D). Each iteration is one pass over the data:

    E-step, per chunk Y_b (b, d), centred:   X_b = Y_b C (CᵀC)⁻¹          (b, D)
    M-step, after the pass:                  C = (Σ_b Y_bᵀ X_b) (Σ_b X_bᵀ X_b)⁻¹

so memory is O(d D + chunk), whatever S. After the iterations C is orthonormalised, the
data projected once more, and the D x D covariance of the projections diagonalised:
the rotated basis are the principal components (rows of ``components``, by decreasing
variance) and its eigenvalues are the variances Σ used by the Mahalanobis metric (6.2).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Callable, Iterator

import numpy as np

log = logging.getLogger(__name__)

#: A source of data: called with no argument, yields chunks (b, d) float32 in order.
Chunks = Callable[[], Iterator[np.ndarray]]


@dataclass
class PCA:
    """``mean`` (d,), ``components`` (D, d) orthonormal rows, ``variances`` (D,) decreasing."""

    mean: np.ndarray
    components: np.ndarray
    variances: np.ndarray

    def project(self, rows: np.ndarray) -> np.ndarray:
        """Coefficients (b, D) of rows (b, d)."""
        return (rows - self.mean) @ self.components.T


def chunks_of(array: np.ndarray, rows: int) -> Chunks:
    """Chunk source over an (S, ...) array (a memmap is read chunk by chunk), as float32 / 255
    when the array is uint8."""
    def gen():
        for start in range(0, len(array), rows):
            block = np.asarray(array[start:start + rows]).reshape(min(rows, len(array) - start), -1)
            yield block.astype(np.float32) / 255 if block.dtype == np.uint8 else block.astype(np.float32)
    return gen


def _mean(chunks: Chunks) -> tuple[np.ndarray, int]:
    total, n = None, 0
    for y in chunks():
        total = y.sum(0, dtype=np.float64) if total is None else total + y.sum(0, dtype=np.float64)
        n += len(y)
    if not n:
        raise ValueError("EM-PCA: no data")
    return total / n, n


def fit(chunks: Chunks, *, components: int, iterations: int, seed: int) -> PCA:
    """EM-PCA with D = ``components`` from a random (seeded) start; see the module text."""
    mean, n = _mean(chunks)
    d = mean.size
    if components > min(n, d):
        raise ValueError(f"EM-PCA: {components} components asked for {n} images of {d} values")
    mean32 = mean.astype(np.float32)
    basis = np.random.default_rng(seed).standard_normal((d, components)).astype(np.float32)
    for it in range(iterations):
        proj = np.linalg.inv(basis.T.astype(np.float64) @ basis)
        yx = np.zeros((d, components))
        xx = np.zeros((components, components))
        for y in chunks():
            y = y - mean32
            x = (y @ basis) @ proj.astype(np.float32)
            yx += y.T @ x
            xx += x.T.astype(np.float64) @ x
        basis = (yx @ np.linalg.inv(xx)).astype(np.float32)
        log.info("EM-PCA iteration %d / %d", it + 1, iterations)
    q, _ = np.linalg.qr(basis.astype(np.float64))
    q32 = q.astype(np.float32)
    cov = np.zeros((components, components))
    for y in chunks():
        p = (y - mean32) @ q32
        cov += p.T.astype(np.float64) @ p
    variances, rot = np.linalg.eigh(cov / n)
    order = np.argsort(variances)[::-1]
    comps = (q @ rot[:, order]).T
    comps *= np.sign(comps.sum(1, keepdims=True) + 1e-30)    # a fixed sign per component
    return PCA(mean32, comps.astype(np.float32), variances[order])


def exact(rows: np.ndarray, components: int, *, overwrite: bool = False) -> PCA:
    """Classical PCA of (S, d) rows (for validation on a subset), from the eigenvectors of the
    smaller of the Gram matrix (S, S) and the covariance (d, d): the SVD's components (up to sign)
    without its (S, d) work arrays. ``overwrite``: a float64 ``rows`` is centred in place instead
    of in a copy."""
    rows = np.asarray(rows, np.float64) if overwrite else np.array(rows, np.float64)
    mean = rows.mean(0)
    rows -= mean
    by_gram = len(rows) <= rows.shape[1]
    values, vectors = np.linalg.eigh(rows @ rows.T if by_gram else rows.T @ rows)
    top = np.argsort(values)[::-1][:components]
    values = np.clip(values[top], 0, None)
    if by_gram:                                        # rows = U S Vᵀ: V's columns are rowsᵀ U / s
        comps = (vectors[:, top].T @ rows) / np.sqrt(np.maximum(values, 1e-300))[:, None]
    else:
        comps = vectors[:, top].T
    return PCA(mean.astype(np.float32), comps.astype(np.float32), values / len(rows))


def principal_angles_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Principal angles (degrees, increasing) between the row spaces of (k, d) arrays."""
    qa, _ = np.linalg.qr(np.asarray(a, np.float64).T)
    qb, _ = np.linalg.qr(np.asarray(b, np.float64).T)
    cos = np.clip(np.linalg.svd(qa.T @ qb, compute_uv=False), -1, 1)
    return np.degrees(np.arccos(cos))
