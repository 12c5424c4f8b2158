"""What a synthetic utterance says and when: words, phones and their timing."""

from __future__ import annotations

import numpy as np

from ..alignment import SILENCE, Segment
from .phones import PHONES, pronounce
from .vocabulary import ONE_SYLLABLE, SENTENCES, TWO_SYLLABLE

#: Spread of phone durations: each is its mean times exp(N(0, DURATION_SPREAD)).
DURATION_SPREAD = 0.15
MIN_PHONE_S = 0.03


def choose_text(rng: np.random.Generator, mix: dict[str, float]) -> str:
    """Draw the text of one utterance: a 1-syllable word, a 2-syllable word or a sentence.

    ``mix`` gives the relative frequencies of the keys ``one_syllable``,
    ``two_syllable`` and ``sentence``.
    """
    kinds = ("one_syllable", "two_syllable", "sentence")
    weights = np.array([mix[k] for k in kinds], dtype=float)
    kind = kinds[rng.choice(3, p=weights / weights.sum())]
    pool = {"one_syllable": ONE_SYLLABLE, "two_syllable": TWO_SYLLABLE, "sentence": SENTENCES}[kind]
    return pool[rng.integers(len(pool))]


def time_phones(text: str, rng: np.random.Generator) -> tuple[list[Segment], list[Segment]]:
    """Words and phones tiers of ``text`` spoken once, with silence before and after.

    Phone durations are the phone's mean duration times a log-normal factor.

    Returns
    -------
    words, phones : lists of :class:`Segment`, times in seconds, contiguous from 0.
    """
    words: list[Segment] = []
    phones: list[Segment] = []
    t = 0.0

    def add_phone(label: str, duration: float) -> None:
        nonlocal t
        phones.append(Segment(round(t, 6), round(t + duration, 6), label))
        t += duration

    lead = PHONES[SILENCE].duration * float(rng.uniform(0.8, 1.3))
    add_phone(SILENCE, lead)
    words.append(Segment(0.0, phones[-1].end, SILENCE))
    for word in text.split():
        start = t
        for ph in pronounce(word):
            add_phone(ph, max(MIN_PHONE_S, PHONES[ph].duration * float(np.exp(rng.normal(0, DURATION_SPREAD)))))
        words.append(Segment(round(start, 6), phones[-1].end, word))
    add_phone(SILENCE, PHONES[SILENCE].duration * float(rng.uniform(0.8, 1.3)))
    words.append(Segment(words[-1].end, phones[-1].end, SILENCE))
    return words, phones


def phone_at(phones: list[Segment], times: np.ndarray) -> list[str]:
    """Label of the phone covering each time (s); times past the end get the last phone."""
    ends = np.array([p.end for p in phones])
    idx = np.minimum(np.searchsorted(ends, times, side="right"), len(phones) - 1)
    return [phones[i].label for i in idx]
