"""Cost of the whole pipeline, stage by stage: wall time, summed CPU, peak memory and disk,
each also as a multiple of decoding the corpus' videos once (a baseline measured in the same run).

    .venv/bin/python benchmarks/pipeline.py --configfile configs/grid_s1.yaml     # runs it
    .venv/bin/python benchmarks/pipeline.py --configfile configs/grid_s1.yaml --cores 1
    .venv/bin/python benchmarks/pipeline.py --synthetic 100 --json scaling_100.json  # scaling
    .venv/bin/python benchmarks/pipeline.py --compare 8766ae5 --configfile configs/grid_s1.yaml

Runs ``snakemake <stage>`` for each pipeline stage in order (the DVC stages, each a
Snakemake target; a stage whose outputs are current runs nothing), then decodes every
source video of the corpus on one core. Per stage: wall time; CPU seconds of Snakemake and
all its jobs (``wait4``'s rusage of the process tree); peak resident memory of the largest
single process (MB); what the stage added under ``results/<corpus>`` (MB, allocated
blocks). ``--synthetic N`` runs the synthetic corpus with N utterances
(``results/synthetic_N``). The stages run one after another, so the summed wall time is
at least that of one ``snakemake all``, which may overlap stages. Like ``make all``, every run
writes bytecode (``PYTHONDONTWRITEBYTECODE`` unset), so a job does not recompile its imports.

``--compare COMMIT`` instead runs ``snakemake all`` from empty results twice, one after the
other on this machine: in a git worktree of COMMIT (the baseline), then in one of HEAD (this
commit; uncommitted changes are not in it), each with its own ``--configfile`` files and its own
package code (``PYTHONPATH``), this checkout's ``.venv`` and ``node_modules``, and ``../shared``
beside it. It prints each run's wall time, CPU time, peak RSS of the largest process and the disk
its results take, and this commit's ratios to the baseline. The worktrees are under
``../.speechmorph-compare/`` and removed afterwards unless ``--keep``.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]
STAGES = ("corpus", "align", "masks", "stabilize", "mmm", "trajectory", "render", "lipsync", "turing", "report")


def disk_mb(folder: Path) -> float:
    """Allocated size of everything under ``folder`` (MB, like ``du``)."""
    total = 0
    for root, _, files in os.walk(folder):
        for name in files:
            st = os.lstat(os.path.join(root, name))
            total += st.st_blocks * 512
    return total / 1e6


def run_measured(cmd: list[str], cwd: Path, log: Path) -> dict:
    """Run ``cmd`` (output to ``log``); its wall time (s), the CPU time of it and all its
    descendants (s) and the peak RSS of its largest process (MB). A failure raises, naming the log."""
    start = time.monotonic()
    with open(log, "w") as out:
        proc = subprocess.Popen(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(proc.pid, 0)        # rusage of the whole process tree
        proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({proc.returncode}); see {log}")
    return {"wall_s": time.monotonic() - start, "cpu_s": usage.ru_utime + usage.ru_stime,
            "peak_mb": usage.ru_maxrss / 1024}


DECODE = "import sys\nfrom speechmorph import media\nprint(sum(1 for p in sys.argv[1:] for _ in media.iter_frames(p)))\n"


def source_videos(config: dict, results: Path) -> list[Path]:
    """The corpus' source videos (for the synthetic corpus, those the corpus stage generated)."""
    corpus = config["corpus"]
    if corpus["kind"] == "synthetic":
        return sorted((results / "corpus" / "source").glob("*.mkv"))
    root = REPO / corpus["path"]
    return sorted((root / "video").glob("*.mpg")) if corpus["kind"] == "grid" else sorted(
        p for p in root.iterdir() if p.suffix.lower() in {".mkv", ".mp4", ".mpg", ".avi", ".mov"})


def main() -> None:
    from speechmorph import config as params

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--configfile", action="append", default=[], help="overlays on params.yaml, as for snakemake")
    ap.add_argument("--synthetic", type=int, metavar="N", help="the synthetic corpus with N utterances")
    ap.add_argument("--cores", default="2")
    ap.add_argument("--json", type=Path, help="also write the measurements here (for benchmarks/scaling.py)")
    ap.add_argument("--compare", metavar="COMMIT", help="run COMMIT and HEAD from empty results, one after the other")
    ap.add_argument("--keep", action="store_true", help="with --compare: keep the worktrees and their results")
    args = ap.parse_args()
    # As `make all` runs it (Makefile): every rule job is a fresh Python process, and without
    # cached bytecode each one would recompile every module it imports.
    os.environ.pop("PYTHONDONTWRITEBYTECODE", None)
    if args.compare:
        print(compare(args.compare, args.configfile, args.cores, keep=args.keep))
        return
    overlays = list(args.configfile)
    if args.synthetic:
        overlay = REPO / "results" / f"benchmark_logs_synthetic_{args.synthetic}" / "corpus.yaml"
        overlay.parent.mkdir(parents=True, exist_ok=True)
        overlay.write_text(yaml.safe_dump({"corpus": {"name": f"synthetic_{args.synthetic}", "kind": "synthetic",
                                                      "synthetic": {"n_utterances": args.synthetic}}}))
        overlays.append(str(overlay))
    config = params.load([REPO / "params.yaml", *overlays], REPO)
    results = REPO / "results" / config["corpus"]["name"]
    logs = REPO / "results" / f"benchmark_logs_{config['corpus']['name']}"
    logs.mkdir(parents=True, exist_ok=True)
    options = ["--cores", args.cores] + (["--configfile", *overlays] if overlays else [])
    rows = []
    for stage in STAGES:
        before = disk_mb(results) if results.exists() else 0.0
        cost = run_measured([sys.executable, "-m", "snakemake", stage, *options], REPO, logs / f"{stage}.log")
        rows.append({"stage": stage, **cost, "disk_mb": disk_mb(results) - before})
        print(f"{stage}: {cost['wall_s']:.0f} s", file=sys.stderr, flush=True)
    videos = source_videos(config, results)
    decode = run_measured([sys.executable, "-c", DECODE, *map(str, videos)], REPO, logs / "decode.log")
    frames = int((logs / "decode.log").read_text().split()[-1])
    print(table(rows, decode, frames, len(videos), config["corpus"]["name"], args.cores))
    if args.json:
        args.json.write_text(json.dumps({"corpus": config["corpus"]["name"], "videos": len(videos), "frames": frames,
                                         "cores": args.cores, "stages": rows, "decode": decode}, indent=1) + "\n")


def worktree(commit: str, where: Path) -> Path:
    """A detached git worktree of ``commit`` at ``where`` (made anew), with this checkout's
    ``.venv`` and ``node_modules`` linked in and ``../shared`` beside it as beside this repository."""
    if where.exists():
        subprocess.run(["git", "worktree", "remove", "--force", str(where)], cwd=REPO, check=False,
                       capture_output=True)
        shutil.rmtree(where, ignore_errors=True)
    where.parent.mkdir(parents=True, exist_ok=True)
    subprocess.run(["git", "worktree", "add", "--detach", "--force", str(where), commit], cwd=REPO, check=True,
                   capture_output=True)
    for name in (".venv", "node_modules"):
        if (REPO / name).exists():
            (where / name).symlink_to(REPO / name)
    shared = where.parent / "shared"
    if (REPO.parent / "shared").exists() and not shared.exists():
        shared.symlink_to((REPO.parent / "shared").resolve())
    return where


def compare(commit: str, overlays: list[str], cores: str, *, keep: bool = False) -> str:
    """Run ``snakemake all`` from empty results at ``commit`` and at HEAD, one after the other
    (see the module text); returns the table of their costs and ratios."""
    from speechmorph import config as params

    base = REPO.parent / ".speechmorph-compare"
    names = {}
    for label, rev in (("baseline", commit), ("this", "HEAD")):
        names[label] = subprocess.run(["git", "rev-parse", "--short", rev], cwd=REPO, check=True,
                                      capture_output=True, text=True).stdout.strip()
    runs = {}
    try:
        for label in ("baseline", "this"):
            tree = worktree(names[label], base / label)
            corpus = params.load([tree / "params.yaml", *(tree / o for o in overlays)], tree)["corpus"]["name"]
            env = {**os.environ, "PYTHONPATH": str(tree / "src"), "NUMBA_CACHE_DIR": str(tree / ".numba_cache")}
            cmd = [sys.executable, "-m", "snakemake", "all", "--cores", cores, *(["--configfile", *overlays] if overlays else [])]
            print(f"{label} ({names[label]}): {' '.join(cmd[1:])} in {tree}", file=sys.stderr, flush=True)
            start, log = time.monotonic(), base / f"{label}.log"
            with open(log, "w") as out:
                proc = subprocess.Popen(cmd, cwd=tree, env=env, stdout=out, stderr=subprocess.STDOUT)
                _, status, usage = os.wait4(proc.pid, 0)
            if os.waitstatus_to_exitcode(status) != 0:
                raise RuntimeError(f"{label} ({names[label]}): snakemake all failed; see {log}")
            runs[label] = {"wall_s": time.monotonic() - start, "cpu_s": usage.ru_utime + usage.ru_stime,
                           "peak_mb": usage.ru_maxrss / 1024, "disk_mb": disk_mb(tree / "results" / corpus)}
            print(f"{label}: {runs[label]['wall_s']:.0f} s", file=sys.stderr, flush=True)
    finally:
        if not keep:
            for label in ("baseline", "this"):
                subprocess.run(["git", "worktree", "remove", "--force", str(base / label)], cwd=REPO, check=False,
                               capture_output=True)
    lines = [f"`snakemake all --cores {cores}{''.join(' --configfile ' + o for o in overlays)}` from empty results, "
             "one run after the other on this machine", "",
             "| run | commit | wall (s) | CPU (s) | peak RSS (MB) | disk (MB) |", "|---|---|---:|---:|---:|---:|"]
    for label, r in runs.items():
        lines.append(f"| {label} | {names[label]} | {r['wall_s']:.0f} | {r['cpu_s']:.0f} | {r['peak_mb']:.0f} | "
                     f"{r['disk_mb']:.0f} |")
    b, t = runs["baseline"], runs["this"]
    lines.append(f"| this / baseline | | {t['wall_s'] / b['wall_s']:.2f} | {t['cpu_s'] / b['cpu_s']:.2f} | "
                 f"{t['peak_mb'] / b['peak_mb']:.2f} | {t['disk_mb'] / b['disk_mb']:.2f} |")
    return "\n".join(lines)


def table(rows: list[dict], decode: dict, frames: int, videos: int, corpus: str, cores: str) -> str:
    """The markdown table: one row per stage, the total, the decode baseline."""
    total = {"stage": "**total**", "wall_s": sum(r["wall_s"] for r in rows), "cpu_s": sum(r["cpu_s"] for r in rows),
             "peak_mb": max(r["peak_mb"] for r in rows), "disk_mb": sum(r["disk_mb"] for r in rows)}
    lines = [f"{corpus}: {videos} videos, {frames} frames, --cores {cores}", "",
             "| stage | wall (s) | CPU (s) | peak RSS (MB) | disk added (MB) | wall / decode | CPU / decode |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    for r in rows + [total]:
        lines.append(f"| {r['stage']} | {r['wall_s']:.1f} | {r['cpu_s']:.1f} | {r['peak_mb']:.0f} | {r['disk_mb']:.0f} "
                     f"| {r['wall_s'] / decode['wall_s']:.1f} | {r['cpu_s'] / decode['cpu_s']:.1f} |")
    lines.append(f"| decode every video once (one core) | {decode['wall_s']:.1f} | {decode['cpu_s']:.1f} "
                 f"| {decode['peak_mb']:.0f} | | 1.0 | 1.0 |")
    return "\n".join(lines)


if __name__ == "__main__":
    main()
