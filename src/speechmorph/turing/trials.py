"""Seeded, balanced trial lists for the three visual Turing tests of chapter 10.

Paradigms:

- ``single``: one clip a trial, the subject answers real (key ``r``) or synthetic (``s``);
- ``fast``: the same, answered while the clips play, with no pause between trials;
- ``double``: the real and the synthetic clip of one utterance in random order, the subject
  answers which one was real (``1`` or ``2``).

For the single paradigms every subject sees each of the M utterances once, half of them
real and half synthetic (which half is drawn per subject), in a random order; the double
paradigm shows every utterance's pair. Clip names are anonymous (``clip_017.mp4``); the
answer key (clip -> utterance and kind) is written apart from the stimuli.
"""

from __future__ import annotations

import numpy as np

PARADIGMS = ("single", "fast", "double")
_STREAM = {"single": 1, "fast": 2, "double": 3}


def clip_names(uids: list[str], seed: int) -> dict[tuple[str, str], str]:
    """Anonymous names for every (utterance, kind) clip, kind in {real, synthetic}, shuffled."""
    clips = [(u, k) for u in sorted(uids) for k in ("real", "synthetic")]
    order = np.random.default_rng([seed, 0]).permutation(len(clips))
    return {clips[i]: f"clip_{n:03d}.mp4" for n, i in enumerate(order)}


def subject_trials(uids: list[str], *, paradigm: str, subject: int, names: dict, seed: int) -> list[dict]:
    """One subject's trials: dicts with ``stimuli`` (clip names) and ``truth`` (``real``/``synthetic``
    per single trial, or the position 1/2 of the real clip for double)."""
    if paradigm not in PARADIGMS:
        raise ValueError(f"unknown paradigm {paradigm!r}; expected one of {PARADIGMS}")
    rng = np.random.default_rng([seed, _STREAM[paradigm], subject])
    uids = sorted(uids)
    order = rng.permutation(len(uids))
    if paradigm == "double":
        trials = []
        for i in order:
            real_first = bool(rng.integers(2))
            pair = [names[(uids[i], "real")], names[(uids[i], "synthetic")]]
            trials.append({"utterance": uids[i], "stimuli": pair if real_first else pair[::-1],
                           "truth": 1 if real_first else 2})
        return trials
    kinds = np.array(["real"] * (len(uids) // 2) + ["synthetic"] * (len(uids) - len(uids) // 2))
    if len(uids) % 2 and rng.integers(2):
        kinds[-1] = "real"                       # an odd M: the extra clip's kind is drawn too
    kinds = rng.permutation(kinds)
    return [{"utterance": uids[i], "stimuli": [names[(uids[i], kinds[n])]], "truth": str(kinds[n])}
            for n, i in enumerate(order)]
