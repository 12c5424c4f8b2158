"""A simulated run of the chapter 10 experiments: subjects answering at chance, written in the
jsPsych CSV format the experiment saves (columns ``paradigm``, ``subject``, ``participant``,
``trial``, ``stimuli``, ``response``, ``task``, ``expected``). Turing answers are a random key;
lipreading answers a random word per GRID slot (or random words of the test's transcripts and of
:data:`COMMON_WORDS`). Every
subject answers its attention checks correctly except every tenth (subjects 9, 19, ...), who misses
the first one, so that the exclusion rule has something to exclude. It exercises the analysis end
to end and shows what the tables look like when real and synthetic clips cannot be told apart."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

from ..words import normalise
from .lipreading import GRID_SLOTS
from .trials import PARADIGMS, subject_trials, with_attention_checks

CHOICES = {"single": ("r", "s"), "fast": ("r", "s"), "double": ("1", "2")}
#: Words a simulated lip-reader types besides the test's own (an open vocabulary is not 1 in a few).
COMMON_WORDS = ("the", "a", "and", "to", "of", "in", "is", "it", "you", "that", "he", "was", "for", "on", "are",
                "with", "as", "his", "they", "be")
COLUMNS = ("paradigm", "subject", "participant", "trial", "stimuli", "response", "task", "expected")


def simulate(uids: list[str], names: dict, *, subjects: int, seed: int, out_dir: Path, transcripts: dict[str, str],
             response_format: str, attention_checks: int) -> list[Path]:
    """One CSV per paradigm and subject under ``out_dir``; returns their paths."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    vocabulary = sorted({w for u in uids for w in normalise(transcripts[u])} | set(COMMON_WORDS))
    paths = []
    for paradigm in PARADIGMS:
        for s in range(subjects):
            rng = np.random.default_rng([seed, 99, PARADIGMS.index(paradigm), s])
            trials = with_attention_checks(subject_trials(uids, paradigm=paradigm, subject=s, names=names, seed=seed),
                                           checks=attention_checks, paradigm=paradigm, subject=s, seed=seed)
            path = out_dir / f"{paradigm}_{s}.csv"
            with open(path, "w", newline="") as fh:
                w = csv.writer(fh, lineterminator="\n")
                w.writerow(COLUMNS)
                missed = s % 10 == 9
                for i, t in enumerate(trials):
                    if "attention" in t:
                        w.writerow([paradigm, s, "", i, "", "a" if missed else t["attention"], "attention", t["attention"]])
                        missed = False
                        continue
                    if paradigm == "lipreading":
                        answer = {slot: str(rng.choice(options)) for slot, options in GRID_SLOTS.items()} \
                            if response_format == "grid" else \
                            {"words": " ".join(rng.choice(vocabulary, size=len(normalise(transcripts[t["utterance"]]))))}
                        response = json.dumps(answer)
                    else:
                        response = CHOICES[paradigm][rng.integers(2)]
                    w.writerow([paradigm, s, "", i, "|".join(t["stimuli"]), response, "response", ""])
            paths.append(path)
    return paths
