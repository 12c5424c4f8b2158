"""MMM synthesis and analysis on prototypes related by known motions."""

import numpy as np

from speechmorph.mmm.candidates import Candidates
from speechmorph.mmm.model import MMM, top_k


def _pattern(h=32, w=40, shift=0.0):
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float32)
    x = xs - shift
    return np.stack([0.5 + 0.3 * np.sin(x / 3), 0.5 + 0.3 * np.cos(x / 5 + ys / 7), 0.4 + 0.2 * np.sin(ys / 4)],
                    -1).astype(np.float32)


def _shift_flow(dx, h=32, w=40):
    return np.stack([np.full((h, w), dx, np.float32), np.zeros((h, w), np.float32)])


def _model():
    images = np.stack([_pattern(), _pattern(shift=2), _pattern(shift=-3)])
    flows = np.stack([_shift_flow(0), _shift_flow(2), _shift_flow(-3)])
    return MMM(images, flows)


def test_top_k_keeps_the_largest_weights_renormalised():
    idx, w = top_k(np.array([0.1, 0.0, 0.5, 0.3, 0.1]), 2)
    assert list(idx) == [2, 3] and np.allclose(w, [0.625, 0.375])


def test_synthesis_at_a_prototype_returns_it():
    m = _model()
    out = m.synthesize(np.array([0, 1.0, 0]), np.array([0, 1.0, 0]))
    assert np.abs(out - m.images[1]).max() < 1e-5


def test_synthesis_between_prototypes_moves_the_pattern():
    m = _model()
    alpha = np.array([0, 0.5, 0])                 # C_synth = 1 px to the right
    out = m.synthesize(alpha, np.array([0.5, 0.5, 0]))
    truth = _pattern(shift=1)
    err = np.abs(out - truth)[:, 4:-4].max()
    assert err < 0.01
    # Blending without moving (Cosatto & Graf) is several times worse.
    assert np.abs(0.5 * (m.images[0] + m.images[1]) - truth)[:, 4:-4].max() > 3 * err


def test_analysis_recovers_shape_and_appearance():
    m = _model()
    novel = _pattern(shift=1)
    alpha, beta = m.analyze(novel, _shift_flow(1))
    assert np.isclose(m.synth_flow(alpha)[0].mean(), 1.0, atol=1e-5)
    assert np.isclose(alpha[0], 0, atol=1e-9)           # C_1 = 0: minimum-norm α leaves it at 0
    assert beta.min() >= 0 and np.isclose(beta.sum(), 1)
    recon = m.synthesize(alpha, beta)
    assert np.abs(recon - novel)[:, 4:-4].max() < 0.01


def test_warped_prototypes_are_hole_free():
    m = _model()
    warped = m.warped_prototypes(np.array([0, 0, 1.0]))
    assert warped.shape == m.images.shape and np.isfinite(warped).all()
    assert np.abs(warped[0][:, 4:-4] - m.images[2][:, 4:-4]).max() < 1e-4


def _six():
    shifts = [0, 2, -3, 1, -1, 3]
    return MMM(np.stack([_pattern(shift=s) for s in shifts]), np.stack([_shift_flow(s) for s in shifts]))


def test_candidate_analysis_solves_the_full_qp_at_an_utterance_start_and_a_subset_after():
    """analysis.candidates: an utterance's first frame uses every prototype; the next frame only the
    previous support and the k of largest α (β 0 elsewhere), and where that subset holds the full
    solution's support it finds the same β; a new utterance starts over."""
    m = _six()
    among = Candidates(m.count, 1)
    frames = [(_pattern(shift=s), _shift_flow(s)) for s in (0.5, 0.6)]
    full = [m.analyze(img, corr)[1] for img, corr in frames]
    among.next_frame("u1")
    assert among(np.zeros(m.count)) is None
    first = m.analyze(*frames[0], among=among)[1]
    assert np.allclose(first, full[0], atol=1e-9)
    among.next_frame("u1")
    alpha = m.alpha(frames[1][1])
    rows = among(alpha)
    assert set(rows) == set(np.flatnonzero(full[0] > 1e-9)) | {int(np.argmax(alpha))} and len(rows) < m.count
    second = m.analyze(*frames[1], among=among)[1]
    assert np.all(second[np.setdiff1d(np.arange(m.count), rows)] == 0) and np.isclose(second.sum(), 1)
    assert set(np.flatnonzero(full[1] > 1e-9)) <= set(rows)          # the support is kept: the same β
    assert np.allclose(second, full[1], atol=1e-6)
    among.next_frame("u2")
    assert among(alpha) is None


def test_no_candidates_is_the_full_qp():
    m = _six()
    img, corr = _pattern(shift=0.5), _shift_flow(0.5)
    among = Candidates(m.count, m.count)
    among.next_frame("u1")
    m.analyze(img, corr, among=among)
    assert among(m.alpha(corr)) is None
    assert np.array_equal(m.analyze(img, corr, among=among)[1], m.analyze(img, corr)[1])
