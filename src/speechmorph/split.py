"""The held-out split shared by the MMM, trajectory, render, lip-sync and Turing stages."""

from __future__ import annotations


def holdout_ids(ids: list[str], every: int) -> set[str]:
    """Every ``every``-th utterance of the sorted ids (0 = none): kept out of PCA, prototype
    selection and trajectory training, and used to measure reconstruction and rendering."""
    return set(sorted(ids)[every - 1::every]) if every else set()
