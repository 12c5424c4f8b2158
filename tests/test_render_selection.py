"""Trajectory-guided sample selection (speechmorph.render.selection) against known answers."""

import itertools
from types import SimpleNamespace

import numpy as np
import pytest

from speechmorph.mmm.model import MMM
from speechmorph.render import selection


def bank_of(z, utterance, sessions, alpha=None):
    z = np.asarray(z, float).reshape(len(utterance), -1)
    return selection.SampleBank(z, np.arange(len(z)), np.asarray(utterance), np.asarray(sessions, float),
                                [f"u{k}" for k in range(len(sessions))],
                                np.zeros((len(z), 2)) if alpha is None else alpha)


def total_cost(bank, z, session, path, costs):
    """The cost the search minimises (module text of speechmorph.render.selection), written out."""
    nxt = bank.successor()
    cost = 0.0
    for t, j in enumerate(path):
        cost += ((z[t] - bank.z[j]) ** 2).sum() + costs.session_weight * ((bank.sessions[bank.utterance[j]]
                                                                            - session) ** 2).sum()
        if t and nxt[path[t - 1]] != j:
            ahead = bank.z[nxt[path[t - 1]]] if nxt[path[t - 1]] >= 0 else bank.z[path[t - 1]]
            cost += costs.jump_cost + costs.join_weight * ((ahead - bank.z[j]) ** 2).sum()
    return cost


def test_the_search_finds_the_cheapest_path_of_an_exhaustive_search():
    rng = np.random.default_rng(3)
    bank = bank_of(rng.normal(size=(7, 2)), [0, 0, 0, 1, 1, 2, 2], rng.normal(size=(3, 2)))
    z, session = rng.normal(size=(4, 2)), rng.normal(size=2)
    costs = selection.Costs(candidates=7, jump_cost=0.7, join_weight=0.5, session_weight=0.3)
    chosen = selection.select(bank, z, session, costs)
    best = min(itertools.product(range(7), repeat=4), key=lambda p: total_cost(bank, z, session, p, costs))
    assert total_cost(bank, z, session, chosen, costs) == pytest.approx(total_cost(bank, z, session, best, costs))
    assert tuple(chosen) == best


def test_the_session_picks_between_identical_utterances_and_jumps_follow_the_trajectory():
    run = np.arange(5.0)
    bank = bank_of(np.r_[run, run], [0] * 5 + [1] * 5, [[0.0], [3.0]])
    assert selection.select(bank, run[:, None], np.array([0.0])).tolist() == [0, 1, 2, 3, 4]
    assert selection.select(bank, run[:, None], np.array([3.0])).tolist() == [5, 6, 7, 8, 9]
    same = bank_of(np.r_[run, run + 10], [0] * 5 + [1] * 5, [[0.0], [0.0]])
    target = np.array([0.0, 1, 2, 12, 13])[:, None]
    jump = selection.Costs(join_weight=0.0)                  # a jump costs jump_cost alone
    assert selection.select(same, target, np.array([0.0]), jump).tolist() == [0, 1, 2, 7, 8]
    stay = selection.Costs(jump_cost=1e6)
    assert selection.select(same, target, np.array([0.0]), stay).tolist() == [0, 1, 2, 3, 4]


def test_a_chosen_frame_is_warped_from_its_own_shape_to_the_trajectorys():
    h, w = 6, 8
    flows = np.zeros((2, 2, h, w), np.float32)
    flows[1, 0] = 1.0                                   # prototype 2: one pixel to the right
    mmm = MMM(np.zeros((2, h, w, 3), np.float32), flows)
    frame = np.random.default_rng(0).integers(0, 255, (1, h, w, 3)).astype(np.uint8)
    bank = bank_of([0.0], [0], [[0.0]], alpha=np.array([[1.0, 0.0]]))     # its own shape: no flow
    same = selection.regions(bank, np.array([0]), frame, mmm, np.array([[1.0, 0.0]]))
    np.testing.assert_allclose(same[0], frame[0] / 255, atol=1e-6)
    moved = selection.regions(bank, np.array([0]), frame, mmm, np.array([[0.0, 1.0]]))
    np.testing.assert_allclose(moved[0][:, 1:], frame[0][:, :-1] / 255, atol=1e-6)


def test_the_bank_is_the_training_frames_of_the_region_in_the_articulators_order():
    index = {"utterance": np.array(["a", "a", "h", "h", "b", "b", "b", "x", "x"]),
             "holdout": np.array([0, 0, 1, 1, 0, 0, 0, 0, 0], bool),
             "valid": np.array([1, 1, 1, 1, 1, 1, 1, 1, 0], bool)}
    scale = np.array([2.0])
    space = SimpleNamespace(offsets={"a": np.array([4.0]), "b": np.array([-2.0]), "__mean__": np.array([1.0])},
                            scale=scale, per_utterance=True)
    x = np.array([[3.0], [5.0], [-3.0], [-2.0], [-1.0]])
    art = SimpleNamespace(space=space, bank_x=x / scale)
    alpha = np.arange(9.0)[:, None] * [1, 2]
    bank = selection.SampleBank.of(art, index, alpha)
    assert bank.ids == ["a", "b"] and bank.rows.tolist() == [0, 1, 4, 5, 6]
    np.testing.assert_allclose(bank.z[:, 0], [-0.5, 0.5, -0.5, 0.0, 0.5])       # (x - own mean) / scale
    np.testing.assert_allclose(bank.alpha, alpha[[0, 1, 4, 5, 6]])
    assert bank.successor().tolist() == [1, -1, 3, 4, -1]
    with pytest.raises(ValueError, match="not of this region"):
        selection.SampleBank.of(SimpleNamespace(space=space, bank_x=x[:4] / scale), index, alpha)
