"""Video and audio I/O through PyAV (FFmpeg): decoding corpora, lossless FFV1 videos, WAV.

Frames are uint8 RGB arrays shaped (T, H, W, 3). Audio is float32 shaped
(channels, samples) in [-1, 1].
"""

from __future__ import annotations

import wave
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Iterable, Iterator

import av
import numpy as np

from .atomic import atomic_file
from .errors import InputError

#: Lossless codec of the stabilized regions: FFV1 on 8-bit RGB in Matroska (~75 MB per
#: minute of whole 360x288 GRID frames, measured; raw arrays would take 466 MB).
CACHE_CODEC = "ffv1"
CACHE_PIX_FMT = "bgr0"


@dataclass
class Clip:
    """A decoded audiovisual clip.

    Attributes
    ----------
    frames : (T, H, W, 3) uint8 RGB
    fps : float, frames per second (from the stream's average rate)
    audio : (C, N) float32 in [-1, 1], at ``audio_rate``
    audio_rate : int, samples per second
    declared_s : the video's duration in seconds as the file's headers declare it (the video
        stream's duration or frame count, else the container's), None when they declare none;
        decoding fewer frames than that means the file was cut short
    declared_by : which header gave ``declared_s``: ``"stream"`` or ``"container"``
    """

    frames: np.ndarray
    fps: float
    audio: np.ndarray
    audio_rate: int
    declared_s: float | None = None
    declared_by: str | None = None

    @property
    def duration(self) -> float:
        """Video duration in seconds (frames / fps)."""
        return len(self.frames) / self.fps

    @property
    def audio_duration(self) -> float:
        return self.audio.shape[1] / self.audio_rate


def _open(path: Path):
    if not path.exists():
        raise InputError(path, "file does not exist")
    if path.stat().st_size == 0:
        raise InputError(path, "file is empty")
    try:
        return av.open(str(path))
    except av.FFmpegError as err:
        raise InputError(path, f"unreadable video: {err}") from err


def decode_clip(path: str | Path) -> Clip:
    """Decode all video frames and the first audio stream of ``path``.

    Raises
    ------
    InputError
        The file is missing, empty, unreadable, has no video or no audio
        stream, has no frames, or fails to decode part-way (truncated).
    """
    path = Path(path)
    with _open(path) as container:
        if not container.streams.video:
            raise InputError(path, "no video stream")
        if not container.streams.audio:
            raise InputError(path, "no audio stream")
        vstream = container.streams.video[0]
        rate = vstream.average_rate or vstream.guessed_rate
        if not rate:
            raise InputError(path, "video stream declares no frame rate")
        declared_s, declared_by = _declared_duration(container, vstream, float(Fraction(rate)))
        frames = []
        try:
            for frame in container.decode(video=0):
                frames.append(frame.to_ndarray(format="rgb24"))
        except av.FFmpegError as err:
            raise InputError(path,
                             f"video decoding failed after {len(frames)} frames (truncated or corrupt): {err}") from err
    if not frames:
        raise InputError(path, "video stream has no frames")
    audio, audio_rate = _decode_audio(path)
    return Clip(np.stack(frames), float(Fraction(rate)), audio, audio_rate, declared_s, declared_by)


def _declared_duration(container, vstream, fps: float) -> tuple[float | None, str | None]:
    """The video's duration (s) in the file's headers and which header says it (see :class:`Clip`).
    A container whose duration FFmpeg estimates from the file size (MPEG-PS) is no evidence of a
    cut: a cut file's estimate shrinks with it, so a cut GRID .mpg is found by its alignment."""
    if vstream.frames:
        return vstream.frames / fps, "stream"
    if vstream.duration and vstream.time_base:
        return float(vstream.duration * vstream.time_base), "stream"
    if container.duration and container.format.name == "matroska,webm":     # Matroska's Duration element
        return container.duration / av.time_base, "container"
    return None, None


def _decode_audio(path: Path, rate: int | None = None, layout: str | None = None) -> tuple[np.ndarray, int]:
    """Decode the first audio stream as float32 (C, N), resampled when ``rate``/``layout`` are given."""
    chunks = []
    with _open(path) as container:
        stream = container.streams.audio[0]
        out_rate = rate or stream.rate
        out_layout = layout or stream.layout.name
        resampler = av.AudioResampler(format="fltp", layout=out_layout, rate=out_rate)
        try:
            for frame in container.decode(audio=0):
                chunks.extend(f.to_ndarray() for f in resampler.resample(frame))
            chunks.extend(f.to_ndarray() for f in resampler.resample(None))
        except av.FFmpegError as err:
            raise InputError(path, f"audio decoding failed (truncated or corrupt): {err}") from err
    if not chunks:
        raise InputError(path, "audio stream has no samples")
    return np.concatenate(chunks, axis=1).astype(np.float32), int(out_rate)


def to_mono_16k(path: str | Path) -> np.ndarray:
    """The first audio stream of ``path`` at 16 kHz (FFmpeg's resampler), channels averaged; float32 (N,)."""
    audio, _ = _decode_audio(Path(path), rate=16000)
    return audio.mean(axis=0)


def write_video(path: str | Path, frames: Iterable[np.ndarray], *, fps: float, size: tuple[int, int],
                audio: np.ndarray | None = None, audio_rate: int | None = None,
                keyframe_interval: int | None = None) -> None:
    """Write uint8 RGB frames losslessly (FFV1 in Matroska), with optional PCM audio, atomically;
    the same frames always give the same bytes.

    Parameters
    ----------
    frames : iterable of (H, W, 3) uint8 RGB
    fps : frames per second
    size : (height, width) of every frame
    audio : (C, N) float32 in [-1, 1], optional; stored as 16-bit PCM
    keyframe_interval : frames from one keyframe to the next (None: FFV1's 12); 1 makes every frame
        a keyframe, so that :func:`frames_at` decodes only the frames asked for (5 % larger files)
    """
    height, width = size
    # bitexact: no random segment id or library version in the file, so equal frames give equal bytes
    with atomic_file(path) as tmp, av.open(str(tmp), "w", format="matroska", options={"fflags": "+bitexact"}) as out:
        vs = out.add_stream(CACHE_CODEC, rate=Fraction(fps).limit_denominator(1001))
        vs.width, vs.height, vs.pix_fmt = width, height, CACHE_PIX_FMT
        if keyframe_interval is not None:
            vs.gop_size = keyframe_interval
        astream = None
        if audio is not None:
            layout = "mono" if audio.shape[0] == 1 else "stereo"
            astream = out.add_stream("pcm_s16le", rate=audio_rate, layout=layout)
        for img in frames:
            if img.shape != (height, width, 3) or img.dtype != np.uint8:
                raise ValueError(f"frame of shape {img.shape} {img.dtype}, expected {(height, width, 3)} uint8")
            for packet in vs.encode(av.VideoFrame.from_ndarray(img, format="rgb24")):
                out.mux(packet)
        for packet in vs.encode():
            out.mux(packet)
        if astream is not None:
            pcm = np.clip(np.round(audio.T * 32767), -32768, 32767).astype(np.int16)
            for start in range(0, len(pcm), 1024):
                block = np.ascontiguousarray(pcm[start:start + 1024]).reshape(1, -1)
                frame = av.AudioFrame.from_ndarray(block, format="s16", layout=astream.layout.name)
                frame.rate = audio_rate
                for packet in astream.encode(frame):
                    out.mux(packet)
            for packet in astream.encode():
                out.mux(packet)


def frame_at(path: str | Path, index: int) -> np.ndarray:
    """Frame ``index`` (0-based) of a video file, (H, W, 3) uint8 RGB (see :func:`frames_at`)."""
    found = frames_at(path, [index])
    if index not in found:
        raise InputError(path, f"has no frame {index}")
    return found[index]


def frames_at(path: str | Path, indices: Iterable[int]) -> dict[int, np.ndarray]:
    """The frames ``indices`` (0-based, display order) of a video file that exist, {index: (H, W, 3)
    uint8 RGB}. Where packets come in display order (FFV1 as :func:`write_video` writes it: a
    keyframe every 12 frames, no reordering), only the packets from the keyframe before each
    wanted frame up to it are decoded; otherwise (MPEG with B-frames, as GRID's) the video is
    decoded up to the last wanted frame."""
    want = set(indices)
    path = Path(path)
    out: dict[int, np.ndarray] = {}
    with _open(path) as container:
        stream = container.streams.video[0]
        packets = [p for p in container.demux(stream) if p.size]
        pts = [p.pts for p in packets]
        if None in pts or any(a >= b for a, b in zip(pts, pts[1:])):        # reordered: decode in turn
            for i, frame in enumerate(iter_frames(path)):
                if i in want:
                    out[i] = frame
                if i >= max(want, default=-1):
                    break
            return out
        index_of = {t: i for i, t in enumerate(pts)}
        keyframes = [i for i, p in enumerate(packets) if p.is_keyframe]
        needed = set()
        for i in want:
            if 0 <= i < len(packets):
                needed.update(range(max(k for k in keyframes if k <= i), i + 1))
        decoder = stream.codec_context
        decoded = (f for j in [*sorted(needed), None] for f in decoder.decode(None if j is None else packets[j]))
        for frame in decoded:                                          # None: the decoder's last frames
            if index_of[frame.pts] in want:
                out[index_of[frame.pts]] = frame.to_ndarray(format="rgb24")
    return out


def iter_frames(path: str | Path, every: int = 1) -> Iterator[np.ndarray]:
    """Yield the (H, W, 3) uint8 RGB frames of a video file one at a time: frames 0, ``every``,
    2 ``every``, ... (the others are decoded but not converted)."""
    path = Path(path)
    with _open(path) as container:
        for i, frame in enumerate(container.decode(video=0)):
            if i % every == 0:
                yield frame.to_ndarray(format="rgb24")


def read_frames(path: str | Path) -> np.ndarray:
    """All frames of a video file as (T, H, W, 3) uint8 RGB."""
    return np.stack(list(iter_frames(path)))


def write_wav(path: str | Path, audio: np.ndarray, rate: int) -> None:
    """Write float audio, (N,) or (C, N) in [-1, 1], as 16-bit PCM WAV, atomically."""
    audio = np.atleast_2d(audio)
    pcm = np.clip(np.round(audio.T * 32767), -32768, 32767).astype("<i2")
    with atomic_file(path) as tmp, wave.open(str(tmp), "wb") as w:
        w.setnchannels(audio.shape[0])
        w.setsampwidth(2)
        w.setframerate(int(rate))
        w.writeframes(pcm.tobytes())


def read_wav(path: str | Path) -> tuple[np.ndarray, int]:
    """Read a 16-bit PCM WAV as float32 (C, N) in [-1, 1] and its sample rate; an InputError
    names the file when it is not one, or is truncated."""
    try:
        with wave.open(str(path), "rb") as w:
            n, c, rate, width = w.getnframes(), w.getnchannels(), w.getframerate(), w.getsampwidth()
            raw = w.readframes(n)
    except (wave.Error, EOFError) as err:
        raise InputError(path, f"not a PCM WAV file ({err})") from err
    if width != 2:
        raise InputError(path, f"{8 * width}-bit samples; expected 16-bit PCM")
    if len(raw) != n * c * 2:
        raise InputError(path, f"truncated: the header says {n} samples, the file holds {len(raw) // (2 * c)}")
    data = np.frombuffer(raw, dtype="<i2").reshape(n, c)
    return (data.T.astype(np.float32) / 32767.0), rate
