"""Phone inventory of the synthetic talker: articulatory targets, dynamics, durations, formants.

Articulatory parameters are dimensionless: ``jaw`` in [0, 1] (closed to wide
open), ``width`` in [-1, 1] (rounded/narrow to spread), ``protrusion`` in [0, 1].
``omega`` is the natural frequency (rad/s) of the articulator while the phone is
the target: stiff for closures and constrictions, slack for vowels and silence.
The values are plausible, not measured; what matters is that they differ per phone.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from pathlib import Path

import pocketsphinx


@dataclass(frozen=True)
class Phone:
    """Targets and acoustics of one phone.

    Attributes
    ----------
    jaw, width, protrusion : articulatory targets (see module doc)
    omega : natural frequency of the articulator towards this target (rad/s)
    duration : mean duration (s)
    formants : (F1, F2, F3) in Hz
    source : "voiced", "unvoiced", "mixed" (voiced fricative), "stop", "vstop" or "silence"
    """

    jaw: float
    width: float
    protrusion: float
    omega: float
    duration: float
    formants: tuple[float, float, float]
    source: str


def _p(jaw, width, protr, omega, dur, f1, f2, f3, source="voiced"):
    return Phone(jaw, width, protr, omega, dur, (f1, f2, f3), source)


PHONES: dict[str, Phone] = {
    "aa": _p(.85, .10, .0, 30, .12, 730, 1090, 2440),
    "ae": _p(.70, .40, .0, 30, .11, 660, 1720, 2410),
    "ah": _p(.55, .10, .0, 30, .08, 640, 1190, 2390),
    "ao": _p(.70, -.30, .4, 30, .12, 570, 840, 2410),
    "aw": _p(.70, -.20, .3, 28, .14, 700, 1200, 2500),
    "ay": _p(.65, .30, .0, 28, .14, 700, 1500, 2500),
    "eh": _p(.50, .35, .0, 30, .09, 530, 1840, 2480),
    "er": _p(.35, -.10, .3, 30, .10, 490, 1350, 1690),
    "ey": _p(.40, .45, .0, 30, .11, 480, 2000, 2600),
    "ih": _p(.30, .35, .0, 32, .07, 390, 1990, 2550),
    "iy": _p(.20, .60, .0, 32, .09, 270, 2290, 3010),
    "ow": _p(.50, -.50, .6, 28, .12, 500, 900, 2400),
    "oy": _p(.50, -.30, .5, 28, .14, 500, 1100, 2500),
    "uh": _p(.30, -.40, .5, 30, .08, 440, 1020, 2240),
    "uw": _p(.20, -.70, .8, 30, .10, 300, 870, 2240),
    "b": _p(.00, .00, .0, 70, .07, 250, 1000, 2300, "vstop"),
    "p": _p(.00, .00, .0, 70, .08, 250, 1000, 2300, "stop"),
    "m": _p(.00, .00, .0, 60, .07, 250, 1200, 2500),
    "f": _p(.10, .10, .0, 50, .09, 300, 1400, 2500, "unvoiced"),
    "v": _p(.10, .10, .0, 50, .07, 300, 1400, 2500, "mixed"),
    "th": _p(.15, .10, .0, 45, .09, 350, 1500, 2600, "unvoiced"),
    "dh": _p(.15, .10, .0, 45, .05, 350, 1500, 2600, "mixed"),
    "s": _p(.12, .30, .0, 45, .10, 300, 1700, 2700, "unvoiced"),
    "z": _p(.12, .30, .0, 45, .08, 300, 1700, 2700, "mixed"),
    "sh": _p(.15, -.20, .6, 45, .10, 300, 1800, 2500, "unvoiced"),
    "zh": _p(.15, -.20, .6, 45, .08, 300, 1800, 2500, "mixed"),
    "ch": _p(.15, -.20, .6, 50, .10, 300, 1800, 2500, "unvoiced"),
    "jh": _p(.15, -.20, .6, 50, .08, 300, 1800, 2500, "mixed"),
    "t": _p(.20, .20, .0, 50, .07, 300, 1700, 2600, "stop"),
    "d": _p(.20, .20, .0, 50, .06, 300, 1700, 2600, "vstop"),
    "n": _p(.20, .20, .0, 45, .07, 250, 1600, 2600),
    "l": _p(.25, .15, .0, 40, .07, 350, 1100, 2700),
    "k": _p(.30, .10, .0, 40, .08, 300, 2000, 2500, "stop"),
    "g": _p(.30, .10, .0, 40, .07, 300, 2000, 2500, "vstop"),
    "ng": _p(.30, .10, .0, 40, .08, 250, 2000, 2600),
    "r": _p(.25, -.30, .4, 35, .07, 420, 1300, 1600),
    "w": _p(.15, -.80, .9, 45, .07, 300, 700, 2200),
    "y": _p(.20, .50, .0, 40, .06, 280, 2200, 2900),
    "hh": _p(.40, .10, .0, 25, .06, 500, 1500, 2500, "unvoiced"),
    "sil": _p(.05, .00, .0, 12, .30, 500, 1500, 2500, "silence"),
}

_VARIANT = re.compile(r"\(\d+\)$")


@functools.lru_cache(maxsize=1)
def cmu_dictionary() -> dict[str, tuple[str, ...]]:
    """The CMU pronouncing dictionary shipped with pocketsphinx: word -> phones (lower case, no stress).

    Only the first pronunciation of each word is kept.
    """
    path = Path(pocketsphinx.get_model_path()) / "en-us" / "cmudict-en-us.dict"
    out: dict[str, tuple[str, ...]] = {}
    with open(path, encoding="utf-8") as fh:
        for line in fh:
            parts = line.split()
            if len(parts) < 2:
                continue
            word = _VARIANT.sub("", parts[0]).lower()
            if word not in out:
                out[word] = tuple(re.sub(r"\d", "", p).lower() for p in parts[1:])
    return out


def pronounce(word: str) -> tuple[str, ...]:
    """Phones of ``word`` from the CMU dictionary; KeyError names a word it lacks."""
    try:
        return cmu_dictionary()[word.lower()]
    except KeyError:
        raise KeyError(f"word {word!r} is not in the CMU dictionary shipped with pocketsphinx") from None
