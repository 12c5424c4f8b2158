"""The timing table of a run (thesis chapter 9): time and memory of each rule from Snakemake's
benchmark files, with the per-frame speeds the metrics record.

Benchmark files are ``results/<corpus>/benchmarks/<rule>/<wildcard values>.tsv``; per rule:
the number of jobs, the summed job time (s, as if run one after another on one core), the
longest job, and the largest peak resident memory of any job (MB).
"""

from __future__ import annotations

import csv
from collections import defaultdict
from pathlib import Path

def rule_costs(benchmark_files: list[Path]) -> list[dict]:
    """Rows (rule, jobs, summed_s, longest_s, peak_mb) of a run's benchmark files (the rule is
    the name of the file's folder)."""
    jobs = defaultdict(list)
    for tsv in sorted(map(Path, benchmark_files)):
        with open(tsv) as fh:
            for row in csv.DictReader(fh, delimiter="\t"):
                jobs[tsv.parent.name].append((float(row["s"]), float(row["max_rss"] or 0)))
    return [{"rule": rule, "jobs": len(v), "summed_s": round(sum(s for s, _ in v), 1),
             "longest_s": round(max(s for s, _ in v), 1), "peak_mb": round(max(m for _, m in v))}
            for rule, v in jobs.items()]


def speeds(stabilize: dict, mmm: dict, render: dict) -> dict[str, float]:
    """The per-frame speeds (frames/s on one core) the stages' metrics record."""
    stab = stabilize["frames_per_second_one_core"]
    return {"stabilisation: head tracking": stab["motion"], "stabilisation: warping": stab["warp"],
            "MMM analysis (alpha, one warp per prototype, beta QP)": mmm["analysis"]["frames_per_second_one_core"],
            "concatenated flows": mmm["graph"]["flows_per_second"],
            "rendering (trajectory, synthesis, noise, compositing, encoding)":
                render["render_frames_per_second_one_core"]}


def markdown(rows: list[dict], speeds: dict[str, float] | None = None) -> str:
    """The timing table, and the per-frame speeds (frames/s on one core) below it when given."""
    lines = ["| rule | jobs | summed time (s) | longest job (s) | peak memory (MB) |", "|---|---:|---:|---:|---:|"]
    lines += [f"| {r['rule']} | {r['jobs']} | {r['summed_s']:.1f} | {r['longest_s']:.1f} | {r['peak_mb']} |" for r in rows]
    if speeds:
        lines += ["", "| per-frame work | frames/s on one core |", "|---|---:|"]
        lines += [f"| {k} | {v:.1f} |" for k, v in speeds.items()]
    return "\n".join(lines) + "\n"
