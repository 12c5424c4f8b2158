"""MMM warping kernels: identities, known shifts, concatenation, reorientation, numba = numpy."""

import numpy as np
import pytest

from speechmorph.mmm import warping, warping_reference as ref


def _smooth_image(h=24, w=30, c=3, seed=0):
    rng = np.random.default_rng(seed)
    ys, xs = np.mgrid[0:h, 0:w]
    chans = [np.sin(xs / (3 + k) + rng.uniform(0, 6)) * np.cos(ys / (4 + k)) for k in range(c)]
    return (0.5 + 0.4 * np.stack(chans, -1)).astype(np.float32)


def _smooth_flow(h=24, w=30, amp=2.5, seed=1):
    rng = np.random.default_rng(seed)
    ys, xs = np.mgrid[0:h, 0:w]
    fx = amp * np.sin(xs / 7 + rng.uniform(0, 6)) * np.cos(ys / 9)
    fy = amp * np.cos(xs / 8) * np.sin(ys / 6 + rng.uniform(0, 6))
    return np.stack([fx, fy]).astype(np.float32)


def _constant_flow(dx, dy, h=24, w=30):
    return np.stack([np.full((h, w), dx), np.full((h, w), dy)]).astype(np.float32)


def test_zero_flow_is_the_identity():
    img = _smooth_image()
    zero = np.zeros((2,) + img.shape[:2], np.float32)
    out, hole = warping.forward_warp(img, zero)
    assert not hole.any() and np.allclose(out, img, atol=1e-6)
    assert np.allclose(warping.backward_warp(img, zero), img, atol=1e-6)


def test_integer_translation_moves_pixels_and_leaves_holes_behind():
    img = _smooth_image()
    out, hole = warping.forward_warp(img, _constant_flow(3, -2))
    assert np.allclose(out[:-2, 3:], img[2:, :-3], atol=1e-6)
    assert hole[:, :3].all() and hole[-2:, :].all() and not hole[:-2, 3:].any()
    back = warping.backward_warp(img, _constant_flow(3, -2))
    assert np.allclose(back[2:, :-3], img[:-2, 3:], atol=1e-6)


def test_subpixel_translation_splats_bilinearly():
    img = _smooth_image()
    out, hole = warping.forward_warp(img, _constant_flow(0.5, 0))
    # Interior pixel q receives half of p = q and half of p = q - 1.
    assert np.allclose(out[:, 1:-1], 0.5 * (img[:, 1:-1] + img[:, :-2]), atol=1e-6)


def test_hole_filling_interpolates_rows_between_endpoints():
    img = np.zeros((3, 6, 1), np.float32)
    img[0, 0], img[0, 4] = 1.0, 5.0
    img[1, 2] = 7.0
    hole = np.ones((3, 6), bool)
    hole[0, [0, 4]] = False
    hole[1, 2] = False
    out = warping.fill_holes(img, hole)
    assert np.allclose(out[0, :, 0], [1, 2, 3, 4, 5, 5])
    assert np.allclose(out[1, :, 0], 7)
    assert np.allclose(out[2, :, 0], 7)        # an all-hole row is filled along the columns


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_numba_kernels_equal_the_numpy_references(seed):
    img, flow = _smooth_image(seed=seed), _smooth_flow(seed=seed + 10)
    out, hole = warping.forward_warp(img, flow)
    out_ref, hole_ref = ref.forward_warp(img, flow)
    assert hole.any() and (hole == hole_ref).all()
    assert np.allclose(out, out_ref, atol=1e-5)
    assert np.allclose(warping.fill_holes(out, hole), ref.fill_holes(out_ref, hole_ref), atol=1e-5)
    assert np.allclose(warping.backward_warp(img, flow), ref.backward_warp(img, flow), atol=1e-5)


def test_concatenating_known_shifts_adds_them():
    from speechmorph.mmm.concatenate import concatenate

    a, b = _constant_flow(1.5, -0.5), _constant_flow(-0.25, 2.0)
    c = concatenate(a, b)
    assert np.allclose(c[:, 4:-4, 4:-4], _constant_flow(1.25, 1.5)[:, 4:-4, 4:-4], atol=1e-5)


def test_concatenation_composes_smooth_maps():
    """C_02(p) = C_01(p) + C_12(p + C_01(p)): following the composed flow lands where following
    the two flows one after the other lands."""
    from speechmorph.mmm.concatenate import concatenate

    a, b = _smooth_flow(seed=3, amp=1.5), _smooth_flow(seed=4, amp=1.5)
    c = concatenate(a, b)
    j, i = 12, 15
    x1, y1 = i + a[0, j, i], j + a[1, j, i]
    bx = ref.backward_warp(np.moveaxis(b, 0, -1), a)[j, i]
    assert np.allclose(c[:, j, i], [x1 + bx[0] - i, y1 + bx[1] - j], atol=1e-5)


def test_reorientation_matches_its_definition():
    """6.4: the reoriented flow at q = p + C_i(p) is C_synth(p) - C_i(p)."""
    c_i = _constant_flow(2, 1)
    c_synth = _smooth_flow(seed=5, amp=1.0)
    out = warping.reorient(c_synth, c_i)
    expected = (c_synth - c_i)[:, :-1, :-2]
    assert np.allclose(out[:, 1:, 2:], expected, atol=1e-5)
    # A prototype whose own flow equals the synthesised one needs no further motion.
    assert np.allclose(warping.reorient(c_i, c_i), 0, atol=1e-6)


def test_post_blend_hole_filling_averages_only_non_holes():
    a, b = np.full((2, 3, 1), 1.0, np.float32), np.full((2, 3, 1), 3.0, np.float32)
    hole_a = np.zeros((2, 3), bool)
    hole_a[0, 0] = True
    blend = warping.Blender((2, 3, 1))
    blend.add(0.25, a, hole_a)
    blend.add(0.75, b, np.zeros((2, 3), bool))
    out = blend.result()[..., 0]
    assert np.isclose(out[0, 0], 3.0)                # only b covers it
    assert np.isclose(out[1, 1], 0.25 * 1 + 0.75 * 3)


@pytest.mark.parametrize("fill", [True, False])
def test_the_compiled_prototype_loop_equals_one_warp_at_a_time(fill):
    """The loop (reorienting along each prototype's planned splat) gives the numbers of
    warp_prototype bit for bit, for all prototypes and for a subset of rows, in any order."""
    images = np.stack([_smooth_image(seed=s) for s in range(3)])
    flows = np.stack([_smooth_flow(seed=s + 20, amp=4.0) for s in range(3)])
    synth = _smooth_flow(seed=30, amp=3.0)
    warped, holes = warping.warp_prototypes(images, flows, synth, fill=fill)
    some, some_holes = warping.warp_prototypes(images, flows, synth, fill=fill, rows=np.array([2, 0]),
                                               plan=warping.SplatPlan(flows))
    for i in range(3):
        one, hole = warping.warp_prototype(images[i], synth, flows[i], fill=fill)
        assert np.array_equal(warped[i], one) and (holes[i] == hole).all()
    assert np.array_equal(some, warped[[2, 0]]) and (some_holes == holes[[2, 0]]).all()
