"""The held-out split shared by the MMM, trajectory, render, lip-sync and Turing stages, and the
training subsets of the corpus-size sweep."""

from __future__ import annotations

import numpy as np


def holdout_ids(ids: list[str], every: int) -> set[str]:
    """Every ``every``-th utterance of the sorted ids (0 = none): kept out of PCA, prototype
    selection and trajectory training, and used to measure reconstruction and rendering."""
    return set(sorted(ids)[every - 1::every]) if every else set()


def training_subset(ids: list[str], held: set[str], count: int | None, seed: int, keep: list[str] = ()) -> set[str]:
    """``count`` of the training utterances (``ids`` not in ``held``; None: all of them): those of
    ``keep`` that are training utterances (the reference frame's, whose frame is the MMM's first
    prototype; the from-audio renders' background, whose analysed frames give its session), then the
    first of one seeded permutation of the others' sorted ids, so that with the same ids, ``keep`` and
    seed a smaller subset lies inside every larger one (nested). The held-out set does not depend on it."""
    training = sorted(set(ids) - set(held))
    if count is None:
        return set(training)
    if count > len(training):
        raise ValueError(f"mmm.training_utterances: {count}, but only {len(training)} training utterances")
    first = [u for u in dict.fromkeys(keep) if u in training][:count]
    others = [u for u in training if u not in first]
    order = np.random.default_rng(seed).permutation(len(others))
    return set(first + [others[i] for i in order[:count - len(first)]])
