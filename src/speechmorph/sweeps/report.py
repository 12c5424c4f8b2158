"""The sweeps' tables and figures: per point the quality figures the pipeline measures (the run's
``metrics/summary.json`` figures of the point, :mod:`speechmorph.report.summary`), its speeds and
what computing it took; ``metrics/sweeps.json``, ``report/sweep_<sweep>.md`` and ``.png``."""

from __future__ import annotations

from pathlib import Path

from ..atomic import read_json
from ..report.reference import cost
from ..report.summary import BY_KEY, formatted

#: The thesis' choice of each sweep's setting, marked in the figures (None: the largest value, the
#: thesis trained on all of its corpus).
THESIS_CHOICE = {"prototypes": 46, "corpus_size": None}
#: The setting's label in the tables and figures.
SETTING_LABEL = {"prototypes": "prototypes N", "corpus_size": "training utterances"}
#: The figures of each point in the table: (summary key, short label).
COLUMNS = (("mmm.mmm.psnr", "MMM held-out PSNR"), ("mmm.mmm.ssim", "MMM held-out SSIM"),
           ("render.thesis.psnr", "re-synthesis PSNR, thesis"), ("render.thesis.ssim", "re-synthesis SSIM, thesis"),
           ("render.default.psnr", "re-synthesis PSNR, default"), ("render.default.ssim", "re-synthesis SSIM, default"),
           ("lipsync.from_audio.thesis.opening_r", "opening r, thesis"),
           ("lipsync.from_audio.default.opening_r", "opening r, default"),
           ("lipsync.from_audio.thesis.lmd", "LMD, thesis"), ("lipsync.from_audio.default.lmd", "LMD, default"),
           ("lipsync.from_audio.thesis.amplitude", "amplitude, thesis"),
           ("lipsync.from_audio.default.amplitude", "amplitude, default"),
           ("mouth.from_audio.thesis.teeth_recall", "teeth recall, thesis"),
           ("mouth.from_audio.default.teeth_recall", "teeth recall, default"),
           ("mouth.from_audio.thesis.sharpness_ratio", "sharpness, thesis"),
           ("mouth.from_audio.default.sharpness_ratio", "sharpness, default"),
           ("turing.observer.thesis", "observer %, thesis"), ("turing.observer.default", "observer %, default"))
#: The ceilings (real video treated the same way) and floors beside the points, when measured.
REFERENCES = {"lipsync.from_audio.reencoded.opening_r": "opening r", "lipsync.from_audio.reencoded.lmd": "LMD",
              "lipsync.from_audio.frozen.lmd": "LMD", "mouth.from_audio.reencoded.teeth_recall": "teeth recall",
              "mouth.from_audio.reencoded.sharpness_ratio": "sharpness"}


def point_row(point: dict) -> dict:
    """One point of ``point.json`` (:func:`speechmorph.sweeps.points.sweep_point`) with its figures
    (the summary of its results folder), speeds and cost."""
    results = Path(point["results"])
    figures = read_json(results / "metrics" / "summary.json")["figures"]
    speeds = cost(results, None, None)
    computed = point["computed"]
    return {"value": point["value"], "same_as_run": point["same_as_run"], "figures": figures,
            "training_utterances": point["training_utterances"],
            "analysis_fps": speeds.get("analysis_fps"), "render_fps_default": speeds.get("render_fps_default"),
            "render_fps_thesis": speeds.get("render_fps_thesis"),
            "wall_min": None if computed is None else round(computed["wall_s"] / 60, 1),
            "cpu_min": None if computed is None else round(computed["cpu_s"] / 60, 1),
            "jobs": None if computed is None else sum(computed["jobs"].values()),
            "jobs_by_rule": {} if computed is None else computed["jobs"]}


def sweep_summary(sweep: str, points: list[dict]) -> dict:
    """A sweep's points (rows sorted by value), the ceilings and floors measured by every point
    (the same real clips: they agree; the first is kept) and the thesis' choice."""
    heldout = {tuple(p["heldout"]) for p in points}
    if len(heldout) > 1:
        raise ValueError(f"sweep {sweep}: the points held out different utterances ({len(heldout)} sets); "
                         "every point must be measured on the run's held-out utterances")
    rows = sorted((point_row(p) for p in points), key=lambda r: r["value"])
    refs = {k: rows[0]["figures"][k] for k in REFERENCES if rows and k in rows[0]["figures"]}
    choice = THESIS_CHOICE[sweep] if THESIS_CHOICE[sweep] is not None else max((r["value"] for r in rows), default=None)
    return {"sweep": sweep, "setting": points[0]["setting"] if points else None, "thesis_choice": choice,
            "heldout": list(heldout.pop()) if heldout else [], "points": rows, "references": refs}


def _cell(key: str, figures: dict) -> str:
    return formatted(key, figures[key]) if key in figures else "—"


def markdown(summary: dict, corpus: str) -> str:
    """``report/sweep_<sweep>.md``: a row per point (figures, speeds, wall time), the ceilings below."""
    sweep = summary["sweep"]
    head = [SETTING_LABEL[sweep], *[label for _, label in COLUMNS], "analysis fps", "render fps, default",
            "wall (min)", "jobs"]
    lines = [f"Sweep of {summary['setting']} on {corpus} (the thesis' choice: {summary['thesis_choice']}): "
             f"the same {len(summary['heldout'])} held-out utterances at every point; speeds in frames/s on one "
             "core; the wall time of computing the point on the machine's cores.", "",
             "| " + " | ".join(head) + " |", "|---:" * len(head) + "|"]
    for r in summary["points"]:
        value = f"{r['value']} (the run)" if r["same_as_run"] else str(r["value"])
        value += " ◆" if r["value"] == summary["thesis_choice"] else ""
        cells = [value, *[_cell(k, r["figures"]) for k, _ in COLUMNS],
                 *[("—" if r[k] is None else f"{r[k]:.1f}") for k in ("analysis_fps", "render_fps_default", "wall_min")],
                 "—" if r["jobs"] is None else str(r["jobs"])]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "◆ the thesis' choice. Ceilings and floors (the same real clips at every point):", ""]
    lines += [f"- {BY_KEY[k].label}, {REFERENCES[k]}: {formatted(k, v)}" for k, v in summary["references"].items()]
    return "\n".join(lines) + "\n"


#: The figure's panels: (title, [(summary key, line label)], [(reference key, label)]).
PANELS = (("MMM and re-synthesis PSNR (dB)", [("mmm.mmm.psnr", "MMM analysis-synthesis"),
                                              ("render.thesis.psnr", "re-synthesis, thesis"),
                                              ("render.default.psnr", "re-synthesis, default")], []),
          ("MMM and re-synthesis SSIM", [("mmm.mmm.ssim", "MMM analysis-synthesis"),
                                         ("render.thesis.ssim", "re-synthesis, thesis"),
                                         ("render.default.ssim", "re-synthesis, default")], []),
          ("from audio: landmark opening r", [("lipsync.from_audio.thesis.opening_r", "thesis"),
                                              ("lipsync.from_audio.default.opening_r", "default")],
           [("lipsync.from_audio.reencoded.opening_r", "ceiling")]),
          ("from audio: LMD (% inter-ocular)", [("lipsync.from_audio.thesis.lmd", "thesis"),
                                                ("lipsync.from_audio.default.lmd", "default")],
           [("lipsync.from_audio.reencoded.lmd", "ceiling"), ("lipsync.from_audio.frozen.lmd", "floor, frozen")]),
          ("from audio: teeth recall", [("mouth.from_audio.thesis.teeth_recall", "thesis"),
                                        ("mouth.from_audio.default.teeth_recall", "default")],
           [("mouth.from_audio.reencoded.teeth_recall", "ceiling")]),
          ("objective observer accuracy (%)", [("turing.observer.thesis", "thesis"),
                                               ("turing.observer.default", "default")], []))


def figure(summary: dict, path: Path, corpus: str) -> None:
    """``report/sweep_<sweep>.png``: each panel a figure against the setting, the ceilings and floors
    as horizontal lines (chance, 50 %, for the observer), the thesis' choice as a vertical one."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = summary["points"]
    x = [r["value"] for r in rows]
    fig, axes = plt.subplots(2, 3, figsize=(13, 7))
    for ax, (title, lines, refs) in zip(axes.flat, PANELS):
        for key, label in lines:
            ys = [r["figures"].get(key, float("nan")) for r in rows]
            ax.plot(x, ys, "o-", label=label)
        for key, label in refs:
            if key in summary["references"]:
                ax.axhline(summary["references"][key], ls="--", c="grey" if "ceiling" in label else "k", lw=1,
                           label=label)
        if title.startswith("objective observer"):
            ax.axhline(50, ls="--", c="grey", lw=1, label="chance (ideal)")
        if summary["thesis_choice"] is not None:
            ax.axvline(summary["thesis_choice"], c="tab:red", lw=0.8, alpha=0.6, label="the thesis' choice")
        ax.set_title(title, fontsize=10)
        ax.set_xlabel(SETTING_LABEL[summary["sweep"]])
        ax.legend(fontsize=7)
    fig.suptitle(f"{summary['setting']} sweep on {corpus}: the held-out utterances at every point")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
