"""The run's headline figures: one table of every stage's measured result, with its ceiling
(real video treated the same way) and floor (a frozen, shuffled or constant baseline).

:data:`FIGURES` names each figure once: where it is read from (a ``metrics/<stage>.json`` file
and a key path into it), how it is printed, and how far a rerun may move it and still count as a
reproduction (``tolerance``, absolute, in the figure's unit: OpenCV's and BLAS's kernels differ
across CPUs, so a run on another machine differs in the last digits).

:func:`summarize` gives ``metrics/summary.json``: ``{"corpus": name, "figures": {key: value}}``
(values rounded to the figure's digits; a figure the run does not have is left out).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Figure:
    """One headline figure: ``key`` (unique), its ``group`` (a stage), the ``label`` a table
    shows, the metrics file ``source`` and ``path`` of keys into it, ``digits`` printed, the
    ``tolerance`` of :func:`speechmorph.report.reference.check`, and ``scale`` (a factor applied
    to the stored value: 100 for a share printed as %)."""

    key: str
    group: str
    label: str
    source: str
    path: tuple
    digits: int
    tolerance: float
    scale: float = 1.0


#: The lip-sync measures of a clip kind: (name, label, key in lipsync.json, digits, tolerance).
LIPSYNC = (("opening_r", "landmark opening r", "opening_r_mean", 3, 0.015),
           ("lmd", "LMD (% inter-ocular distance)", "lmd_mean", 2, 0.05),
           ("amplitude", "opening amplitude / real", "amplitude_ratio_mean", 2, 0.03))
#: The mouth-appearance measures of a clip kind, likewise.
APPEARANCE = (("teeth_recall", "teeth recall", "teeth_recall", 2, 0.05),
              ("teeth_ratio", "teeth share / real", "teeth_ratio", 2, 0.05),
              ("sharpness_ratio", "sharpness / real", "sharpness_ratio", 2, 0.03),
              ("change_ratio", "frame-to-frame change / real", "change_ratio", 2, 0.03),
              ("lip_delta_e", "lip colour ΔE (CIELAB)", "lip_delta_e", 1, 0.3))


def _clip_figures(group: str, base: tuple, setting: str, clip: str, role: str, measures: tuple) -> list[Figure]:
    """The figures of one clip kind (``clip``) of one ``setting`` of ``metrics/lipsync.json``."""
    return [Figure(f"{group}.{setting}.{clip}.{name}", group, f"{role}: {label}", "lipsync.json",
                   base + (setting, clip, key), digits, tolerance)
            for name, label, key, digits, tolerance in measures]


def _lipsync(setting: str, clip: str, role: str) -> list[Figure]:
    return _clip_figures("lipsync", ("summary",), setting, clip, role, LIPSYNC)


def _appearance(setting: str, clip: str, role: str) -> list[Figure]:
    return _clip_figures("mouth", ("appearance", "summary"), setting, clip, role, APPEARANCE)


def _reconstruction(method: str, role: str) -> list[Figure]:
    base = ("reconstruction", method)
    return [Figure(f"mmm.{method}.psnr", "mmm", f"{role}: held-out PSNR (dB)", "mmm.json",
                   base + ("psnr_mean_db",), 2, 0.1),
            Figure(f"mmm.{method}.ssim", "mmm", f"{role}: held-out SSIM", "mmm.json", base + ("ssim_mean",), 3, 0.005)]


def _resynthesis(method: str, role: str) -> list[Figure]:
    base = ("methods", method)
    return [Figure(f"render.{method}.psnr", "render", f"{role}: held-out re-synthesis PSNR (dB)", "render.json",
                   base + ("psnr_db_mean",), 2, 0.1),
            Figure(f"render.{method}.ssim", "render", f"{role}: held-out re-synthesis SSIM", "render.json",
                   base + ("ssim_mean",), 3, 0.005)]


CEILING, THESIS, DEFAULT = "ceiling, real re-encoded", "thesis-exact", "default"
FROZEN, SHUFFLED = "floor, frozen mouth", "floor, another utterance's render"

#: Every headline figure, in the order the tables print them.
FIGURES: tuple[Figure, ...] = (
    Figure("corpus.utterances", "corpus", "utterances", "corpus.json", ("ok",), 0, 0),
    Figure("corpus.minutes", "corpus", "minutes of video", "corpus.json", ("duration_s",), 1, 0.05, 1 / 60),
    Figure("align.boundary_median_ms", "align", "word boundary error, median (ms)", "align.json",
           ("word_boundary_error", "median_ms"), 0, 2.5),
    Figure("align.within_one_frame", "align", "word boundaries within one frame (%)", "align.json",
           ("word_boundary_error", "within_one_frame"), 1, 1.0, 100),
    Figure("stabilize.before_px", "stabilize", "floor, unstabilized: head motion within an utterance, median (px)",
           "stabilize.json", ("residual_motion_px", "within_utterance", "before", "median"), 2, 0.05),
    Figure("stabilize.after_px", "stabilize", "residual motion within an utterance, median (px)", "stabilize.json",
           ("residual_motion_px", "within_utterance", "after", "median"), 2, 0.02),
    *_reconstruction("mmm", "MMM analysis-synthesis (thesis 6.4)"),
    *_reconstruction("nearest_prototype", "floor, nearest prototype"),
    *_reconstruction("blend_no_flow", "floor, blend without flow"),
    Figure("mmm.beta_nonzero", "mmm", "non-zero β per frame, mean", "mmm.json",
           ("analysis", "beta_nonzero_per_frame", "mean"), 1, 0.3),
    Figure("trajectory.lambda", "trajectory", "thesis-exact: chosen λ", "trajectory.json", ("lambda",), 1, 0),
    Figure("trajectory.order", "trajectory", "thesis-exact: chosen smoothness order", "trajectory.json",
           ("order",), 0, 0),
    Figure("trajectory.alpha_trained", "trajectory", "thesis-exact: held-out α RMS, trained", "trajectory.json",
           ("heldout_rms", "alpha", "trained"), 3, 0.01),
    Figure("trajectory.alpha_constant", "trajectory", "floor, constant: held-out α RMS", "trajectory.json",
           ("heldout_rms", "alpha", "constant"), 3, 0.01),
    Figure("trajectory.default_trained", "trajectory", "default: held-out articulation RMS, trained",
           "trajectory.json", ("default_heldout_rms", "trained"), 3, 0.02),
    Figure("trajectory.default_constant", "trajectory", "floor, constant: held-out articulation RMS",
           "trajectory.json", ("default_heldout_rms", "constant"), 3, 0.02),
    *_resynthesis("thesis", THESIS),
    *_resynthesis("default", DEFAULT),
    *_lipsync("from_audio", "reencoded", CEILING),
    *_lipsync("from_audio", "thesis", THESIS),
    *_lipsync("from_audio", "default", DEFAULT),
    *_lipsync("from_audio", "shuffled", SHUFFLED),
    *_lipsync("from_audio", "frozen", FROZEN),
    *_appearance("from_audio", "reencoded", CEILING),
    *_appearance("from_audio", "thesis", THESIS),
    *_appearance("from_audio", "default", DEFAULT),
    *_appearance("from_audio", "frozen", FROZEN),
    Figure("turing.observer.thesis", "turing", "thesis-exact: objective observer accuracy (%)", "turing.json",
           ("objective_observer_by_method", "thesis", "accuracy_over_fold_seeds", "mean"), 1, 10.0, 100),
    Figure("turing.observer.default", "turing", "default: objective observer accuracy (%)", "turing.json",
           ("objective_observer_by_method", "default", "accuracy_over_fold_seeds", "mean"), 1, 10.0, 100),
)
BY_KEY = {f.key: f for f in FIGURES}
#: The groups in pipeline order, with their table titles.
GROUPS = {"corpus": "Corpus", "align": "Phonetic alignment", "stabilize": "Head stabilization",
          "mmm": "Multidimensional morphable model", "trajectory": "Trajectory synthesis (λ × order sweep)",
          "render": "Rendering", "lipsync": "Lip sync from audio + transcript (dlib landmarks)",
          "mouth": "Mouth appearance from audio + transcript", "turing": "Visual Turing test"}


def _lookup(data: dict, path: tuple):
    for key in path:
        if not isinstance(data, dict) or key not in data:
            return None
        data = data[key]
    return data


def summarize(metrics_dir: Path) -> dict:
    """The headline figures of the run whose ``metrics/`` folder is ``metrics_dir``:
    {key: value}, in :data:`FIGURES` order; a figure whose file or key is missing, or whose value
    is not a finite number, is left out."""
    loaded: dict[str, dict] = {}
    figures = {}
    for fig in FIGURES:
        if fig.source not in loaded:
            path = Path(metrics_dir) / fig.source
            loaded[fig.source] = json.loads(path.read_text()) if path.is_file() else {}
        value = _lookup(loaded[fig.source], fig.path)
        if isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value):
            figures[fig.key] = round(value * fig.scale, fig.digits)
    return figures


def formatted(key: str, value: float) -> str:
    """``value`` printed with its figure's digits (a value that rounds to zero without a sign)."""
    text = f"{value:.{BY_KEY[key].digits}f}"
    return text[1:] if text.startswith("-") and not text.strip("-0.") else text


def group_table(figures: dict, group: str, pivot: bool = False) -> str:
    """One group's ``figures`` ({key: value}) as a markdown table: figure | value, or with ``pivot``
    a row per clip and a column per measure (the labels read ``row: column``)."""
    if group not in GROUPS:
        raise ValueError(f"no group {group!r} (groups: {', '.join(GROUPS)})")
    figs = [f for f in FIGURES if f.group == group and f.key in figures]
    value = {f.key: formatted(f.key, figures[f.key]) for f in figs}
    if not pivot:
        return "\n".join(["| figure | value |", "|---|---:|", *[f"| {f.label} | {value[f.key]} |" for f in figs]]) + "\n"
    cells: dict[str, dict[str, str]] = {}
    columns: list[str] = []
    for f in figs:
        row, column = f.label.split(": ", 1)
        cells.setdefault(row, {})[column] = value[f.key]
        columns += [column] if column not in columns else []
    lines = ["| | " + " | ".join(columns) + " |", "|---|" + "---:|" * len(columns)]
    lines += [f"| {row} | " + " | ".join(c.get(col, "—") for col in columns) + " |" for row, c in cells.items()]
    return "\n".join(lines) + "\n"


def markdown(figures: dict, title: str) -> str:
    """``report/summary.md``: one table per group (figure | value), ``title`` above them."""
    lines = [title, ""]
    for group, heading in GROUPS.items():
        if any(f.group == group and f.key in figures for f in FIGURES):
            lines += [f"### {heading}", "", group_table(figures, group)]
    return "\n".join(lines)
