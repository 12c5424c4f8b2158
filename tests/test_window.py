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
