"""The Snakemake workflow end to end on small corpora, in a scratch copy of the repository."""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import av
import pytest
import yaml

from speechmorph.corpus.manifest import read_manifest
from speechmorph.turing import analysis
from speechmorph.workflow_tools import compare, dvc_yaml, param_use

from conftest import GRID_IDS, REPO, SNAKEMAKE, dvc, make_clip, merged, run

pytestmark = pytest.mark.workflow
def _render_inputs(folder: Path) -> None:
    """A phone alignment to render, and a spoken sentence (the synthetic corpus' voice) with its
    transcript to align: nothing from outside the repository."""
    import numpy as np

    from speechmorph import media
    from speechmorph.alignment import Segment, write_textgrid
    from speechmorph.synthetic import audio, script

    folder.mkdir()
    phones = [Segment(0.0, 0.2, "sil"), Segment(0.2, 0.3, "b"), Segment(0.3, 0.6, "aa"), Segment(0.6, 0.8, "sil")]
    write_textgrid(folder / "ba.TextGrid", {"words": [Segment(0.0, 0.8, "ba")], "phones": phones}, 0.8)
    rng = np.random.default_rng(7)
    text = script.choose_text(rng, {"one_syllable": 0, "two_syllable": 0, "sentence": 1})
    _, spoken = script.time_phones(text, rng)
    media.write_wav(folder / "spoken.wav", audio.synthesize(spoken, duration=spoken[-1].end + 0.2, rate=16000,
                                                            rng=rng)[None], 16000)
    (folder / "spoken.txt").write_text(text + "\n")


def _git(repo: Path, *args: str) -> str:
    proc = subprocess.run(["git", "-c", "user.name=test", "-c", "user.email=test@localhost", *args], cwd=repo,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc.stdout


def test_synthetic_corpus_end_to_end(repo, tmp_path, monkeypatch):
    """The whole pipeline as `make all` runs it (snakemake all, then dvc commit), with the ci
    corpus as the default in params.yaml; then DVC agrees with the run, a code change shows
    in exactly the stages whose scripts import it, a run killed during the MMM analysis
    resumes to the same outputs (and DVC sees no change), a DVC experiment applies cleanly,
    the corpus' limits are checked with results present, and a new export keeps the answers."""
    overlay = yaml.safe_load((repo / "configs" / "ci.yaml").read_text())
    _render_inputs(tmp_path / "inputs")
    overlay["render"] = {"inputs": str(tmp_path / "inputs")}
    params = merged(yaml.safe_load((repo / "params.yaml").read_text()), overlay)
    (repo / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    shutil.copytree(REPO / "src", repo / "src", ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
    (repo / "dvc.yaml").write_text(dvc_yaml.render_workflow(repo / "Snakefile"))
    (repo / ".venv").symlink_to(Path(sys.executable).parents[1])          # what dvc.yaml's commands run
    (repo / ".gitignore").write_text("results/\n.snakemake/\n.venv\nnode_modules\noverlay.yaml\n__pycache__/\n")
    _git(repo, "init", "-q")
    dvc(repo, "init", "-q")
    _git(repo, "add", "-A")
    _git(repo, "commit", "-qm", "the workflow")
    monkeypatch.setenv(param_use.ENV, str(tmp_path / "params_read"))
    run(repo, "all")
    monkeypatch.delenv(param_use.ENV)
    # every rule reads every key its params hold (so that no other key reruns it)
    assert param_use.unread(tmp_path / "params_read") == {}
    dvc(repo, "commit", "--force", "-q")
    assert json.loads(dvc(repo, "status", "--json")) == {}
    assert "Running stage" not in dvc(repo, "repro")
    homography = repo / "src" / "speechmorph" / "stabilize" / "homography.py"
    code = homography.read_text()
    homography.write_text(code + "# a comment\n")
    assert set(json.loads(dvc(repo, "status", "--json"))) == {"masks", "stabilize"}
    homography.write_text(code)
    out = repo / "results" / "ci"
    rows = read_manifest(out / "corpus" / "manifest.tsv")
    assert [r["id"] for r in rows] == ["syn0000", "syn0001", "syn0002"]
    assert all(r["width"] == 100 and r["height"] == 120 and r["fps"] == 25 and r["frames"] > 10 for r in rows)
    metrics = json.loads((out / "metrics" / "corpus.json").read_text())
    assert metrics["ok"] == 3 and metrics["skipped"] == 0 and metrics["frames"] == sum(r["frames"] for r in rows)
    sheet = out / "report" / "corpus_contact_sheet.png"
    assert sheet.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and sheet.stat().st_size > 20_000
    for uid in ("syn0000", "syn0001", "syn0002"):
        assert (out / "corpus" / "truth" / f"{uid}.npz").is_file()
        assert (out / "corpus" / "utterances" / uid / "alignment.TextGrid").is_file()
        phones = (out / "align" / "utterances" / uid / "frame_phones.tsv").read_text().splitlines()
        assert len(phones) == 1 + next(r["frames"] for r in rows if r["id"] == uid)
        stable = out / "stabilize" / "utterances" / uid
        assert (stable / "region.mkv").is_file() and (stable / "homographies.npy").is_file()
    align = json.loads((out / "metrics" / "align.json").read_text())
    assert align["aligned"] == 3 and align["word_boundary_error"]["n"] > 0
    masks = json.loads((out / "metrics" / "masks.json").read_text())
    assert masks["iou_with_truth"]["head"] > 0.85
    stab = json.loads((out / "metrics" / "stabilize.json").read_text())
    assert stab["stabilized"] == 3
    for kind in ("to_reference", "within_utterance"):
        res = stab["residual_motion_px"][kind]
        assert res["after"]["median"] < res["before"]["median"]
    mmm = json.loads((out / "metrics" / "mmm.json").read_text())
    assert mmm["frames"] == stab["frames"] and mmm["held_out_utterances"] == 1
    assert mmm["graph"]["bridges"] >= 0 and mmm["analysis"]["beta_sum_error_max"] < 1e-9
    recon = mmm["reconstruction"]
    assert recon["mmm"]["psnr_mean_db"] > recon["nearest_prototype"]["psnr_mean_db"]
    assert mmm["beta_solver_vs_cvxpy"]["max_abs_beta_difference"] < 1e-4
    assert mmm["flow_error_vs_truth"]["dijkstra"]["mean_px"] < mmm["flow_error_vs_truth"]["zero_flow"]["mean_px"]
    assert (out / "mmm" / "evaluation" / "reconstruction.md").read_text().startswith("| method |")
    traj = json.loads((out / "metrics" / "trajectory.json").read_text())
    assert traj["heldout_utterances"] == 1 and (traj["lambda"], traj["order"]) in {(10, 1), (10, 4), (1000, 1), (1000, 4)}
    render = json.loads((out / "metrics" / "render.json").read_text())
    assert render["utterances"] == 1 and render["frames"] == next(r["frames"] for r in rows if r["id"] == "syn0002")
    from speechmorph import media
    assert render["method"] == "default" and set(render["methods"]) == {"thesis", "default"}
    for method in ("thesis", "default"):
        assert (out / "render" / "heldout" / method / "syn0002.mp4").stat().st_size > 5_000
        assert (out / "render" / "from_audio" / method / "syn0002.mp4").stat().st_size > 5_000
    lipsync = json.loads((out / "metrics" / "lipsync.json").read_text())["summary"]
    ceiling = lipsync["heldout"]["reencoded"]
    assert ceiling["frames_without_face"] == 0 and ceiling["opening_r_mean"] > 0.9
    assert ceiling["lmd_mean"] < lipsync["heldout"]["frozen"]["lmd_mean"]
    assert (out / "render" / "lipsync_table.md").read_text().count("| from_audio |") == 10    # lip sync, appearance
    looks = json.loads((out / "metrics" / "lipsync.json").read_text())["appearance"]["summary"]["heldout"]
    assert looks["reencoded"]["teeth_recall"] >= 0.9 and looks["frozen"]["change_ratio"] == 0
    assert looks["default"]["sharpness_ratio"] > looks["thesis"]["sharpness_ratio"]                 # the texture
    side = media.read_frames(out / "report" / "side_by_side_syn0002.mp4")
    assert side.shape[1:] == (120, 300, 3) and len(side) == render["frames"]
    traj_table = (out / "trajectory" / "articulation_table.md").read_text()
    assert "global-variance compensation" in traj_table and traj["spaces"]["default"]["phone_r2"] > 0
    assert len(media.read_frames(out / "render" / "novel" / "ba.mp4")) == 20                    # 0.8 s at 25 fps
    spoken, rate = media.read_wav(tmp_path / "inputs" / "spoken.wav")
    assert abs(len(media.read_frames(out / "render" / "novel" / "spoken.mp4")) - spoken.shape[1] / rate * 25) <= 5
    turing = json.loads((out / "metrics" / "turing.json").read_text())
    assert [r["paradigm"] for r in turing["table_10_1"]] == ["single", "fast", "double"]
    exp = out / "turing" / "export"
    key = analysis.read_key(exp / "answer_key.csv")      # real and default with sound, real, thesis, default silent
    assert sorted((c["kind"], c["sound"]) for c in key.values()) == sorted(
        [("real", "sound"), ("synthetic", "sound"), ("real", "silent"), ("thesis", "silent"), ("synthetic", "silent")])
    for clip, c in key.items():
        with av.open(str(exp / "experiment" / "stimuli" / clip)) as container:
            assert bool(container.streams.audio) == (c["sound"] == "sound"), clip
    assert not (exp / "experiment" / "answer_key.csv").exists() and (exp / "jatos_study.jzip").is_file()
    assert [r["condition"] for r in turing["intelligibility"]["conditions"]] and turing["power"]["single"]["subjects_needed"]
    assert "Intelligibility" in (out / "report" / "table_intelligibility.md").read_text()
    assert (exp / "experiment" / "jspsych" / "jspsych.js").stat().st_size > 10_000
    for fig in ("figure_5-1_masks.png", "stabilization.png", "align_boundary_errors.png", "figure_6-1_prototypes.png",
                "figure_6-3_reconstructions.png", "figure_6-4_parameters.png", "figure_7-1_histograms.png",
                "figure_7-2_trajectories.png", "figure_8-1_noise.png", "figure_8-2_compositing.png",
                "render_heldout_frames.png", "lipsync_openings.png", "mouth_detail.png"):
        assert (out / "report" / fig).stat().st_size > 10_000
    if shutil.which("espeak-ng"):             # make test installs it; the text front end end to end
        from speechmorph import cli

        assert cli.main(["say", "hello world, this is a test", "-o", str(tmp_path / "hello.mp4"), "--repo", str(repo),
                         "--cores", "2"]) == 0
        speech, rate = media.read_wav(next((out / "render" / "say").glob("say_*.wav")))   # the one said
        assert abs(len(media.read_frames(tmp_path / "hello.mp4")) - speech.shape[1] / rate * 25) <= 1
        # three identical calls at once wait for each other (at 8766ae5 two failed with Snakemake's
        # LockException) and write the same video
        calls = [subprocess.Popen([sys.executable, "-m", "speechmorph.cli", "say", "three at once", "-o",
                                   str(tmp_path / f"same{k}.mp4"), "--repo", str(repo), "--cores", "1"],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for k in range(3)]
        results = [(c.wait(600), c.stderr.read()) for c in calls]
        assert [code for code, _ in results] == [0, 0, 0], results
        assert len({(tmp_path / f"same{k}.mp4").read_bytes() for k in range(3)}) == 1
    again = run(repo, "all", "--dry-run")     # the run is complete (and `say` retrained nothing)
    assert "Nothing to be done" in again.stdout + again.stderr
    _reruns_follow_the_keys_read(repo)
    _a_run_killed_during_the_mmm_analysis_resumes_to_the_same_outputs(repo)
    _a_dvc_experiment_applies_cleanly(repo)
    _a_queued_dvc_experiment_reruns_only_the_stages_it_changes(repo)
    _corpus_limits_are_checked_whatever_results_exist(repo)
    _answers_survive_a_new_export(repo)
    _the_default_mouths_by_each_synthesis(repo)


def planned(repo: Path, *args: str) -> dict[str, int]:
    """The jobs a dry run of `snakemake all` plans, per rule (nothing: {})."""
    proc = run(repo, "all", "--dry-run", *args)
    stats = (proc.stdout + proc.stderr).split("Job stats:", 1)
    rows = re.findall(r"^(\w+)\s+(\d+)$", stats[1], re.M) if len(stats) > 1 else []
    return {rule: int(n) for rule, n in rows if rule != "total"}


def _reruns_follow_the_keys_read(repo: Path) -> None:
    """After a complete run: the same params with their keys in another order plan nothing; the final
    lambda plans no sweep point (the sweep does not read it); the noise level plans renders but no
    fit_noise. At 8766ae5 they planned the whole run, all 20 sweep points and fit_noise."""
    params = repo / "params.yaml"
    text = params.read_text()
    params.write_text(yaml.safe_dump(yaml.safe_load(text), sort_keys=True))
    assert planned(repo) == {}
    params.write_text(text)
    lam = planned(repo, "--config", "trajectory={lambda: 5.0}")
    assert "train_trajectory_models" in lam and "trajectory_sweep_order" not in lam, lam
    noise = planned(repo, "--config", "render={noise_level: 0.7}")
    assert "render_heldout" in noise and "fit_noise" not in noise, noise


def _a_dvc_experiment_applies_cleanly(repo: Path) -> None:
    """`dvc exp run -S render.noise_level=0.5`, `dvc exp apply`, `dvc status`: up to date. At 8766ae5
    render/from_audio, an output of the render stage, was rebuilt by the lipsync stage's command,
    so the experiment's dvc.lock recorded two hashes for it and `dvc status` stayed dirty."""
    _git(repo, "add", "-A")
    _git(repo, "commit", "-qm", "the run")
    ran = dvc(repo, "exp", "run", "-S", "render.noise_level=0.5")
    assert "Running stage 'render'" in ran and "Running stage 'mmm'" not in ran
    name = re.search(r"Ran experiment\(s\): (\S+)", ran).group(1)
    dvc(repo, "exp", "apply", name)
    assert json.loads(dvc(repo, "status", "--json")) == {}
    assert yaml.safe_load((repo / "params.yaml").read_text())["render"]["noise_level"] == 0.5


def _a_queued_dvc_experiment_reruns_only_the_stages_it_changes(repo: Path) -> None:
    """`dvc exp run --queue -S prototypes.count=6`, then `--run-all`: the experiment runs in a copy of the
    git-tracked files (.dvc/tmp/exps/), DVC restores the corpus, align, masks and stabilize outs and no job
    of their rules runs; the MMM stage onward reruns, its jobs forced (Snakemake keeps no records there),
    and the experiment's metrics have 6 prototypes. Before, each stage's Snakemake reran the upstream jobs
    whose inputs DVC had restored after their outputs, and the queue could not find .venv."""
    from speechmorph.workflow_tools.dvc_stage import parsed_workflow, stage_rules

    _git(repo, "add", "-A")
    _git(repo, "commit", "-qm", "the applied experiment")
    dvc(repo, "exp", "run", "--queue", "-S", "prototypes.count=6", "-n", "six", "-C", "node_modules")
    dvc(repo, "exp", "run", "--run-all", "-j", "1")
    log = dvc(repo, "queue", "logs", "six")
    for stage in ("corpus", "align", "masks", "stabilize"):
        assert f"Stage '{stage}' didn't change, skipping" in log, log[-3000:]
    with parsed_workflow(repo / "Snakefile") as workflow:
        owned = stage_rules(workflow)
    upstream = {r for stage in ("corpus", "align", "masks", "stabilize") for r in owned[stage]}
    jobs = set(re.findall(r"^(?:local)?(?:rule|checkpoint) (\w+):", log, re.M))
    assert "choose_prototypes" in jobs and "export_turing" in jobs and not jobs & upstream, jobs
    shown = json.loads(dvc(repo, "exp", "show", "--json"))
    six = next(e for base in shown for exp in base.get("experiments") or [] for e in exp["revs"] if e["name"] == "six")
    assert six["data"]["metrics"]["results/ci/metrics/mmm.json"]["data"]["analysis"]["prototypes"] == 6


def _corpus_limits_are_checked_whatever_results_exist(repo: Path) -> None:
    """With results present, a hold-out or a fold count the corpus cannot meet stops the run before
    any job, and nothing changes (at 8766ae5 `mmm={holdout_every: 30}` ran 4 jobs, overwrote
    metrics/turing.json and table_10-1.md with an empty table, and `folds: 50` exited 0)."""
    before = compare.outputs(repo / "results" / "ci")
    for setting, message in (("mmm={holdout_every: 30}", "mmm.holdout_every: 30 holds out no utterance of the 3"),
                             ("trajectory={sweep: {folds: 50}}", "trajectory.sweep.folds: 50 folds, but only 2 training")):
        proc = run(repo, "all", "--config", setting, check=False)
        assert proc.returncode != 0 and message in proc.stderr, proc.stderr[-2000:]
    assert compare.differences(before, compare.outputs(repo / "results" / "ci")) == []


def _answers_survive_a_new_export(repo: Path) -> None:
    """Answers saved by the experiment's server survive a rerun of the export, and turing.responses
    analyses them. At 8766ae5 they lay in the export's own data/ folder, which the rerun deleted."""
    import importlib.util

    out = repo / "results" / "ci" / "turing"
    spec = importlib.util.spec_from_file_location("experiment_server", out / "export" / "experiment" / "server.py")
    server = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(server)
    assert Path(server.DEFAULT_DATA) == out / "answers"
    clips = json.loads((out / "export" / "experiment" / "trials" / "single_0.json").read_text())
    rows = ["paradigm,subject,trial,stimuli,response"] + [f"single,0,{i},{t['stimuli'][0]},r" for i, t in enumerate(clips)
                                                          if "stimuli" in t]   # no task column, as at 8766ae5
    saved = server.save(("\n".join(rows) + "\n").encode(), "single", "0")
    run(repo, "turing", overlay={"turing": {"subjects": 3}})                    # the export is made again
    assert (out / "export" / "experiment" / "trials" / "single_2.json").is_file()
    assert (out / "answers" / saved).read_text().count("\n") == len(rows)
    run(repo, "turing", overlay={"turing": {"subjects": 3, "responses": "results/ci/turing/answers"}})
    turing = json.loads((repo / "results" / "ci" / "metrics" / "turing.json").read_text())
    assert turing["source"] == "responses in results/ci/turing/answers"
    assert next(r for r in turing["table_10_1"] if r["paradigm"] == "single")["subjects"] == 1


def _the_default_mouths_by_each_synthesis(repo: Path) -> None:
    """render.synthesis switches the default method's mouths (samples, the default; MMM synthesis;
    sample selection): each another mouth, still close to the real one, and the thesis-exact render
    is never made again (its path is MMM synthesis composited bilinearly whatever the switch says)."""
    import numpy as np

    heldout = repo / "results" / "ci" / "render" / "heldout"
    samples, thesis = np.load(heldout / "default" / "syn0002.npz"), heldout / "thesis" / "syn0002.npz"
    thesis_written = thesis.stat().st_mtime_ns
    targets = str((heldout / "default").relative_to(repo)), str((heldout / "thesis").relative_to(repo))
    regions = {"samples": samples["synthetic_regions"]}
    for synthesis in ("mmm", "selection"):
        run(repo, *targets, overlay={"render": {"synthesis": synthesis}})
        chosen = np.load(heldout / "default" / "syn0002.npz")
        assert chosen["synthetic_regions"].shape == samples["synthetic_regions"].shape
        assert np.mean(chosen["psnr_db"]) > 25
        regions[synthesis] = chosen["synthetic_regions"]
    assert thesis.stat().st_mtime_ns == thesis_written
    assert not np.array_equal(regions["samples"], regions["mmm"])
    assert not np.array_equal(regions["mmm"], regions["selection"])


def test_real_grid_clips(repo, grid_subset):
    small = yaml.safe_load((repo / "configs" / "ci.yaml").read_text())   # sizes for a 3-utterance corpus
    small["corpus"] = {"name": "grid3", "kind": "grid", "path": str(grid_subset)}
    small["trajectory"]["sweep"] |= {"lambdas": [10], "orders": [1]}      # one sweep point: real data through it
    small["masks"] = {"utterances": 2}                                       # motion energy of two clips
    run(repo, "mmm", "trajectory", overlay=small)     # rendering and export: the synthetic run covers them
    rows = read_manifest(repo / "results" / "grid3" / "corpus" / "manifest.tsv")
    assert [r["id"] for r in rows] == sorted(GRID_IDS)
    assert all(r["width"] == 360 and r["height"] == 288 and r["audio_rate"] == 44100 for r in rows)
    assert rows[0]["transcript"] == "bin blue at f three soon"
    mmm = json.loads((repo / "results" / "grid3" / "metrics" / "mmm.json").read_text())
    assert mmm["frames"] == 225 and mmm["region"]["width"] > 40
    assert mmm["reconstruction"]["mmm"]["psnr_mean_db"] > mmm["reconstruction"]["nearest_prototype"]["psnr_mean_db"]
    assert json.loads((repo / "results" / "grid3" / "metrics" / "trajectory.json").read_text())["heldout_utterances"] == 1


def _a_run_killed_during_the_mmm_analysis_resumes_to_the_same_outputs(repo: Path) -> None:
    """After a clean run: the MMM analysis is deleted and made again by a run killed with SIGKILL
    (Snakemake and its jobs) while the analysis runs, unlocked and run again as the README's
    Troubleshooting says: the outputs equal the clean run's, byte for byte."""
    clean = compare.outputs(repo / "results" / "ci")
    shutil.rmtree(repo / "results" / "ci" / "mmm" / "analysis")
    started = repo / "results" / "ci" / "logs" / "mmm" / "analyze_shard_0.log"
    started.unlink()
    proc = subprocess.Popen(SNAKEMAKE + ["merge_analysis", "--cores", "2"], cwd=repo, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.monotonic() + 600
        while not started.exists() and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.05)
        assert proc.poll() is None, "the run ended before the MMM analysis started"
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    assert not (repo / "results" / "ci" / "mmm" / "analysis").exists()
    run(repo, "--unlock", "merge_analysis")
    run(repo, "merge_analysis")
    resumed = compare.outputs(repo / "results" / "ci")
    assert "mmm/analysis/alpha.npy" in clean and compare.differences(clean, resumed) == []
    # byte for byte: DVC finds the outputs it recorded, without a `dvc commit` (at 8766ae5 the
    # analysis' wall time in analysis.json made it dirty)
    assert json.loads(dvc(repo, "status", "--json")) == {}


def test_fetch_rule_then_ingest(repo, grid_subset):
    rels = [f"video/{u}.mpg" for u in GRID_IDS] + [f"align/{u}.align" for u in GRID_IDS]
    sums = "".join(f"{hashlib.sha256((grid_subset / r).read_bytes()).hexdigest()}  {r}\n" for r in rels)
    (repo / "configs" / "sums.txt").write_text(sums)
    overlay = {"corpus": {"name": "fetched", "kind": "grid", "path": "data/fetched", "ids": "configs/sums.txt",
                          "fetch": {"enabled": True, "source": grid_subset.as_uri(), "checksums": "configs/sums.txt"}}}
    run(repo, "corpus", overlay=overlay)
    assert (repo / "data" / "fetched" / "SHA256SUMS").read_text() == sums
    assert len(read_manifest(repo / "results" / "fetched" / "corpus" / "manifest.tsv")) == 3


def _folder_corpus(root: Path) -> None:
    root.mkdir()
    make_clip(root / "good.mkv")
    (root / "good.txt").write_text("hello world")
    make_clip(root / "mute.mkv", audio=False)
    (root / "mute.txt").write_text("no sound here")
    make_clip(root / "orphan.mkv")


def test_skip_mode_reports_bad_utterances_and_a_changed_clip_redoes_only_its_shard(repo, tmp_path):
    """Bad clips are listed with their reasons; ingest runs one job per shard of corpus.shard_size
    utterances (sorted ids: good and mute, then orphan), and a changed source file of one clip
    reruns its shard and the corpus-wide manifest, not the other shard."""
    _folder_corpus(tmp_path / "clips")
    overlay = {"corpus": {"name": "clips", "kind": "folder", "path": str(tmp_path / "clips"), "on_error": "skip",
                          "shard_size": 2}}
    first = run(repo, "corpus", "results/clips/corpus/validation.json", overlay=overlay)
    out = repo / "results" / "clips" / "corpus"
    assert [r["id"] for r in read_manifest(out / "manifest.tsv")] == ["good"]
    skipped = {s["id"]: s for s in json.loads((out / "validation.json").read_text())["skipped"]}
    assert skipped["mute"]["reason"] == "no audio stream" and skipped["mute"]["path"].endswith("mute.mkv")
    assert skipped["orphan"]["reason"].startswith("missing transcript")
    assert "orphan" in (out / "validation.md").read_text()
    assert "ingest_utterance_s00" in first.stderr and "ingest_utterance_s01" in first.stderr
    assert "good: 10 frames" in (repo / "results" / "clips" / "logs" / "corpus" / "ingest" / "s00.log").read_text()
    (tmp_path / "clips" / "good.txt").write_text("hello there")
    plan = run(repo, "corpus", "--dry-run", "--quiet", "rules", overlay=overlay).stdout
    assert dict(re.findall(r"^(\w+)\s+(\d+)$", plan, re.M)) == {"corpus": "1", "ingest_utterance_s00": "1",
                                                              "write_manifest": "1", "total": "3"}


def _folder_corpus_with_bad_clips(root: Path) -> None:
    """Five synthetic utterances (ci size) as a folder corpus, one transcript with accents and an
    emoji; a clip of one frame (syn9001) and a clip cut to its first 30 % of bytes without a
    TextGrid (syn9002)."""
    import numpy as np

    from speechmorph import media
    from speechmorph.synthetic import generate

    cfg = yaml.safe_load((REPO / "params.yaml").read_text())["corpus"]["synthetic"] | {"height": 120, "width": 100}
    face = generate.make_face(cfg, 5)
    for k in range(5):
        generate.generate_utterance(f"syn{k:04d}", cfg=cfg, fps=25.0, seed=5, face=face, source_dir=root,
                                    truth_dir=root.parent / "truth")
    text = (root / "syn0000.txt").read_text().strip()
    (root / "syn0000.txt").write_text(text.replace("e", "é").replace("a", "à") + " 🙂\n")
    frame = media.read_frames(root / "syn0001.mkv")[:1]
    media.write_video(root / "syn9001.mkv", frame, fps=25, size=frame.shape[1:3],
                      audio=np.zeros((1, 640), np.float32) + 0.01, audio_rate=16000)
    (root / "syn9001.txt").write_text("bin\n")
    data = (root / "syn0003.mkv").read_bytes()
    (root / "syn9002.mkv").write_bytes(data[: int(len(data) * 0.3)])
    (root / "syn9002.txt").write_text((root / "syn0003.txt").read_text())


def test_skipped_utterances_are_in_no_later_set(repo, tmp_path):
    """corpus.on_error: skip with a one-frame clip and a cut one: both are left out at ingest, listed
    once in validation.md, and in none of the later stages' sets: the hold-out (syn9001 is every
    3rd), the sweep's folds, the renders, the Turing export. At 8766ae5 both were ingested as ok,
    the one-frame clip was held out, and the sweep failed on its frame_phones.tsv."""
    _folder_corpus_with_bad_clips(tmp_path / "clips")
    overlay = yaml.safe_load((repo / "configs" / "ci.yaml").read_text())
    overlay["corpus"] = {"name": "bad", "kind": "folder", "path": str(tmp_path / "clips"), "on_error": "skip"}
    overlay["trajectory"]["sweep"] |= {"lambdas": [10], "orders": [1]}
    run(repo, "render", "turing", "results/bad/corpus/validation.json", overlay=overlay)
    out = repo / "results" / "bad"
    report = json.loads((out / "corpus" / "validation.json").read_text())
    reasons = {r["id"]: (r["stage"], r["reason"]) for r in report["skipped"]}
    assert list(reasons) == ["syn9001", "syn9002"], reasons
    assert reasons["syn9001"] == ("ingest", "too short: 1 frames, fewer than corpus.min_frames (10)")
    assert reasons["syn9002"][1].startswith("truncated: its container header declares")
    assert report["warnings"]["dropped_symbols"] == {"syn0000": ["🙂"]}
    validation = (out / "corpus" / "validation.md").read_text()
    assert validation.count("| syn9001 |") == 1
    assert "syn0000: the transcript's 🙂 are not words and were left out" in validation
    region = json.loads((out / "mmm" / "region" / "region.json").read_text())
    assert region["holdout_utterances"] == ["syn0002"] and region["utterances"] == 5
    assert json.loads((out / "trajectory" / "sweep" / "lambda_10_order_1.json").read_text())["utterances"] == 4
    for method in ("thesis", "default"):
        assert sorted(p.name for p in (out / "render" / "heldout" / method).glob("*.mp4")) == ["syn0002.mp4"]
        assert sorted(p.name for p in (out / "render" / "from_audio" / method).glob("*.mp4")) == ["syn0002.mp4"]
    key = (out / "turing" / "export" / "answer_key.csv").read_text().splitlines()[1:]
    assert {line.split(",")[1] for line in key} == {"syn0002"}


def _jobs_run(proc: subprocess.CompletedProcess) -> set[str]:
    """The rules of the jobs a Snakemake run executed (from its log on stderr)."""
    return set(re.findall(r"^(?:local)?(?:rule|checkpoint) (\w+):$", proc.stderr, re.M))


def test_a_changed_utterance_reruns_its_shards_and_a_changed_mask_every_shard(repo):
    """Shards of 2 of 4 utterances. A changed transcript of syn0001 reruns its shard of every
    per-utterance step and the corpus-wide jobs after them, but no job of the other shard: the
    masks and the crop, gates of the stabilize shards, come out with the same content. A
    changed mask (another feathering) reruns the stabilize shards of every utterance."""
    overlay = {"corpus": {"name": "cascade", "shard_size": 2, "synthetic": {"n_utterances": 4}}}
    run(repo, "stabilize", overlay=overlay)
    out = repo / "results" / "cascade"
    masks = compare.content_digest(out / "masks" / "masks.npz")
    transcript = out / "corpus" / "source" / "syn0001.txt"
    transcript.write_text(transcript.read_text().upper())
    ran = _jobs_run(run(repo, "stabilize", overlay=overlay))
    assert {"ingest_utterance_s00", "align_utterance_s00", "estimate_head_motion_s00", "stabilize_utterance_s00",
            "choose_reference", "derive_masks", "choose_crop", "summarize_stabilization"} <= ran, ran
    assert not {r for r in ran if r.endswith("_s01")}, ran
    assert compare.content_digest(out / "masks" / "masks.npz") == masks
    feathered = {**overlay, "masks": {"feather_px": 3}}
    ran = _jobs_run(run(repo, "stabilize", overlay=feathered))
    assert {"estimate_head_motion_s00", "estimate_head_motion_s01", "stabilize_utterance_s00",
            "stabilize_utterance_s01"} <= ran and "ingest_utterance_s01" not in ran, ran


def test_fail_mode_stops_before_any_job_and_names_the_files(repo, tmp_path):
    _folder_corpus(tmp_path / "clips")
    proc = run(repo, "corpus", overlay={"corpus": {"name": "clips", "kind": "folder", "path": str(tmp_path / "clips")}},
               check=False)
    assert proc.returncode != 0
    assert f"{tmp_path / 'clips' / 'orphan.mkv'}: missing transcript" in proc.stderr
    assert not (repo / "results").exists()


def test_a_bad_parameter_fails_before_any_job(repo):
    proc = run(repo, "all", overlay={"corpus": {"synthetic": {"n_utterances": -1}}}, check=False)
    assert proc.returncode != 0
    assert "params: corpus.synthetic.n_utterances: -1 is less than the minimum of 1" in proc.stderr
    assert not (repo / "results").exists()


def test_corpus_limits_stop_a_full_run_before_any_job_but_not_a_corpus_run(repo):
    small = {"corpus": {"synthetic": {"n_utterances": 3}}}
    proc = run(repo, "all", overlay=small, check=False)
    assert proc.returncode != 0 and not (repo / "results").exists()
    assert "mmm.holdout_every: 10 holds out no utterance of the 3" in proc.stderr
    assert "trajectory.sweep.folds: 5 folds, but only 3 training utterances" in proc.stderr
    assert run(repo, "corpus", "--dry-run", overlay=small).returncode == 0


def test_a_missing_corpus_folder_fails_with_its_name(repo):
    proc = run(repo, "all", overlay={"corpus": {"name": "g", "kind": "grid", "path": "no/such/grid"}}, check=False)
    assert proc.returncode != 0 and "params: corpus.path: folder no/such/grid does not exist" in proc.stderr


def test_lint_is_clean():
    proc = subprocess.run(SNAKEMAKE + ["--lint", "--cores", "1"], cwd=REPO, capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_snakefmt_is_clean():
    """The rules files as snakefmt writes them (line length in pyproject.toml), with no warning."""
    proc = subprocess.run([sys.executable, "-m", "snakefmt", "--check", "Snakefile", "workflow"], cwd=REPO,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0 and "WARNING" not in proc.stderr, proc.stdout + proc.stderr


def test_committed_dvc_yaml_is_current():
    assert (REPO / "dvc.yaml").read_text() == dvc_yaml.render_workflow(), \
        "dvc.yaml is stale: run `make dvc-yaml` and commit it"


def test_dvc_reads_the_pipeline():
    proc = subprocess.run([str(Path(sys.executable).parent / "dvc"), "dag", "--md"], cwd=REPO,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert "corpus" in proc.stdout and "report" in proc.stdout and "-->" in proc.stdout
