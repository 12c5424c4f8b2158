"""Time-aligned transcriptions: Praat TextGrids (words and phones tiers) and GRID ``.align`` files.

An alignment is a list of ``Segment(start, end, label)`` per tier, times in seconds.
Silence is labelled ``sil``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from praatio import textgrid

from .atomic import atomic_file
from .errors import InputError

SILENCE = "sil"
#: GRID ``.align`` times are in units of 1/25000 s.
GRID_TIME_UNIT = 1.0 / 25000.0
#: Labels that mark silence or short pauses in GRID alignments.
GRID_SILENCES = frozenset({"sil", "sp"})


@dataclass(frozen=True)
class Segment:
    """One labelled interval of a tier; times in seconds, ``start < end``."""

    start: float
    end: float
    label: str


def read_grid_align(path: str | Path) -> list[Segment]:
    """Read a GRID ``.align`` file (``start end word`` per line, 1/25000 s units).

    Silence and short-pause labels become ``sil``.
    """
    path = Path(path)
    segments = []
    try:
        lines = path.read_text().splitlines()
    except (OSError, UnicodeDecodeError) as err:
        raise InputError(path, f"unreadable alignment: {err}") from err
    for lineno, line in enumerate(lines, 1):
        if not line.strip():
            continue
        parts = line.split()
        try:
            start, end = int(parts[0]), int(parts[1])
            word = parts[2]
        except (IndexError, ValueError):
            raise InputError(path, f"line {lineno}: expected 'start end word', got {line!r}") from None
        if end <= start:
            raise InputError(path, f"line {lineno}: segment ends ({end}) before it starts ({start})")
        label = SILENCE if word in GRID_SILENCES else word.lower()
        segments.append(Segment(start * GRID_TIME_UNIT, end * GRID_TIME_UNIT, label))
    if not segments:
        raise InputError(path, "alignment has no segments")
    return segments


def words_of(segments: list[Segment]) -> list[str]:
    """The spoken words of a words tier, silences dropped."""
    return [s.label for s in segments if s.label != SILENCE]


def write_textgrid(path: str | Path, tiers: dict[str, list[Segment]], duration: float) -> None:
    """Write tiers (e.g. ``{"words": [...], "phones": [...]}``) as a Praat TextGrid, atomically.

    Gaps between segments are written as empty intervals; ``duration`` (s) is the
    TextGrid's end time.
    """
    tg = textgrid.Textgrid()
    for name, segments in tiers.items():
        entries = [(s.start, s.end, s.label) for s in segments]
        tg.addTier(textgrid.IntervalTier(name, entries, 0.0, duration))
    with atomic_file(path) as tmp:
        tg.save(str(tmp), format="long_textgrid", includeBlankSpaces=True, maxTimestamp=duration)


def read_textgrid(path: str | Path) -> tuple[dict[str, list[Segment]], float]:
    """Read every interval tier of a TextGrid; returns ``(tiers, duration_s)``.

    Empty intervals are dropped.
    """
    path = Path(path)
    try:
        tg = textgrid.openTextgrid(str(path), includeEmptyIntervals=False, reportingMode="silence")
    except Exception as err:  # praatio raises a variety of exception types on bad files
        raise InputError(path, f"unreadable TextGrid: {err}") from err
    tiers = {}
    for name in tg.tierNames:
        tier = tg.getTier(name)
        if isinstance(tier, textgrid.IntervalTier):
            tiers[name] = [Segment(float(e.start), float(e.end), e.label.strip()) for e in tier.entries]
    return tiers, float(tg.maxTimestamp)
