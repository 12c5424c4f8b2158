"""Lip-sync measures by landmarks: the dlib detector on clips of known mouth motion, and the
measures against known answers."""

import numpy as np
import pytest

from speechmorph.lipsync import evaluation, measures


@pytest.fixture(scope="module")
def jaw_sweep():
    """A synthetic face whose jaw opens and closes twice (known articulation), its landmarks."""
    from speechmorph.lipsync.landmarks import LandmarkDetector
    from speechmorph.synthetic import generate

    face = generate.make_face({"height": 240, "width": 200}, 11)
    t = 40
    jaw = 0.5 - 0.5 * np.cos(np.linspace(0, 4 * np.pi, t))
    params = np.c_[jaw, 0.3 * np.sin(np.linspace(0, 3 * np.pi, t)), np.zeros(t)]
    shift = np.tile(np.eye(3), (t, 1, 1))
    shift[:, 0, 2] = np.linspace(-3, 3, t)                        # the head drifts sideways
    frames = [f for f, _ in generate.render_frames(face, params, np.zeros(t), shift, noise_sigma=0.008,
                                                    rng=np.random.default_rng(0))]
    return jaw, LandmarkDetector().clip(frames), frames


def test_landmark_opening_follows_the_true_jaw(jaw_sweep):
    jaw, landmarks, _ = jaw_sweep
    assert not np.isnan(landmarks).any()                          # a face in every frame
    opening = measures.opening(measures.normalise(landmarks, measures.canonical_rigid(landmarks)))
    assert np.corrcoef(jaw, opening)[0, 1] >= 0.9


def test_the_face_is_detected_on_every_nth_frame_and_its_box_kept_between(jaw_sweep):
    """The detector runs on frames 0, n, 2n, ... only; the frames between keep its box, which on a
    head drifting 6 px gives points within a small fraction of a pixel of a detection on every frame."""
    from speechmorph.lipsync.landmarks import DETECT_EVERY, LandmarkDetector

    _, landmarks, frames = jaw_sweep
    detector = LandmarkDetector()
    calls, detect = [], detector._detect
    detector._detect = lambda image, upsample: calls.append(upsample) or detect(image, upsample)
    again = detector.clip(frames)
    every_frame = LandmarkDetector().clip(frames, every=1)
    assert len(calls) == -(-len(frames) // DETECT_EVERY) and np.array_equal(again, landmarks)
    assert np.linalg.norm(landmarks - every_frame, axis=2).mean() < 0.25


def test_a_clip_against_itself_is_the_ceiling_and_a_frozen_mouth_the_floor(jaw_sweep):
    _, landmarks, _ = jaw_sweep
    ref = measures.normalise(landmarks, measures.canonical_rigid(landmarks))
    same = measures.compare(ref, ref)
    assert same["opening_r"] == pytest.approx(1) and same["lmd"] == 0 and same["amplitude_ratio"] == 1
    assert same["best_lag"] == 0
    frozen = measures.compare(ref, measures.frozen(ref))
    assert frozen["amplitude_ratio"] == pytest.approx(0, abs=1e-9) and frozen["lmd"] > 0.5
    assert np.isnan(frozen["opening_r"])


def test_a_late_copy_is_found_at_its_lag_and_a_missing_face_is_counted(jaw_sweep):
    _, landmarks, _ = jaw_sweep
    ref = measures.normalise(landmarks, measures.canonical_rigid(landmarks))
    late = np.concatenate([ref[:2], ref[:-2]])                    # the same motion two frames late
    late[5] = np.nan
    out = measures.compare(ref, late)
    assert out["best_lag"] == 2 and out["opening_r_best_lag"] > 0.99 > out["opening_r"]
    assert out["frames_without_face"] == 1


def test_normalisation_removes_a_similarity_of_the_whole_face(jaw_sweep):
    _, landmarks, _ = jaw_sweep
    angle, scale, shift = 0.2, 1.3, np.array([15.0, -8.0])
    rot = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    moved = scale * landmarks @ rot.T + shift
    canonical = measures.canonical_rigid(landmarks)
    a = measures.normalise(landmarks, canonical)
    b = measures.normalise(moved, canonical)
    assert np.abs(a - b).max() < 1e-9
    s, r, t = measures.similarity(landmarks[0], moved[0])
    assert s == pytest.approx(scale) and np.allclose(r, rot) and np.allclose(t, shift)


def test_shuffled_pairs_each_utterance_with_another():
    lm = {u: np.full((3, 68, 2), i, float) for i, u in enumerate("abc")}
    out = evaluation.shuffled(lm)
    assert [out[u][0, 0, 0] for u in "abc"] == [1, 2, 0]
