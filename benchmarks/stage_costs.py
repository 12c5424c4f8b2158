"""Time and memory of each rule of a finished run, from Snakemake's benchmark files; prints a table.

    .venv/bin/python benchmarks/stage_costs.py [--results results/grid_s1]

Per rule: the number of jobs, the summed job time (s, as if run one after another on
one core), the longest job, and the largest peak resident memory of any job (MB).
Job files are ``results/<corpus>/benchmarks/<stage>/<rule or folder>/...tsv``.
"""

from __future__ import annotations

import argparse
import csv
import re
from collections import defaultdict
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


SHARD = re.compile(r"(_[0-9][0-9.e+-]*)+$")


def rule_of(path: Path, root: Path, ids: set[str]) -> str:
    """``stabilize/motion/<id>.tsv`` -> ``stabilize/motion``; ``mmm/analyze_shard_3.tsv`` -> ``mmm/analyze_shard``."""
    rel = path.relative_to(root)
    folder = "/".join(rel.parts[:-1])
    return folder if rel.stem in ids else f"{folder}/{SHARD.sub('', rel.stem)}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", type=Path, default=REPO / "results" / "grid_s1")
    args = ap.parse_args()
    root = args.results / "benchmarks"
    with open(args.results / "corpus" / "manifest.tsv") as fh:
        ids = {row["id"] for row in csv.DictReader(fh, delimiter="\t")}
    jobs = defaultdict(list)
    for tsv in sorted(root.rglob("*.tsv")):
        with open(tsv) as fh:
            for row in csv.DictReader(fh, delimiter="\t"):
                jobs[rule_of(tsv, root, ids)].append((float(row["s"]), float(row["max_rss"] or 0)))
    print("| rule | jobs | summed time (s) | longest job (s) | peak memory (MB) |")
    print("|---|---:|---:|---:|---:|")
    for rule, values in jobs.items():
        print(f"| {rule} | {len(values)} | {sum(s for s, _ in values):.1f} | {max(s for s, _ in values):.1f} | "
              f"{max(m for _, m in values):.0f} |")


if __name__ == "__main__":
    main()
