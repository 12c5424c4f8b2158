"""Inputs for rendering new utterances: a phone alignment (Praat TextGrid with a ``phones``
tier, optionally with ``<name>.wav`` beside it), or audio with a transcript (``<name>.wav``
and ``<name>.txt``, aligned with the align stage's pocketsphinx aligner); and the background
sequence they are composited onto.

A folder named by ``render.inputs`` may hold any number of these; each ``<name>`` renders
to ``results/<corpus>/render/novel/<name>.mp4``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import media
from ..alignment import read_textgrid
from ..errors import InputError
from ..align.aligner import AlignmentFailed, frame_phones
from ..align.pronunciations import normalise
from ..align.stage import load_aligner


#: Audio shorter than this per transcript word cannot be that transcript.
MIN_SECONDS_PER_WORD = 0.1


def phones_of(folder: Path, *, name: str, fps: float,
              dictionary_extra: str | None = None) -> tuple[list[str], tuple | None]:
    """The frame phones of input ``name`` and its audio ((C, N) float32, rate) if it has any."""
    folder = Path(folder)
    wav = folder / f"{name}.wav"
    audio = media.read_wav(wav) if wav.is_file() else None
    grid = folder / f"{name}.TextGrid"
    if grid.is_file():
        tiers, duration = read_textgrid(grid)
        if "phones" not in tiers:
            raise ValueError(f"{grid}: no 'phones' tier (tiers: {', '.join(tiers)})")
        phones = tiers["phones"]
    else:
        return phones_from_audio(wav, transcript=(folder / f"{name}.txt").read_text(), fps=fps,
                                 dictionary_extra=dictionary_extra,
                                 transcript_file=folder / f"{name}.txt"), audio
    n = int(round(duration * fps))
    if n < 1:
        raise ValueError(f"{grid}: shorter than one frame")
    return frame_phones(phones, n, fps), audio


def phones_from_audio(wav: Path, *, transcript: str, fps: float, dictionary_extra: str | None = None,
                      transcript_file: Path | None = None, aligner=None, dither: float = 0.0) -> list[str]:
    """Frame phones of audio ``wav`` with its ``transcript``, force-aligned by pocketsphinx as
    the align stage does (``aligner``: a loaded one to reuse, else one is loaded; ``dither``: the
    standard deviation of seeded white noise added to the audio for the alignment only)."""
    words = normalise(transcript)
    if not words:
        raise ValueError(f"{transcript_file or wav}: empty transcript")
    aligner = aligner or load_aligner(dictionary_extra)
    unknown = [w for w in dict.fromkeys(words) if not aligner.knows(w)]
    if unknown:
        raise InputError(transcript_file or wav, f"no pronunciation for {', '.join(map(repr, unknown))}: add them to "
                         "the file named by align.dictionary_extra ('word PH ON ES' per line), or say the text with "
                         "`speechmorph say` / render.say, which pronounce such words with eSpeak NG")
    audio = media.to_mono_16k(wav)
    seconds = len(audio) / 16000
    if not np.abs(audio).max(initial=0) > 1e-4:
        raise InputError(wav, "the audio is silent")
    if seconds < MIN_SECONDS_PER_WORD * len(words):
        raise InputError(wav, f"{seconds:.2f} s of audio for {len(words)} words: too short for its transcript")
    if dither:
        audio = audio + (dither * np.random.default_rng(0).standard_normal(len(audio))).astype(np.float32)
    try:
        _, phones = aligner.align(audio, words)
    except AlignmentFailed as err:
        raise InputError(wav, f"the aligner could not align it to its transcript ({err})") from err
    n = int(round(phones[-1].end * fps))
    if n < 1:
        raise ValueError(f"{wav}: shorter than one frame")
    return frame_phones(phones, n, fps)


def ping_pong(count: int, length: int) -> np.ndarray:
    """Indices into a background of ``count`` frames covering ``length`` frames, playing it
    forwards then backwards (the head and eye motion stays continuous at the turns)."""
    if count == 1:
        return np.zeros(length, int)
    cycle = np.r_[np.arange(count), np.arange(count - 2, 0, -1)]
    return np.resize(cycle, length)
