"""Mouth-appearance measures against the synthetic face, whose teeth are known: they show when its
lips part, and the measure finds them."""

import numpy as np
import pytest

from speechmorph import media
from speechmorph.lipsync import appearance
from speechmorph.lipsync.landmarks import LandmarkDetector
from speechmorph.synthetic.face import visible_teeth


@pytest.fixture(scope="module")
def measured(synthetic_corpus):
    """Per frame of four synthetic utterances: the true share of teeth in the outer-lip polygon,
    and the measures."""
    detector, truth, looks = LandmarkDetector(), [], []
    for video, known in list(zip(synthetic_corpus["frames"], synthetic_corpus["truth"]))[:4]:
        frames = list(media.iter_frames(video))
        landmarks = detector.clip(frames)
        looks.append(appearance.clip_measures(frames, landmarks))
        area = np.array([appearance._polygon(p[appearance.OUTER], frames[0].shape[:2]).sum() for p in landmarks])
        truth.append(np.array([visible_teeth(synthetic_corpus["face"], a) for a in np.load(known)["articulation"]])
                     / area)
    return np.concatenate(truth), looks


def test_teeth_are_found_where_the_synthetic_face_shows_them(measured):
    truth, looks = measured
    teeth = np.concatenate([m["teeth"] for m in looks])
    shows, found = truth > appearance.SHOWS_TEETH, teeth > appearance.SHOWS_TEETH
    assert shows.sum() > 20 and (~shows).sum() > 10                     # open and closed mouths both
    assert (found & shows).sum() / shows.sum() >= 0.9                  # recall
    assert (found & shows).sum() / found.sum() >= 0.9                  # precision
    assert np.corrcoef(truth, teeth)[0, 1] > 0.9


def test_a_clip_against_itself_and_against_a_frozen_mouth(measured):
    _, looks = measured
    rows = [appearance.compare(m, m) for m in looks]
    same = appearance.summary(rows)
    assert same["teeth_recall"] == 1 and same["teeth_precision"] == 1 and same["lip_delta_e"] == 0
    assert same["sharpness_ratio"] == pytest.approx(1) and same["change_ratio"] == pytest.approx(1)
    floor = appearance.summary([appearance.compare(m, appearance.frozen(m)) for m in looks])
    assert floor["teeth_recall"] < 0.2 and floor["change_ratio"] == 0


def test_blur_lowers_sharpness_and_a_tint_raises_delta_e():
    import cv2

    rng = np.random.default_rng(0)
    image = rng.integers(0, 256, (60, 80, 3), dtype=np.uint8)
    points = np.zeros((68, 2))
    outer, inner = np.linspace(0, 2 * np.pi, 12, endpoint=False), np.linspace(0, 2 * np.pi, 8, endpoint=False)
    points[48:60] = np.c_[40 + 20 * np.cos(outer), 30 + 10 * np.sin(outer)]
    points[60:68] = np.c_[40 + 10 * np.cos(inner), 30 + 4 * np.sin(inner)]
    sharp = appearance.frame_measures(image, points)
    blurred = appearance.frame_measures(cv2.GaussianBlur(image, (5, 5), 1.5), points)
    assert blurred["sharpness"] < 0.3 * sharp["sharpness"]
    tinted = appearance.frame_measures(np.clip(image.astype(int) + [40, 0, 0], 0, 255).astype(np.uint8), points)
    assert appearance.delta_e(sharp["lip_lab"][None], tinted["lip_lab"][None]) > 10
