"""One point of a sweep: a run of the MMM stage onward with one setting changed, in its own results
folder ``results/<corpus>/sweeps/<sweep>/<value>/``.

The point's folder links (relative symlinks) the run's outputs that no swept setting changes,
:data:`SHARED`: the corpus, alignment, masks and stabilization, and the real clips' landmarks and
encodings (an ingested utterance's ``record.json`` is copied, its source video's relative path
re-rooted: the point's folder lies deeper than the run's). Its nested Snakemake run may use only the other rules (``--allowed-rules``), so no job of
those stages runs inside a point. A value equal to the run's own setting is the run itself: nothing
is computed for it. Each call appends to the point's ``sweep_runs.jsonl`` (wall and CPU time, the
jobs run), so that a later call with nothing to do still reports what computing the point took.
"""

from __future__ import annotations

import copy
import json
import logging
import os
import re
import resource
import subprocess
import sys
import time
from pathlib import Path

import yaml

from ..artifacts import RECORD, Region, path_from, resolve_from

log = logging.getLogger(__name__)

#: Sweep name -> the setting (a key path into the params) its values set.
SWEEP_KEYS = {"prototypes": ("prototypes", "count"), "corpus_size": ("mmm", "training_utterances")}
#: What a point reads from the run (paths under a results folder): no swept setting changes them.
SHARED = ("corpus", "align", "masks", "stabilize",
          "metrics/corpus.json", "metrics/align.json", "metrics/masks.json", "metrics/stabilize.json",
          "lipsync/landmarks/real.npz", "lipsync/landmarks/reencoded.npz",
          "lipsync/appearance/real.npz", "lipsync/appearance/reencoded.npz", "turing/real")
#: The point's target: every figure of the run's summary (metrics/summary.json) needs all stages.
TARGET = "metrics/summary.json"
HISTORY = "sweep_runs.jsonl"


def point_dir(results: str | Path, sweep: str, value) -> Path:
    return Path(results) / "sweeps" / sweep / str(value)


def overrides(sweep: str, value: int) -> dict:
    """The params a point changes, as a nested dict: ``{"prototypes": {"count": 30}}``."""
    if sweep not in SWEEP_KEYS:
        raise ValueError(f"sweeps: no sweep {sweep!r} (sweeps: {', '.join(SWEEP_KEYS)})")
    block, key = SWEEP_KEYS[sweep]
    return {block: {key: int(value)}}


def run_value(config: dict, sweep: str, box: dict) -> int:
    """The run's own value of ``sweep``'s setting; mmm.training_utterances null reads as the run's
    number of training utterances (``box``: the run's ``mmm/region/region.json``)."""
    block, key = SWEEP_KEYS[sweep]
    value = config[block][key]
    if value is None and sweep == "corpus_size":
        return _split(box)["training_utterances"]
    return value


def with_setting(config: dict, sweep: str, value: int) -> dict:
    """A copy of ``config`` with ``sweep``'s setting at ``value``."""
    cfg = copy.deepcopy(config)
    for block, values in overrides(sweep, value).items():
        cfg[block].update(values)
    return cfg


def point_config(config: dict, sweep: str, value: int, results: str | Path, background: str) -> dict:
    """The whole params of a point: the run's ``config`` with the swept setting, the point's
    ``results`` folder, and the run's background utterance pinned (the from-audio renders of every
    point are composited onto the same footage and measured against the same real clips)."""
    cfg = with_setting(config, sweep, value)
    cfg["results"] = str(results)
    cfg["render"]["background"] = background
    return cfg


def _link(source: Path, link: Path) -> None:
    """A relative symlink ``link`` -> ``source`` (kept when it is one already)."""
    link.parent.mkdir(parents=True, exist_ok=True)
    if link.is_symlink() or link.exists():
        if link.is_symlink() and link.resolve() == source.resolve():
            return
        raise FileExistsError(f"{link}: exists and is not a link to {source}; remove the sweep point's folder")
    link.symlink_to(os.path.relpath(source, link.parent))


def _link_utterance(source: Path, folder: Path) -> None:
    """An ingested utterance of the run in the point: its files linked, its ``record.json`` copied
    with the source video's path (relative to the folder) re-rooted at the point's folder, which
    lies deeper than the run's."""
    for f in sorted(source.iterdir()):
        if f.name != RECORD:
            _link(f, folder / f.name)
    record = json.loads((source / RECORD).read_text())
    if "video" in record:
        record["video"] = path_from(folder, resolve_from(source, record["video"]))
    text = json.dumps(record, indent=2, sort_keys=True) + "\n"
    if not (folder / RECORD).is_file() or (folder / RECORD).read_text() != text:
        (folder / RECORD).write_text(text)


def link_shared(run: Path, point: Path) -> None:
    """Link every :data:`SHARED` output of the run into the point (relative symlinks; the ingested
    utterances as folders of links, see :func:`_link_utterance`; a missing one is named)."""
    for rel in SHARED:
        source = run / rel
        if not source.exists():
            raise FileNotFoundError(f"{source}: missing; a sweep point reads it from the run (make the run first)")
        if rel != "corpus":
            _link(source, point / rel)
            continue
        for entry in sorted(source.iterdir()):
            if entry.name != "utterances":
                _link(entry, point / rel / entry.name)
        for utterance in sorted((source / "utterances").iterdir()):
            _link_utterance(utterance, point / rel / "utterances" / utterance.name)


def jobs_run(output: str) -> dict[str, int]:
    """The jobs per rule that a Snakemake run's log says finished ({}: nothing was done). Not its
    "Job stats" table: that also counts jobs planned before a checkpoint ran that then were not needed."""
    rules = re.findall(r"^Finished jobid: \d+ \(Rule: (\w+)\)$", output, re.M)
    return {rule: rules.count(rule) for rule in sorted(set(rules))}


def history(point: Path) -> list[dict]:
    path = point / HISTORY
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()] if path.is_file() else []


def run_point(point: Path, cfg: dict, allowed_rules: list[str], cores: int, log_path: Path,
              profile: str | None = None) -> dict:
    """Run Snakemake for the point's :data:`TARGET` with ``cfg`` (written to the point's
    ``config.yaml``) on ``cores`` (or through the workflow profile ``profile``), only ``allowed_rules``
    allowed; the nested run's log goes to ``log_path``. Returns this call's record: wall_s, cpu_s
    (the nested run's local processes), jobs."""
    point.mkdir(parents=True, exist_ok=True)
    config_path = point / "config.yaml"
    config_path.write_text(yaml.safe_dump(cfg, sort_keys=True))
    command = [sys.executable, "-m", "snakemake", str(point / TARGET), "--configfile", str(config_path),
               *(["--workflow-profile", profile] if profile else ["--cores", str(cores)]),
               "--allowed-rules", *allowed_rules]
    log.info("point %s: %s", point, " ".join(command[:8]) + " ...")
    before, start = resource.getrusage(resource.RUSAGE_CHILDREN), time.monotonic()
    with open(log_path, "w") as out:
        proc = subprocess.run(command, stdout=out, stderr=subprocess.STDOUT, text=True)
    wall, after = time.monotonic() - start, resource.getrusage(resource.RUSAGE_CHILDREN)
    text = Path(log_path).read_text()
    if proc.returncode != 0:
        raise RuntimeError(f"sweep point {point}: the nested Snakemake run failed (exit {proc.returncode}); "
                           f"its log: {log_path}\n{text[-3000:]}")
    record = {"wall_s": round(wall, 1), "cpu_s": round(after.ru_utime + after.ru_stime - before.ru_utime
                                                       - before.ru_stime, 1), "jobs": jobs_run(text)}
    with open(point / HISTORY, "a") as fh:
        fh.write(json.dumps(record, sort_keys=True) + "\n")
    log.info("point %s: %d jobs in %.1f s wall, %.1f s CPU", point, sum(record["jobs"].values()), wall,
             record["cpu_s"])
    return record


def sweep_point(*, run: Path, sweep: str, value: int, config: dict, region: Path, background: str,
                allowed_rules: list[str], cores: int, log_path: Path, profile: str | None = None) -> dict:
    """Make one point (see the module text; ``region``: the run's MMM region folder, ``background``
    its background utterance) and return its ``point.json``: sweep, setting, value, the held-out
    utterances and the number of training ones,
    ``results`` (the folder whose metrics are the point's: the run's own for the run's value),
    ``same_as_run``, ``last`` (this call's wall_s, cpu_s, jobs) and ``computed`` (the latest call
    that ran jobs, None when none did)."""
    block, key = SWEEP_KEYS[sweep]
    record = {"sweep": sweep, "setting": f"{block}.{key}", "value": int(value)}
    box = Region(region).box()
    if int(value) == run_value(config, sweep, box):
        log.info("%s = %s is the run's own setting: the point is the run (%s)", record["setting"], value, run)
        Path(log_path).write_text(f"{record['setting']} = {value}: the run itself ({run}); nothing to do\n")
        return {**record, **_split(box), "results": str(run), "same_as_run": True, "last": None, "computed": None}
    point = point_dir(run, sweep, value)
    link_shared(run, point)
    cfg = point_config(config, sweep, value, point, background)
    last = run_point(point, cfg, allowed_rules, cores, log_path, profile)
    computed = next((h for h in reversed(history(point)) if h["jobs"]), None)
    return {**record, **_split(Region(Region.pattern(point)).box()), "results": str(point), "same_as_run": False,
            "last": last, "computed": computed}


def _split(box: dict) -> dict:
    """The held-out utterances and the number of training ones of a region's ``region.json``."""
    return {"heldout": sorted(box["holdout_utterances"]),
            "training_utterances": box["utterances"] - len(box["holdout_utterances"])}
