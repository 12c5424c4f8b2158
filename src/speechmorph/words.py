"""Transcript words as the pronunciation dictionary spells them.

Unicode NFKD with the accents folded ("naïve" -> "naive"), lower case, and everything but
letters, digits and apostrophes dropped; :func:`dropped_symbols` names what was dropped beyond
ordinary punctuation, for a warning.
"""

from __future__ import annotations

import re
import unicodedata

_WORD = re.compile(r"[^a-z0-9']+")
#: Punctuation a transcript may hold without a warning (it separates or ends words).
PUNCTUATION = set(".,;:!?\"()[]-–—/&’‘“”")


def _folded(transcript: str) -> str:
    """NFKD with the combining marks (accents) removed, lower case; ’ read as an apostrophe."""
    decomposed = unicodedata.normalize("NFKD", transcript.replace("’", "'"))
    return "".join(c for c in decomposed if not unicodedata.combining(c)).lower()


def normalise(transcript: str) -> list[str]:
    """Words of a transcript as the dictionary spells them: accents folded, lower case,
    everything but a-z, 0-9 and apostrophes dropped (see the module text)."""
    return [w for w in (_WORD.sub("", t) for t in _folded(transcript).split()) if w]


def dropped_symbols(transcript: str) -> list[str]:
    """The characters :func:`normalise` drops that are not ordinary punctuation (symbols, emoji,
    letters of other scripts), in order of appearance, each once."""
    kept = set("abcdefghijklmnopqrstuvwxyz0123456789'") | PUNCTUATION
    return list(dict.fromkeys(c for c in _folded(transcript) if not c.isspace() and c not in kept))
