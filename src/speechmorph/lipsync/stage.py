"""The lip-sync stage: landmarks of clip sets, and the table comparing them with the real clips.

Clip sets (``landmarks/<set>.npz``, one array (T, 68, 2) px per utterance id, NaN where no
face was found): ``real`` (the corpus frames), ``reencoded`` (the same frames through the
renders' H.264 encoder and back: the ceiling), ``heldout_<method>`` (re-synthesis on the
utterance's own frames) and ``from_audio_<method>`` (rendered from audio + transcript onto the
background sequence). Beside each, ``appearance/<set>.npz``: the mouth appearance of every
frame (:mod:`.appearance`: teeth, sharpness, lip colour, frame-to-frame change; keys
``<uid>.<measure>``); the ``real`` set also holds the background utterance's own clip, whose
lips set the colour a render from audio should have (its lighting is the footage's).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import media
from ..artifacts import IngestedUtterance
from ..atomic import write_json, write_npz, write_text
from . import appearance, evaluation
from .landmarks import LandmarkDetector

NOTES = {"reencoded": "the real clip through the renders' encoder (ceiling)",
         "frozen": "the real clip's mean mouth at every frame (floor)",
         "shuffled": "another utterance's default render (floor)",
         "thesis": "thesis-exact method", "default": "the new default method"}


def measured_clip(frames, detector: LandmarkDetector) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Landmarks (T, 68, 2) of a clip's frames and their mouth appearance (:func:`.appearance.clip_measures`)."""
    frames = list(frames)
    landmarks = detector.clip(frames)
    return landmarks, appearance.clip_measures(frames, landmarks)


def landmarks_of_videos(paths: dict[str, Path], detector: LandmarkDetector,
                        progress=None) -> tuple[dict[str, np.ndarray], dict[str, dict]]:
    """Landmarks (T, 68, 2) and mouth appearance of every video (uid -> path)."""
    landmarks, looks = {}, {}
    for uid, path in sorted(paths.items()):
        landmarks[uid], looks[uid] = measured_clip(media.iter_frames(path), detector)
        if progress:
            progress.step()
    return landmarks, looks


def real_and_reencoded_landmarks(paths: dict[str, Path], reencoded: list[Path], *, detector: LandmarkDetector,
                                 progress=None) -> tuple[tuple[dict, dict], tuple[dict, dict]]:
    """:func:`landmarks_of_videos` of every video (uid -> path), and of the same utterances' clips
    through the renders' encoder (``reencoded``: ``<uid>.mp4``, the Turing stage's real clips, whose
    video is that of the frames through :func:`..render.encode.write_mp4`); ``progress`` steps
    once per clip, 2 x len(paths) in all."""
    encoded = {Path(p).stem: Path(p) for p in reencoded}
    return (landmarks_of_videos(paths, detector, progress),
            landmarks_of_videos({uid: encoded[uid] for uid in paths}, detector, progress))


def save(path: Path, landmarks: dict[str, np.ndarray]) -> None:
    """Write landmarks (uid -> (T, 68, 2)) as .npz, atomically."""
    write_npz(path, compressed=True, **landmarks)


def load(path: Path) -> dict[str, np.ndarray]:
    z = np.load(path)
    return {k: z[k] for k in z.files}


def save_appearance(path: Path, looks: dict[str, dict[str, np.ndarray]]) -> None:
    """Write mouth appearance (uid -> measure -> array) as .npz (keys ``<uid>.<measure>``), atomically."""
    write_npz(path, compressed=True, **{f"{uid}.{k}": v for uid, m in looks.items() for k, v in m.items()})


def save_measured(landmarks_path: Path, appearance_path: Path, landmarks: dict, looks: dict) -> None:
    """:func:`save` the landmarks and :func:`save_appearance` the appearance of a clip set."""
    save(landmarks_path, landmarks)
    save_appearance(appearance_path, looks)


def load_appearance(path: Path) -> dict[str, dict[str, np.ndarray]]:
    """:func:`save_appearance`'s file as uid -> measure -> array."""
    out: dict[str, dict[str, np.ndarray]] = {}
    with np.load(path) as z:
        for key in z.files:
            uid, measure = key.rsplit(".", 1)
            out.setdefault(uid, {})[measure] = z[key]
    return out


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


def clip_paths(videos: list[Path] | Path) -> dict[str, Path]:
    """uid -> video of a clip set given as mp4 files, or as one folder of them (the renders from
    audio and the held-out ones), alone or in a list."""
    videos = [Path(videos)] if isinstance(videos, (str, Path)) else [Path(p) for p in videos]
    if len(videos) == 1 and videos[0].is_dir():
        videos = sorted(videos[0].glob("*.mp4"))
    return {p.stem: p for p in videos}


def real_clip_paths(ingest_dirs: list[Path]) -> dict[str, Path]:
    """uid -> the video of each ingested utterance."""
    return {d.name: d.frames for d in map(IngestedUtterance, ingest_dirs)}


def appearance_table(real: dict, sets: dict[str, dict[str, dict]], background: dict | None) -> tuple[dict, dict]:
    """Per setting and clip kind, the mouth-appearance rows (:func:`.appearance.compare`) and their
    summaries; ``sets``: setting -> {kind: appearance per uid}. Floors added per setting: ``frozen``
    (the real clip's first frame held) and ``shuffled`` (another utterance's default render). From
    audio the renders' lip colour is compared with the ``background`` clip's (its footage's lighting)."""
    rows, summaries = {}, {}
    for setting, kinds in sets.items():
        uids = sorted(kinds["default"])
        if not uids:
            continue
        kinds = {**kinds, "frozen": {u: appearance.frozen(real[u]) for u in uids},
                 "shuffled": {u: kinds["default"][w] for u, w in zip(uids, uids[1:] + uids[:1])}}
        colour = background if setting == "from_audio" else None
        rows[setting] = {kind: [{"utterance": u, **appearance.compare(real[u], looks[u], None if kind == "reencoded"
                                                                         else colour)}
                                for u in sorted(looks)] for kind, looks in kinds.items()}
        summaries[setting] = {kind: appearance.summary(r) for kind, r in rows[setting].items()}
    return rows, summaries


def evaluate_sets(landmarks: dict[str, Path], looks: dict[str, Path], methods: tuple, *, max_lag: int,
                  background: str | None, table_out: Path, metrics_out: Path) -> tuple[dict, dict]:
    """The lip-sync table (Markdown) and ``metrics/lipsync.json`` from the landmark and appearance
    files of the sets ``real``, ``reencoded``, ``heldout_<method>`` and ``from_audio_<method>``
    (``background``: the utterance the renders from audio lie on). Returns the real landmarks and,
    per setting, the landmarks of each kind (for the figure)."""
    real_lm, reencoded_lm = load(landmarks["real"]), load(landmarks["reencoded"])
    real_look, reencoded_look = load_appearance(looks["real"]), load_appearance(looks["reencoded"])
    sets, look_sets = {}, {}
    for setting in ("heldout", "from_audio"):
        by_method = {m: load(landmarks[f"{setting}_{m}"]) for m in methods}
        sets[setting] = {"reencoded": {u: reencoded_lm[u] for u in by_method["default"]}, **by_method}
        looked = {m: load_appearance(looks[f"{setting}_{m}"]) for m in methods}
        look_sets[setting] = {"reencoded": {u: reencoded_look[u] for u in looked["default"]}, **looked}
    rows, summaries = table(real_lm, sets, max_lag)
    look_rows, look_summaries = appearance_table(real_look, look_sets, real_look.get(background))
    order = ["reencoded", "thesis", "default", "frozen", "shuffled"]
    text = ("Lip sync by dlib 68-point landmarks (faces normalised to an inter-ocular distance of 1 by a similarity "
            "on the eyes and nose). heldout: re-synthesis on the utterance's own frames; from_audio: rendered from "
            "its audio + transcript onto the background sequence.\n\n"
            + evaluation.markdown(summaries, order, NOTES)
            + "\nMouth appearance, from the same landmarks (speechmorph.lipsync.appearance): teeth recall = real frames "
              "showing teeth (> 2 % of the mouth) where the clip shows them too, precision the converse; teeth, "
              "sharpness (Laplacian variance over the mouth box) and frame-to-frame change as ratios clip / real; "
              "lip colour ΔE (CIELAB, lip ring) against the real clip (from audio: against the background "
              "utterance's own lips, whose lighting the footage has).\n\n"
            + appearance.markdown(look_summaries, order, NOTES | {"frozen": "the real clip's first frame held (floor)"}))
    write_text(table_out, text)
    write_json(metrics_out, {"max_lag": max_lag, "summary": summaries, "per_utterance": rows,
                             "appearance": {"summary": look_summaries, "per_utterance": look_rows}})
    return real_lm, sets
