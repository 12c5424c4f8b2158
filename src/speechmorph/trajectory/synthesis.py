"""Regularised trajectory synthesis (thesis 7.1, equations 7.1-7.6).

For one utterance of T frames with phone stream P_1..P_T, and one parameter set (α or β,
d dimensions) with per-phone means μ_p (d,) and diagonal variances σ²_p (d,), the
trajectory y (T, d) minimises

    (y - μ)ᵀ Dᵀ Σ⁻¹ D (y - μ) + λ ||W_n y||²

where D is the duration weighting of 7.4, D_t² = 1 - L_t / T with L_t the length in
frames of the phone segment containing frame t (floored at :data:`MIN_WEIGHT` so that an
utterance of one phone still has a unique solution), and W_n is the n-th order difference
operator ((T - n) x T; the thesis' "repeatedly multiplying W with itself"). The normal
equations (7.6) are

    (diag(a) + λ W_nᵀ W_n) y = diag(a) μ,   a_t = D_t² / σ²_{P_t}.

With diagonal Σ they decouple into one symmetric positive definite banded system per
dimension (bandwidth n), solved in O(T n²) by a banded Cholesky factorisation (numba
kernels over all dimensions; a system is factorised once however many right-hand sides it
solves; the tests compare it with a dense solve). The kernels use numpy's error model, without
Python's zero-division checks in their loops (they divide only by the factor's diagonal, positive
once the matrix is found positive definite): the same numbers, the sweep 0.9 x the time. An
utterance of T ≤ n frames uses order T - 1.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

from math import comb

import numba
import numpy as np

MIN_WEIGHT = 1e-3


def segments(phones: list[str] | np.ndarray) -> list[tuple[str, int, int]]:
    """Runs of equal phones: (phone, start, stop) with stop exclusive."""
    out, start = [], 0
    for t in range(1, len(phones) + 1):
        if t == len(phones) or phones[t] != phones[start]:
            out.append((str(phones[start]), start, t))
            start = t
    return out


def duration_weights(phones) -> np.ndarray:
    """D_t² (T,) of 7.4: 1 - (length of frame t's phone segment) / T, floored at MIN_WEIGHT."""
    t = len(phones)
    w = np.empty(t)
    for _, a, b in segments(phones):
        w[a:b] = 1 - (b - a) / t
    return np.maximum(w, MIN_WEIGHT)


def difference_operator(t: int, order: int) -> np.ndarray:
    """W_n, the (T - n) x T matrix of n-th order differences (dense; for tests and small T)."""
    w = np.eye(t)
    for _ in range(order):
        w = w[1:] - w[:-1]
    return w


def smoothness_bands(t: int, order: int) -> np.ndarray:
    """W_nᵀ W_n in upper banded form ((n + 1, T)): ``bands[n - k, j]`` = entry (j - k, j)
    (the layout of ``scipy.linalg.solveh_banded``)."""
    coeffs = np.array([(-1) ** (order - k) * comb(order, k) for k in range(order + 1)], float)
    bands = np.zeros((order + 1, t))
    rows = t - order                                 # row r of W_n touches columns r..r+n
    for i in range(order + 1):
        for j in range(i, order + 1):
            bands[order - (j - i), j:j + rows] += coeffs[i] * coeffs[j]
    return bands


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _factor_batch(ab, a, low):
    """Per dimension d, the banded Cholesky factor L of banded(ab) + diag(a[:, d]) into
    ``low[:, :, d]`` (T, n + 1), ``low[i, m - i + n, d]`` = L(i, m); False if a matrix is not
    positive definite. The dimensions are independent: the innermost loop runs over them (without
    a branch, so that it vectorises), row i's entries left of the diagonal first, then L(i, i)."""
    n = ab.shape[0] - 1
    t, dims = a.shape
    s = np.empty(dims)
    for i in range(t):
        first = max(0, i - n)
        for k in range(first, i):
            for d in range(dims):
                s[d] = ab[n - (i - k), i]
            for m in range(first, k):
                for d in range(dims):
                    s[d] -= low[i, m - i + n, d] * low[k, m - k + n, d]
            for d in range(dims):
                low[i, k - i + n, d] = s[d] / low[k, n, d]
        for d in range(dims):
            s[d] = ab[n, i] + a[i, d]
        for m in range(first, i):
            for d in range(dims):
                s[d] -= low[i, m - i + n, d] * low[i, m - i + n, d]
        for d in range(dims):
            if s[d] <= 0.0:
                return False
        for d in range(dims):
            low[i, n, d] = np.sqrt(s[d])
    return True


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _substitute_batch(low, rhs, out):
    """Per dimension d, out[:, d] = (L Lᵀ)⁻¹ rhs[:, d] with L = ``low[:, :, d]`` (forward, then
    back substitution)."""
    t, width, dims = low.shape
    n = width - 1
    z = np.empty((t, dims))
    for i in range(t):
        for d in range(dims):
            z[i, d] = rhs[i, d]
        for m in range(max(0, i - n), i):
            for d in range(dims):
                z[i, d] -= low[i, m - i + n, d] * z[m, d]
        for d in range(dims):
            z[i, d] = z[i, d] / low[i, n, d]
    for i in range(t - 1, -1, -1):
        for d in range(dims):
            out[i, d] = z[i, d]
        for m in range(i + 1, min(t, i + n + 1)):
            for d in range(dims):
                out[i, d] -= low[m, i - m + n, d] * out[m, d]
        for d in range(dims):
            out[i, d] = out[i, d] / low[i, n, d]


@dataclass
class System:
    """The banded system of one utterance: ``a`` (T, d) target weights, ``bands`` (n + 1, T)
    of λ W_nᵀ W_n, ``mu`` (T, d) the frame targets, ``rows`` (T,) each frame's phone row in the
    models. The matrix is factorised once (banded
    Cholesky per dimension, a compiled kernel), on the first :meth:`solve`."""

    a: np.ndarray
    bands: np.ndarray
    mu: np.ndarray
    rows: np.ndarray
    _low: np.ndarray | None = field(default=None, repr=False)

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        """A⁻¹ rhs per dimension, rhs (T, d)."""
        if self._low is None:
            t, dims = self.a.shape
            low = np.empty((t, self.bands.shape[0], dims))
            if not _factor_batch(self.bands, np.ascontiguousarray(self.a, np.float64), low):
                raise ValueError("trajectory synthesis: the system 7.6 is not positive definite")
            self._low = low
        out = np.empty(rhs.shape, np.float64)
        _substitute_batch(self._low, np.ascontiguousarray(rhs, np.float64), out)
        return out


@functools.lru_cache(maxsize=8192)
def _fixed_part(phones: tuple, lam: float, order: int) -> tuple[np.ndarray, np.ndarray]:
    """What 7.6 of a phone stream does not owe to the models: D_t² (T,) and λ W_nᵀ W_n in
    banded form; cached, since training solves each utterance's system once per pass (the
    arrays are shared: never written to)."""
    t = len(phones)
    order = min(order, t - 1) if t > 1 else 0
    bands = lam * smoothness_bands(t, order) if order else np.zeros((1, t))
    return duration_weights(phones), bands


@dataclass(frozen=True)
class Layout:
    """What the system 7.6 of one phone stream does not owe to the models' values: ``rows`` (T,)
    each frame's phone row in the models, ``weights`` (T,) D_t², ``bands`` λ W_nᵀ W_n in banded form
    (shared arrays: never written to). Training builds it once per utterance, not once per step."""

    rows: np.ndarray
    weights: np.ndarray
    bands: np.ndarray


def layout(phones, phone_index: dict[str, int], *, lam: float, order: int) -> Layout:
    """The :class:`Layout` of ``phones`` (T,) for models whose rows ``phone_index`` names."""
    missing = sorted({p for p in phones if p not in phone_index})
    if missing:
        raise KeyError(f"no model for phone(s) {', '.join(missing)}")
    weights, bands = _fixed_part(tuple(phones), float(lam), int(order))
    return Layout(np.array([phone_index[p] for p in phones]), weights, bands)


def system(fixed: Layout, means: np.ndarray, variances: np.ndarray) -> System:
    """The system 7.6 of a :class:`Layout` under ``means``, ``variances`` (P, d) per phone."""
    return System(fixed.weights[:, None] / variances[fixed.rows], fixed.bands, means[fixed.rows], fixed.rows)


def build(phones, means: np.ndarray, variances: np.ndarray, phone_index: dict[str, int], *, lam: float,
          order: int) -> System:
    """The system 7.6 of one utterance. ``means``, ``variances`` (P, d) per phone, rows named by
    ``phone_index``; ``phones`` (T,) the frame phones."""
    return system(layout(phones, phone_index, lam=lam, order=order), means, variances)


def synthesize(phones, means: np.ndarray, variances: np.ndarray, phone_index: dict[str, int], *, lam: float,
               order: int) -> np.ndarray:
    """The trajectory y (T, d) of 7.6 for a phone stream."""
    system = build(phones, means, variances, phone_index, lam=lam, order=order)
    return system.solve(system.a * system.mu)
