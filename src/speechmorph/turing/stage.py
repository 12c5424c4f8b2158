"""The Turing stage's analysis job: Table 10.1 (a simulated chance-level run, or a real
experiment's response CSVs) and the objective observer of each articulation method."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..artifacts import Region
from ..atomic import atomic_dir, write_json, write_text
from . import analysis
from .export import ANSWER_KEY
from .simulate import simulate
from .trials import clip_names


def analyze(export_dir: Path, comparisons: list[Path], region_dir: Path, responses: list[Path], *, uids: list[str],
            methods: tuple, method: str, simulated_subjects: int, seed: int, simulated_out: Path, table_out: Path,
            metrics_out: Path, fold_seeds: int = 1) -> dict:
    """Score ``responses`` (jsPsych CSVs; none: simulated subjects answering at chance, written to
    ``simulated_out``) against the export's answer key, and run the objective observer on the real
    region frames against each method's held-out renders (``comparisons``: ``<method>/<uid>.npz``).
    Writes Table 10.1 (Markdown) and ``metrics/turing.json``; returns the metrics. ``fold_seeds``:
    see :func:`.analysis.observe`."""
    key = analysis.read_key(Path(export_dir) / ANSWER_KEY)
    with atomic_dir(Path(simulated_out)) as tmp:                 # the simulated run appears whole or not at all
        simulated = simulate(uids, clip_names(uids, seed), subjects=simulated_subjects, seed=seed, out_dir=tmp)
        paths, source = (responses, f"responses in {Path(responses[0]).parent}") if responses else \
            (simulated, "simulated subjects answering at chance")
        rows = analysis.table(analysis.read_responses(paths), key)
    write_text(table_out, f"Table 10.1 ({source})\n\n" + analysis.markdown(rows))
    region = Region(region_dir)
    index, frames, mouth = region.index(), region.frames(), region.masks()["mouth"]
    real = {uid: np.asarray(frames[np.flatnonzero(index["utterance"] == uid)], np.float32) / 255 for uid in uids}
    observers = {}
    for m in methods:
        by_uid = {Path(c).stem: c for c in map(Path, comparisons) if c.parent.name == m}
        synthetic = {uid: np.load(by_uid[uid])["synthetic_regions"].astype(np.float32) / 255 for uid in uids}
        observers[m] = analysis.observe(real, synthetic, mouth, folds=min(5, len(uids)), seed=seed,
                                        fold_seeds=fold_seeds)
    metrics = {"table_10_1": rows, "source": source, "objective_observer": observers[method],
               "objective_observer_by_method": observers, "method": method, "utterances": len(uids)}
    write_json(metrics_out, metrics)
    return metrics
