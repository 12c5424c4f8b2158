"""The reference frame of a corpus: a neutral, closed-mouth frame that stabilization aligns to.

Rule: among frames labelled silence by the alignment (the talker at rest, mouth
closed, before and after speaking), sampled evenly across the corpus, the one
closest (mean squared grey-level difference at quarter resolution) to the
per-pixel median of them all: the most typical resting face.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from ..media import frame_at, frames_at

SCALE = 0.25


def silence_frames(frame_phones_tsv: str | Path) -> list[int]:
    """Indices of the frames labelled ``sil`` in a ``frame_phones.tsv``."""
    rows = Path(frame_phones_tsv).read_text().splitlines()[1:]
    return [int(r.split("\t")[0]) for r in rows if r.split("\t")[2] == "sil"]


def _small_grey(frame: np.ndarray) -> np.ndarray:
    g = cv2.cvtColor(frame, cv2.COLOR_RGB2GRAY).astype(np.float32)
    return cv2.resize(g, None, fx=SCALE, fy=SCALE, interpolation=cv2.INTER_AREA)


def choose_reference(candidates: list[tuple[str, Path, list[int]]], per_utterance: int = 3) -> tuple[str, int, np.ndarray]:
    """Pick the reference frame.

    Parameters
    ----------
    candidates : (utterance id, video path, silence frame indices) per utterance
    per_utterance : how many silence frames to sample from each (evenly spaced)

    Returns
    -------
    (utterance id, frame index, frame (H, W, 3) uint8)
    """
    keys, smalls = [], []
    for uid, path, sil in candidates:
        if not sil:
            continue
        pick = set(np.asarray(sil)[np.round(np.linspace(0, len(sil) - 1, min(per_utterance, len(sil)))).astype(int)].tolist())
        for i, frame in sorted(frames_at(path, pick).items()):
            keys.append((uid, i, path))
            smalls.append(_small_grey(frame))
    if not smalls:
        raise ValueError("no silence frame in the corpus: cannot choose a neutral reference frame")
    stack = np.stack(smalls)
    median = np.median(stack, axis=0)
    best = int(np.argmin(((stack - median) ** 2).mean(axis=(1, 2))))
    uid, index, path = keys[best]
    frame = frame_at(path, index)
    return uid, index, frame


def choose_corpus_reference(ingest_dirs: list[Path], align_dirs: list[Path]) -> dict:
    """The corpus' reference frame (``reference.json``: ``id``, ``frame``, ``rule``, ``candidates``)
    from the ingested and aligned utterances (pairwise, in the same order; skipped ones left out)."""
    from ..artifacts import Alignment, IngestedUtterance

    candidates = [(ingest.name, ingest.frames, silence_frames(aligned.frame_phones))
                  for ingest, aligned in zip(map(IngestedUtterance, ingest_dirs), map(Alignment, align_dirs))
                  if aligned.ok]
    uid, frame, _ = choose_reference(candidates)
    return {"id": uid, "frame": frame, "rule": "silence frame closest to the median silence frame"}
