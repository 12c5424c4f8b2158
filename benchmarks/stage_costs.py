"""Time and memory of each rule of a finished run, from Snakemake's benchmark files; prints a table.

    .venv/bin/python benchmarks/stage_costs.py [--results results/grid_s1]

See :mod:`speechmorph.report.timing` (the pipeline writes the same table, with the
per-frame speeds, to ``results/<corpus>/timing/table_timing.md``).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from speechmorph.report.timing import markdown, rule_costs

REPO = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", type=Path, default=REPO / "results" / "grid_s1")
    print(markdown(rule_costs(sorted((ap.parse_args().results / "benchmarks").rglob("*.tsv")))), end="")


if __name__ == "__main__":
    main()
