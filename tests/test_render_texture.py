"""The default method's texture of real frames (speechmorph.render.texture) against known answers."""

import numpy as np
import pytest

from speechmorph.artifacts import TextureBank
from speechmorph.mmm.model import MMM
from speechmorph.render import bank as bank_files
from speechmorph.render import texture
from speechmorph.render.selection import SampleBank


def smooth_image(h=12, w=16, seed=0):
    y, x = np.mgrid[0:h, 0:w].astype(np.float32)
    phase = np.random.default_rng(seed).uniform(0, 3, 3)
    return np.stack([0.5 + 0.4 * np.sin(0.4 * x + 0.3 * y + p) for p in phase], -1).astype(np.float32)


def test_the_reference_points_of_a_constant_flow_are_shifted_back():
    flow = np.zeros((2, 8, 10), np.float32)
    flow[0], flow[1] = 1.5, -0.5
    px, py = texture.reference_points(flow)
    y, x = np.mgrid[0:8, 0:10]
    assert np.allclose(px, x - 1.5) and np.allclose(py, y + 0.5)


def test_warp_to_shape_keeps_an_image_of_its_own_shape_and_moves_it_by_a_shift():
    image = smooth_image()
    zero = np.zeros((2, *image.shape[:2]), np.float32)
    assert np.allclose(texture.warp_to_shape(image, zero, zero), image, atol=1e-5)
    right = zero.copy()
    right[0] = 1.0                                          # the target shape: everything one pixel right
    moved = texture.warp_to_shape(image, zero, right)
    assert np.allclose(moved[:, 1:], image[:, :-1], atol=1e-5)
    back = texture.warp_to_shape(moved, right, zero)        # and back: from its own (shifted) shape to rest
    assert np.allclose(back[:, 1:-1], image[:, 1:-1], atol=1e-5)


def test_warp_smoothing_keeps_a_uniform_displacement_and_evens_out_a_torn_one():
    image = smooth_image(24, 32)
    zero = np.zeros((2, 24, 32), np.float32)
    right = zero.copy()
    right[0] = 1.0
    assert np.allclose(texture.warp_to_shape(image, zero, right, smoothing=2.0),
                       texture.warp_to_shape(image, zero, right), atol=1e-5)
    torn = right.copy()                                     # the image's own shape: every other column 1.5 px further
    torn[0, :, ::2] += 1.5
    mean = zero.copy()
    mean[0] = 1.75                                          # what those columns move on average
    whole = texture.warp_to_shape(image, mean, zero)[4:-4, 4:-4]
    assert np.abs(texture.warp_to_shape(image, torn, zero, smoothing=2.0)[4:-4, 4:-4] - whole).max() < 1e-3
    assert np.abs(texture.warp_to_shape(image, torn, zero)[4:-4, 4:-4] - whole).mean() > 0.05


def test_inside_an_opening_the_warp_keeps_the_pixels_in_place():
    image = smooth_image(40, 24)
    zero = np.zeros((2, 40, 24), np.float32)
    opening = zero.copy()                                   # the lower lip 7.2 px down over rows 12-20: the
    opening[1] = np.clip((np.arange(40) - 12) * 0.9, 0, 7.2)[:, None]   # target's rows 13-19 come from a thin strip
    keep = texture.rigidity(texture.reference_points(opening), 0.8)
    assert keep[:8].min() > 0.97 and keep[28:].min() > 0.97 and keep[14:19].max() < 0.5
    gap = np.s_[14:22, 4:-4]
    kept = texture.warp_to_shape(image, zero, opening, keep=keep)
    smeared = texture.warp_to_shape(image, zero, opening)
    assert np.abs(kept[gap] - image[gap]).mean() < 0.6 * np.abs(smeared[gap] - image[gap]).mean()
    assert np.allclose(kept[:6], smeared[:6], atol=1e-4)    # far from it, the warp is the flows'


def test_texture_regions_of_the_identity_pose_are_the_frames_box():
    frames = np.random.default_rng(1).integers(0, 256, (2, 30, 40, 3), dtype=np.uint8)
    box = {"x": 5, "y": 3, "width": 12, "height": 9, "margin_px": 2}
    masks = {"reference": np.zeros((30, 40, 3), np.uint8), "eyes_soft": np.zeros((30, 40), np.float32)}
    out = texture.texture_regions(frames, np.stack([np.eye(3)] * 2), masks, box)
    assert out.shape == (2, 9, 12, 3) and np.array_equal(out, frames[:, 5:14, 7:19])


def _bank(z, alpha):
    z = np.asarray(z, float)
    return SampleBank(z, np.arange(len(z)), np.zeros(len(z), int), np.zeros((1, z.shape[1])), ["u0"],
                      np.asarray(alpha, float))


def test_nearest_frames_are_ordered_and_weighted():
    bank = _bank([[0.0], [1.0], [3.0], [10.0]], np.zeros((4, 2)))
    idx, w = texture.nearest(bank, np.array([[0.9], [9.0]]), np.zeros(1),
                             texture.TextureSettings(candidates=2, query_gain=1.0))
    assert idx.tolist() == [[1, 0], [3, 2]]
    assert np.allclose(w.sum(1), 1) and (w[:, 0] > w[:, 1]).all()
    far = texture.nearest(bank, np.array([[0.9]]), np.zeros(1), texture.TextureSettings(candidates=1, query_gain=3.0))
    assert far[0].tolist() == [[2]]                          # 2.7 is nearest frame 2
    two = SampleBank(np.zeros((2, 1)), np.arange(2), np.array([0, 1]), np.array([[0.0], [2.0]]), ["a", "b"],
                     np.zeros((2, 2)))                          # the same coordinates, other sessions
    for footage, frame in ((np.array([0.1]), 0), (np.array([1.9]), 1)):
        assert texture.nearest(two, np.zeros((1, 1)), footage, texture.TextureSettings(candidates=1))[0].tolist() == \
            [[frame]]


def test_one_candidate_without_a_window_is_the_nearest_frame_itself():
    rng = np.random.default_rng(2)
    frames = rng.integers(0, 256, (3, 12, 16, 3), dtype=np.uint8)
    mmm = MMM(np.zeros((2, 12, 16, 3), np.float32), np.zeros((2, 2, 12, 16), np.float32))
    bank = _bank([[0.0], [5.0], [9.0]], np.zeros((3, 2)))
    got = texture.textures(bank, frames, mmm, np.array([[4.5], [0.2]]), np.zeros((2, 2)), np.zeros(1),
                           texture.TextureSettings(candidates=1, window=0, query_gain=1.0))
    assert np.allclose(got[0], frames[1] / 255, atol=1e-6) and np.allclose(got[1], frames[0] / 255, atol=1e-6)
    # a window of 2 takes the neighbours' candidates, weighted 1 / (1 + offset): at the middle frame
    # frame 0 holds 1/3 + 1/2 + 1/2 + 1/3 of the weight, its own candidate (frame 1) 1: the median is frame 0
    five = texture.textures(bank, frames, mmm, np.array([[0.0], [0.1], [4.6], [0.1], [0.0]]), np.zeros((5, 2)),
                            np.zeros(1), texture.TextureSettings(candidates=1, window=2, query_gain=1.0))
    assert np.allclose(five[2], frames[0] / 255, atol=1e-6)
    alone = texture.textures(bank, frames, mmm, np.array([[0.0], [0.1], [4.6], [0.1], [0.0]]), np.zeros((5, 2)),
                             np.zeros(1), texture.TextureSettings(candidates=1, window=0, query_gain=1.0))
    assert np.allclose(alone[2], frames[1] / 255, atol=1e-6)


def test_the_texture_bank_on_disk_gives_back_exactly_the_rows_written(tmp_path):
    rng = np.random.default_rng(3)
    frames = rng.integers(0, 256, (7, 12, 16, 3), dtype=np.uint8)
    rows = {"a": np.array([0, 1, 2]), "b": np.array([4, 6])}        # rows 3 and 5: held out, not in the bank
    entries = {}
    for uid, at in rows.items():
        entries |= bank_files.write_utterance(tmp_path, uid, at, frames[at], 25.0)
    bank_files.write_index(tmp_path, rows=7, height=12, width=16, utterances=entries)
    got = bank_files.FrameBank(TextureBank(tmp_path))
    assert got.shape == frames.shape and len(got) == 7
    assert np.array_equal(got[np.array([6, 0, 2, 4])], frames[[6, 0, 2, 4]]) and np.array_equal(got[1], frames[1])
    with pytest.raises(KeyError, match="rows \\[3\\] hold no training frame"):
        got[np.array([2, 3])]
    mmm = MMM(np.zeros((2, 12, 16, 3), np.float32), np.zeros((2, 2, 12, 16), np.float32))
    sample_bank = SampleBank(np.array([[0.0], [5.0], [9.0]]), np.array([0, 4, 6]), np.zeros(3, int),
                             np.zeros((1, 1)), ["u0"], np.zeros((3, 2)))
    z = np.array([[4.5], [0.2], [8.0]])
    settings = texture.TextureSettings(candidates=2, window=1, query_gain=1.0)
    assert np.array_equal(texture.textures(sample_bank, got, mmm, z, np.zeros((3, 2)), np.zeros(1), settings),
                          texture.textures(sample_bank, frames, mmm, z, np.zeros((3, 2)), np.zeros(1), settings))
