"""Seeded, balanced trial lists for the visual Turing tests and the intelligibility test of chapter 10.

Paradigms:

- ``single``: one clip a trial, the subject answers real (key ``r``) or synthetic (``s``);
- ``fast``: the same, answered while the clips play, with no pause between trials;
- ``double``: the real and the synthetic clip of one utterance in random order, the subject
  answers which one was real (``1`` or ``2``);
- ``lipreading``: one silent clip a trial, real, thesis-exact or synthetic (the default method),
  the subject reports the words.

For the single paradigms every subject sees each of the M utterances once, half of them
real and half synthetic (which half is drawn per subject), in a random order; the double
paradigm shows every utterance's pair; lipreading shows every utterance once in one of its three
conditions, rotated across subjects (a Latin square: over three consecutive subjects each utterance
is seen in each condition once). Clip names are anonymous (``clip_017.mp4``); the answer key
(clip -> utterance, kind, sound) is written apart from the stimuli.

Attention checks (:func:`with_attention_checks`) are instructed-response items inserted at seeded
positions: "press the key K now".
"""

from __future__ import annotations

import numpy as np

TURING_PARADIGMS = ("single", "fast", "double")
PARADIGMS = (*TURING_PARADIGMS, "lipreading")
#: The conditions of the lipreading paradigm, in the order the Latin square rotates them.
LIPREADING_KINDS = ("real", "thesis", "synthetic")
_STREAM = {"single": 1, "fast": 2, "double": 3, "lipreading": 4}
#: Keys an attention check may ask for: none of the answer keys of any paradigm.
ATTENTION_KEYS = tuple("bcfgjkmnpqtvxz")


def clip_keys(uids: list[str]) -> list[tuple[str, str, str]]:
    """Every clip of the test utterances ``uids``: (utterance, kind, sound), sound ``sound`` for the
    Turing paradigms (real, synthetic), ``silent`` for lipreading (real, thesis, synthetic)."""
    return [(u, k, "sound") for u in sorted(uids) for k in ("real", "synthetic")] + \
        [(u, k, "silent") for u in sorted(uids) for k in LIPREADING_KINDS]


def clip_names(keys: list[tuple[str, str, str]], seed: int) -> dict[tuple[str, str, str], str]:
    """Anonymous names for the clips ``keys`` (:func:`clip_keys`), shuffled: key -> ``clip_NNN.mp4``."""
    keys = sorted(keys)
    order = np.random.default_rng([seed, 0]).permutation(len(keys))
    return {keys[i]: f"clip_{n:03d}.mp4" for n, i in enumerate(order)}


def subject_trials(uids: list[str], *, paradigm: str, subject: int, names: dict, seed: int) -> list[dict]:
    """One subject's trials: dicts with ``utterance``, ``stimuli`` (clip names) and ``truth``
    (``real``/``synthetic`` per single trial, the position 1/2 of the real clip for double, the
    condition for lipreading)."""
    if paradigm not in PARADIGMS:
        raise ValueError(f"unknown paradigm {paradigm!r}; expected one of {PARADIGMS}")
    rng = np.random.default_rng([seed, _STREAM[paradigm], subject])
    uids = sorted(uids)
    order = rng.permutation(len(uids))
    if paradigm == "lipreading":
        kinds = [LIPREADING_KINDS[(i + subject) % len(LIPREADING_KINDS)] for i in range(len(uids))]
        return [{"utterance": uids[i], "stimuli": [names[(uids[i], kinds[i], "silent")]], "truth": kinds[i]}
                for i in order]
    if paradigm == "double":
        trials = []
        for i in order:
            real_first = bool(rng.integers(2))
            pair = [names[(uids[i], "real", "sound")], names[(uids[i], "synthetic", "sound")]]
            trials.append({"utterance": uids[i], "stimuli": pair if real_first else pair[::-1],
                           "truth": 1 if real_first else 2})
        return trials
    kinds = np.array(["real"] * (len(uids) // 2) + ["synthetic"] * (len(uids) - len(uids) // 2))
    if len(uids) % 2 and rng.integers(2):
        kinds[-1] = "real"                       # an odd M: the extra clip's kind is drawn too
    kinds = rng.permutation(kinds)
    return [{"utterance": uids[i], "stimuli": [names[(uids[i], kinds[n], "sound")]], "truth": str(kinds[n])}
            for n, i in enumerate(order)]


def attention_checks_for(setting: int, uids: list[str]) -> int:
    """The attention checks of a trial list of the utterances ``uids``: ``setting`` (turing.experiment
    .attention_checks), at most one after each trial."""
    return min(setting, len(uids))


def with_attention_checks(trials: list[dict], *, checks: int, paradigm: str, subject: int, seed: int) -> list[dict]:
    """``trials`` with ``checks`` attention items ``{"attention": key}`` inserted at seeded
    positions (never first, never two in a row), each asking for a key of :data:`ATTENTION_KEYS`."""
    if checks <= 0:
        return list(trials)
    if checks > len(trials):
        raise ValueError(f"{checks} attention checks in {len(trials)} trials: at most one after each trial")
    rng = np.random.default_rng([seed, 7, _STREAM[paradigm], subject])
    after = set(rng.choice(len(trials), size=checks, replace=False).tolist())   # inserted after these trials
    keys = rng.choice(ATTENTION_KEYS, size=checks, replace=False)
    out, n = [], 0
    for i, t in enumerate(trials):
        out.append(t)
        if i in after:
            out.append({"attention": str(keys[n])})
            n += 1
    return out


def practice_trials(uids: list[str], *, paradigm: str, names: dict) -> list[dict]:
    """The practice trials (the same for every subject) on utterances that are not in the test:
    real and synthetic clips alternately (lipreading: silent ones), a pair per utterance for double."""
    trials = []
    for n, uid in enumerate(sorted(uids)):
        kind = ("real", "synthetic")[n % 2]
        if paradigm == "double":
            pair = [names[(uid, "real", "sound")], names[(uid, "synthetic", "sound")]]
            trials.append({"stimuli": pair if n % 2 == 0 else pair[::-1]})
        else:
            trials.append({"stimuli": [names[(uid, kind, "silent" if paradigm == "lipreading" else "sound")]]})
    return trials


def practice_keys(uids: list[str]) -> list[tuple[str, str, str]]:
    """Every clip the practice trials of :func:`practice_trials` may show: (utterance, kind, sound)."""
    return [(u, k, s) for u in sorted(uids) for k in ("real", "synthetic") for s in ("sound", "silent")]
