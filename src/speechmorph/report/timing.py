"""The timing table of a run (thesis chapter 9): time and memory of each rule from Snakemake's
benchmark files, with the per-frame speeds the jobs' timing files record.

Benchmark files are ``results/<corpus>/benchmarks/<rule>/<wildcard values>.tsv``; per rule:
the number of jobs, the summed job time (s, as if run one after another on one core), the
longest job, and the largest peak resident memory of any job (MB).
"""

from __future__ import annotations

import csv
from collections import defaultdict
from pathlib import Path

from ..atomic import read_json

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


def speeds(timing_files: list[Path]) -> dict[str, float]:
    """The per-frame speeds (frames/s on one core) and the aligner's real-time factor, from the jobs'
    timing files (:mod:`speechmorph.timing`; the rule is the name of the file's folder)."""
    by_rule = defaultdict(list)
    for path in map(Path, timing_files):
        by_rule[path.parent.name].append(read_json(path))

    def per_utterance(rule: str, key: str) -> float:
        figures = [f for shard in by_rule[rule] for f in shard.values()]
        return sum(f[key] for f in figures)

    def rate(rule: str) -> float:
        return round(per_utterance(rule, "frames") / max(per_utterance(rule, "seconds"), 1e-9), 1)

    out = {"stabilization: head tracking": rate("estimate_head_motion"), "stabilization: warping": rate("stabilize_utterance"),
           "MMM analysis (alpha, one warp per prototype, beta QP)": by_rule["merge_analysis"][0]["frames_per_s_one_core"],
           "concatenated flows": by_rule["compute_flows"][0]["flows_per_s_one_core"]}
    renders = by_rule["evaluate_renders"][0]
    out |= {f"rendering, {m} method (trajectory, synthesis, noise, compositing, encoding)": v
            for m, v in renders["render_frames_per_s_one_core"].items()}
    audio = per_utterance("align_utterance", "audio_s")
    out["alignment: real-time factor (aligner seconds per second of audio)"] = (
        round(per_utterance("align_utterance", "align_s") / audio, 4) if audio else float("nan"))
    return out


def markdown(rows: list[dict], speeds: dict[str, float] | None = None) -> str:
    """The timing table, and the per-frame speeds (frames/s on one core) below it when given."""
    lines = ["| rule | jobs | summed time (s) | longest job (s) | peak memory (MB) |", "|---|---:|---:|---:|---:|"]
    lines += [f"| {r['rule']} | {r['jobs']} | {r['summed_s']:.1f} | {r['longest_s']:.1f} | {r['peak_mb']} |" for r in rows]
    if speeds:
        lines += ["", "| per-frame work | frames/s on one core (real-time factor: s per s of audio) |", "|---|---:|"]
        lines += [f"| {k} | {v:g} |" for k, v in speeds.items()]
    return "\n".join(lines) + "\n"
