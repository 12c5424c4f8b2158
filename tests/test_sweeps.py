"""The sweeps: a point's params and links, and `snakemake sweeps` on a small synthetic corpus."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
import yaml

from speechmorph.report import sweep_tables
from speechmorph.sweeps import points, report

from conftest import merged, run


def test_a_point_changes_its_setting_and_its_results_folder_and_pins_the_background():
    config = {"prototypes": {"count": 46}, "mmm": {"training_utterances": None, "holdout_every": 10},
              "render": {"background": None, "noise_level": 1.0}, "results": None}
    cfg = points.point_config(config, "corpus_size", 40, "results/x/sweeps/corpus_size/40", "bbaf3s")
    assert cfg["mmm"] == {"training_utterances": 40, "holdout_every": 10} and cfg["prototypes"] == {"count": 46}
    assert cfg["results"] == "results/x/sweeps/corpus_size/40" and cfg["render"]["background"] == "bbaf3s"
    assert config["mmm"]["training_utterances"] is None and config["results"] is None          # not changed
    assert points.overrides("prototypes", "64") == {"prototypes": {"count": 64}}
    with pytest.raises(ValueError, match="no sweep 'frames'"):
        points.overrides("frames", 3)


def test_the_runs_own_value_is_read_from_its_region_when_the_setting_is_null():
    box = {"utterances": 300, "holdout_utterances": [f"u{i}" for i in range(30)]}
    config = {"prototypes": {"count": 46}, "mmm": {"training_utterances": None}}
    assert points.run_value(config, "corpus_size", box) == 270 and points.run_value(config, "prototypes", box) == 46
    assert points.run_value({**config, "mmm": {"training_utterances": 75}}, "corpus_size", box) == 75


def test_jobs_run_counts_finished_jobs_not_the_planned_table():
    log = ("Job stats:\njob  count\n---  -----\nlipsync_real_landmarks  1\nfit_pca  1\ntotal  2\n\n"
           "Finished jobid: 3 (Rule: fit_pca)\nFinished jobid: 4 (Rule: analyze_shard)\n"
           "Finished jobid: 5 (Rule: analyze_shard)\n")
    assert points.jobs_run(log) == {"analyze_shard": 2, "fit_pca": 1}
    assert points.jobs_run("Nothing to be done (all requested files are present and up to date).") == {}


def test_shared_outputs_are_linked_relatively_and_a_missing_one_is_named(tmp_path):
    run_dir = tmp_path / "results" / "c"
    for rel in points.SHARED:
        path = run_dir / rel
        if "." in Path(rel).name:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(rel)
        else:
            path.mkdir(parents=True)
    video = tmp_path / "corpora" / "u1.mpg"
    video.parent.mkdir()
    video.write_bytes(b"video")
    utterance = run_dir / "corpus" / "utterances" / "u1"
    utterance.mkdir(parents=True)
    (utterance / "audio_16k.wav").write_bytes(b"audio")
    (utterance / "record.json").write_text(json.dumps({"id": "u1", "video": "../../../../../corpora/u1.mpg"}))
    (run_dir / "corpus" / "manifest.tsv").write_text("id\n")
    point = points.point_dir(run_dir, "prototypes", 16)
    points.link_shared(run_dir, point)
    points.link_shared(run_dir, point)                                  # again: the links are kept
    assert (point / "metrics" / "align.json").read_text() == "metrics/align.json"
    linked = [rel for rel in points.SHARED if rel != "corpus"] + ["corpus/manifest.tsv", "corpus/utterances/u1/audio_16k.wav"]
    assert all((point / rel).is_symlink() and not Path((point / rel).readlink()).is_absolute() for rel in linked)
    # the ingested utterance's video, a path relative to its folder, still reaches the video from the point
    from speechmorph.artifacts import IngestedUtterance

    assert IngestedUtterance(point / "corpus" / "utterances" / "u1").frames.read_bytes() == b"video"
    assert not (point / "corpus").is_symlink() and not (point / "corpus" / "utterances" / "u1" / "record.json").is_symlink()
    (run_dir / "turing" / "real").rmdir()
    with pytest.raises(FileNotFoundError, match="turing/real: missing; a sweep point reads it from the run"):
        points.link_shared(run_dir, points.point_dir(run_dir, "prototypes", 30))


def _summary(values, heldout=("u9",)):
    rows = [{"value": v, "same_as_run": v == 46, "figures": {"mmm.mmm.psnr": 30.0 + v / 100,
                                                            "lipsync.from_audio.reencoded.lmd": 1.5},
             "training_utterances": 270, "analysis_fps": 50.0, "render_fps_default": 40.0, "render_fps_thesis": 45.0,
             "wall_min": None if v == 46 else 6.5, "cpu_min": None, "jobs": None if v == 46 else 80, "jobs_by_rule": {}}
            for v in values]
    return {"sweep": "prototypes", "setting": "prototypes.count", "thesis_choice": 46, "heldout": list(heldout),
            "points": rows, "references": {"lipsync.from_audio.reencoded.lmd": 1.5}}


def test_the_table_marks_the_run_and_the_thesis_choice_and_names_the_held_out_set(tmp_path):
    text = sweep_tables.markdown(_summary([16, 46, 96]), "grid_s1")
    assert "the same 1 held-out utterances at every point" in text and text.count("### ") == 3
    rows = [line for line in text.splitlines() if line.startswith("| ") and line[2].isdigit()]
    assert [r.split(" | ")[0] for r in rows] == ["| 16", "| 46 (the run) ◆", "| 96"] * 3
    assert "| 30.16 |" in rows[0] and rows[7].endswith("| — | — |") and rows[8].endswith("| 6.5 | 80 |")
    small = sweep_tables.compact(_summary([16, 46, 96])).splitlines()
    assert small[2].startswith("| 16 | 30.16 | — |") and small[3].endswith("| — |") and small[4].endswith("| 6.5 |")
    report.figure(_summary([16, 46, 96]), tmp_path / "sweep.png", "grid_s1")
    assert (tmp_path / "sweep.png").read_bytes()[:4] == b"\x89PNG"


def test_points_with_different_held_out_sets_are_refused(monkeypatch):
    monkeypatch.setattr(report, "point_row", lambda p: {"value": p["value"], "figures": {}})
    pts = [{"value": 40, "heldout": ["a", "b"], "setting": "mmm.training_utterances"},
           {"value": 75, "heldout": ["a", "c"], "setting": "mmm.training_utterances"}]
    with pytest.raises(ValueError, match="the points held out different utterances"):
        report.sweep_summary("corpus_size", pts)


#: The rules of the stages a point links from the run: none may run inside a point.
LINKED = ("generate_synthetic", "ingest_utterance", "write_manifest", "check_vocabulary", "align_utterance",
          "summarize_alignment", "validate_corpus", "choose_reference", "derive_masks", "estimate_head_motion",
          "choose_crop", "stabilize_utterance", "summarize_stabilization", "lipsync_real_landmarks", "encode_real_clip")


@pytest.mark.workflow
def test_sweeps_reuse_the_run_and_measure_every_point_on_its_held_out_utterances(repo):
    """`snakemake sweeps` on five synthetic utterances (one held out): two prototype counts (one the
    run's own: nothing computed) and two nested training subsets. No job of a linked stage runs in a
    point, every point holds out the run's utterance, and another value reruns only its own point."""
    overlay = merged(yaml.safe_load((repo / "configs" / "ci.yaml").read_text()),
                     {"corpus": {"name": "sweep5", "synthetic": {"n_utterances": 5}},
                      "sweeps": {"prototypes": [6, 8], "corpus_size": [2, 3]}})
    run(repo, "sweeps", overlay=overlay)
    out = repo / "results" / "sweep5"
    summary = json.loads((out / "metrics" / "sweeps.json").read_text())["sweeps"]
    protos, sizes = summary["prototypes"], summary["corpus_size"]
    assert [p["value"] for p in protos["points"]] == [6, 8] and protos["points"][1]["same_as_run"]
    assert [p["value"] for p in sizes["points"]] == [2, 3]
    assert [p["training_utterances"] for p in sizes["points"]] == [2, 3] and sizes["heldout"] == ["syn0002"]
    computed = [protos["points"][0], *sizes["points"]]
    for p in computed:
        assert p["jobs"] > 0 and p["wall_min"] > 0 and "mmm.mmm.psnr" in p["figures"]
        assert "extract_region" in p["jobs_by_rule"]
        assert not [r for r in p["jobs_by_rule"] if r.startswith(LINKED)], p["jobs_by_rule"]
    # the subsets are nested; the held-out utterance and the run's background are in every one
    used = {n: set(l.split("\t")[1] for l in (out / "sweeps" / "corpus_size" / str(n) / "mmm" / "region" / "index.tsv")
                   .read_text().splitlines()[1:]) for n in (2, 3)}
    background = json.loads((out / "render" / "background.json").read_text())["id"]
    assert used[2] < used[3] and {"syn0002", background} <= used[2] and len(used[3]) == 4
    assert (out / "sweeps" / "prototypes" / "6" / "stabilize").is_symlink()
    for sweep in ("prototypes", "corpus_size"):
        assert (out / "report" / f"sweep_{sweep}.png").stat().st_size > 20_000
        assert "(the run)" in (out / "report" / "sweep_prototypes.md").read_text()
    again = run(repo, "sweeps", "--dry-run", overlay=overlay)
    assert "Nothing to be done" in again.stdout + again.stderr
    more = merged(overlay, {"sweeps": {"prototypes": [6, 8, 10]}})
    plan = run(repo, "sweeps", "--dry-run", overlay=more).stdout
    assert re.findall(r"output: (\S+/point\.json)", plan) == ["results/sweep5/sweeps/prototypes/10/point.json"]
    bad = run(repo, "sweeps", "--dry-run", overlay=merged(overlay, {"sweeps": {"corpus_size": [5]}}), check=False)
    assert bad.returncode != 0 and "sweeps.corpus_size: 5: invalid parameters for this corpus" in bad.stdout + bad.stderr
