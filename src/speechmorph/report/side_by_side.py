"""Side-by-side videos: the real clip and renders of the same utterance next to each other."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from .. import media
from ..render.encode import write_mp4


def labelled(frame: np.ndarray, label: str) -> np.ndarray:
    """``frame`` (H, W, 3) uint8 with ``label`` written in its top-left corner."""
    out = np.ascontiguousarray(frame).copy()
    cv2.putText(out, label, (6, 18), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 3, cv2.LINE_AA)
    cv2.putText(out, label, (6, 18), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255), 1, cv2.LINE_AA)
    return out


def side_by_side(videos: list[tuple[str, Path]], *, out: Path, fps: float, audio: tuple[np.ndarray, int] | None) -> int:
    """Write the (label, video) clips next to each other, left to right, cut to the shortest, as
    H.264 + AAC ``out``; returns the frame count."""
    clips = [(label, media.read_frames(path)) for label, path in videos]
    n = min(len(f) for _, f in clips)
    h, w = clips[0][1].shape[1:3]
    frames = (np.hstack([labelled(f[t], label) for label, f in clips]) for t in range(n))
    samples, rate = audio if audio is not None else (None, None)
    return write_mp4(out, frames, fps=fps, size=(h, w * len(clips)), audio=samples, audio_rate=rate)
