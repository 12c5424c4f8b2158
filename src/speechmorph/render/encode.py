"""Browser-playable mp4 (H.264 video, AAC audio, moov atom first) with PyAV."""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path
from typing import Iterable

import av
import numpy as np

from ..atomic import atomic_file


def write_mp4(path: str | Path, frames: Iterable[np.ndarray], *, fps: float, size: tuple[int, int],
              audio: np.ndarray | None = None, audio_rate: int | None = None, crf: int = 18) -> int:
    """Write (H, W, 3) uint8 RGB ``frames`` as H.264 (yuv420p, even sizes) with optional
    ``audio`` (C, N) float32 in [-1, 1] as AAC; atomically; the same input gives the same bytes.
    Returns the frame count."""
    height, width = size
    if height % 2 or width % 2:
        raise ValueError(f"H.264 in yuv420p needs an even frame size, got {width}x{height}")
    n = 0
    with atomic_file(path) as tmp, av.open(str(tmp), "w", format="mp4",
                                           options={"movflags": "faststart"}) as out:
        # The same frames give the same bytes only with one thread and without x264's macroblock-tree
        # rate control: with it, encodes of the same frames in one process differed (3 of 8, 200x240).
        vs = out.add_stream("libx264", rate=Fraction(fps).limit_denominator(1001),
                            options={"crf": str(crf), "preset": "veryfast", "threads": "1", "x264-params": "mbtree=0"})
        vs.width, vs.height, vs.pix_fmt = width, height, "yuv420p"
        astream = None
        if audio is not None:
            astream = out.add_stream("aac", rate=audio_rate, layout="mono" if audio.shape[0] == 1 else "stereo")
        for img in frames:
            if img.shape != (height, width, 3) or img.dtype != np.uint8:
                raise ValueError(f"frame of shape {img.shape} {img.dtype}, expected {(height, width, 3)} uint8")
            for packet in vs.encode(av.VideoFrame.from_ndarray(img, format="rgb24")):
                out.mux(packet)
            n += 1
        for packet in vs.encode():
            out.mux(packet)
        if astream is not None:
            samples = np.ascontiguousarray(audio.astype(np.float32))
            step = 1024
            for start in range(0, samples.shape[1], step):
                frame = av.AudioFrame.from_ndarray(np.ascontiguousarray(samples[:, start:start + step]), format="fltp",
                                                   layout=astream.layout.name)
                frame.rate = audio_rate
                for packet in astream.encode(frame):
                    out.mux(packet)
            for packet in astream.encode():
                out.mux(packet)
    return n
