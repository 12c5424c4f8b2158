"""The synthetic corpus generator: determinism, and ground truth that agrees with the pixels."""

import numpy as np
import pytest

from speechmorph import media
from speechmorph.alignment import read_textgrid
from speechmorph.synthetic import articulation, face as face_mod, generate, motion, script
from speechmorph.synthetic.phones import PHONES, pronounce

CFG = {"height": 120, "width": 100, "audio_rate": 16000, "noise_sigma": 0.01, "head_motion_px": 1.5,
       "blink_rate_hz": 0.5, "mix": {"one_syllable": 1.0, "two_syllable": 1.0, "sentence": 1.0}}


def _generate(tmp_path, name, seed, uid="syn0003"):
    face = generate.make_face(CFG, seed)
    generate.generate_utterance(uid, cfg=CFG, fps=25.0, seed=seed, face=face, source_dir=tmp_path / name / "src",
                                truth_dir=tmp_path / name / "truth")
    return tmp_path / name


def test_same_seed_same_corpus_and_other_seed_differs(tmp_path):
    a, b, c = _generate(tmp_path, "a", 7), _generate(tmp_path, "b", 7), _generate(tmp_path, "c", 8)
    fa, fb, fc = (media.read_frames(d / "src" / "syn0003.mkv") for d in (a, b, c))
    assert np.array_equal(fa, fb)
    assert fa.shape != fc.shape or not np.array_equal(fa, fc)
    ta, tb = np.load(a / "truth" / "syn0003.npz"), np.load(b / "truth" / "syn0003.npz")
    for key in ("articulation", "homographies", "blink", "displacement", "phones"):
        assert np.array_equal(ta[key], tb[key]), key
    assert (a / "src" / "syn0003.TextGrid").read_text() == (b / "src" / "syn0003.TextGrid").read_text()
    assert np.array_equal(media.decode_clip(a / "src" / "syn0003.mkv").audio,
                          media.decode_clip(b / "src" / "syn0003.mkv").audio)


def test_outputs_are_consistent(tmp_path):
    d = _generate(tmp_path, "a", 3)
    clip = media.decode_clip(d / "src" / "syn0003.mkv")
    truth = np.load(d / "truth" / "syn0003.npz")
    t = len(clip.frames)
    assert truth["articulation"].shape == (t, 3) and truth["homographies"].shape == (t, 3, 3)
    assert truth["displacement"].shape == (t, 2, 120, 100) and truth["phones"].shape == (t,)
    assert abs(clip.audio_duration - clip.duration) < 0.01
    tiers, duration = read_textgrid(d / "src" / "syn0003.TextGrid")
    assert abs(duration - clip.duration) < 1e-6
    text = (d / "src" / "syn0003.txt").read_text().split()
    assert [s.label for s in tiers["words"] if s.label != "sil"] == text
    spoken = [p for w in text for p in pronounce(w)]
    assert [s.label for s in tiers["phones"] if s.label != "sil"] == spoken


def test_true_field_explains_the_rendered_mouth():
    """Away from the inner mouth, the articulated face at p + d(p) is the neutral face at p."""
    face = generate.make_face({"height": 240, "width": 200}, 1)
    params = np.array([0.6, 0.3, 0.2])
    img = face_mod.articulate_face(face, params, blink=0.0)
    d = face_mod.true_field(face, params)
    ys, xs = np.nonzero(face.masks["mouth"] & (np.hypot(d[0], d[1]) > 1.0))
    qx, qy = xs + d[0, ys, xs], ys + d[1, ys, xs]
    # sample the articulated image at the moved positions (nearest pixel) and compare textures
    inside = (qx >= 0) & (qx < 199) & (qy >= 0) & (qy < 239)
    moved = img[np.round(qy[inside]).astype(int), np.round(qx[inside]).astype(int)]
    original = face.neutral[ys[inside], xs[inside]]
    err = np.abs(moved - original).mean(axis=1)
    # the cavity (where lips part) shows other content: exclude pixels whose target is inner mouth
    assert np.median(err) < 0.03
    unmoved_err = np.abs(img[ys, xs] - face.neutral[ys, xs]).mean(axis=1)
    assert np.median(unmoved_err) > 2 * np.median(err), "the field must explain more than no motion does"


def test_lips_part_only_when_the_jaw_opens():
    face = generate.make_face({"height": 240, "width": 200}, 1)
    closed = face_mod.articulate_face(face, np.array([0.0, 0.0, 0.0]), 0.0)
    opened = face_mod.articulate_face(face, np.array([0.9, 0.1, 0.0]), 0.0)
    assert np.abs(closed - face.neutral).max() < 1e-4
    teeth = (opened.min(axis=2) > 0.7) & face.masks["mouth"]
    assert teeth.sum() > 20 and ((face.neutral.min(axis=2) > 0.7) & face.masks["mouth"]).sum() == 0


def test_articulator_reaches_stiff_targets_and_undershoots_short_slack_ones():
    long_m = [script.Segment(0, 0.3, "aa"), script.Segment(0.3, 0.5, "m"), script.Segment(0.5, 0.8, "aa")]
    x = articulation.articulate(long_m, np.array([0.45]))
    assert abs(x[0, 0] - PHONES["m"].jaw) < 0.05          # lips closed for /m/
    short_aa = [script.Segment(0, 0.3, "m"), script.Segment(0.3, 0.34, "aa"), script.Segment(0.34, 0.6, "m")]
    y = articulation.articulate(short_aa, np.linspace(0.3, 0.34, 5))
    assert y[:, 0].max() < 0.6 * PHONES["aa"].jaw         # a 40 ms vowel is coarticulated away


def test_head_motion_is_small_and_smooth():
    rng = np.random.default_rng(0)
    t = np.arange(75) / 25
    homs = motion.head_homographies(rng, t, (100, 115), translation_px=1.5)
    corners = np.array([[0, 0, 1], [200, 0, 1], [0, 240, 1], [200, 240, 1.0]]).T
    moved = np.einsum("tij,jk->tik", homs, corners)
    moved = moved[:, :2] / moved[:, 2:]
    shift = np.linalg.norm(moved - corners[None, :2], axis=1)
    assert 0.1 < shift.max() < 8
    assert np.abs(np.diff(moved, axis=0)).max() < 1.0     # no jumps between frames


def test_blinks_follow_the_rate():
    t = np.arange(25 * 100) / 25
    closure = motion.blinks(np.random.default_rng(1), t, 0.3)
    starts = np.sum((closure[1:] > 0.5) & (closure[:-1] <= 0.5))
    assert 15 <= starts <= 45 and closure.max() == pytest.approx(1.0, abs=0.1)


def test_every_vocabulary_word_is_in_the_dictionary():
    from speechmorph.synthetic.vocabulary import ONE_SYLLABLE, SENTENCES, TWO_SYLLABLE
    words = set(ONE_SYLLABLE) | set(TWO_SYLLABLE) | {w for s in SENTENCES for w in s.split()}
    for w in words:
        assert all(p in PHONES for p in pronounce(w)), w


def test_audio_is_timed_to_the_phones():
    from speechmorph.synthetic import audio

    rng = np.random.default_rng(0)
    words, phones = script.time_phones("moon", rng)
    sound = audio.synthesize(phones, duration=phones[-1].end, rate=16000, rng=rng)
    assert len(sound) == round(phones[-1].end * 16000) and np.abs(sound).max() <= 0.5 + 1e-6

    def rms(seg, pad=0.04):
        a, b = int((seg.start + pad) * 16000), int((seg.end - pad) * 16000)
        return float(np.sqrt(np.mean(sound[a:b] ** 2)))

    silences = [rms(p) for p in phones if p.label == "sil"]
    vowel = rms(next(p for p in phones if p.label == "uw"), pad=0.01)
    assert max(silences) < 0.05 * vowel
