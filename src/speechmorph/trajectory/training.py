"""Phone models and their gradient-descent training (thesis 7.1-7.2, equations 7.7-7.14).

A :class:`PhoneModels` holds, for one parameter set (α or β), a mean μ_p (d,) and a
diagonal variance σ²_p (d,) per phone. They start as the sample means and variances of
the analysed training frames, and are then trained by online gradient descent on the
Euclidean error E = ||z - y||² (7.7) between each training utterance's analysed
trajectory z and its synthesis y (7.6), one utterance at a time (7.13-7.14).

Gradients (exact, for the variance parametrisation used here): with A y = a ∘ μ, a_t =
D_t² / σ²_t, and g = A⁻¹ (∂E/∂y) = A⁻¹ (-2 (z - y)) (one adjoint banded solve, A is
symmetric),

    ∂E/∂μ_t = a_t g_t,      ∂E/∂σ²_t = g_t a_t (y_t - μ_t) / σ²_t,

summed over the frames t of each phone. The thesis (7.12) writes the same derivative for
a covariance entry σ_ij. Variances are kept positive by projection: after each step
they are clipped to at least ``floor`` (a fraction of the sample variance).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numba
import numpy as np

from .synthesis import Layout, _factor_batch, _substitute_batch, layout, synthesize

VARIANCE_FLOOR_SHARE = 1e-3


@dataclass
class PhoneModels:
    """``phones`` (P,) names, ``means`` (P, d), ``variances`` (P, d), ``floor`` (d,); ``pooled``:
    the mean and variance (d,) of all training frames, the back-off for unseen phones."""

    phones: list[str]
    means: np.ndarray
    variances: np.ndarray
    floor: np.ndarray
    pooled: tuple[np.ndarray, np.ndarray] | None = None
    index: dict[str, int] = field(init=False)

    def __post_init__(self):
        self.index = {p: i for i, p in enumerate(self.phones)}

    def to_arrays(self, prefix: str) -> dict:
        """The models as named arrays (``{prefix}labels``, ``means``, ``variances``, ``floor``,
        ``pooled_mean``, ``pooled_variance``), for ``np.savez``."""
        return {f"{prefix}labels": np.array(self.phones), f"{prefix}means": self.means,
                f"{prefix}variances": self.variances, f"{prefix}floor": self.floor,
                f"{prefix}pooled_mean": self.pooled[0], f"{prefix}pooled_variance": self.pooled[1]}

    @classmethod
    def from_arrays(cls, arrays, prefix: str) -> "PhoneModels":
        """The models written by :meth:`to_arrays`."""
        return cls([str(p) for p in arrays[f"{prefix}labels"]], arrays[f"{prefix}means"], arrays[f"{prefix}variances"],
                   arrays[f"{prefix}floor"], (arrays[f"{prefix}pooled_mean"], arrays[f"{prefix}pooled_variance"]))

    def copy(self) -> "PhoneModels":
        return PhoneModels(list(self.phones), self.means.copy(), self.variances.copy(), self.floor.copy(),
                           self.pooled)

    def covering(self, phones) -> "PhoneModels":
        """These models, plus the pooled Gaussian (a broad, uninformative target) for every phone of
        ``phones`` never seen in training (documented back-off; without ``pooled`` it is an error)."""
        unseen = sorted({p for p in phones if p not in self.index})
        if not unseen:
            return self
        if self.pooled is None:
            raise KeyError(f"no model for phone(s) {', '.join(unseen)}")
        k = len(unseen)
        return PhoneModels(self.phones + unseen, np.vstack([self.means, np.tile(self.pooled[0], (k, 1))]),
                           np.vstack([self.variances, np.tile(self.pooled[1], (k, 1))]), self.floor, self.pooled)


    def trajectory(self, phones, lam: float, order: int) -> np.ndarray:
        """The trajectory (T, d) of 7.6 for a phone stream (unseen phones backed off, see :meth:`covering`)."""
        m = self.covering(phones)
        return synthesize(phones, m.means, m.variances, m.index, lam=lam, order=order)


def fit_sample(utterances: list[tuple[list[str], np.ndarray]]) -> PhoneModels:
    """Sample means and variances per phone from (phones (T,), z (T, d)) pairs. A phone seen in
    a single frame gets the pooled variance of all frames."""
    phones = np.concatenate([np.asarray(p) for p, _ in utterances])
    z = np.concatenate([z for _, z in utterances])
    names = sorted(set(phones.tolist()))
    pooled = z.var(0)
    floor = np.maximum(VARIANCE_FLOOR_SHARE * pooled, 1e-12)
    order = np.argsort(np.searchsorted(names, phones), kind="stable")     # each phone's frames, in order
    groups = np.split(order, np.cumsum(np.unique(phones, return_counts=True)[1])[:-1])
    means = np.stack([z[g].mean(0) for g in groups])
    variances = np.stack([z[g].var(0) if len(g) > 1 else pooled for g in groups])
    return PhoneModels(names, means, np.maximum(variances, floor), floor, (z.mean(0), np.maximum(pooled, floor)))


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _gradients(weights, bands, rows, means, variances, z, resid, d_mu, d_var):
    """One utterance's step of 7.13-7.14 in one compiled pass: the system 7.6 (a_t = D_t² / σ²_t,
    ``weights`` (T,) D_t², ``bands`` λ W_nᵀ W_n, ``rows`` (T,) each frame's phone), y, ``resid`` (T, d)
    = z - y written, the adjoint g and the gradients summed into ``d_mu``, ``d_var`` (P, d, zeros in)
    frame by frame. The same operations, in the same order, as the NumPy expressions of the module
    docstring (bit for bit: tests/test_trajectory.py), without their temporaries; False when the
    system is not positive definite."""
    t, dims = z.shape
    a, mu, var = np.empty((t, dims)), np.empty((t, dims)), np.empty((t, dims))
    for i in range(t):
        for d in range(dims):
            var[i, d] = variances[rows[i], d]
            mu[i, d] = means[rows[i], d]
            a[i, d] = weights[i] / var[i, d]
    low = np.empty((t, bands.shape[0], dims))
    if not _factor_batch(bands, a, low):
        return False
    y, g = np.empty((t, dims)), np.empty((t, dims))
    _substitute_batch(low, a * mu, y)
    for i in range(t):
        for d in range(dims):
            resid[i, d] = z[i, d] - y[i, d]
    _substitute_batch(low, -2.0 * resid, g)
    for i in range(t):
        for d in range(dims):
            d_mu[rows[i], d] += a[i, d] * g[i, d]
            d_var[rows[i], d] += g[i, d] * a[i, d] * (y[i, d] - mu[i, d]) / var[i, d]
    return True


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _train_pass(starts, weights, bands, rows, z, means, variances, floor, learning_rate, resid):
    """One pass of online gradient descent (7.13-7.14) over the utterances in order, compiled:
    utterance u is rows ``starts[u]:starts[u + 1]`` of the concatenated ``weights`` (S,), ``bands``
    (n + 1, S), ``rows`` (S,) and ``z`` (S, d) (:class:`_Utterances`); ``means``, ``variances`` (P, d)
    are stepped in place (μ -= η ∂E/∂μ, σ² = max(σ² - η ∂E/∂σ², floor)) and ``resid`` (S, d) gets
    each utterance's z - y before its step. False when a system is not positive definite."""
    d_mu, d_var = np.zeros_like(means), np.zeros_like(variances)
    for u in range(len(starts) - 1):
        a, b = starts[u], starts[u + 1]
        d_mu[:] = 0.0
        d_var[:] = 0.0
        if not _gradients(weights[a:b], bands[:, a:b], rows[a:b], means, variances, z[a:b], resid[a:b], d_mu, d_var):
            return False
        for p in range(means.shape[0]):
            for k in range(means.shape[1]):
                means[p, k] -= learning_rate * d_mu[p, k]
                v = variances[p, k] - learning_rate * d_var[p, k]
                variances[p, k] = floor[k] if v < floor[k] else v
    return True


@dataclass(frozen=True)
class _Utterances:
    """Training utterances concatenated along time for :func:`_train_pass`: ``starts`` (U + 1,),
    ``weights`` (S,), ``bands`` (n + 1, S) (an utterance shorter than the order, whose system has fewer
    bands, padded with zero bands: the same factor), ``rows`` (S,), ``z`` (S, d)."""

    starts: np.ndarray
    weights: np.ndarray
    bands: np.ndarray
    rows: np.ndarray
    z: np.ndarray

    @classmethod
    def of(cls, data: list[tuple[Layout, np.ndarray]]) -> "_Utterances":
        width = max(fixed.bands.shape[0] for fixed, _ in data)
        bands = [np.vstack([np.zeros((width - f.bands.shape[0], len(f.rows))), f.bands]) for f, _ in data]
        return cls(np.cumsum([0, *(len(f.rows) for f, _ in data)]), np.concatenate([f.weights for f, _ in data]),
                   np.hstack(bands), np.concatenate([f.rows for f, _ in data]),
                   np.ascontiguousarray(np.vstack([z for _, z in data]), np.float64))

    def errors(self, resid: np.ndarray, blocks: list[slice]) -> list[float]:
        """E (7.7) summed over the utterances per block of columns, utterance by utterance."""
        totals = [0.0] * len(blocks)
        for a, b in zip(self.starts[:-1], self.starts[1:]):
            totals = [t + float((np.ascontiguousarray(resid[a:b, k]) ** 2).sum()) for t, k in zip(totals, blocks)]
        return totals


def error_and_gradients(models: PhoneModels, phones, z: np.ndarray, *, lam: float, order: int):
    """E (7.7) of one utterance, and ∂E/∂μ, ∂E/∂σ² (P, d)."""
    fixed = layout(phones, models.index, lam=lam, order=order)
    errors, d_mu, d_var = _errors_and_gradients(models, fixed, z, [slice(None)])
    return errors[0], d_mu, d_var


def _errors_and_gradients(models: PhoneModels, fixed: Layout, z: np.ndarray, blocks: list[slice]):
    """E (7.7) of one utterance per block of columns (``blocks``: the models of :func:`train_together`),
    and ∂E/∂μ, ∂E/∂σ² (P, d). Every column's numbers are those of its block trained alone."""
    resid = np.empty(z.shape)
    d_mu, d_var = np.zeros_like(models.means), np.zeros_like(models.variances)
    if not _gradients(fixed.weights, fixed.bands, fixed.rows, models.means, models.variances,
                      np.ascontiguousarray(z, np.float64), resid, d_mu, d_var):
        raise ValueError("trajectory synthesis: the system 7.6 is not positive definite")
    errors = [float((np.ascontiguousarray(resid[:, block]) ** 2).sum()) for block in blocks]
    return errors, d_mu, d_var


def train(models: PhoneModels, utterances: list[tuple[list[str], np.ndarray]], *, lam: float, order: int,
          learning_rate: float, iterations: int) -> tuple[PhoneModels, list[float]]:
    """Online gradient descent (7.13-7.14) for ``iterations`` passes over the utterances (in the
    given order); returns the trained copy and the summed training error of each pass (while
    the models change) and after the last."""
    return train_together([models], [(phones, [z]) for phones, z in utterances], lam=lam, order=order,
                          learning_rate=learning_rate, iterations=iterations)[0]


def train_together(parts: list[PhoneModels], utterances: list[tuple[list[str], list[np.ndarray]]], *, lam: float,
                   order: int, learning_rate: float, iterations: int) -> list[tuple[PhoneModels, list[float]]]:
    """:func:`train` of several models of the same phones (α and β) side by side, each on its own
    trajectories (``utterances``: phones (T,) and one z (T, d_k) per part): one system per utterance
    and step for all of them, the same numbers as training each alone (the dimensions of 7.6 are
    independent). Returns (trained copy, history) per part."""
    if any(p.phones != parts[0].phones for p in parts):
        raise ValueError("train_together: the models' phones differ")
    bounds = np.cumsum([0, *(p.means.shape[1] for p in parts)])
    blocks = [slice(a, b) for a, b in zip(bounds, bounds[1:])]
    m = PhoneModels(list(parts[0].phones), *(np.hstack([getattr(p, k) for p in parts]) for k in ("means", "variances")),
                    np.concatenate([p.floor for p in parts]))
    data = [(layout(phones, m.index, lam=lam, order=order), np.hstack(zs)) for phones, zs in utterances]
    joined, history = _Utterances.of(data), []
    for _ in range(iterations):
        resid = np.empty(joined.z.shape)
        if not _train_pass(joined.starts, joined.weights, joined.bands, joined.rows, joined.z, m.means, m.variances,
                           m.floor, float(learning_rate), resid):
            raise ValueError("trajectory synthesis: the system 7.6 is not positive definite")
        history.append(joined.errors(resid, blocks))
    final = [0] * len(parts)
    for fixed, z in data:
        final = [t + e for t, e in zip(final, _errors_and_gradients(m, fixed, z, blocks)[0])]
    history.append(final)
    return [(PhoneModels(list(p.phones), m.means[:, block].copy(), m.variances[:, block].copy(), p.floor.copy(),
                         p.pooled), [h[k] for h in history]) for k, (p, block) in enumerate(zip(parts, blocks))]


def load_models(path, kind: str, trained: bool = True) -> tuple[PhoneModels, float, int]:
    """The (trained or sample) models of one kind from the thesis' ``models.npz``
    (:mod:`.final` writes it), with λ and the order."""
    z = np.load(path)
    prefix = f"{kind}_" if trained else f"{kind}_sample_"
    models = PhoneModels([str(p) for p in z[f"{kind}_phones"]], z[f"{prefix}means"], z[f"{prefix}variances"],
                         z[f"{kind}_floor"], (z[f"{kind}_pooled_mean"], z[f"{kind}_pooled_variance"]))
    return models, float(z["lambda"]), int(z["order"])
