"""The stages' job functions that rule scripts call: known answers on small inputs."""

import json
from types import SimpleNamespace

import numpy as np
import pytest

from speechmorph import timing
from speechmorph.lipsync.stage import clip_paths
from speechmorph.render.stage import evaluate_heldout
from speechmorph.report.timing import speeds
from speechmorph.trajectory.joint import background_choice
from speechmorph.trajectory.stage import chosen_settings


def test_chosen_settings_pinned_or_the_sweep_optimum():
    optimum = {"lambda": 10.0, "order": 4, "default": {"lambda": 1000.0, "order": 2}}
    free = chosen_settings({"lambda": None, "order": None}, optimum)
    assert free == {"thesis": {"lambda": 10.0, "order": 4}, "default": {"lambda": 1000.0, "order": 2}}
    pinned = chosen_settings({"lambda": 100.0, "order": None}, optimum)
    assert pinned == {"thesis": {"lambda": 100.0, "order": 4}, "default": {"lambda": 100.0, "order": 2}}


def test_background_is_given_or_the_most_typical_session():
    space = SimpleNamespace(scale=np.array([1.0, 2.0]),
                            offsets={"__mean__": np.zeros(2), "a": np.array([1.0, 0.0]), "b": np.array([0.0, 1.5]),
                                     "c": np.array([-0.2, 3.0])})
    assert background_choice("x", space) == {"id": "x", "rule": "render.background"}
    assert background_choice(None, space)["id"] == "b"          # (0, 1.5 / 2) is nearest the mean in scale units


def test_clip_paths_of_files_or_a_folder(tmp_path):
    for name in ("u2.mp4", "u1.mp4", "renders.json"):
        (tmp_path / name).write_bytes(b"")
    assert clip_paths([tmp_path]) == {"u1": tmp_path / "u1.mp4", "u2": tmp_path / "u2.mp4"}
    assert clip_paths([tmp_path / "u2.mp4"]) == {"u2": tmp_path / "u2.mp4"}
    assert clip_paths(str(tmp_path)) == clip_paths([tmp_path])


def test_evaluate_heldout_summarises_each_method(tmp_path):
    folders, timings = [], []
    for method, level in (("thesis", 20.0), ("default", 30.0)):
        folders.append(tmp_path / method)
        folders[-1].mkdir()
        for uid in ("b", "a"):
            np.savez(folders[-1] / f"{uid}.npz", id=uid, psnr_db=np.full(4, level + (uid == "b")), ssim=np.full(4, 0.5),
                     lip_correlation=0.9, frames=4)
        timings.append(tmp_path / "timing" / f"{method}.json")
        timing.write(timings[-1], {"frames": 8, "seconds": 1.0 if method == "default" else 0.5})
    result = evaluate_heldout(folders, timings, method="default", metrics=tmp_path / "m.json",
                              table=tmp_path / "t.md", timing_out=tmp_path / "speed.json")
    metrics = json.loads((tmp_path / "m.json").read_text())
    assert metrics["method"] == "default" and metrics["psnr_db_mean"] == 30.5
    assert metrics["methods"]["thesis"]["psnr_db_mean"] == 20.5 and "render_frames_per_second_one_core" not in metrics
    speed = json.loads((tmp_path / "speed.json").read_text())
    assert speed["render_frames_per_s_one_core"] == {"default": 8, "thesis": 16}
    assert result["video"] == tmp_path / "default" / "a.mp4" and "| thesis | a |" in (tmp_path / "t.md").read_text()
    (tmp_path / "none").mkdir()
    with pytest.raises(ValueError, match="no held-out utterance"):
        evaluate_heldout([tmp_path / "none"], [], method="default", metrics=tmp_path / "m2.json",
                         table=tmp_path / "t2.md", timing_out=tmp_path / "s2.json")


def test_speeds_read_the_timing_files(tmp_path):
    files = {"estimate_head_motion/s00.json": {"u1": {"frames": 40, "seconds": 1.0}, "u2": {"frames": 20, "seconds": 2.0}},
             "stabilize_utterance/s00.json": {"u1": {"frames": 60, "seconds": 2.0}},
             "align_utterance/s00.json": {"u1": {"audio_s": 4.0, "align_s": 0.1}, "u2": {"audio_s": 6.0, "align_s": 0.1}},
             "merge_analysis/job.json": {"frames": 100, "frames_per_s_one_core": 50.0},
             "compute_flows/job.json": {"flows_per_s_one_core": 200.0},
             "evaluate_renders/job.json": {"render_frames_per_s_one_core": {"default": 40.0, "thesis": 45.0}}}
    for name, figures in files.items():
        timing.write(tmp_path / name, figures)
    got = speeds([tmp_path / name for name in files])
    assert list(got.values()) == [20.0, 30.0, 50.0, 200.0, 40.0, 45.0, 0.02]


def test_frame_caches_are_byte_reproducible(tmp_path):
    from speechmorph import media

    frames = np.random.default_rng(0).integers(0, 256, (5, 16, 24, 3), dtype=np.uint8)
    media.write_video(tmp_path / "a.mkv", frames, fps=25, size=(16, 24))
    media.write_video(tmp_path / "b.mkv", frames, fps=25, size=(16, 24))
    assert (tmp_path / "a.mkv").read_bytes() == (tmp_path / "b.mkv").read_bytes()
    assert np.array_equal(media.read_frames(tmp_path / "a.mkv"), frames)


def test_a_failing_job_leaves_its_reason_and_traceback_in_its_log(tmp_path):
    import subprocess
    import sys

    log = tmp_path / "job.log"
    script = ("from types import SimpleNamespace\n"
              "from speechmorph.logs import start_job\n"
              f"log = start_job(SimpleNamespace(log=[{str(log)!r}], threads=1))\n"
              "log.info('working')\n"
              "raise ValueError('clip.wav: truncated')\n")
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert proc.returncode == 1 and "ValueError: clip.wav: truncated" in proc.stderr
    text = log.read_text()
    assert "INFO root: working" in text and "ERROR root: failed: ValueError: clip.wav: truncated" in text
    assert "Traceback (most recent call last)" in text


def test_pca_and_prototype_counts_beyond_the_corpus_name_their_keys(tmp_path):
    from speechmorph.artifacts import Region
    from speechmorph.mmm import stage

    region = Region(tmp_path / "region")
    region.path.mkdir()
    np.save(region.frames_path, np.random.default_rng(0).integers(0, 256, (6, 4, 4, 3), dtype=np.uint8))
    region.index_path.write_text("row\tutterance\tframe\tholdout\tvalid\n"
                                 + "".join(f"{i}\tu{i // 3}\t{i % 3}\t0\t1\n" for i in range(6)))
    with pytest.raises(ValueError, match="pca.components: 8 components, but the corpus has 6 valid training frames; set it below that"):
        stage.fit_pca(region.path, out_dir=tmp_path / "pca", cfg={"components": 8}, seed=0)
    with pytest.raises(ValueError, match="prototypes.count: 9 prototypes, but the corpus has 6 valid training"):
        stage.choose_prototypes(region.path, tmp_path / "pca", {"id": "u0", "frame": 0}, out_dir=tmp_path / "p",
                                count=9, seed=0)


def test_renders_are_byte_reproducible(tmp_path):
    """The same frames, encoded 12 times in one process, give the same bytes. Synthetic-corpus
    frames (240x200, not a multiple of 16 wide): with x264's macroblock-tree rate control the
    first encode of each process differed from the rest (3 of 3 processes)."""
    import hashlib

    from speechmorph import media
    from speechmorph.render.encode import write_mp4
    from speechmorph.synthetic import generate

    cfg = {"height": 240, "width": 200, "audio_rate": 16000, "noise_sigma": 0.008, "head_motion_px": 1.5,
           "blink_rate_hz": 1.0, "mix": {"one_syllable": 0.0, "two_syllable": 0.0, "sentence": 1.0}}
    generate.generate_utterance("syn0001", cfg=cfg, fps=25.0, seed=3, face=generate.make_face(cfg, 3),
                                source_dir=tmp_path, truth_dir=tmp_path / "truth")
    frames = media.read_frames(tmp_path / "syn0001.mkv")[:40]
    audio = (0.1 * np.random.default_rng(1).standard_normal((1, 25600))).astype(np.float32)
    digests = set()
    for i in range(12):
        write_mp4(tmp_path / f"{i}.mp4", iter(frames), fps=25, size=(240, 200), audio=audio, audio_rate=16000)
        digests.add(hashlib.sha256((tmp_path / f"{i}.mp4").read_bytes()).hexdigest())
    assert len(digests) == 1
