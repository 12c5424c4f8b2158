"""Trajectory synthesis (7.6) and training (7.7-7.14)."""

import numpy as np
import pytest

from speechmorph.trajectory import synthesis, training


def _stream():
    return ["sil"] * 6 + ["b"] * 2 + ["aa"] * 7 + ["t"] * 3 + ["sil"] * 5


def _models(d=3, seed=0):
    rng = np.random.default_rng(seed)
    names = ["aa", "b", "sil", "t"]
    means = rng.normal(0, 1, (4, d))
    variances = rng.uniform(0.05, 1.0, (4, d))
    return training.PhoneModels(names, means, variances, np.full(d, 1e-4))


def _dense_solve(phones, m, lam, order):
    t = len(phones)
    idx = np.array([m.index[p] for p in phones])
    w = synthesis.duration_weights(phones)
    wn = synthesis.difference_operator(t, order)
    out = np.empty((t, m.means.shape[1]))
    for k in range(m.means.shape[1]):
        dsd = np.diag(w / m.variances[idx, k])             # Dᵀ Σ⁻¹ D
        out[:, k] = np.linalg.solve(dsd + lam * wn.T @ wn, dsd @ m.means[idx, k])
    return out


@pytest.mark.parametrize("order", [1, 2, 3, 4])
def test_banded_solve_equals_the_dense_equation_7_6(order):
    m = _models()
    y = synthesis.synthesize(_stream(), m.means, m.variances, m.index, lam=7.0, order=order)
    assert np.allclose(y, _dense_solve(_stream(), m, 7.0, order), atol=1e-10)


def test_a_system_factorised_once_solves_every_right_hand_side():
    m = _models(d=4)
    phones = _stream()
    system = synthesis.build(phones, m.means, m.variances, m.index, lam=3.0, order=3)
    idx = np.array([m.index[p] for p in phones])
    wn = synthesis.difference_operator(len(phones), 3)
    rng = np.random.default_rng(1)
    for _ in range(3):                                     # the factor of the first solve is reused
        rhs = rng.normal(size=(len(phones), 4))
        got = system.solve(rhs)
        for k in range(4):
            dense = np.diag(synthesis.duration_weights(phones) / m.variances[idx, k]) + 3.0 * wn.T @ wn
            assert np.allclose(got[:, k], np.linalg.solve(dense, rhs[:, k]), atol=1e-10)


def test_duration_weights_follow_7_4():
    w = synthesis.duration_weights(["a", "a", "b", "a"])
    assert np.allclose(w, [0.5, 0.5, 0.75, 0.75])
    assert synthesis.duration_weights(["a"] * 5).min() == synthesis.MIN_WEIGHT   # one phone: floored


def test_smoothing_grows_monotonically_with_lambda():
    m = _models()
    rough = []
    for lam in (0.01, 1, 100, 10_000):
        y = synthesis.synthesize(_stream(), m.means, m.variances, m.index, lam=lam, order=2)
        rough.append(float((np.diff(y, 2, axis=0) ** 2).sum()))
    assert all(a > b for a, b in zip(rough, rough[1:]))
    near = synthesis.synthesize(_stream(), m.means, m.variances, m.index, lam=1e-9, order=2)
    idx = [m.index[p] for p in _stream()]
    assert np.allclose(near, m.means[idx], atol=1e-4)      # λ -> 0: the targets themselves


def test_a_small_variance_phone_pulls_the_trajectory_to_its_mean():
    m = _models(d=1)
    m.means[:] = [[1.0], [5.0], [0.0], [0.0]]               # aa, b, sil, t
    stream = ["sil"] * 5 + ["b"] * 2 + ["aa"] * 5
    at_b = slice(5, 7)
    m.variances[:] = 1.0
    m.variances[m.index["b"]] = 0.01
    tight = synthesis.synthesize(stream, m.means, m.variances, m.index, lam=1.0, order=2)[at_b, 0]
    m.variances[m.index["b"]] = 10.0
    loose = synthesis.synthesize(stream, m.means, m.variances, m.index, lam=1.0, order=2)[at_b, 0]
    assert np.abs(tight - 5).max() < np.abs(loose - 5).min()


def test_edges_one_frame_phone_short_utterance_unknown_phone():
    m = _models()
    assert synthesis.synthesize(["t"], m.means, m.variances, m.index, lam=10.0, order=4).shape == (1, 3)
    y = synthesis.synthesize(["sil", "b", "sil"], m.means, m.variances, m.index, lam=10.0, order=4)
    assert np.isfinite(y).all()
    with pytest.raises(KeyError, match="no model for phone"):
        synthesis.synthesize(["sil", "zh"], m.means, m.variances, m.index, lam=10.0, order=2)


@pytest.mark.parametrize("order", [1, 4])
def test_gradients_match_finite_differences(order):
    m = _models(seed=1)
    rng = np.random.default_rng(2)
    z = rng.normal(0, 1, (len(_stream()), 3))
    err, d_mu, d_var = training.error_and_gradients(m, _stream(), z, lam=3.0, order=order)
    eps = 1e-6
    for p, k in [(0, 0), (1, 2), (3, 1)]:
        for name, grad in (("means", d_mu), ("variances", d_var)):
            plus, minus = m.copy(), m.copy()
            getattr(plus, name)[p, k] += eps
            getattr(minus, name)[p, k] -= eps
            numeric = (training.error_and_gradients(plus, _stream(), z, lam=3.0, order=order)[0]
                       - training.error_and_gradients(minus, _stream(), z, lam=3.0, order=order)[0]) / (2 * eps)
            assert grad[p, k] == pytest.approx(numeric, rel=1e-5, abs=1e-8)


def _numpy_gradients(m, phones, z, *, lam, order):
    """The gradients of the module docstring in plain NumPy: y = A⁻¹ (a ∘ μ), g = A⁻¹ (-2 (z - y))."""
    fixed = synthesis.layout(phones, m.index, lam=lam, order=order)
    system = synthesis.system(fixed, m.means, m.variances)
    y = system.solve(system.a * system.mu)
    g = system.solve(-2 * (z - y))
    d_mu, d_var = np.zeros_like(m.means), np.zeros_like(m.variances)
    np.add.at(d_mu, system.rows, system.a * g)
    np.add.at(d_var, system.rows, g * system.a * (y - system.mu) / m.variances[system.rows])
    return float(((z - y) ** 2).sum()), d_mu, d_var


@pytest.mark.parametrize("order", [1, 2, 4])
def test_the_compiled_gradient_step_is_the_numpy_one_bit_for_bit(order):
    m = _models(d=5, seed=4)
    z = np.random.default_rng(5).normal(0, 1, (len(_stream()), 5))
    err, d_mu, d_var = training.error_and_gradients(m, _stream(), z, lam=7.0, order=order)
    ref_err, ref_mu, ref_var = _numpy_gradients(m, _stream(), z, lam=7.0, order=order)
    assert np.array_equal(d_mu, ref_mu) and np.array_equal(d_var, ref_var)
    assert err == ref_err
    assert np.abs(d_mu).max() > 0 and np.abs(d_var).max() > 0


def test_a_compiled_training_pass_steps_as_the_utterance_by_utterance_loop():
    rng = np.random.default_rng(6)
    streams = [_stream(), ["t", "t"], _stream()[::-1], ["sil", "b", "b", "aa", "aa", "t"]]   # one shorter than order 4
    utts = [(s, rng.normal(0, 1, (len(s), 3))) for s in streams]
    start = training.fit_sample(utts)
    trained, history = training.train(start, utts, lam=10.0, order=4, learning_rate=1e-3, iterations=5)
    ref, ref_history = start.copy(), []
    for _ in range(5):
        total = 0.0
        for phones, z in utts:
            err, d_mu, d_var = training.error_and_gradients(ref, phones, z, lam=10.0, order=4)
            total += err
            ref.means -= 1e-3 * d_mu
            ref.variances = np.maximum(ref.variances - 1e-3 * d_var, ref.floor)
        ref_history.append(total)
    assert np.array_equal(trained.means, ref.means) and np.array_equal(trained.variances, ref.variances)
    assert history[:-1] == ref_history
    assert not np.allclose(trained.means, start.means)


def test_training_lowers_the_training_error_and_keeps_variances_positive():
    rng = np.random.default_rng(3)
    utts = [(_stream(), rng.normal(0, 1, (len(_stream()), 3))) for _ in range(4)]
    start = training.fit_sample(utts)
    trained, history = training.train(start, utts, lam=10.0, order=2, learning_rate=1e-3, iterations=10)
    assert history[-1] < history[0]
    assert (trained.variances >= trained.floor).all()
    assert not np.allclose(trained.means, start.means)


def test_models_trained_together_equal_each_trained_alone():
    rng = np.random.default_rng(4)
    alpha = [(_stream(), rng.normal(0, 1, (len(_stream()), 3))) for _ in range(4)]
    beta = [(p, rng.normal(0, 2, (len(p), 2))) for p, _ in alpha]
    starts = [training.fit_sample(alpha), training.fit_sample(beta)]
    both = training.train_together(starts, [(p, [za, zb]) for (p, za), (_, zb) in zip(alpha, beta)], lam=10.0,
                                   order=2, learning_rate=1e-3, iterations=5)
    for start, data, (models, history) in zip(starts, (alpha, beta), both):
        alone, alone_history = training.train(start, data, lam=10.0, order=2, learning_rate=1e-3, iterations=5)
        assert np.array_equal(models.means, alone.means) and np.array_equal(models.variances, alone.variances)
        assert history == alone_history
    assert not np.array_equal(both[0][0].means, starts[0].means)


def test_dominance_model_recovers_targets_of_a_blend():
    from speechmorph.trajectory import dominance

    names = {"a": 0, "b": 1, "sil": 2}
    targets = np.array([[2.0], [-1.0], [0.0]])
    streams = [["sil"] * 4 + ["a"] * 5 + ["b"] * 4 + ["sil"] * 3, ["sil"] * 3 + ["b"] * 6 + ["a"] * 3 + ["sil"] * 4]
    utts = [(s, dominance.mixing(s, names, rate=0.4, power=2.0) @ targets) for s in streams]
    model = dominance.fit(utts)
    assert (model.rate, model.power) == (0.4, 2.0)
    assert np.allclose(model.targets[[model.names[p] for p in ("a", "b", "sil")]], targets, atol=0.05)
