"""Head stabilization: robust homography fits, recovered synthetic head motion, warping and cropping."""

import json

import cv2
import numpy as np
import pytest

from speechmorph.artifacts import StabilizedUtterance, path_from
from speechmorph.media import iter_frames, read_frames
from speechmorph.stabilize import homography, stage, warp
from speechmorph.flow import FlowEstimator

STAB = {"flow_backend": "dis", "correspondences": "dense", "tracking_flow_scale": 0, "track_every": 1,
        "retrack_above_px": 2.0, "metric_every": 5,
        "metric_phases": 1, "refine_iterations": 1, "max_jump_share": 0.05}
H_TRUE = np.array([[1.01, -0.02, 3.0], [0.015, 0.995, -2.0], [2e-5, -1e-5, 1.0]])


def _grid_points(n=30, size=200):
    g = np.linspace(10, size - 10, n)
    return np.stack(np.meshgrid(g, g), axis=-1).reshape(-1, 2).astype(np.float32)


def test_fit_recovers_an_exact_homography():
    src = _grid_points()
    h, inliers = homography.fit(src, homography.apply(H_TRUE, src).astype(np.float32))
    assert inliers.all()
    assert homography.corner_error(h, H_TRUE, (200, 200)).max() < 1e-3


def test_robust_fit_ignores_an_injected_non_rigid_region():
    rng = np.random.default_rng(0)
    src = _grid_points()
    dst = homography.apply(H_TRUE, src) + rng.normal(0, 0.05, src.shape)
    mouth = (src[:, 1] > 130) & (np.abs(src[:, 0] - 100) < 50)          # a quarter of the points move otherwise
    dst[mouth] += rng.normal(0, 4, (mouth.sum(), 2)) + [0, 6]
    src32, dst32 = src, dst.astype(np.float32)
    h, inliers = homography.fit(src32, dst32)
    assert homography.corner_error(h, H_TRUE, (200, 200)).mean() < 0.05
    assert inliers[mouth].mean() < 0.2 and inliers[~mouth].mean() > 0.95
    plain, _ = cv2.findHomography(src32, dst32, 0)                       # what least squares alone would give
    assert homography.corner_error(plain / plain[2, 2], H_TRUE, (200, 200)).mean() > 1.0


def test_warp_to_reference_undoes_the_motion():
    rng = np.random.default_rng(1)
    ref = cv2.GaussianBlur(rng.integers(0, 256, (120, 140, 3), dtype=np.uint8), (0, 0), 2)
    moved = cv2.warpPerspective(ref, H_TRUE, (140, 120), flags=cv2.INTER_LINEAR)   # frame(H p) = ref(p)
    back = warp.to_reference(moved, H_TRUE)
    inner = np.s_[15:-15, 15:-15]
    assert np.abs(back[inner].astype(int) - ref[inner].astype(int)).mean() < 2.0
    assert warp.crop(back, 5).shape == (110, 130, 3)


def test_paste_blends_through_the_mask():
    a, b = np.zeros((4, 4, 3), np.uint8), np.full((4, 4, 3), 200, np.uint8)
    alpha = np.zeros((4, 4), np.float32)
    alpha[0, 0], alpha[1, 1] = 1.0, 0.5
    out = warp.paste(a, b, alpha)
    assert out[0, 0, 0] == 200 and out[1, 1, 0] == 100 and out[2, 2, 0] == 0


@pytest.mark.parametrize("backend", ["dis", "ilk"])
def test_flow_convention(backend):
    rng = np.random.default_rng(2)
    ref = cv2.GaussianBlur(rng.integers(0, 256, (80, 96), dtype=np.uint8), (0, 0), 2.5)
    shifted = np.roll(ref, (1, 2), axis=(0, 1))                          # image(p + (2, 1)) = ref(p)
    flow = FlowEstimator(backend)(ref, shifted)
    inner = np.s_[:, 15:-15, 15:-15]
    assert np.median(flow[inner][0]) == pytest.approx(2.0, abs=0.15)
    assert np.median(flow[inner][1]) == pytest.approx(1.0, abs=0.15)


@pytest.mark.parametrize("kind, scale, every", [("dense", 0, 1), ("dense", 1, 1), ("sparse", 0, 1), ("dense", 1, 2)])
def test_synthetic_head_motion_is_recovered(synthetic_corpus, tmp_path, kind, scale, every):
    c = synthetic_corpus
    cfg = STAB | {"correspondences": kind, "tracking_flow_scale": scale, "track_every": every}
    face_truth = np.load(c["root"] / "truth" / "face.npz")
    ref_frame = 0
    ref_pose = np.load(c["truth"][0])["homographies"][ref_frame]
    reference = next(iter_frames(c["frames"][0]))
    h, w = reference.shape[:2]
    moved = {k: cv2.warpPerspective(face_truth[f"mask_{k}"].astype(np.float32), ref_pose, (w, h)) > 0.5
             for k in ("head", "mouth", "eyes")}
    masks = dict(moved, reference=reference, eyes_soft=moved["eyes"].astype(np.float32))
    ingest = tmp_path / "ingest"
    ingest.mkdir()
    (ingest / "record.json").write_text(json.dumps({"id": c["ids"][3], "status": "ok", "fps": 25.0,
                                                    "video": path_from(ingest, c["frames"][3])}))
    record = stage.estimate_motion(ingest, masks, cfg=cfg, out_dir=tmp_path / "motion")
    est = np.load(tmp_path / "motion" / "homographies.npy")
    true = np.load(c["truth"][3])["homographies"] @ np.linalg.inv(ref_pose)
    err = np.array([homography.corner_error(a, b, (h, w)).mean() for a, b in zip(est, true)])
    # measured (mean / max px): dense 0.12 / 0.22, its tracking flow at half resolution 0.17 / 0.35, sparse 0.12 / 0.24
    assert err.mean() < 0.25 and err.max() < 1.0
    assert record["interpolated_frames"] == (0 if every == 1 else (record["frames"] - 1) // 2)
    assert record["max_head_shift_px"] > 0.5                # there was motion to recover
    box = {"x": 10, "y": 30, "width": 40, "height": 24, "margin_px": 4}
    out = stage.stabilize_utterance(ingest, tmp_path / "motion", masks, cfg=cfg, out_dir=tmp_path / "stable",
                                    box=box)
    stable = read_frames(StabilizedUtterance(tmp_path / "stable").region)
    assert stable.shape[1:3] == (24, 40) and len(stable) == record["frames"] and out["box"] == box
    homs = np.load(tmp_path / "motion" / "homographies.npy")
    whole = stage.stabilized(warp.to_reference(read_frames(c["frames"][3])[7], homs[7]), masks, 4)
    assert whole.shape[:2] == (h - 8, w - 8) and np.array_equal(stable[7], whole[30:54, 10:50])
    assert np.median(out["residual_after_px"]) < 0.25 * np.median(record["residual_before_px"])


def test_each_utterance_measures_one_interleaved_share_of_the_sampled_frames():
    cfg = {"metric_every": 5, "metric_phases": 3}
    ids = [f"utt{n:03d}" for n in range(300)]
    shares = [stage.measured_frames(u, 75, cfg) for u in ids]
    assert all(s.step == 15 and s.start in (0, 5, 10) and s == stage.measured_frames(u, 75, cfg)
               for u, s in zip(ids, shares))
    counts = np.bincount([s.start // 5 for s in shares], minlength=3)
    assert counts.min() > 80                                  # each phase about a third of the utterances
    assert sorted(set().union(*shares)) == list(range(0, 75, 5))
    assert stage.measured_frames("utt000", 75, {"metric_every": 5, "metric_phases": 1}) == range(0, 75, 5)


def test_mean_and_std_of_images_are_numpys_in_any_order():
    images = np.random.default_rng(3).integers(0, 256, (40, 6, 5, 3), dtype=np.uint8)
    images[0] = 255  # squares of 255 overflow uint8 and int16 accumulators
    forward, backward = stage.MeanStd(), stage.MeanStd()
    for img in images:
        forward.add(img)
    for img in images[::-1]:
        backward.add(img)
    mean, std = forward.result()
    assert np.allclose(mean, images.mean(0)) and np.allclose(std, images.std(0))
    assert all(np.array_equal(a, b) for a, b in zip(forward.result(), backward.result()))


def test_crop_margin_from_the_measured_motion():
    records = [{"status": "ok", "max_head_shift_px": 2.3}, {"status": "ok", "max_head_shift_px": 4.01},
               {"status": "skipped"}]
    assert stage.choose_crop(records, None, (240, 200)) == {"margin_px": 6, "max_head_shift_px": 4.01,
                                                            "chosen": "measured"}
    assert stage.choose_crop(records, 3, (240, 200))["margin_px"] == 3
    wild = stage.choose_crop([{"status": "ok", "max_head_shift_px": 300.0}], None, (240, 200))
    assert wild["margin_px"] == 20 and wild["chosen"].startswith("capped")


def test_brightness_is_matched_inside_the_region():
    from speechmorph.flow import match_brightness

    rng = np.random.default_rng(3)
    ref = rng.integers(50, 200, (40, 40)).astype(np.uint8)
    darker = (ref.astype(float) * 0.6 + 10).astype(np.uint8)
    region = np.ones((40, 40), bool)
    back = match_brightness(darker, ref, region)
    assert np.abs(back.astype(int) - ref.astype(int)).mean() < 1.5


def _truth_masks(c):
    face_truth = np.load(c["root"] / "truth" / "face.npz")
    return {k: face_truth[f"mask_{k}"] for k in ("head", "mouth", "eyes")}, face_truth["neutral"]


def test_registration_recovers_a_zoom_and_shift_under_other_lighting(synthetic_corpus):
    """Another session: the face 8% larger, moved by (6, -9) px, rotated 1.5 degrees, darker."""
    from speechmorph.stabilize.register import Registrar

    masks, neutral = _truth_masks(synthetic_corpus)
    ref = (np.clip(neutral, 0, 1) * 255).astype(np.uint8) if neutral.dtype != np.uint8 else neutral
    ref = cv2.cvtColor(ref, cv2.COLOR_RGB2GRAY)
    h, w = ref.shape
    sim = cv2.getRotationMatrix2D((w / 2, h / 2), 1.5, 1.08)
    sim[:, 2] += (6, -9)
    truth = np.vstack([sim, [0, 0, 1]])
    moved = cv2.warpAffine(ref, sim, (w, h), borderMode=cv2.BORDER_REPLICATE)
    moved = np.clip(moved.astype(np.float32) * 0.7 + 20, 0, 255).astype(np.uint8)
    registrar = Registrar(ref, masks["eyes"], masks["mouth"])
    est, score = registrar(moved)
    assert score > 0.9
    assert homography.corner_error(est, truth, (h, w)).max() < 1.5
    # the windowed search picks what the whole frame's does (up to the response's float sums)
    whole, whole_score = registrar(moved, whole_frame=True)
    assert homography.corner_error(est, whole, (h, w)).max() < 1e-2
    assert abs(score - whole_score) < 1e-4


def test_registration_finds_a_face_far_from_where_the_reference_has_it(synthetic_corpus):
    """A head moved by 40 px (beyond the full-resolution window's pad) is found by the
    half-resolution pass; the frames padded so that the face stays inside."""
    from speechmorph.stabilize.register import WINDOW_PAD_PX, Registrar

    masks, neutral = _truth_masks(synthetic_corpus)
    ref = (np.clip(neutral, 0, 1) * 255).astype(np.uint8) if neutral.dtype != np.uint8 else neutral
    ref = cv2.copyMakeBorder(cv2.cvtColor(ref, cv2.COLOR_RGB2GRAY), 50, 50, 50, 50, cv2.BORDER_REPLICATE)
    masks = {k: np.pad(v, 50) for k, v in masks.items()}
    h, w = ref.shape
    registrar = Registrar(ref, masks["eyes"], masks["mouth"])
    for dx, dy in ((-40, 12), (36, -30)):
        assert max(abs(dx), abs(dy)) > WINDOW_PAD_PX
        shift = np.float64([[1, 0, dx], [0, 1, dy]])
        moved = cv2.warpAffine(ref, shift, (w, h), borderMode=cv2.BORDER_REPLICATE)
        est, score = registrar(moved)
        assert score > 0.99
        assert homography.corner_error(est, np.vstack([shift, [0, 0, 1]]), (h, w)).max() < 0.1


@pytest.mark.parametrize("kind", ["dense", "sparse"])
def test_tracker_holds_the_pose_on_an_implausible_frame(synthetic_corpus, kind):
    from speechmorph.stabilize.track import HeadTracker, matcher

    masks, _ = _truth_masks(synthetic_corpus)
    c = synthetic_corpus
    frames = [cv2.cvtColor(f, cv2.COLOR_RGB2GRAY) for f in read_frames(c["frames"][1])[:3]]
    region = stage.rigid_region(masks)
    tracker = HeadTracker(matcher(kind, FlowEstimator("dis"), frames[0], region), stage.head_box(masks["head"]), 1,
                          10.0)
    assert tracker(frames[0]).how == "tracked"
    good = tracker(frames[1])
    assert good.how == "tracked" and good.inlier_share > 0.5
    noise = np.random.default_rng(0).integers(0, 256, frames[0].shape, dtype=np.uint8)
    held = tracker(noise)
    assert held.how == "held" and np.array_equal(held.h, good.h)
    assert tracker(frames[2]).how == "tracked"


def test_a_blank_first_frame_is_not_the_utterance_reference():
    from speechmorph.stabilize.track import Window

    rng = np.random.default_rng(0)
    textured = rng.integers(0, 256, (60, 80), dtype=np.uint8)
    blank = np.full((60, 80), 128, np.uint8)
    window = Window(10, 50, 10, 70)
    assert stage.own_reference_frame([blank, blank, textured, textured], textured, window) == 2
    with pytest.raises(ValueError, match="blank"):
        stage.own_reference_frame([blank], textured, window)


def test_frames_between_tracked_ones_are_interpolated_unless_the_head_moved_far():
    """A stub tracker whose frame i is the translation x = shift(i): linear motion is
    interpolated exactly; a 5 px jump between two tracked frames gets the frames between tracked."""
    from speechmorph.stabilize.track import Pose, track_frames

    def shift(i):
        return 0.5 * i + (5.0 if i >= 6 else 0.0)

    class Stub:
        def __init__(self):
            self.previous, self.calls = np.eye(3), []

        def __call__(self, i):
            self.calls.append(i)
            return Pose(np.array([[1, 0, shift(i)], [0, 1, 0], [0, 0, 1.0]]), 1.0, "tracked")

    stub = Stub()
    poses = track_frames(stub, list(range(9)), every=2, retrack_above_px=2.0, points=np.zeros((1, 2)))
    assert stub.calls == [0, 2, 4, 6, 5, 8]               # 4 -> 6 moved 6 px: frame 5 tracked too
    assert [p.how for p in poses] == ["tracked", "interpolated", "tracked", "interpolated", "tracked", "tracked",
                                      "tracked", "interpolated", "tracked"]
    assert all(p.h[0, 2] == pytest.approx(shift(i)) for i, p in enumerate(poses))
    every = track_frames(Stub(), list(range(5)), every=1, retrack_above_px=2.0, points=np.zeros((1, 2)))
    assert [p.how for p in every] == ["tracked"] * 5
