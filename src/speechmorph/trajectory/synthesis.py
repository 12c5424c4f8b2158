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
dimension (bandwidth n), solved in O(T n²) by a banded Cholesky factorisation (a numba
kernel over all dimensions; the tests compare it with a dense solve). An utterance of
T ≤ n frames uses order T - 1.
"""

from __future__ import annotations

from dataclasses import dataclass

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


@numba.njit(cache=True, nogil=True)
def _solve_batch(ab, a, rhs, out):
    """Per dimension d, solve (banded(ab) + diag(a[:, d])) y = rhs[:, d] by banded Cholesky;
    False if a matrix is not positive definite."""
    n = ab.shape[0] - 1
    t, dims = a.shape
    low = np.empty((t, n + 1))                       # low[i, m - i + n] = L(i, m)
    z = np.empty(t)
    for d in range(dims):
        for i in range(t):
            for k in range(max(0, i - n), i + 1):
                s = ab[n, i] + a[i, d] if k == i else ab[n - (i - k), i]
                for m in range(max(0, i - n), k):
                    s -= low[i, m - i + n] * low[k, m - k + n]
                if k == i:
                    if s <= 0.0:
                        return False
                    low[i, n] = np.sqrt(s)
                else:
                    low[i, k - i + n] = s / low[k, n]
        for i in range(t):
            s = rhs[i, d]
            for m in range(max(0, i - n), i):
                s -= low[i, m - i + n] * z[m]
            z[i] = s / low[i, n]
        for i in range(t - 1, -1, -1):
            s = z[i]
            for m in range(i + 1, min(t, i + n + 1)):
                s -= low[m, i - m + n] * out[m, d]
            out[i, d] = s / low[i, n]
    return True


@dataclass
class System:
    """The banded system of one utterance: ``a`` (T, d) target weights, ``bands`` (n + 1, T)
    of λ W_nᵀ W_n, ``mu`` (T, d) the frame targets."""

    a: np.ndarray
    bands: np.ndarray
    mu: np.ndarray

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        """A⁻¹ rhs per dimension, rhs (T, d), by one compiled banded Cholesky per dimension."""
        out = np.empty(rhs.shape, np.float64)
        if not _solve_batch(self.bands, np.ascontiguousarray(self.a, np.float64),
                            np.ascontiguousarray(rhs, np.float64), out):
            raise ValueError("trajectory synthesis: the system 7.6 is not positive definite")
        return out


def build(phones, means: np.ndarray, variances: np.ndarray, phone_index: dict[str, int], *, lam: float,
          order: int) -> System:
    """The system 7.6 of one utterance. ``means``, ``variances`` (P, d) per phone, rows named by
    ``phone_index``; ``phones`` (T,) the frame phones."""
    missing = sorted({p for p in phones if p not in phone_index})
    if missing:
        raise KeyError(f"no model for phone(s) {', '.join(missing)}")
    idx = np.array([phone_index[p] for p in phones])
    t = len(idx)
    order = min(order, t - 1) if t > 1 else 0
    a = duration_weights(phones)[:, None] / variances[idx]
    bands = lam * smoothness_bands(t, order) if order else np.zeros((1, t))
    return System(a, bands, means[idx])


def synthesize(phones, means: np.ndarray, variances: np.ndarray, phone_index: dict[str, int], *, lam: float,
               order: int) -> np.ndarray:
    """The trajectory y (T, d) of 7.6 for a phone stream."""
    system = build(phones, means, variances, phone_index, lam=lam, order=order)
    return system.solve(system.a * system.mu)
