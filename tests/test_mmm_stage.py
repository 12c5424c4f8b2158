"""MMM stage helpers: the region box, held-out utterances, analysis shards, the synthetic truth flow."""

import numpy as np
import pytest

from speechmorph import region_box
from speechmorph.mmm import evaluation, stage
from speechmorph.split import holdout_ids, training_subset


def test_region_box_grows_around_the_mask_in_cropped_coordinates():
    mask = np.zeros((100, 120), bool)
    mask[60:70, 40:60] = True                               # 20 wide, 10 high
    box = region_box.box_of(mask, 0.5, margin=5)
    assert box == {"x": 25, "y": 50, "width": 40, "height": 20, "margin_px": 5}
    ref = np.arange(100 * 120).reshape(100, 120)
    assert np.array_equal(region_box.cut_reference(ref, box), ref[55:75, 30:70])
    with pytest.raises(ValueError, match="empty"):
        region_box.box_of(np.zeros((10, 10), bool), 0.2, 0)


def test_holdout_takes_every_nth_sorted_utterance():
    assert holdout_ids(["c", "a", "b", "e", "d", "f"], 3) == {"c", "f"}
    assert holdout_ids(["a", "b"], 0) == set()


def test_training_subsets_are_seeded_nested_and_leave_the_held_out_set_alone():
    ids = [f"u{i:02d}" for i in range(30)]
    held = holdout_ids(ids, 10)
    subsets = {n: training_subset(ids, held, n, seed=3) for n in (4, 9, 27)}
    assert [len(s) for s in subsets.values()] == [4, 9, 27] and not any(s & held for s in subsets.values())
    assert subsets[4] < subsets[9] < subsets[27] == set(ids) - held                 # nested, the last one all
    assert training_subset(ids, held, 9, seed=3) == subsets[9] != training_subset(ids, held, 9, seed=4)
    assert training_subset(ids, held, None, seed=3) == set(ids) - held
    assert subsets[9] != {*sorted(set(ids) - held)[:9]}                                 # drawn, not the first ones
    with pytest.raises(ValueError, match="mmm.training_utterances: 28, but only 27 training utterances"):
        training_subset(ids, held, 28, seed=3)
    # the reference frame's and the background's utterances are in every subset, still nested
    kept = {n: training_subset(ids, held, n, seed=3, keep=["u05", "u17", "u05"]) for n in (1, 2, 4, 9)}
    assert kept[1] == {"u05"} and kept[2] == {"u05", "u17"} and kept[2] < kept[4] < kept[9] and len(kept[9]) == 9
    assert "u17" not in subsets[4] and "u17" in kept[4]
    assert training_subset(ids, held, 4, seed=3, keep=["u09"]) == subsets[4]       # u09 is held out: no effect


def test_shards_cover_every_frame_once_and_a_gap_is_an_error(tmp_path):
    parts = [stage.shard_rows(10, 3, k) for k in range(3)]
    assert np.array_equal(np.concatenate(parts), np.arange(10))
    files = []
    for k, rows in enumerate(parts):
        f = tmp_path / f"{k}.npz"
        np.savez(f, rows=rows, alpha=np.zeros((len(rows), 2)), beta=np.tile([0.25, 0.75], (len(rows), 1)), seconds=1.0)
        files.append(f)
    info = stage.merge_analysis(files, 10, tmp_path / "analysis")
    assert info["beta_nonzero_per_frame"]["median"] == 2 and np.load(tmp_path / "analysis" / "beta.npy").shape == (10, 2)
    with pytest.raises(ValueError, match="cover 7 of 10 frames"):
        stage.merge_analysis(files[:2], 10, tmp_path / "other")


def test_true_correspondence_composes_the_fields_and_the_pose():
    h, w = 40, 50
    d0 = np.zeros((2, h, w), np.float32)
    d0[0] = 1.0                                             # I_1: the face moved 1 px right
    d1 = np.zeros((2, h, w), np.float32)
    d1[1] = -2.0                                            # the frame: the face moved 2 px up
    pose = np.array([[1, 0, 3.0], [0, 1, -1.0], [0, 0, 1]])  # a pure shift: it cancels out
    box = {"x": 10, "y": 10, "width": 20, "height": 16, "margin_px": 2}
    flow = evaluation.true_correspondence(d0, d1, pose, box=box)
    assert flow.shape == (2, 16, 20)
    assert np.allclose(flow[0], -1.0, atol=1e-4) and np.allclose(flow[1], -2.0, atol=1e-4)
    mask = np.ones((16, 20), bool)
    assert evaluation.endpoint_error(flow, flow + np.array([3.0, 4.0], np.float32)[:, None, None], mask) == \
        pytest.approx(5.0)


def test_an_utterance_skipped_at_alignment_is_in_no_set_of_the_region(tmp_path):
    """At 8766ae5 an utterance skipped at alignment (but stabilized) was still held out by the region,
    and the trajectory sweep failed on its missing frame_phones.tsv."""
    from speechmorph import media
    from speechmorph.artifacts import Alignment, Region, StabilizedUtterance

    box = {"x": 0, "y": 0, "width": 8, "height": 6, "margin_px": 0}
    masks = {name: np.ones((6, 8), bool) for name in ("mouth", "head", "eyes", "background")}
    stable, aligned = [], []
    for k, uid in enumerate(("u0", "u1", "u2", "u3")):
        s, a = StabilizedUtterance(tmp_path / "stable" / uid), Alignment(tmp_path / "aligned" / uid)
        s.path.mkdir(parents=True)
        a.path.mkdir(parents=True)
        frames = np.random.default_rng(k).integers(0, 256, (3, 6, 8, 3), dtype=np.uint8)
        media.write_video(s.region, frames, fps=25, size=(6, 8))
        s.write_record({"id": uid, "status": "ok", "frames": 3, "box": box})
        a.write_record({"id": uid, "status": "skipped" if uid == "u1" else "ok", "reason": "alignment failed"})
        stable.append(s.path)
        aligned.append(a.path)
    cfg = {"region": "mouth", "region_grow": 0.0, "training_utterances": None}
    stage.extract_region(stable, aligned, masks, tmp_path / "region", margin=0, cfg=cfg, holdout={"u1", "u3"}, seed=0)
    region = Region(tmp_path / "region")
    assert region.box()["holdout_utterances"] == ["u3"] and region.box()["utterances"] == 3
    assert sorted(set(region.index()["utterance"].tolist())) == ["u0", "u2", "u3"]
    # a training subset of one: the held-out utterance stays, one of the two usable training ones goes
    stage.extract_region(stable, aligned, masks, tmp_path / "subset", margin=0,
                         cfg={**cfg, "training_utterances": 1}, holdout={"u1", "u3"}, seed=0)
    kept = sorted(set(Region(tmp_path / "subset").index()["utterance"].tolist()))
    assert len(kept) == 2 and "u3" in kept and Region(tmp_path / "subset").box()["holdout_utterances"] == ["u3"]
