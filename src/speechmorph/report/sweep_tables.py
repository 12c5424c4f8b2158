"""The sweeps' tables (``report/sweep_<sweep>.md`` and the README's), from the summaries of
``metrics/sweeps.json`` (:func:`speechmorph.sweeps.report.sweep_summary`): a row per point."""

from __future__ import annotations

from .summary import BY_KEY, formatted

#: The thesis' choice of each sweep's setting, marked in the figures (None: the largest value, the
#: thesis trained on all of its corpus).
THESIS_CHOICE = {"prototypes": 46, "corpus_size": None}
#: The setting's label in the tables and figures.
SETTING_LABEL = {"prototypes": "prototypes N", "corpus_size": "training utterances"}
#: The tables of ``report/sweep_<sweep>.md``: (title, [(summary key, column label)]).
TABLES = (("Held-out reconstruction and re-synthesis on their own frames",
           (("mmm.mmm.psnr", "MMM PSNR"), ("mmm.mmm.ssim", "MMM SSIM"),
            ("render.thesis.psnr", "thesis PSNR"), ("render.thesis.ssim", "thesis SSIM"),
            ("render.default.psnr", "default PSNR"), ("render.default.ssim", "default SSIM"))),
          ("Held-out utterances rendered from audio + transcript",
           (("lipsync.from_audio.thesis.opening_r", "thesis opening r"),
            ("lipsync.from_audio.default.opening_r", "default opening r"),
            ("lipsync.from_audio.thesis.lmd", "thesis LMD"), ("lipsync.from_audio.default.lmd", "default LMD"),
            ("lipsync.from_audio.thesis.amplitude", "thesis amplitude"),
            ("lipsync.from_audio.default.amplitude", "default amplitude"),
            ("mouth.from_audio.thesis.teeth_recall", "thesis teeth recall"),
            ("mouth.from_audio.default.teeth_recall", "default teeth recall"),
            ("mouth.from_audio.thesis.sharpness_ratio", "thesis sharpness"),
            ("mouth.from_audio.default.sharpness_ratio", "default sharpness"))),
          ("Objective observer (% correct, 50 is ideal) and cost",
           (("turing.observer.thesis", "thesis observer %"), ("turing.observer.default", "default observer %"))))
#: The README's table of a sweep: the figures a reader compares first.
COMPACT = (("mmm.mmm.psnr", "MMM PSNR (dB)"), ("render.default.ssim", "re-synthesis SSIM, default"),
           ("lipsync.from_audio.thesis.opening_r", "opening r, thesis"),
           ("lipsync.from_audio.default.opening_r", "opening r, default"),
           ("lipsync.from_audio.default.lmd", "LMD, default"),
           ("mouth.from_audio.default.teeth_recall", "teeth recall, default"),
           ("turing.observer.thesis", "observer %, thesis"), ("turing.observer.default", "observer %, default"))


def _cell(key: str, figures: dict) -> str:
    return formatted(key, figures[key]) if key in figures else "—"


def _value(row: dict, choice) -> str:
    return f"{row['value']}{' (the run)' if row['same_as_run'] else ''}{' ◆' if row['value'] == choice else ''}"


#: Columns of a point's cost: (row key, label).
COST = (("analysis_fps", "analysis fps"), ("render_fps_default", "render fps, default"), ("wall_min", "wall (min)"),
        ("jobs", "jobs"))


def _table(summary: dict, columns, extras=()) -> list[str]:
    """Markdown rows: the setting, the figures of ``columns`` and the row values of ``extras``."""
    head = [SETTING_LABEL[summary["sweep"]], *[label for _, label in (*columns, *extras)]]
    lines = ["| " + " | ".join(head) + " |", "|---:" * len(head) + "|"]
    for r in summary["points"]:
        cells = [_value(r, summary["thesis_choice"]), *[_cell(k, r["figures"]) for k, _ in columns]]
        cells += ["—" if r[k] is None else (str(r[k]) if k == "jobs" else f"{r[k]:.1f}") for k, _ in extras]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def markdown(summary: dict, corpus: str) -> str:
    """``report/sweep_<sweep>.md``: per point the figures of :data:`TABLES`, speeds (frames/s on one
    core), the wall time and jobs of computing it; the ceilings and floors below."""
    lines = [f"Sweep of {summary['setting']} on {corpus}: the same {len(summary['heldout'])} held-out "
             f"utterances at every point. ◆ the thesis' choice ({summary['thesis_choice']}); \"the run\": the "
             "run's own setting (nothing computed for it); wall: computing the point on this machine's cores."]
    for k, (title, columns) in enumerate(TABLES):
        lines += ["", f"### {title}", "", *_table(summary, columns, COST if k == len(TABLES) - 1 else ())]
    lines += ["", "Ceilings and floors (the same real clips at every point):", ""]
    lines += [f"- {BY_KEY[k].label}: {formatted(k, v)}" for k, v in summary["references"].items()]
    return "\n".join(lines) + "\n"


def compact(summary: dict) -> str:
    """The README's table of a sweep: the figures of :data:`COMPACT` and each point's wall time."""
    return "\n".join(_table(summary, COMPACT, (("wall_min", "wall (min)"),))) + "\n"


