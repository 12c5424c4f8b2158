"""Forced alignment of words and phones with pocketsphinx 5 (the thesis used CMU Sphinx).

Two passes, as pocketsphinx requires: a word alignment (``set_align_text``), then a
phone alignment over it (``set_alignment``). The decoder is created with
``bestpath=False``: with the default, the second pass fails on some GRID clips.
Times come in 10 ms frames.
"""

from __future__ import annotations

import re

import numpy as np
from pocketsphinx import Decoder

from ..alignment import SILENCE, Segment

FRAME_S = 0.01
_VARIANT = re.compile(r"\(\d+\)$")


class AlignmentFailed(RuntimeError):
    """pocketsphinx could not align the audio to the words."""


def _label(name: str) -> str:
    name = _VARIANT.sub("", name)
    if name.startswith("<") or name.startswith("+") or name.upper() == "SIL":
        return SILENCE
    return name.lower()


class ForcedAligner:
    """A pocketsphinx decoder set up for forced alignment.

    Parameters
    ----------
    extra : ``{word: "PH ON ES"}`` added to the dictionary (see
        :func:`speechmorph.align.pronunciations.read_pronunciations`).
    """

    def __init__(self, extra: dict[str, str] | None = None):
        self.decoder = Decoder(bestpath=False, lm=None, loglevel="FATAL")
        self.add(extra or {})

    def add(self, pronunciations: dict[str, str]) -> None:
        """Add ``{word: "PH ON ES"}`` to the dictionary."""
        for word, phones in pronunciations.items():
            self.decoder.add_word(word, phones, True)

    def knows(self, word: str) -> bool:
        """Whether ``word`` has a pronunciation."""
        return self.decoder.lookup_word(word) is not None

    def _decode(self, pcm: bytes) -> None:
        self.decoder.start_utt()
        self.decoder.process_raw(pcm, full_utt=True)
        self.decoder.end_utt()

    def align(self, audio: np.ndarray, words: list[str]) -> tuple[list[Segment], list[Segment]]:
        """Align ``words`` to 16 kHz mono ``audio`` (float32 in [-1, 1]).

        Returns
        -------
        words, phones : tiers of :class:`Segment` (seconds), silences labelled ``sil``,
            phones lower-case ARPAbet without stress.

        Raises
        ------
        AlignmentFailed
        """
        pcm = np.clip(np.round(audio * 32767), -32768, 32767).astype("<i2").tobytes()
        try:
            self.decoder.reinit_feat()        # the noise floor it tracks starts afresh: no utterance
            self.decoder.set_align_text(" ".join(words))      # depends on those aligned before it
            self._decode(pcm)
            self.decoder.set_alignment()
            self._decode(pcm)
            result = self.decoder.get_alignment()
        except RuntimeError as err:
            raise AlignmentFailed(str(err)) from err
        if result is None:
            raise AlignmentFailed("no alignment found")
        word_tier, phone_tier = [], []
        for w in result:
            start, end = w.start * FRAME_S, (w.start + w.duration) * FRAME_S
            word_tier.append(Segment(round(start, 3), round(end, 3), _label(w.name)))
            for p in w:
                ps, pe = p.start * FRAME_S, (p.start + p.duration) * FRAME_S
                phone_tier.append(Segment(round(ps, 3), round(pe, 3), _label(p.name)))
        spoken = [s.label for s in word_tier if s.label != SILENCE]
        if spoken != list(words):
            raise AlignmentFailed(f"aligned words {spoken} differ from the transcript {list(words)}")
        return _merge_silences(word_tier), _merge_silences(phone_tier)


def _merge_silences(tier: list[Segment]) -> list[Segment]:
    """Join neighbouring silence segments."""
    out: list[Segment] = []
    for s in tier:
        if out and s.label == SILENCE and out[-1].label == SILENCE:
            out[-1] = Segment(out[-1].start, s.end, SILENCE)
        else:
            out.append(s)
    return out


def frame_phones(phones: list[Segment], n_frames: int, fps: float) -> list[str]:
    """The phone covering the centre of each video frame; ``sil`` outside the alignment."""
    centres = (np.arange(n_frames) + 0.5) / fps
    starts = np.array([p.start for p in phones])
    ends = np.array([p.end for p in phones])
    idx = np.searchsorted(ends, centres, side="right")
    out = []
    for t, i in zip(centres, idx):
        out.append(phones[i].label if i < len(phones) and starts[i] <= t else SILENCE)
    return out


def boundary_errors(reference: list[Segment], test: list[Segment]) -> np.ndarray:
    """|start| and |end| differences (s) of the spoken words of two word tiers, paired in order.

    Raises ValueError if the two tiers do not hold the same words.
    """
    ref = [s for s in reference if s.label != SILENCE]
    tst = [s for s in test if s.label != SILENCE]
    if [s.label for s in ref] != [s.label for s in tst]:
        raise ValueError(f"different words: {[s.label for s in ref]} vs {[s.label for s in tst]}")
    return np.array([abs(a.start - b.start) for a, b in zip(ref, tst)] +
                    [abs(a.end - b.end) for a, b in zip(ref, tst)])
