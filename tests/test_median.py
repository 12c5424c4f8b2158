"""The weighted per-pixel median against known answers."""

import numpy as np
import pytest

from speechmorph.render.median import weighted_median


def test_weighted_median_of_known_stacks():
    stack = np.array([[1.0, 10.0], [2.0, 20.0], [3.0, 30.0], [100.0, -5.0]])[:, :, None]   # (K=4, 2, 1)
    assert weighted_median(stack, np.ones(4))[:, 0].tolist() == [2.0, 10.0]
    # one heavy image wins wherever it holds half the weight
    assert weighted_median(stack, [0.1, 0.1, 0.1, 1.0])[:, 0].tolist() == [100.0, -5.0]
    # an outlier of small weight (100 in the first pixel) does not move the median to it, where it
    # moves a weighted mean far; in the second pixel the weights leave 20 the value with half below
    got = weighted_median(stack, [1.0, 1.0, 1.0, 0.5])[:, 0]
    assert got.tolist() == [2.0, 20.0] and np.average(stack[:, 0, 0], weights=[1, 1, 1, 0.5]) > 10


def test_a_sharp_edge_survives_the_median_of_shifted_copies():
    edge = np.zeros((9, 16), np.float32)
    edge[:, 8:] = 1.0
    stack = np.stack([edge, np.roll(edge, 1, 1), np.roll(edge, -1, 1), edge, edge])
    med = weighted_median(stack, np.ones(5))
    assert np.array_equal(med, edge)                      # the mean would leave a 3-pixel ramp
    assert not np.array_equal(stack.mean(0), edge)


def test_bad_weights_are_refused():
    with pytest.raises(ValueError, match="2 images for 3 weights"):
        weighted_median(np.zeros((2, 3)), np.ones(3))
    with pytest.raises(ValueError, match="non-negative"):
        weighted_median(np.zeros((2, 3)), [1.0, -1.0])
