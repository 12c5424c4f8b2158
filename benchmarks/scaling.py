"""How the pipeline's cost grows with the corpus: the runs of ``benchmarks/pipeline.py --json``
at several corpus sizes side by side, a table and a figure.

    .venv/bin/python benchmarks/pipeline.py --synthetic 100 --json results/scaling/synthetic_100.json
    .venv/bin/python benchmarks/pipeline.py --synthetic 300 --json results/scaling/synthetic_300.json
    .venv/bin/python benchmarks/scaling.py results/scaling/synthetic_*.json [--figure results/scaling/scaling.png]

Per run: frames, total wall time, CPU, peak RSS (the largest process of any stage), disk, wall,
CPU and disk also per 1,000 frames, and the peak RSS of the per-utterance stages (corpus, align, stabilize:
their jobs hold one utterance at a time, so it should not grow with the corpus). The last
line gives, for wall time, CPU and disk, the cost per frame of the largest run over that of the
smallest (1.00: linear in frames), and the ratio of their peak RSS. The figure draws the same
per 1,000 frames against the frames (log axis).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

#: Stages whose jobs work one utterance at a time (in shards).
PER_UTTERANCE = ("corpus", "align", "stabilize")


def summary(run: dict) -> dict:
    """Totals of one ``pipeline.py --json`` run."""
    stages = run["stages"]
    return {"corpus": run["corpus"], "frames": run["frames"], "wall_s": sum(s["wall_s"] for s in stages),
            "cpu_s": sum(s["cpu_s"] for s in stages), "peak_mb": max(s["peak_mb"] for s in stages),
            "disk_mb": sum(s["disk_mb"] for s in stages),
            "per_utterance_peak_mb": max(s["peak_mb"] for s in stages if s["stage"] in PER_UTTERANCE)}


def table(rows: list[dict]) -> str:
    lines = ["| corpus | frames | wall (s) | CPU (s) | peak RSS (MB) | disk (MB) | wall per 1k frames (s) "
             "| CPU per 1k frames (s) | disk per 1k frames (MB) | per-utterance stages' peak RSS (MB) |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        k = r["frames"] / 1000
        lines.append(f"| {r['corpus']} | {r['frames']} | {r['wall_s']:.0f} | {r['cpu_s']:.0f} | {r['peak_mb']:.0f} "
                     f"| {r['disk_mb']:.0f} | {r['wall_s'] / k:.1f} | {r['cpu_s'] / k:.1f} | {r['disk_mb'] / k:.1f} "
                     f"| {r['per_utterance_peak_mb']:.0f} |")
    if len(rows) > 1:
        small, large = rows[0], rows[-1]
        per_frame = {key: (large[key] / large["frames"]) / (small[key] / small["frames"])
                     for key in ("wall_s", "cpu_s", "disk_mb")}
        lines.append("")
        lines.append(f"{large['corpus']} against {small['corpus']} ({large['frames'] / small['frames']:.1f}x the frames): "
                     f"per frame, wall x{per_frame['wall_s']:.2f}, CPU x{per_frame['cpu_s']:.2f}, "
                     f"disk x{per_frame['disk_mb']:.2f}; peak RSS x{large['peak_mb'] / small['peak_mb']:.2f}, "
                     f"per-utterance stages' peak RSS x{large['per_utterance_peak_mb'] / small['per_utterance_peak_mb']:.2f}")
    return "\n".join(lines)


def figure(rows: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    frames = [r["frames"] for r in rows]
    per_k = {key: [1000 * r[key] / r["frames"] for r in rows] for key in ("wall_s", "cpu_s", "disk_mb")}
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    axes[0].plot(frames, per_k["wall_s"], "o-", label="wall")
    axes[0].plot(frames, per_k["cpu_s"], "s-", label="CPU (summed over processes)")
    axes[0].set_ylabel("seconds per 1,000 frames")
    axes[1].plot(frames, [r["peak_mb"] for r in rows], "o-", label="whole pipeline (largest process)")
    axes[1].plot(frames, [r["per_utterance_peak_mb"] for r in rows], "s--", label="per-utterance stages")
    axes[1].axhline(2000, color="grey", ls=":", label="2 GB")
    axes[1].set_ylabel("peak RSS (MB)")
    axes[2].plot(frames, per_k["disk_mb"], "o-", label="results")
    axes[2].set_ylabel("disk (MB per 1,000 frames)")
    for ax in axes:
        ax.set_xlabel("frames")
        ax.set_xscale("log")
        ax.set_xticks(frames, [f"{f:,}" for f in frames])    # the corpora's own sizes, no minor labels
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=8)
    fig.suptitle("pipeline cost against corpus size (benchmarks/pipeline.py, 2 cores)")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", type=Path, help="outputs of benchmarks/pipeline.py --json")
    ap.add_argument("--figure", type=Path)
    args = ap.parse_args()
    rows = sorted((summary(json.loads(p.read_text())) for p in args.runs), key=lambda r: r["frames"])
    print(table(rows))
    if args.figure:
        figure(rows, args.figure)


if __name__ == "__main__":
    main()
