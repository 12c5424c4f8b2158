"""Automatic masks: checked against the synthetic ground truth, and their building blocks."""

import cv2
import numpy as np
import pytest

from speechmorph.artifacts import SyntheticTruth
from speechmorph.masks import auto, reference, stage
from speechmorph.media import iter_frames


@pytest.fixture(scope="module")
def derived(synthetic_corpus):
    c = synthetic_corpus
    frames0 = list(iter_frames(c["frames"][0]))
    silent = [i for i, s in enumerate(c["speaking"][0]) if not s]
    ref = frames0[silent[0]]
    phones_files = []
    for uid, speaking in zip(c["ids"], c["speaking"]):
        path = c["root"] / f"{uid}.phones.tsv"
        path.write_text("frame\ttime_s\tphone\n" + "".join(f"{i}\t0\t{'aa' if s else 'sil'}\n" for i,
                                                           s in enumerate(speaking)))
        phones_files.append(path)
    masks = stage.derive(ref, list(zip(c["frames"], phones_files)), 8)
    return masks, silent[0]


def test_masks_match_the_ground_truth(synthetic_corpus, derived):
    masks, frame = derived
    iou = stage.truth_iou(masks, SyntheticTruth(synthetic_corpus["root"] / "truth"),
                          {"id": synthetic_corpus["ids"][0], "frame": frame})
    # measured on the default synthetic corpus: head 0.96, background 0.98, eyes 0.82, mouth 0.72
    assert iou["head"] > 0.9 and iou["background"] > 0.95
    assert iou["eyes"] > 0.6 and iou["mouth"] > 0.5


def test_masks_are_where_they_should_be(derived):
    masks, _ = derived
    rows = lambda m: np.nonzero(m.any(axis=1))[0]  # noqa: E731
    assert rows(masks["eyes"]).max() < rows(masks["mouth"]).min()
    assert not (masks["head"] & masks["background"]).any()
    assert (masks["mouth"] <= masks["head"]).all() and (masks["eyes"] <= masks["head"]).all()
    n, _ = cv2.connectedComponents(masks["eyes"].astype(np.uint8))
    assert n - 1 == 2, "two eyes"


def test_background_of_a_plain_frame():
    frame = np.zeros((60, 80, 3), np.uint8)
    frame[:] = (30, 60, 200)
    frame[20:50, 30:50] = (200, 150, 120)       # a skin-coloured block, not touching the border
    bg = auto.background_mask(frame)
    assert bg[:20].all() and not bg[22:48, 32:48].any()


def test_feather_is_soft_only_at_the_edge():
    m = np.zeros((40, 40), bool)
    m[10:30, 10:30] = True
    soft = auto.feather(m, 4)
    assert soft.dtype == np.float32 and 0 <= soft.min() and soft.max() <= 1
    assert soft[20, 20] > 0.99 and soft[0, 0] < 0.01 and 0.3 < soft[10, 20] < 0.7


def test_reference_is_the_most_typical_silence_frame(tmp_path):
    from conftest import make_clip

    frames = make_clip(tmp_path / "a.mkv", n_frames=6, seed=1)
    typical = frames[2].copy()
    # make frames 0, 2, 4 near-copies of one another and frame 5 an outlier; all are 'silence'
    from speechmorph import media
    stack = np.stack([typical, frames[1], typical, frames[3], np.clip(typical.astype(int) + 3, 0,
                                                                      255).astype(np.uint8), frames[5]])
    media.write_video(tmp_path / "b.mkv", stack, fps=25, size=stack.shape[1:3])
    uid, index, frame = reference.choose_reference([("b", tmp_path / "b.mkv", [0, 2, 4, 5])], per_utterance=4)
    assert uid == "b" and index in (0, 2) and np.array_equal(frame, typical)
