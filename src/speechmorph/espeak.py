"""Speech and phonemes from eSpeak NG (the ``espeak-ng`` program, Debian's package; ``make
espeak`` installs it).

:func:`speak` writes a sentence as 16 kHz mono 16-bit PCM (eSpeak writes 22,050 Hz, which the
aligner cannot use; FFmpeg's resampler converts it); :func:`phonemes` gives a word's phonemes
in eSpeak's ASCII mnemonics (``espeak-ng -x``), which :mod:`speechmorph.align.arpabet` maps to the dictionary's
phone set.
"""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from functools import lru_cache
from pathlib import Path

import numpy as np

from . import media

PROGRAM = "espeak-ng"
#: Words per minute eSpeak speaks at by default.
DEFAULT_RATE = 160


class SpeechError(RuntimeError):
    """eSpeak NG is missing, or cannot speak the request (the message says which and why)."""


def _run(args: list[str], text: str | None = None) -> str:
    if shutil.which(PROGRAM) is None:
        raise SpeechError(f"{PROGRAM} is not installed: run `make espeak` (apt-get install espeak-ng)")
    proc = subprocess.run([PROGRAM, *args], input=text, capture_output=True, text=True, timeout=120)
    if proc.returncode != 0:
        raise SpeechError(f"{PROGRAM} {' '.join(args[:4])}: {proc.stderr.strip() or f'exit {proc.returncode}'}")
    return proc.stdout


@lru_cache(maxsize=1)
def voices() -> frozenset[str]:
    """The voices eSpeak NG has: language codes (``en-us``) and voice names, lower case."""
    names = set()
    for line in _run(["--voices"]).splitlines()[1:]:
        cols = line.split()
        if len(cols) >= 4:
            names |= {cols[1].lower(), cols[3].lower(), cols[4].lower() if len(cols) > 4 else cols[1].lower()}
    return frozenset(names)


def check_voice(voice: str) -> None:
    """Raise SpeechError unless eSpeak NG has ``voice``."""
    if voice.lower() not in voices():
        english = sorted(v for v in voices() if v.startswith("en"))
        raise SpeechError(f"eSpeak NG has no voice {voice!r}; English voices: {', '.join(english)}")


def speak(text: str, out: Path, *, voice: str, rate: int = DEFAULT_RATE) -> float:
    """Speak ``text`` with ``voice`` at ``rate`` words per minute into ``out`` (16 kHz mono 16-bit
    wav, written atomically); returns its duration in seconds."""
    if not text.strip():
        raise SpeechError("empty text: nothing to say")
    check_voice(voice)
    with tempfile.TemporaryDirectory() as tmp:
        raw = Path(tmp) / "espeak.wav"
        _run(["-v", voice, "-s", str(int(rate)), "-w", str(raw), "--stdin"], text)
        audio = media.to_mono_16k(raw)
    if not np.abs(audio).max(initial=0) > 0:
        raise SpeechError(f"eSpeak NG produced silence for {text!r}")
    media.write_wav(out, audio[None], 16000)
    return len(audio) / 16000


def phonemes(words: list[str], *, voice: str) -> dict[str, list[str]]:
    """eSpeak's phonemes of each word (spoken alone), ``{word: ["h", "@", "l", "'oU"]}`` with
    stress marks kept on the phoneme they precede."""
    check_voice(voice)
    lines = [line.strip() for line in _run(["-v", voice, "-q", "-x", "--sep=_"], "\n".join(words)).splitlines()]
    lines = [line for line in lines if line]
    if len(lines) != len(words):
        raise SpeechError(f"eSpeak NG gave {len(lines)} phoneme lines for {len(words)} words")
    return {w: [p for p in line.replace(" ", "_").split("_") if p] for w, line in zip(words, lines)}
