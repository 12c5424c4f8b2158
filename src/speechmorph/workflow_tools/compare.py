"""Two results folders compared output by output, timings aside: what "the same outputs" means
for the reproducibility tests and for checking that a change left the numbers alone.

    python -m speechmorph.workflow_tools.compare results_a/synthetic results_b/synthetic

Logs, benchmarks and the timing files (``timing/``, with the timing table) are left out; JSON
files are compared without timing keys (wall times and rates: ``fit_s``, ``seconds``,
``frames_per_second``, ``real_time_factor``, ``ms_per_solve``; outputs have none since the times
moved to ``timing/``, but older runs do), ``.npz`` files array by array without such keys;
every other file byte for byte.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import re
import sys
from pathlib import Path

import numpy as np

TIMING_KEY = re.compile(r"(^|_)s$|second|time_factor|^ms_")
LEFT_OUT = ("logs/", "benchmarks/", "timing/", "report/table_timing.md")


def without_timings(value):
    """``value`` (parsed JSON) without the keys of :data:`TIMING_KEY`, at any depth (NaN as "NaN",
    so that equal files compare equal)."""
    if isinstance(value, float) and value != value:
        return "NaN"
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if not TIMING_KEY.search(k)}
    return [without_timings(v) for v in value] if isinstance(value, list) else value


def fingerprint(path: Path) -> object:
    """What is compared of one file: its JSON without timings, its arrays' digests, or its bytes' digest."""
    if path.suffix == ".json":
        return without_timings(json.loads(path.read_text()))
    if path.suffix == ".npz":
        with np.load(path, allow_pickle=False) as z:
            return {k: hashlib.sha256(np.ascontiguousarray(z[k]).tobytes()).hexdigest()
                    for k in z.files if not TIMING_KEY.search(k)}
    return hashlib.sha256(path.read_bytes()).hexdigest()


def content_digest(path: str | Path) -> str:
    """SHA-256 of :func:`fingerprint` (hex): equal for files that compare equal, timings aside
    (an .npz written again with the same arrays has other bytes: its zip entries are dated)."""
    return hashlib.sha256(json.dumps(fingerprint(Path(path)), sort_keys=True).encode()).hexdigest()


def outputs(root: str | Path) -> dict[str, object]:
    """relative path -> :func:`fingerprint`, for every file under ``root`` but :data:`LEFT_OUT`."""
    root = Path(root)
    return {rel: fingerprint(p) for p in sorted(root.rglob("*"))
            if p.is_file() and not (rel := p.relative_to(root).as_posix()).startswith(LEFT_OUT)}


def differences(a: dict[str, object], b: dict[str, object]) -> list[str]:
    """Files only in one of two :func:`outputs`, or different in both."""
    return sorted(k for k in a.keys() | b.keys() if a.get(k) != b.get(k))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("first", type=Path)
    parser.add_argument("second", type=Path)
    args = parser.parse_args(argv)
    a, b = outputs(args.first), outputs(args.second)
    diff = differences(a, b)
    print(f"{len(a)} and {len(b)} files compared (timings aside); {len(diff)} differ")
    for rel in diff:
        print(f"  {rel}")
    return 1 if diff else 0


if __name__ == "__main__":
    sys.exit(main())
