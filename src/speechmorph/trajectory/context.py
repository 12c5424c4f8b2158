"""Context-dependent frame labels for the default articulation method.

A frame of phone p in a segment (a run of equal phones) between the segments of phones l
(left) and r (right) is labelled at five levels, most specific first:

    l-p+r/s,  p+r/s,  l-p/s,  p/s,  p

where s is the frame's state: its position in the segment cut into ``states`` equal parts
(0 = the first part), as the states of an HMM phone model. Utterance edges have the
context ``#``. A labeller fitted on training streams keeps a label when it covers at least
``min_frames`` training frames; a frame then takes its most specific kept label (the plain
phone always exists for a phone seen in training; an unseen phone is left as it is and
backs off to the pooled Gaussian in :class:`.training.PhoneModels`).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from .synthesis import segments

EDGE = "#"


def candidates(phones, states: int) -> list[tuple[str, ...]]:
    """Per frame, its labels from the most to the least specific (see the module text)."""
    segs = segments(phones)
    out = []
    for i, (p, a, b) in enumerate(segs):
        left = segs[i - 1][0] if i else EDGE
        right = segs[i + 1][0] if i + 1 < len(segs) else EDGE
        for t in range(a, b):
            s = min(states - 1, (t - a) * states // (b - a))
            out.append((f"{left}-{p}+{right}/{s}", f"{p}+{right}/{s}", f"{left}-{p}/{s}", f"{p}/{s}", p))
    return out


@dataclass
class ContextLabeller:
    """The kept labels (``kept``), the ``states`` per segment and the ``min_frames`` rule."""

    states: int
    min_frames: int
    kept: set[str] = field(default_factory=set)

    def fit(self, streams) -> "ContextLabeller":
        """Keep every label covering at least ``min_frames`` frames of the training ``streams``
        (frame phone lists); plain phones are always kept."""
        counts = Counter(label for phones in streams for c in candidates(phones, self.states) for label in c)
        self.kept = {k for k, n in counts.items() if n >= self.min_frames or "/" not in k}
        return self

    def labels(self, phones) -> list[str]:
        """The most specific kept label of every frame."""
        return [next((k for k in c if k in self.kept), c[-1]) for c in candidates(phones, self.states)]
