"""Pronunciations: the CMU dictionary shipped with pocketsphinx, a user file for other words,
and eSpeak NG's pronunciations (in ARPAbet) for words neither has. Transcripts are split into
words by :func:`speechmorph.words.normalise`."""

from __future__ import annotations

import re
from collections import defaultdict
from pathlib import Path

from .. import espeak
from ..errors import InputError
from ..words import normalise
from .arpabet import to_arpabet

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


def espeak_pronunciations(words: list[str], *, voice: str = "en-us") -> dict[str, str]:
    """``{word: "PH ON ES"}``: eSpeak NG's pronunciation of each word, mapped to the dictionary's
    ARPAbet (:mod:`.arpabet`); a word with a phoneme the map lacks is left out. Raises
    :class:`speechmorph.espeak.SpeechError` when eSpeak NG is missing or has no such voice."""
    if not words:
        return {}
    out = {}
    for word, phonemes in espeak.phonemes(list(words), voice=voice).items():
        try:
            phones = to_arpabet(phonemes)
        except ValueError:
            continue
        if phones:
            out[word] = " ".join(phones)
    return out
