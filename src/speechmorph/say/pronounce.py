"""Pronunciations of any English word: the CMU dictionary's, else eSpeak NG's phonemes in ARPAbet."""

from __future__ import annotations

from pathlib import Path

from ..atomic import write_text
from ..align.pronunciations import espeak_pronunciations, normalise


def missing_pronunciations(text: str, known, *, voice: str) -> dict[str, str]:
    """``{word: "PH ON ES"}`` for the words of ``text`` that ``known(word)`` (the aligner's
    dictionary) lacks, from eSpeak. Raises ValueError when ``text`` has no word."""
    words = normalise(text)
    if not words:
        raise ValueError(f"no pronounceable word in {text!r}")
    unknown = [w for w in dict.fromkeys(words) if not known(w)]
    if not unknown:
        return {}
    return espeak_pronunciations(unknown, voice=voice)


def write_dictionary(path: Path, entries: dict[str, str], extra: Path | None = None) -> None:
    """A pronunciation file (``word PH ON ES`` per line) of ``entries`` after the lines of ``extra``
    (the user's ``align.dictionary_extra``), for :func:`speechmorph.align.stage.load_aligner`."""
    lines = [line for line in Path(extra).read_text().splitlines()] if extra else []
    lines += [f"{w} {p}" for w, p in sorted(entries.items())]
    write_text(path, "\n".join(lines) + "\n")
