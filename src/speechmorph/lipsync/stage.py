"""The lip-sync stage: landmarks of clip sets, and the table comparing them with the real clips.

Clip sets (``landmarks/<set>.npz``, one array (T, 68, 2) px per utterance id, NaN where no
face was found): ``real`` (the corpus frames), ``reencoded`` (the same frames through the
renders' H.264 encoder and back: the ceiling), ``heldout_<method>`` (re-synthesis on the
utterance's own frames) and ``from_audio_<method>`` (rendered from audio + transcript onto the
background sequence).
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

from .. import media
from ..artifacts import IngestedUtterance
from ..atomic import write_json, write_npz, write_text
from ..render.encode import write_mp4
from . import evaluation
from .landmarks import LandmarkDetector

NOTES = {"reencoded": "the real clip through the renders' encoder (ceiling)",
         "frozen": "the real clip's mean mouth at every frame (floor)",
         "shuffled": "another utterance's default render (floor)",
         "thesis": "thesis-exact method", "default": "the new default method"}


def landmarks_of_videos(paths: dict[str, Path], detector: LandmarkDetector, progress=None) -> dict[str, np.ndarray]:
    """Landmarks (T, 68, 2) of every video (uid -> path)."""
    out = {}
    for uid, path in sorted(paths.items()):
        out[uid] = detector.clip(media.iter_frames(path))
        if progress:
            progress.step()
    return out


def real_and_reencoded_landmarks(paths: dict[str, Path], *, fps: float, detector: LandmarkDetector,
                                 progress=None) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """Landmarks of every video (uid -> path), and of the same frames after a round trip through
    :func:`..render.encode.write_mp4` (each video decoded once)."""
    real, reencoded = {}, {}
    with tempfile.TemporaryDirectory() as tmp:
        for uid, path in sorted(paths.items()):
            frames = media.read_frames(path)
            real[uid] = detector.clip(frames)
            clip = Path(tmp) / f"{uid}.mp4"
            write_mp4(clip, iter(frames), fps=fps, size=frames.shape[1:3])
            reencoded[uid] = detector.clip(media.iter_frames(clip))
            if progress:
                progress.step()
    return real, reencoded


def save(path: Path, landmarks: dict[str, np.ndarray]) -> None:
    """Write landmarks (uid -> (T, 68, 2)) as .npz, atomically."""
    write_npz(path, compressed=True, **landmarks)


def load(path: Path) -> dict[str, np.ndarray]:
    z = np.load(path)
    return {k: z[k] for k in z.files}


def table(real: dict, sets: dict[str, dict[str, dict]], max_lag: int) -> tuple[dict, dict]:
    """Per setting (``heldout``, ``from_audio``) and clip kind, per-utterance rows and summaries.

    ``sets``: setting -> {kind: landmarks}, kinds among ``reencoded``, ``thesis``, ``default``;
    the ``frozen`` and ``shuffled`` baselines are added per setting from the real clips and
    the ``default`` kind."""
    rows, summaries = {}, {}
    for setting, kinds in sets.items():
        uids = sorted(kinds["default"])
        if not uids:                    # e.g. every from-audio alignment failed
            continue
        rows[setting] = {kind: evaluation.rows_for(real, lm, max_lag) for kind, lm in kinds.items()}
        rows[setting]["frozen"] = evaluation.frozen_rows(real, uids, max_lag)
        rows[setting]["shuffled"] = evaluation.rows_for(real, evaluation.shuffled(kinds["default"]), max_lag)
        summaries[setting] = {kind: evaluation.summary(r) for kind, r in rows[setting].items()}
    return rows, summaries


def clip_paths(videos: list[Path]) -> dict[str, Path]:
    """uid -> video of a clip set given as mp4 files, or as one folder of them (renders from audio)."""
    videos = [Path(p) for p in videos]
    if len(videos) == 1 and videos[0].is_dir():
        videos = sorted(videos[0].glob("*.mp4"))
    return {p.stem: p for p in videos}


def real_clip_paths(ingest_dirs: list[Path]) -> dict[str, Path]:
    """uid -> the video of each ingested utterance."""
    return {d.name: d.frames for d in map(IngestedUtterance, ingest_dirs)}


def evaluate_sets(real: Path, reencoded: Path, renders: dict[str, Path], methods: tuple, *, max_lag: int,
                  table_out: Path, metrics_out: Path) -> tuple[dict, dict]:
    """The lip-sync table (Markdown) and ``metrics/lipsync.json`` from the landmark files:
    ``renders`` maps ``heldout_<method>`` and ``from_audio_<method>`` to theirs. Returns the
    real landmarks and, per setting, the landmarks of each kind (for the figure)."""
    real_lm, reencoded_lm = load(real), load(reencoded)
    sets = {}
    for setting in ("heldout", "from_audio"):
        by_method = {m: load(renders[f"{setting}_{m}"]) for m in methods}
        sets[setting] = {"reencoded": {u: reencoded_lm[u] for u in by_method["default"]}, **by_method}
    rows, summaries = table(real_lm, sets, max_lag)
    text = ("Lip sync by dlib 68-point landmarks (faces normalised to an inter-ocular distance of 1 by a similarity "
            "on the eyes and nose). heldout: re-synthesis on the utterance's own frames; from_audio: rendered from "
            "its audio + transcript onto the background sequence.\n\n"
            + evaluation.markdown(summaries, ["reencoded", "thesis", "default", "frozen", "shuffled"], NOTES))
    write_text(table_out, text)
    write_json(metrics_out, {"max_lag": max_lag, "summary": summaries, "per_utterance": rows})
    return real_lm, sets
