"""Shared fixtures: the repository, a few real GRID clips from ../shared, small synthetic media."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
GRID = (REPO.parent / "shared" / "corpora" / "grid_s1").resolve()
GRID_IDS = ("bbaf3s", "bbal6n", "bgaa6n")

os.environ.setdefault("NUMBA_CACHE_DIR", str(REPO / ".numba_cache"))


@pytest.fixture(scope="session")
def grid_root() -> Path:
    if not (GRID / "video").is_dir():
        pytest.skip(f"the shared GRID corpus is not at {GRID}")
    return GRID


@pytest.fixture
def grid_subset(tmp_path, grid_root) -> Path:
    """A GRID-layout folder with three real utterances (copied, so that tests may damage them)."""
    root = tmp_path / "grid"
    for sub, ext in (("video", "mpg"), ("align", "align")):
        (root / sub).mkdir(parents=True)
        for uid in GRID_IDS:
            shutil.copy(grid_root / sub / f"{uid}.{ext}", root / sub / f"{uid}.{ext}")
    return root


def make_clip(path: Path, n_frames: int = 10, fps: float = 25, size=(48, 64), audio: bool = True,
              seed: int = 0, audio_s: float | None = None) -> np.ndarray:
    """Write a small lossless clip (random frames; a tone of ``audio_s`` s, default the video's
    length) and return its frames (T, H, W, 3) uint8."""
    from speechmorph import media

    rng = np.random.default_rng(seed)
    frames = rng.integers(0, 256, (n_frames, *size, 3), dtype=np.uint8)
    sound = None
    if audio:
        t = np.arange(int(round((n_frames / fps if audio_s is None else audio_s) * 16000))) / 16000
        sound = (0.3 * np.sin(2 * np.pi * 440 * t))[None].astype(np.float32)
    media.write_video(path, frames, fps=fps, size=size, audio=sound, audio_rate=16000 if audio else None)
    return frames


def _shared_dir(tmp_path_factory, name: str) -> Path:
    """A folder for the whole test run: shared by the pytest-xdist workers (their base
    folders' parent), the run's own base folder without xdist."""
    base = tmp_path_factory.getbasetemp()
    return (base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base) / name


@pytest.fixture(scope="session")
def synthetic_corpus(tmp_path_factory):
    """Eight synthetic utterances (240x200) with ground truth, and per-frame speech labels from their TextGrids.

    Generated once per test run (the first worker to ask writes them under a lock, the others
    read them). Returns a dict: face (Face), ids, frames (paths), truth (paths), speaking (list
    of bool per frame), root.
    """
    import fcntl

    from speechmorph.alignment import read_textgrid
    from speechmorph.align.aligner import frame_phones
    from speechmorph.synthetic import generate

    root = _shared_dir(tmp_path_factory, "synthetic")
    cfg = {"height": 240, "width": 200, "audio_rate": 16000, "noise_sigma": 0.008, "head_motion_px": 1.5,
           "blink_rate_hz": 1.0, "mix": {"one_syllable": 1.0, "two_syllable": 1.0, "sentence": 1.0}}
    face = generate.make_face(cfg, 11)
    ids = [f"syn{i:04d}" for i in range(8)]
    root.mkdir(parents=True, exist_ok=True)
    with open(root.parent / "synthetic.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not (root / "complete").exists():
            generate.save_face(face, root / "truth" / "face.npz")
            for uid in ids:
                generate.generate_utterance(uid, cfg=cfg, fps=25.0, seed=11, face=face, source_dir=root / "src",
                                            truth_dir=root / "truth")
            (root / "complete").touch()
    out = {"face": face, "ids": ids, "frames": [], "truth": [], "speaking": [], "root": root}
    for uid in ids:
        tiers, _ = read_textgrid(root / "src" / f"{uid}.TextGrid")
        n = len(np.load(root / "truth" / f"{uid}.npz")["blink"])
        out["frames"].append(root / "src" / f"{uid}.mkv")
        out["truth"].append(root / "truth" / f"{uid}.npz")
        out["speaking"].append([p != "sil" for p in frame_phones(tiers["phones"], n, 25.0)])
    return out


SNAKEMAKE = [sys.executable, "-m", "snakemake"]


@pytest.fixture
def repo(tmp_path) -> Path:
    """A scratch copy of the workflow (the package itself is imported from the installed tree)."""
    dst = tmp_path / "repo"
    dst.mkdir()
    for name in ("Snakefile", "params.yaml", "requirements.lock", "package.json", "package-lock.json"):
        shutil.copy(REPO / name, dst / name)
    for name in ("workflow", "configs", "profiles"):
        shutil.copytree(REPO / name, dst / name, ignore=shutil.ignore_patterns("__pycache__"))
    if (REPO / "node_modules").is_dir():
        (dst / "node_modules").symlink_to(REPO / "node_modules")       # jsPsych, installed by make
    return dst


def run(repo: Path, *args: str, overlay: dict | None = None, check: bool = True) -> subprocess.CompletedProcess:
    cmd = SNAKEMAKE + list(args) + ["--cores", "2"]
    if overlay is not None:
        (repo / "overlay.yaml").write_text(yaml.safe_dump(overlay))
        cmd += ["--configfile", "overlay.yaml"]
    proc = subprocess.run(cmd, cwd=repo, capture_output=True, text=True, timeout=900)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-5000:]}")
    return proc


def merged(base: dict, overlay: dict) -> dict:
    """``base`` with ``overlay``'s values, nested dicts merged key by key (as Snakemake's --configfile)."""
    return {**base, **{k: merged(base[k], v) if isinstance(v, dict) and isinstance(base.get(k), dict) else v
                       for k, v in overlay.items()}}


def dvc(repo: Path, *args: str) -> str:
    """Run DVC in ``repo``, with the virtual environment first on PATH (a queued experiment's worker
    starts `dvc`); its stdout (a failure fails the test)."""
    bin_dir = Path(sys.executable).parent
    env = {**os.environ, "PATH": f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}"}
    proc = subprocess.run([str(bin_dir / "dvc"), *args], cwd=repo, capture_output=True, text=True, timeout=600,
                          env=env)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc.stdout


LONGEST = ("test_synthetic_corpus_end_to_end", "test_skipped_utterances_are_in_no_later_set",  # ~1-4 min each:
           "test_the_corpus_stage_on_slurm_survives_a_cancelled_job_and_equals_a_local_run",  # the longest first
           "test_real_grid_clips")                                                            # in the 3 workers' shares


def pytest_collection_modifyitems(items):
    """The longest tests first in the workers' shares, dealt out in turn: `pytest -n N --dist
    worksteal` (make test) splits the collection into N consecutive shares, and idle workers
    steal from the ends of the others' queues."""
    longest = [i for name in LONGEST for i in items if i.name == name]
    rest = [i for i in items if i not in longest]
    workers = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    order, given = [], 0
    for k in range(workers):
        share = (len(items) - given) // (workers - k)
        head = longest[k::workers]
        order += head + rest[:share - len(head)]
        rest = rest[share - len(head):]
        given += share
    items[:] = order + rest
