"""Reference figures: a run's headline figures committed as ``docs/reference/<corpus>.json``,
the README's and docs' tables generated from them, and a new run checked against them.

A reference file: ``{"corpus", "commit", "machine", "command", "figures": {key: value},
"cost": {name: value}, "background"}``; ``figures`` is a run's ``metrics/summary.json`` figures
(:mod:`.summary`), ``cost`` what the run took (not compared: machines of one kind differ 2x),
``background`` the utterance its renders from audio were composited onto (``render/background.json``'s
rule can tie nearly on GRID: when a run's differs, :func:`background_note` says so).
``sweeps``, ``sweeps_commit`` (and ``sweeps_machine``): the points of ``snakemake sweeps`` after
the run (or after a later run whose figures all equal the reference's within tolerance, :func:`add_sweeps`).

Generated tables sit in markdown between ``<!-- reference: <corpus> <group> [pivot] -->`` and
``<!-- /reference -->`` (group ``sweep_<sweep>``: the reference's ``sweeps``, from the run's
``metrics/sweeps.json`` when ``snakemake sweeps`` ran after it); :func:`fill` rewrites them from the
references, each under its :func:`caption`. ``pivot`` prints the figures labelled ``row: column`` as
a row per clip and a column per measure.

Command line::

    python -m speechmorph.report.reference write results/grid_s1 --commit C --machine M [--wall-s S]
        [--peak-rss-mb M] [--sweeps-wall-s S]
    python -m speechmorph.report.reference add-sweeps results/grid_s1 --commit C [--sweeps-wall-s S] [--machine M]
    python -m speechmorph.report.reference fill [--check]      # README.md and docs/*.md
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

from ..artifacts import Background
from ..atomic import read_json, write_json, write_text
from ..errors import InputError
from . import sweep_tables
from .summary import FIGURES, GROUPS, formatted, group_table
from .timing import rule_costs, speeds

REPO = Path(__file__).resolve().parents[3]
REFERENCES = REPO / "docs" / "reference"
#: The markdown files whose generated tables :func:`fill` keeps current.
DOCUMENTS = ("README.md", "docs/*.md")
BLOCK = re.compile(r"(<!-- reference: (\S+) (\S+)( pivot)? -->\n)(.*?)(<!-- /reference -->)", re.S)
#: A run's cost, as the reference lists it: name -> (label, digits).
COST_LABELS = {"wall_min": ("`snakemake all`, every job run, wall (min)", 1),
               "peak_rss_gb": ("peak resident memory of the run (GB)", 2),
               "disk_gb": ("the run's results on disk: the size of its files (GB)", 2),
               "jobs_summed_min": ("the jobs' time summed, as on one core (min)", 1),
               "render_fps_default": ("rendering, default: frames/s on one core", 1),
               "render_fps_thesis": ("rendering, thesis-exact: frames/s on one core", 1),
               "analysis_fps": ("MMM analysis: frames/s on one core", 1),
               "sweeps_wall_min": ("`snakemake sweeps` after the run, every point computed, wall (min)", 1)}


def run_figures(results: Path) -> dict:
    """The figures of the run at ``results`` (its ``metrics/summary.json``)."""
    path = Path(results) / "metrics" / "summary.json"
    if not path.is_file():
        raise InputError(path, f"missing; make the run's summary first "
                               f"(`snakemake {path} --cores all` with the run's --configfile)")
    return read_json(path)["figures"]


def run_background(results: Path) -> str | None:
    """The background utterance of the run at ``results`` (``render/background.json``), or None."""
    found = Background.of(results)
    return found.utterance() if found.path.is_file() else None


def background_note(results: Path, reference: dict) -> str | None:
    """A paragraph when the run's background utterance is not the reference's (else None): the
    figures from audio + transcript are then of other footage, and how to rerun them onto the
    reference's (only the renders from audio and what reads them run again)."""
    ran, ref = run_background(results), reference.get("background")
    if ran is None or ref is None or ran == ref:
        return None
    return (f"The run's renders from audio + transcript were composited onto utterance {ran}, the reference's "
            f"onto {ref} ({Background.PATTERN}'s rule chose another): their figures are of other footage. To "
            f"compare them, run snakemake all again with --config 'render={{background: {ref}}}' added.")


def cost(results: Path, wall_s: float | None, peak_rss_mb: float | None, sweeps_wall_s: float | None = None) -> dict:
    """What the run at ``results`` took: its jobs' summed time and per-frame speeds (benchmark and
    timing files), the size of its files (GB of 10^9 bytes), and the wall time and peak
    memory measured around it (and around `snakemake sweeps` after it) when given."""
    results = Path(results)
    costs = rule_costs(sorted(results.glob("benchmarks/*/*.tsv")))
    rates = speeds(sorted(results.glob("timing/*/*.json")))
    out = {"jobs_summed_min": round(sum(r["summed_s"] for r in costs) / 60, 1),
           "disk_gb": round(disk_bytes(results) / 1e9, 2)}
    for name, key in (("render_fps_default", "rendering, default method"), ("render_fps_thesis", "rendering, thesis method"),
                      ("analysis_fps", "MMM analysis")):
        out[name] = next(round(v, 1) for k, v in rates.items() if k.startswith(key))
    if wall_s is not None:
        out["wall_min"] = round(wall_s / 60, 1)
    if peak_rss_mb is not None:
        out["peak_rss_gb"] = round(peak_rss_mb / 1000, 2)
    if sweeps_wall_s is not None:
        out["sweeps_wall_min"] = round(sweeps_wall_s / 60, 1)
    return _ordered(out)


def disk_bytes(folder: Path) -> int:
    """The apparent size of the files under ``folder`` (bytes; symbolic links not followed)."""
    return sum(p.lstat().st_size for p in Path(folder).rglob("*") if p.is_file() and not p.is_symlink())


def _ordered(spent: dict) -> dict:
    """A cost dict in :data:`COST_LABELS`' order (the tables' rows)."""
    return {k: spent[k] for k in COST_LABELS if k in spent}


def _sweeps_of(path: Path, commit: str) -> dict:
    """A reference's ``sweeps`` and ``sweeps_commit`` from a run's ``metrics/sweeps.json``."""
    return {"sweeps": read_json(path)["sweeps"], "sweeps_commit": commit}


def check(figures: dict, reference: dict) -> list[dict]:
    """Rows (key, label, reference, run, difference, tolerance, verdict) for every reference
    figure; verdict ``ok`` within tolerance, ``moved`` outside it, ``missing`` when the run
    lacks it."""
    rows = []
    for fig in (f for f in FIGURES if f.key in reference["figures"]):
        key, ref = fig.key, reference["figures"][fig.key]
        run = figures.get(key)
        diff = None if run is None else round(run - ref, fig.digits + 1)
        verdict = "missing" if run is None else ("ok" if abs(run - ref) <= fig.tolerance + 1e-9 else "moved")
        rows.append({"key": key, "label": f"{GROUPS[fig.group].split(' (')[0]}: {fig.label}", "reference": ref,
                     "run": run, "difference": diff, "tolerance": fig.tolerance, "verdict": verdict})
    return rows


def check_table(rows: list[dict]) -> str:
    """:func:`check`'s rows as a markdown table, the figures that moved named below it."""
    lines = ["| figure | reference | run | difference | tolerance | verdict |", "|---|---:|---:|---:|---:|---|"]
    for r in rows:
        run = "—" if r["run"] is None else formatted(r["key"], r["run"])
        diff = "—" if r["difference"] is None else f"{r['difference']:+g}"
        lines.append(f"| {r['label']} | {formatted(r['key'], r['reference'])} | {run} | {diff} | "
                     f"{r['tolerance']:g} | {r['verdict']} |")
    bad = [r for r in rows if r["verdict"] != "ok"]
    ok = len(rows) - len(bad)
    lines += ["", f"{ok} of {len(rows)} figures within tolerance" + (":" if bad else "")]
    lines += [f"- {r['verdict']}: {r['label']} ({formatted(r['key'], r['reference'])} -> "
              f"{'—' if r['run'] is None else formatted(r['key'], r['run'])})" for r in bad]
    return "\n".join(lines) + "\n"


def table(reference: dict, group: str, pivot: bool = False) -> str:
    """One group's figures of a reference as a markdown table (``group`` ``cost``: its cost;
    ``sweep_<sweep>``: that sweep's points)."""
    if group.startswith("sweep_"):
        return sweep_tables.compact(reference["sweeps"][group.removeprefix("sweep_")])
    if group != "cost":
        return group_table(reference["figures"], group, pivot)
    spent = reference["cost"]
    rows = [f"| {label} | {spent[k]:.{digits}f} |" for k, (label, digits) in COST_LABELS.items() if k in spent]
    return "\n".join(["| measured | value |", "|---|---:|", *rows]) + "\n"


def read(path: Path) -> dict:
    """The reference file at ``path`` (InputError when it is not JSON)."""
    try:
        return read_json(path)
    except ValueError as err:
        raise InputError(path, f"not a reference file ({err})") from None


def load(corpus: str, folder: Path = REFERENCES) -> dict:
    path = Path(folder) / f"{corpus}.json"
    if not path.is_file():
        raise InputError(path, f"no reference for corpus {corpus!r}")
    return read(path)


def fill(text: str, folder: Path = REFERENCES) -> str:
    """``text`` with every generated table rewritten from the references in ``folder``."""
    def block(m: re.Match) -> str:
        ref = load(m.group(2), folder)
        return m.group(1) + caption(ref, m.group(3)) + table(ref, m.group(3), bool(m.group(4))) + "\n" + m.group(6)
    return BLOCK.sub(block, text)


def caption(reference: dict, group: str) -> str:
    """The italic line above a generated table: the run it comes from, and for the sweeps' tables
    (and a cost that includes their wall time) the later commit and machine they ran on, if other."""
    text = f"the run of commit {reference['commit']} on {reference['machine']}"
    later = reference.get("sweeps_commit", reference["commit"]) != reference["commit"]
    sweeps = (f"`snakemake sweeps` at commit {reference.get('sweeps_commit')} on "
              f"{reference.get('sweeps_machine', reference['machine'])}, after a run whose figures equal those of "
              f"commit {reference['commit']}")
    if later and group.startswith("sweep_"):
        text = sweeps
    elif later and group == "cost" and "sweeps_wall_min" in reference["cost"]:
        text = f"{text}; {sweeps}"
    return f"*{reference['corpus']}: {text}.*\n\n"


def documents(repo: Path = REPO) -> list[Path]:
    return [p for pattern in DOCUMENTS for p in sorted(repo.glob(pattern))]


def write(results: Path, commit: str, machine: str, command: str, wall_s: float | None,
          peak_rss_mb: float | None, out: Path, sweeps_wall_s: float | None = None) -> dict:
    """Write the reference of the run at ``results`` to ``out``; returns it."""
    reference = {"corpus": Path(results).name, "commit": commit, "machine": machine, "command": command,
                 "figures": run_figures(results), "cost": cost(results, wall_s, peak_rss_mb, sweeps_wall_s)}
    background = run_background(results)
    if background is not None:
        reference["background"] = background
    sweeps = Path(results) / "metrics" / "sweeps.json"
    if sweeps.is_file():                # `snakemake sweeps` after the run: the README's sweep tables
        reference.update(_sweeps_of(sweeps, commit))
    write_json(out, reference)
    return reference


def add_sweeps(results: Path, commit: str, sweeps_wall_s: float | None, path: Path, machine: str | None = None) -> dict:
    """Add to the reference at ``path`` the sweeps of the run at ``results`` (its
    ``metrics/sweeps.json``, made at ``commit`` on ``machine``, in ``sweeps_wall_s``), when every
    figure of that run equals the reference's within tolerance (InputError naming those that moved
    otherwise); returns the reference. The run's own cost stays the reference's."""
    reference, results = read(path), Path(results)
    moved = [f"{r['key']} ({r['reference']} -> {r['run']})" for r in check(run_figures(results), reference)
             if r["verdict"] != "ok"]
    if moved:
        raise InputError(results / "metrics" / "summary.json", f"{len(moved)} figures differ from {path}: "
                         f"{', '.join(moved)}; write a new reference (`write`) instead")
    sweeps = results / "metrics" / "sweeps.json"
    if not sweeps.is_file():
        raise InputError(sweeps, "missing; run `snakemake sweeps` after the run first")
    reference.update(_sweeps_of(sweeps, commit))
    reference.pop("sweeps_machine", None)
    if machine is not None:
        reference["sweeps_machine"] = machine
    if sweeps_wall_s is not None:
        reference["cost"] = _ordered({**reference["cost"], "sweeps_wall_min": round(sweeps_wall_s / 60, 1)})
    write_json(path, reference)
    return reference


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m speechmorph.report.reference", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="action", required=True)
    w = sub.add_parser("write", help="write docs/reference/<corpus>.json from a finished run")
    w.add_argument("results", type=Path)
    w.add_argument("--commit", required=True)
    w.add_argument("--machine", required=True)
    w.add_argument("--command", default="snakemake all --cores all --workflow-profile profiles/default")
    w.add_argument("--wall-s", type=float)
    w.add_argument("--peak-rss-mb", type=float)
    w.add_argument("--sweeps-wall-s", type=float, help="the wall time of `snakemake sweeps` after the run")
    a = sub.add_parser("add-sweeps", help="add the sweeps after a run that reproduces the reference's figures")
    a.add_argument("results", type=Path)
    a.add_argument("--commit", required=True, help="the commit `snakemake sweeps` ran at")
    a.add_argument("--sweeps-wall-s", type=float, help="the wall time of `snakemake sweeps` after the run")
    a.add_argument("--machine", help="the machine `snakemake sweeps` ran on (default: the run's)")
    f = sub.add_parser("fill", help="rewrite the generated tables of README.md and docs/*.md")
    f.add_argument("--check", action="store_true", help="only report the files whose tables are stale")
    args = parser.parse_args(argv)
    if args.action in ("write", "add-sweeps"):
        out = REFERENCES / f"{args.results.name}.json"
        try:
            if args.action == "write":
                write(args.results, args.commit, args.machine, args.command, args.wall_s, args.peak_rss_mb, out,
                      args.sweeps_wall_s)
            else:
                add_sweeps(args.results, args.commit, args.sweeps_wall_s, out, args.machine)
        except InputError as err:
            print(f"error: {err}", file=sys.stderr)
            return 2
        print(f"{'wrote' if args.action == 'write' else 'added the sweeps to'} {out}")
        return 0
    stale = []
    for path in documents():
        text = path.read_text()
        new = fill(text)
        if new != text:
            stale.append(path)
            if not args.check:
                write_text(path, new)
    verb = "stale" if args.check else "rewrote"
    print("\n".join(f"{verb} {p.relative_to(REPO)}" for p in stale) or "every generated table is current")
    return 1 if args.check and stale else 0


if __name__ == "__main__":
    sys.exit(main())
