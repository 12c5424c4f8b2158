"""The lip-sync table: candidate clips against the real clips of the same utterances.

Inputs are landmark sequences (T, 68, 2) in pixels per utterance id (see :mod:`.landmarks`);
each utterance's canonical face is built from its real clip, and every candidate of that
utterance is normalised into it (:mod:`.measures`). Besides the candidates (renders), two
baselines come from the landmarks alone: ``frozen`` (the real clip's mean mouth at every
frame: no articulation at all) and ``shuffled`` (another utterance's clip of a named
candidate, paired with this one's real clip; every pair is compared over the frames both have).
"""

from __future__ import annotations

import numpy as np

from . import measures

def rows_for(real: dict[str, np.ndarray], candidate: dict[str, np.ndarray], max_lag: int = 5) -> list[dict]:
    """Per utterance of ``candidate`` the measures of :func:`.measures.compare` against its real clip,
    over the frames both have (``length_difference``: candidate frames - real frames; a render
    from audio can be a frame shorter or longer than the video)."""
    rows = []
    for uid in sorted(candidate):
        canonical = measures.canonical_rigid(real[uid])
        n = min(len(real[uid]), len(candidate[uid]))
        ref = measures.normalise(real[uid][:n], canonical)
        cand = measures.normalise(candidate[uid][:n], canonical)
        rows.append({"utterance": uid, **measures.compare(ref, cand, max_lag),
                     "length_difference": int(len(candidate[uid]) - len(real[uid]))})
    return rows


def frozen_rows(real: dict[str, np.ndarray], uids: list[str], max_lag: int = 5) -> list[dict]:
    """The frozen-mouth baseline per utterance."""
    rows = []
    for uid in uids:
        ref = measures.normalise(real[uid], measures.canonical_rigid(real[uid]))
        rows.append({"utterance": uid, **measures.compare(ref, measures.frozen(ref), max_lag)})
    return rows


def shuffled(candidate: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Each utterance paired with the next one's (sorted ids, cyclic) candidate landmarks."""
    uids = sorted(candidate)
    return {u: candidate[uids[(i + 1) % len(uids)]] for i, u in enumerate(uids)}


def summary(rows: list[dict]) -> dict:
    """Means over utterances (NaN-safe), the median best lag, the frame counts and the largest
    length difference (frames) between a candidate and its real clip."""
    out = {"utterances": len(rows), "frames": int(sum(r["frames"] for r in rows)),
           "frames_without_face": int(sum(r["frames_without_face"] for r in rows)),
           "length_difference_max": int(max((abs(r.get("length_difference", 0)) for r in rows), default=0))}
    for key in ("opening_r", "lmd", "amplitude_ratio"):
        values = np.array([r[key] for r in rows], float)
        out[f"{key}_mean"] = round(float(np.nanmean(values)), 4) if np.isfinite(values).any() else None
    out["opening_r_median"] = (round(float(np.nanmedian([r["opening_r"] for r in rows])), 4)
                               if np.isfinite([r["opening_r"] for r in rows]).any() else None)
    out["best_lag_median"] = float(np.median([r["best_lag"] for r in rows]))
    return out


def markdown(table: dict[str, dict], order: list[str], notes: dict[str, str]) -> str:
    """Markdown of ``table`` (name -> {setting -> summary}) rows in ``order``; ``notes`` describe each row."""
    lines = ["| setting | clip | utterances | opening r (mean) | best lag (median, frames) | LMD (% IOD) | "
             "amplitude ratio | frames without a face |", "|---|---|---:|---:|---:|---:|---:|---:|"]

    def num(v, fmt):
        return "—" if v is None or (isinstance(v, float) and not np.isfinite(v)) else format(v, fmt)

    for setting, rows in table.items():
        for name in order:
            if name not in rows:
                continue
            s = rows[name]
            lines.append(f"| {setting} | {name}: {notes.get(name, '')} | {s['utterances']} | "
                         f"{num(s['opening_r_mean'], '.3f')} | {num(s['best_lag_median'], '+.0f')} | "
                         f"{num(s['lmd_mean'], '.2f')} | {num(s['amplitude_ratio_mean'], '.2f')} | "
                         f"{s['frames_without_face']} of {s['frames']} |")
    return "\n".join(lines) + "\n"
