"""The Turing stage's analysis job: Table 10.1 (a simulated chance-level run, or a real
experiment's response CSVs) and the objective observer of each articulation method, on what a
viewer sees: the encoded clips' mouths (:func:`.analysis.viewer_features`)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import media
from ..atomic import atomic_dir, write_json, write_text
from ..lipsync import stage as lipsync_stage
from . import analysis
from .export import ANSWER_KEY
from .simulate import simulate
from .trials import clip_names


def analyze(export_dir: Path, responses: list[Path], *, uids: list[str], simulated_subjects: int, seed: int,
            simulated_out: Path, table_out: Path) -> tuple[list[dict], str]:
    """Score ``responses`` (jsPsych CSVs; none: simulated subjects answering at chance, written to
    ``simulated_out``) against the export's answer key and write Table 10.1 (Markdown); returns its
    rows and where the answers came from."""
    key = analysis.read_key(Path(export_dir) / ANSWER_KEY)
    with atomic_dir(Path(simulated_out)) as tmp:                 # the simulated run appears whole or not at all
        simulated = simulate(uids, clip_names(uids, seed), subjects=simulated_subjects, seed=seed, out_dir=tmp)
        paths, source = (responses, f"responses in {Path(responses[0]).parent}") if responses else \
            (simulated, "simulated subjects answering at chance")
        rows = analysis.table(analysis.read_responses(paths), key)
    write_text(table_out, f"Table 10.1 ({source})\n\n" + analysis.markdown(rows))
    return rows, source


def viewed(videos: dict[str, Path], landmarks: Path, looks: Path) -> dict[str, np.ndarray]:
    """uid -> :func:`.analysis.viewer_features` of each encoded clip (``videos``: uid -> mp4) with its
    landmarks and mouth appearance (the lip-sync stage's files of the clip set)."""
    marks, appearance = lipsync_stage.load(landmarks), lipsync_stage.load_appearance(looks)
    return {uid: analysis.viewer_features(media.read_frames(path), marks[uid], appearance[uid])
            for uid, path in sorted(videos.items())}


def observers(real: dict[str, np.ndarray], synthetic: dict[str, dict[str, np.ndarray]], *, seed: int,
              fold_seeds: int) -> dict:
    """The objective observer of each method (``synthetic``: method -> uid -> features) against the
    real clips' features (uid -> features), on the utterances both have (5 folds, or fewer)."""
    out = {}
    for method, features in synthetic.items():
        uids = sorted(set(features) & set(real))
        out[method] = analysis.observe_features({u: (real[u], features[u]) for u in uids}, analysis.VIEWER_FEATURES,
                                                folds=min(5, len(uids)), seed=seed, fold_seeds=fold_seeds)
    return out


def write_metrics(metrics_out: Path, *, rows: list[dict], source: str, observed: dict, method: str,
                  utterances: int) -> dict:
    """``metrics/turing.json``: Table 10.1, the objective observer of ``method`` and of every method."""
    metrics = {"table_10_1": rows, "source": source, "objective_observer": observed[method],
               "objective_observer_by_method": observed, "method": method, "utterances": utterances,
               "observer_utterances": observed[method]["clips"] // 2}
    write_json(metrics_out, metrics)
    return metrics
