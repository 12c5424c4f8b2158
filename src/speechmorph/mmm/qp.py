"""The β quadratic programme of analysis (thesis 6.11) on its reduced form.

min_β ||y - A β||²  subject to  β ≥ 0, Σ β = 1, with A (P, N) the warped prototypes as
columns and y (P,) the image. Only the Gram matrix G = AᵀA (N, N) and c = Aᵀy (N,)
are needed: the objective is βᵀGβ - 2cᵀβ + yᵀy.

- :func:`solve_active_set` (default): a primal active-set method on the KKT system of the
  free variables; exact up to round-off, ~ms for N = 46.
- :func:`solve_cvxpy`: the same problem handed to cvxpy with the CLARABEL solver, the
  reference the tests compare against.
- :func:`kkt_violation`: how far a β is from satisfying the optimality conditions.
"""

from __future__ import annotations

import numpy as np

SOLVERS = ("active_set", "cvxpy")
_TOL = 1e-10


def _ridge(gram: np.ndarray) -> np.ndarray:
    """G plus a tiny multiple of its mean diagonal: keeps the KKT systems solvable when
    prototypes coincide, changing β by round-off only."""
    return gram + np.eye(len(gram)) * (1e-12 * max(float(np.trace(gram)) / len(gram), 1e-300))


def _equality_solve(gram: np.ndarray, c: np.ndarray, free: np.ndarray) -> np.ndarray:
    """Minimiser of βᵀGβ - 2cᵀβ over β_free with Σ β_free = 1 (others zero)."""
    idx = np.flatnonzero(free)
    k = len(idx)
    kkt = np.zeros((k + 1, k + 1))
    kkt[:k, :k] = gram[np.ix_(idx, idx)]
    kkt[:k, k] = kkt[k, :k] = 1.0
    rhs = np.append(c[idx], 1.0)
    sol = np.linalg.lstsq(kkt, rhs, rcond=None)[0]
    beta = np.zeros(len(c))
    beta[idx] = sol[:k]
    return beta


def solve_active_set(gram: np.ndarray, c: np.ndarray, max_iter: int = 500,
                     warm: np.ndarray | None = None) -> np.ndarray:
    """β (N,) minimising βᵀGβ - 2cᵀβ on the simplex, by a primal active-set method. It starts at
    the best vertex of the simplex with that vertex free, and ``warm`` (indices, e.g. the previous
    frame's support) free too: the same optimum in fewer steps when the supports are alike."""
    gram = _ridge(np.asarray(gram, np.float64))
    c = np.asarray(c, np.float64)
    n = len(c)
    start = int(np.argmin(np.diag(gram) - 2 * c))     # the best vertex of the simplex
    beta = np.zeros(n)
    beta[start] = 1.0
    free = np.zeros(n, bool)
    free[start] = True
    if warm is not None:
        free[np.asarray(warm, int)] = True
    for _ in range(max_iter):
        target = _equality_solve(gram, c, free)
        if (target[free] >= -_TOL).all():
            beta = np.where(free, np.maximum(target, 0), 0.0)
            grad = gram @ beta - c
            nu = -float(np.mean(grad[free]))          # grad_i + nu = 0 on the free set
            mult = grad + nu                           # bound multipliers, >= 0 at the optimum
            mult[free] = np.inf
            worst = int(np.argmin(mult))
            scale = max(1.0, float(np.abs(np.diag(gram)).max()))
            if mult[worst] >= -1e-12 * scale:
                return beta / beta.sum()
            free[worst] = True
        else:
            step = target - beta
            blocking = free & (step < 0)
            ratios = np.where(blocking, beta / np.where(blocking, -step, 1.0), np.inf)
            t = min(1.0, float(ratios.min()))
            beta = beta + t * step
            free &= ~(blocking & (ratios <= t + 1e-15))
            beta[~free] = 0.0
            if not free.any():                          # numerically degenerate: restart at the best vertex
                free[start] = True
                beta[:] = 0
                beta[start] = 1
    raise RuntimeError("beta QP: active-set method did not converge")


class CvxpySolver:
    """cvxpy + CLARABEL on the Cholesky-reduced problem ||Lᵀβ||² - 2cᵀβ, built once for N
    prototypes with L and c as parameters (DPP), so that re-solving skips the compilation."""

    def __init__(self, n: int):
        import cvxpy as cp

        self.cp = cp
        self.factor = cp.Parameter((n, n))
        self.c = cp.Parameter(n)
        self.beta = cp.Variable(n)
        self.problem = cp.Problem(cp.Minimize(cp.sum_squares(self.factor.T @ self.beta) - 2 * self.c @ self.beta),
                                  [self.beta >= 0, cp.sum(self.beta) == 1])

    def __call__(self, gram: np.ndarray, c: np.ndarray) -> np.ndarray:
        self.factor.value = np.linalg.cholesky(_ridge(np.asarray(gram, np.float64)))
        self.c.value = np.asarray(c, np.float64)
        self.problem.solve(solver=self.cp.CLARABEL, tol_gap_abs=1e-12, tol_gap_rel=1e-12, tol_feas=1e-12)
        if self.problem.status not in ("optimal", "optimal_inaccurate"):
            raise RuntimeError(f"beta QP: cvxpy status {self.problem.status}")
        out = np.maximum(np.asarray(self.beta.value).ravel(), 0)
        return out / out.sum()


_CVXPY: dict[int, CvxpySolver] = {}


def solve_cvxpy(gram: np.ndarray, c: np.ndarray) -> np.ndarray:
    """β (N,) from cvxpy + CLARABEL (one cached :class:`CvxpySolver` per N)."""
    n = len(c)
    if n not in _CVXPY:
        _CVXPY[n] = CvxpySolver(n)
    return _CVXPY[n](gram, c)


def solve(gram: np.ndarray, c: np.ndarray, solver: str = "active_set", warm: np.ndarray | None = None) -> np.ndarray:
    """β by the named solver (see :data:`SOLVERS`); ``warm``: :func:`solve_active_set`'s."""
    if solver == "active_set":
        return solve_active_set(gram, c, warm=warm)
    if solver == "cvxpy":
        return solve_cvxpy(gram, c)
    raise ValueError(f"unknown beta solver {solver!r}; expected one of {SOLVERS}")


def kkt_violation(gram: np.ndarray, c: np.ndarray, beta: np.ndarray) -> dict:
    """Optimality conditions of the simplex QP at ``beta``, each as a non-negative violation:
    feasibility (min β, |Σβ - 1|), dual feasibility (most negative bound multiplier) and
    complementarity (largest β_i λ_i), relative to the scale of G."""
    grad = np.asarray(gram) @ beta - np.asarray(c)
    support = beta > 1e-9
    nu = -float(np.mean(grad[support]))
    mult = grad + nu
    scale = max(1.0, float(np.abs(np.diag(gram)).max()))
    return {"negative_beta": float(max(0.0, -beta.min())), "sum_error": float(abs(beta.sum() - 1)),
            "stationarity": float(np.abs(mult[support]).max() / scale),
            "dual_infeasibility": float(max(0.0, -mult.min()) / scale),
            "complementarity": float(np.abs(beta * mult).max() / scale)}
