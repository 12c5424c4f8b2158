"""The timing table of a run (thesis chapter 9): time and memory of each rule from Snakemake's
benchmark files, with the per-frame speeds the metrics record.

Benchmark files are ``results/<corpus>/benchmarks/<stage>/<rule or folder>/...tsv``; per rule:
the number of jobs, the summed job time (s, as if run one after another on one core), the
longest job, and the largest peak resident memory of any job (MB).
"""

from __future__ import annotations

import csv
import re
from collections import defaultdict
from pathlib import Path

SHARD = re.compile(r"(_[0-9][0-9.e+-]*)+$")


def rule_of(path: Path, root: Path, ids: set[str]) -> str:
    """``stabilize/motion/<id>.tsv`` -> ``stabilize/motion``; ``mmm/analyze_shard_3.tsv`` -> ``mmm/analyze_shard``."""
    rel = path.relative_to(root)
    folder = "/".join(rel.parts[:-1])
    return folder if rel.stem in ids else f"{folder}/{SHARD.sub('', rel.stem)}"


def rule_costs(results: Path) -> list[dict]:
    """Rows (rule, jobs, summed_s, longest_s, peak_mb) of a run's benchmark files."""
    root = Path(results) / "benchmarks"
    with open(Path(results) / "corpus" / "manifest.tsv") as fh:
        ids = {row["id"] for row in csv.DictReader(fh, delimiter="\t")}
    jobs = defaultdict(list)
    for tsv in sorted(root.rglob("*.tsv")):
        with open(tsv) as fh:
            for row in csv.DictReader(fh, delimiter="\t"):
                jobs[rule_of(tsv, root, ids)].append((float(row["s"]), float(row["max_rss"] or 0)))
    return [{"rule": rule, "jobs": len(v), "summed_s": round(sum(s for s, _ in v), 1),
             "longest_s": round(max(s for s, _ in v), 1), "peak_mb": round(max(m for _, m in v))}
            for rule, v in jobs.items()]


def markdown(rows: list[dict], speeds: dict[str, float] | None = None) -> str:
    """The timing table, and the per-frame speeds (frames/s on one core) below it when given."""
    lines = ["| rule | jobs | summed time (s) | longest job (s) | peak memory (MB) |", "|---|---:|---:|---:|---:|"]
    lines += [f"| {r['rule']} | {r['jobs']} | {r['summed_s']:.1f} | {r['longest_s']:.1f} | {r['peak_mb']} |" for r in rows]
    if speeds:
        lines += ["", "| per-frame work | frames/s on one core |", "|---|---:|"]
        lines += [f"| {k} | {v:.1f} |" for k, v in speeds.items()]
    return "\n".join(lines) + "\n"
