"""Shared fixtures: the repository, a few real GRID clips from ../shared, small synthetic media."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import numpy as np
import pytest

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


@pytest.fixture(scope="session")
def synthetic_corpus(tmp_path_factory):
    """Eight synthetic utterances (240x200) with ground truth, and per-frame speech labels from their TextGrids.

    Returns a dict: face (Face), ids, frames (paths), truth (paths), speaking (list of bool per frame).
    """
    from speechmorph.alignment import read_textgrid
    from speechmorph.phonetic.aligner import frame_phones
    from speechmorph.synthetic import generate

    root = tmp_path_factory.mktemp("synthetic")
    cfg = {"height": 240, "width": 200, "audio_rate": 16000, "noise_sigma": 0.008, "head_motion_px": 1.5,
           "blink_rate_hz": 1.0, "mix": {"one_syllable": 1.0, "two_syllable": 1.0, "sentence": 1.0}}
    face = generate.make_face(cfg, 11)
    generate.save_face(face, root / "truth" / "face.npz")
    ids = [f"syn{i:04d}" for i in range(8)]
    out = {"face": face, "ids": ids, "frames": [], "truth": [], "speaking": [], "root": root}
    for uid in ids:
        generate.generate_utterance(uid, cfg=cfg, fps=25.0, seed=11, face=face, source_dir=root / "src",
                                    truth_dir=root / "truth")
        tiers, _ = read_textgrid(root / "src" / f"{uid}.TextGrid")
        n = len(np.load(root / "truth" / f"{uid}.npz")["blink"])
        out["frames"].append(root / "src" / f"{uid}.mkv")
        out["truth"].append(root / "truth" / f"{uid}.npz")
        out["speaking"].append([p != "sil" for p in frame_phones(tiers["phones"], n, 25.0)])
    return out


LONGEST = ("test_synthetic_corpus_end_to_end", "test_real_grid_clips")     # over a minute each


def pytest_collection_modifyitems(items):
    """Each of the longest tests first in one worker's share: `pytest -n N --dist worksteal` (make
    test) splits the collection into N consecutive shares, and idle workers steal from queue ends."""
    longest = [i for name in LONGEST for i in items if i.name == name]
    rest = [i for i in items if i not in longest]
    workers = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    order, given = [], 0
    for k in range(workers):
        share = (len(items) - given) // (workers - k)
        head = longest[k:k + 1] if k < workers - 1 else longest[k:]
        order += head + rest[:share - len(head)]
        rest = rest[share - len(head):]
        given += share
    items[:] = order + rest
