"""Decode one utterance, check it, and write its ingest folder.

The frames are not copied: later stages decode them from the corpus' own video where they need
them (the record's ``video``; decoding again gives the same frames bit for bit, and GRID's MPEG
decodes 3.5x faster than the lossless FFV1 cache this replaced, which took 1.1 GB for 15 minutes).
Per utterance the ingest folder ``<out>/`` holds

- ``audio_16k.wav``: 16 kHz mono 16-bit PCM, for the aligner;
- ``audio_orig.wav``: the original audio (its rate and channels), for export;
- ``alignment.TextGrid``: the corpus' own alignment, when it ships one
  (GRID: a ``words`` tier; synthetic: ``words`` and ``phones`` tiers);
- ``record.json``: the utterance's manifest entry (see :func:`ingest`).

A skipped utterance's folder holds ``record.json`` alone, with ``status: skipped``
and the reason. The folder appears only once complete.
"""

from __future__ import annotations

import logging
from pathlib import Path

from .. import media
from ..alignment import Segment, read_grid_align, read_textgrid, words_of, write_textgrid
from ..artifacts import IngestedUtterance, path_from
from ..atomic import atomic_dir
from ..errors import InputError
from ..words import dropped_symbols, normalise
from .fetch import sha256
from .sources import SourceUtterance

log = logging.getLogger(__name__)

#: The video may end at most this many frame periods before the alignment does.
MAX_SHORTFALL_FRAMES = 2.0
#: Audio and video durations may differ by at most this much (s).
MAX_AV_MISMATCH_S = 0.25
FPS_TOLERANCE = 0.01


def _transcript_and_alignment(src: SourceUtterance) -> tuple[str, dict[str, list[Segment]] | None, float | None]:
    """The utterance's transcript, its shipped alignment tiers (or None) and the alignment's end (s)."""
    if src.transcript is not None and src.transcript.suffix == ".align":
        words = read_grid_align(src.transcript)
        text = " ".join(words_of(words))
        tiers, end = {"words": words}, words[-1].end
    else:
        try:
            text = " ".join(src.transcript.read_text().split())
        except (OSError, UnicodeDecodeError) as err:
            raise InputError(src.transcript, f"unreadable transcript: {err}") from err
        tiers, end = None, None
        if src.alignment is not None:
            tiers, end = read_textgrid(src.alignment)
            if not tiers:
                raise InputError(src.alignment, "TextGrid has no interval tier")
    if not text:
        raise InputError(src.transcript, "transcript is empty")
    return text, tiers, end


def _check_clip(src: SourceUtterance, clip: media.Clip, fps: float, alignment_end: float | None,
                min_frames: int = 1) -> None:
    if abs(clip.fps - fps) > FPS_TOLERANCE:
        raise InputError(src.video, f"frame rate {clip.fps:g} fps differs from the corpus' {fps:g} fps (corpus.fps)")

    if abs(clip.audio_duration - clip.duration) > MAX_AV_MISMATCH_S:
        raise InputError(src.video, f"audio lasts {clip.audio_duration:.2f} s but video {clip.duration:.2f} s "
                                    f"({len(clip.frames)} frames): truncated or out of sync")
    if clip.declared_s is not None:            # a container's duration may be its audio's: as long, give or take
        slack = MAX_SHORTFALL_FRAMES / fps if clip.declared_by == "stream" else MAX_AV_MISMATCH_S
        if clip.duration < clip.declared_s - slack:
            raise InputError(src.video, f"truncated: its {clip.declared_by} header declares {clip.declared_s:.2f} s "
                                        f"but only {len(clip.frames)} frames ({clip.duration:.2f} s) decode")
    if len(clip.frames) < min_frames:
        raise InputError(src.video, f"too short: {len(clip.frames)} frames, fewer than corpus.min_frames "
                                    f"({min_frames})")
    if alignment_end is not None and clip.duration < alignment_end - MAX_SHORTFALL_FRAMES / fps:
        raise InputError(src.video, f"truncated: the alignment runs to {alignment_end:.2f} s but the video "
                                    f"has {len(clip.frames)} frames ({clip.duration:.2f} s)")


def ingest(src: SourceUtterance, fps: float, out_dir: str | Path, *, min_frames: int = 1) -> dict:
    """Decode and check ``src``, then write its ingest folder ``out_dir``.

    Parameters
    ----------
    src : the utterance as found by :func:`speechmorph.corpus.sources.scan`
    fps : the corpus frame rate (``corpus.fps``); a clip at another rate is an error
    min_frames : a clip with fewer frames is an error (``corpus.min_frames``)

    Returns
    -------
    dict
        The record: ``id, status="ok", frames, fps, duration_s, height, width,
        audio_rate, audio_channels, audio_duration_s, transcript, source_video`` (as given),
        ``video`` (the same, relative to ``out_dir``), ``source_sha256`` (so that the record
        changes whenever the video does), ``has_alignment``, and ``dropped_symbols`` when the
        transcript holds characters its words leave out (logged as a warning).

    Raises
    ------
    InputError
        Any problem with the files, naming the file and the reason.
    """
    if src.problem:
        raise InputError(src.problem_path, src.problem)
    text, tiers, alignment_end = _transcript_and_alignment(src)
    if not normalise(text):
        raise InputError(src.transcript, f"no word in the transcript {text!r}")
    clip = media.decode_clip(src.video)
    _check_clip(src, clip, fps, alignment_end, min_frames)
    audio_16k = media.to_mono_16k(src.video)
    height, width = clip.frames.shape[1:3]
    record = {
        "id": src.uid,
        "status": "ok",
        "frames": int(len(clip.frames)),
        "fps": clip.fps,
        "duration_s": round(clip.duration, 6),
        "height": int(height),
        "width": int(width),
        "audio_rate": clip.audio_rate,
        "audio_channels": int(clip.audio.shape[0]),
        "audio_duration_s": round(clip.audio_duration, 6),
        "transcript": text,
        "source_video": str(src.video),
        "video": path_from(out_dir, src.video),
        "source_sha256": sha256(src.video),
        "has_alignment": tiers is not None,
    }
    dropped = dropped_symbols(text)
    if dropped:
        record["dropped_symbols"] = dropped
        log.warning("%s: the transcript's symbols %s are not words and are left out", src.transcript,
                    " ".join(map(repr, dropped)))
    with atomic_dir(out_dir) as tmp:
        out = IngestedUtterance(tmp)
        media.write_wav(out.audio_16k, audio_16k, 16000)
        media.write_wav(out.audio_orig, clip.audio, clip.audio_rate)
        if tiers is not None:
            write_textgrid(out.alignment, tiers, max(clip.duration, max(s[-1].end for s in tiers.values())))
        out.write_record(record)
    return record


def ingest_or_skip(src: SourceUtterance, *, fps: float, out_dir: str | Path, on_error: str,
                   min_frames: int = 1) -> dict:
    """:func:`ingest`, but with ``on_error == "skip"`` a bad utterance gets a skipped record instead of an error."""
    try:
        return ingest(src, fps, out_dir, min_frames=min_frames)
    except InputError as err:
        if on_error != "skip":
            raise
        log.warning("skipping %s: %s", src.uid, err)
        record = {"id": src.uid, "status": "skipped", "path": err.path, "reason": err.reason}
        with atomic_dir(out_dir) as tmp:
            IngestedUtterance(tmp).write_record(record)
        return record


def ingest_from_folder(uid: str, *, kind: str, root: str | Path, fps: float, out_dir: str | Path,
                       on_error: str, min_frames: int = 1) -> dict:
    """Find utterance ``uid`` among the sources of the corpus folder ``root`` (``kind``: ``grid``,
    ``folder``, or ``synthetic``: a folder of generated sources) and :func:`ingest_or_skip` it."""
    from .sources import scan

    by_id = {u.uid: u for u in scan("folder" if kind == "synthetic" else kind, root)}
    if uid not in by_id:
        raise InputError(root, f"no utterance {uid!r} in the corpus folder")
    return ingest_or_skip(by_id[uid], fps=fps, out_dir=out_dir, on_error=on_error, min_frames=min_frames)
