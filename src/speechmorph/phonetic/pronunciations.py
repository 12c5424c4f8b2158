"""Pronunciations: the CMU dictionary shipped with pocketsphinx, plus a user file for other words."""

from __future__ import annotations

import re
from collections import defaultdict
from pathlib import Path

from ..errors import InputError

_WORD = re.compile(r"[^a-z0-9']+")


def normalise(transcript: str) -> list[str]:
    """Words of a transcript as the dictionary spells them: lower case, punctuation dropped."""
    return [w for w in (_WORD.sub("", t) for t in transcript.lower().split()) if w]


def read_pronunciations(path: str | Path) -> dict[str, str]:
    """A pronunciation file: ``word PH1 PH2 ...`` per line (ARPAbet, CMU style), ``#`` comments.

    Returns ``{word: "PH1 PH2 ..."}`` with upper-case phones and stress digits removed.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(path, "pronunciation file (align.dictionary_extra) does not exist")
    out = {}
    for lineno, line in enumerate(path.read_text().splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        parts = line.split()
        if len(parts) < 2:
            raise InputError(path, f"line {lineno}: expected 'word PH ON ES', got {line!r}")
        out[parts[0].lower()] = " ".join(re.sub(r"\d", "", p).upper() for p in parts[1:])
    return out


def missing_words(transcripts: dict[str, str], known) -> dict[str, list[str]]:
    """Words of ``transcripts`` (``{utterance id: text}``) for which ``known(word)`` is false.

    Returns ``{word: [utterance ids]}``, sorted by word.
    """
    out: dict[str, list[str]] = defaultdict(list)
    for uid, text in transcripts.items():
        for w in dict.fromkeys(normalise(text)):
            if not known(w):
                out[w].append(uid)
    return dict(sorted(out.items()))


def oov_message(missing: dict[str, list[str]]) -> str:
    """One message naming every word without a pronunciation and the utterances that use it."""
    lines = [f"  {w!r}: {', '.join(ids[:8])}{' ...' if len(ids) > 8 else ''}" for w, ids in missing.items()]
    return (f"{len(missing)} word(s) have no pronunciation; add them to the file named by "
            f"align.dictionary_extra ('word PH ON ES' per line):\n" + "\n".join(lines))
