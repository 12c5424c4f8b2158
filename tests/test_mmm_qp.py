"""The β QP (6.11): KKT conditions, agreement of the default solver with cvxpy + CLARABEL."""

import numpy as np
import pytest

from speechmorph.mmm import qp


def _problem(seed, n=46, p=600, mix=None):
    rng = np.random.default_rng(seed)
    a = rng.uniform(0, 1, (p, n))
    if mix is None:
        y = rng.uniform(0, 1, p)
    else:                                # an image that is a sparse convex mix plus noise
        w = np.zeros(n)
        w[rng.choice(n, mix, replace=False)] = rng.dirichlet(np.ones(mix))
        y = a @ w + rng.normal(0, 0.01, p)
    return a.T @ a, a.T @ y, a, y


@pytest.mark.parametrize("seed,mix", [(0, None), (1, 3), (2, 7), (3, 1)])
def test_active_set_solution_satisfies_kkt_and_matches_cvxpy(seed, mix):
    gram, c, a, y = _problem(seed, mix=mix)
    beta = qp.solve_active_set(gram, c)
    v = qp.kkt_violation(gram, c, beta)
    assert v["negative_beta"] == 0 and v["sum_error"] < 1e-12
    assert v["stationarity"] < 1e-9 and v["dual_infeasibility"] < 1e-9 and v["complementarity"] < 1e-9
    ref = qp.solve_cvxpy(gram, c)
    assert np.abs(beta - ref).max() < 1e-5
    cost = lambda b: float(np.sum((y - a @ b) ** 2))   # noqa: E731
    assert cost(beta) <= cost(ref) + 1e-9 * cost(ref)
    assert (beta > 1e-9).sum() < 46                  # the constraints make β sparse


def test_a_non_optimal_beta_violates_kkt():
    gram, c, _, _ = _problem(4, mix=3)
    v = qp.kkt_violation(gram, c, np.full(46, 1 / 46))
    assert max(v["stationarity"], v["dual_infeasibility"], v["complementarity"]) > 1e-3


def test_an_image_equal_to_one_prototype_gets_that_prototype():
    gram, c, a, _ = _problem(5)
    y = a[:, 17]
    beta = qp.solve_active_set(a.T @ a, a.T @ y)
    assert beta[17] > 1 - 1e-9


def test_unknown_solver_is_named():
    with pytest.raises(ValueError, match="unknown beta solver 'quadprog'"):
        qp.solve(np.eye(2), np.zeros(2), "quadprog")


@pytest.mark.parametrize("seed,mix", [(2, 7), (6, 4)])
def test_a_warm_start_reaches_the_cold_starts_optimum(seed, mix):
    gram, c, _, _ = _problem(seed, mix=mix)
    cold = qp.solve_active_set(gram, c)
    support = np.flatnonzero(cold > 1e-9)
    assert np.array_equal(qp.solve_active_set(gram, c, warm=support), cold)
    wrong = np.random.default_rng(seed).choice(46, 10, replace=False)      # mostly outside the support
    warm = qp.solve_active_set(gram, c, warm=wrong)
    assert np.abs(warm - cold).max() < 1e-10
    v = qp.kkt_violation(gram, c, warm)
    assert v["dual_infeasibility"] < 1e-9 and v["complementarity"] < 1e-9
