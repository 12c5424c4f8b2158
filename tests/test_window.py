"""The sliding-window regression from phones to a trajectory."""

import numpy as np

from speechmorph.trajectory import window


def test_a_trajectory_linear_in_the_window_phones_is_recovered_and_unseen_phones_add_nothing():
    rng = np.random.default_rng(0)
    vocabulary = ["a", "b", "c"]
    effect = {-1: rng.normal(size=(3, 2)), 0: rng.normal(size=(3, 2)), 1: rng.normal(size=(3, 2))}

    def truth(phones):              # z(t) = sum over offsets k of effect[k][phone at t + k], ends repeated
        idx = [vocabulary.index(p) for p in phones]
        pad = [idx[0]] + idx + [idx[-1]]
        return np.array([sum(effect[k][pad[t + 1 + k]] for k in (-1, 0, 1)) for t in range(len(phones))]) + 0.5

    pairs = [(list(s), truth(list(s))) for s in ("aabbbcca", "cbbaaacc", "abcabcab", "ccbbaab")]
    model = window.fit(pairs, half_width=1, ridge=1e-9)
    probe = list("bacaab")
    assert np.allclose(model.trajectory(probe), truth(probe), atol=1e-6)
    assert window.fit(pairs, half_width=0, ridge=1e-9).weights.shape == (3 + 1, 2)
    unseen = model.features(["a", "x", "a"])
    assert unseen.shape == (3, 3 * 3 + 1) and unseen[1, 3:6].sum() == 0    # 'x' at offset 0: no code
    again = window.WindowRegression.from_arrays(model.to_arrays("w_"), "w_")
    assert np.array_equal(again.trajectory(probe), model.trajectory(probe))


def test_the_accumulated_normal_equations_equal_those_of_the_explicit_design_matrix():
    rng = np.random.default_rng(1)
    labels = [list(rng.choice(["a", "b", "c", "d"], size=n)) for n in (9, 5, 12)]
    pairs = [(p, rng.normal(size=(len(p), 3))) for p in labels]
    model = window.fit(pairs, half_width=2, ridge=0.5)
    x = np.vstack([window.features(p, model.labels, 2) for p, _ in pairs])
    z = np.vstack([t for _, t in pairs])
    dense = np.linalg.solve(x.T @ x + 0.5 * np.eye(x.shape[1]), x.T @ z)
    assert np.allclose(model.weights, dense, atol=1e-12)
    probe = ["b", "q", "a", "d", "q"]                     # 'q' is unseen
    assert np.allclose(model.trajectory(probe), window.features(probe, model.labels, 2) @ model.weights, atol=1e-12)
