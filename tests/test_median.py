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


def test_a_repeated_image_counts_as_one_with_the_summed_weight():
    """What the texture relies on to warp a candidate nearest to several frames once."""
    rng = np.random.default_rng(4)
    images = rng.random((4, 6, 7, 3)).astype(np.float32)
    picks, weights = [2, 0, 2, 3, 0, 2], rng.random(6) + 0.1
    merged = np.bincount([0, 1, 0, 2, 1, 0], weights=weights)               # 2, 0, 3 in order of first use
    assert np.array_equal(weighted_median(images[picks], weights), weighted_median(images[[2, 0, 3]], merged))
    assert not np.array_equal(weighted_median(images[picks], weights), weighted_median(images[[2, 0, 3]], np.ones(3)))


def test_bad_weights_are_refused():
    with pytest.raises(ValueError, match="2 images for 3 weights"):
        weighted_median(np.zeros((2, 3)), np.ones(3))
    with pytest.raises(ValueError, match="non-negative"):
        weighted_median(np.zeros((2, 3)), [1.0, -1.0])
