"""A real utterance's own audio and its clip through the renders' encoder: light imports only (media
and the encoder), so that the one-clip jobs start fast."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import media
from ..artifacts import IngestedUtterance
from .encode import write_mp4


def audio_of(ingest_dir: Path) -> tuple[np.ndarray, int]:
    """The utterance's original audio (C, N) float32 and rate."""
    samples, rate = media.read_wav(IngestedUtterance(ingest_dir).audio_orig)
    return samples, rate


def encode_real_clip(ingest_dir: Path, out: Path) -> int:
    """A real utterance re-encoded exactly as the synthetic clips are (H.264 + AAC, the same
    settings), so that compression gives no cue; returns the frame count."""
    ingest = IngestedUtterance(ingest_dir)
    if not ingest.ok:
        raise ValueError(f"{ingest.path}: utterance {ingest.name} was skipped at ingest, it has no real clip")
    frames = media.read_frames(ingest.frames)
    samples, rate = audio_of(ingest.path)
    return write_mp4(out, iter(frames), fps=ingest.record["fps"], size=frames.shape[1:3], audio=samples,
                     audio_rate=rate)
