"""The sweeps' summaries and figures: per point the quality figures the pipeline measures (the
``metrics/summary.json`` figures of the point, :mod:`speechmorph.report.summary`), its speeds and
what computing it took (``metrics/sweeps.json``), and ``report/sweep_<sweep>.png``; the tables are
:mod:`speechmorph.report.sweep_tables`'."""

from __future__ import annotations

from pathlib import Path

from ..atomic import read_json
from ..report.reference import cost
from ..report.sweep_tables import SETTING_LABEL, THESIS_CHOICE

#: The ceilings (real video treated the same way) and floors beside the points, when measured.
REFERENCES = ("lipsync.from_audio.reencoded.opening_r", "lipsync.from_audio.reencoded.lmd",
              "lipsync.from_audio.frozen.lmd", "mouth.from_audio.reencoded.teeth_recall",
              "mouth.from_audio.reencoded.sharpness_ratio")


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


#: One colour per method in every panel ("re-synthesis, thesis" and "thesis" alike); others green.
METHOD_COLORS = {"thesis": "tab:blue", "default": "tab:orange"}


def figure(summary: dict, path: Path, corpus: str) -> None:
    """``report/sweep_<sweep>.png``: each panel a figure against the setting, the ceilings and floors
    as horizontal lines (chance, 50 %, for the observer), the thesis' choice as a vertical one; each
    panel's legend below it, where it hides no point."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = summary["points"]
    x = [r["value"] for r in rows]
    fig, axes = plt.subplots(2, 3, figsize=(13, 8.6))
    for ax, (title, lines, refs) in zip(axes.flat, PANELS):
        for key, label in lines:
            ys = [r["figures"].get(key, float("nan")) for r in rows]
            ax.plot(x, ys, "o-", label=label, c=METHOD_COLORS.get(label.split(", ")[-1], "tab:green"))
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
        ax.set_xticks(x)                      # the swept values (integers), not fractions between them
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, frameon=False)  # off the data
    fig.suptitle(f"{summary['setting']} sweep on {corpus}: the held-out utterances at every point")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
