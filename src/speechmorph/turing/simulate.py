"""A simulated run of the Turing tests: subjects answering at chance, written in the jsPsych
CSV format the experiment saves (columns ``paradigm``, ``subject``, ``trial``, ``stimuli``,
``response``, ``task``). It exercises the analysis end to end and shows what Table 10.1 looks
like when real and synthetic clips cannot be told apart."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from .trials import PARADIGMS, subject_trials

CHOICES = {"single": ("r", "s"), "fast": ("r", "s"), "double": ("1", "2")}


def simulate(uids: list[str], names: dict, *, subjects: int, seed: int, out_dir: Path) -> list[Path]:
    """One CSV per paradigm and subject under ``out_dir``; returns their paths."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for paradigm in PARADIGMS:
        for s in range(subjects):
            rng = np.random.default_rng([seed, 99, PARADIGMS.index(paradigm), s])
            path = out_dir / f"{paradigm}_{s}.csv"
            with open(path, "w", newline="") as fh:
                w = csv.writer(fh, lineterminator="\n")
                w.writerow(["paradigm", "subject", "trial", "stimuli", "response", "task"])
                for i, t in enumerate(subject_trials(uids, paradigm=paradigm, subject=s, names=names, seed=seed)):
                    w.writerow([paradigm, s, i, "|".join(t["stimuli"]), CHOICES[paradigm][rng.integers(2)], "response"])
            paths.append(path)
    return paths
