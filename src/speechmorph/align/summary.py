"""Alignment metrics: how many utterances aligned, and pocketsphinx's boundary errors against the corpus."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..alignment import read_textgrid
from ..artifacts import Alignment, IngestedUtterance
from .aligner import boundary_errors


def _stats(errors: np.ndarray, frame_s: float) -> dict:
    if errors.size == 0:
        return {"n": 0}
    return {"n": int(errors.size), "median_ms": round(float(np.median(errors)) * 1e3, 2),
            "p90_ms": round(float(np.percentile(errors, 90)) * 1e3, 2),
            "within_one_frame": round(float(np.mean(errors <= frame_s + 1e-9)), 4)}


def summarize(align_dirs: list[Path], ingest_dirs: list[Path], fps: float) -> tuple[dict, np.ndarray]:
    """Alignment metrics and the word-boundary errors (s) of pocketsphinx against the corpus' own words.

    The corpus' own words come from the ingest folder's ``alignment.TextGrid``
    (GRID's ``.align``, or the synthetic truth); phones are compared where the
    corpus ships them (synthetic).
    """
    by_id = {Path(d).name: IngestedUtterance(d) for d in ingest_dirs}
    words_err, phones_err = [], []
    counts = {"utterances": 0, "aligned": 0, "skipped": 0, "check_failed": 0}
    skipped = []
    for d in map(Alignment, align_dirs):
        rec = d.record
        counts["utterances"] += 1
        if rec["status"] != "ok":
            counts["skipped"] += 1
            skipped.append({"id": rec["id"], "path": rec.get("path"), "reason": rec["reason"]})
            continue
        counts["aligned"] += 1
        if "check_error" in rec:
            counts["check_failed"] += 1
            continue
        shipped_path = by_id[d.name].alignment
        if not shipped_path.exists():
            continue
        shipped, _ = read_textgrid(shipped_path)
        mine, _ = read_textgrid(d.pocketsphinx)
        words_err.append(boundary_errors(shipped["words"], mine["words"]))
        if "phones" in shipped:
            try:
                phones_err.append(boundary_errors(shipped["phones"], mine["phones"]))
            except ValueError:
                pass  # a pronunciation variant: the phone sequences differ
    words_all = np.concatenate(words_err) if words_err else np.zeros(0)
    phones_all = np.concatenate(phones_err) if phones_err else np.zeros(0)
    metrics = dict(counts, skipped_utterances=skipped)
    metrics["word_boundary_error"] = _stats(words_all, 1 / fps)
    if phones_err:
        metrics["phone_boundary_error"] = _stats(phones_all, 1 / fps)
    return metrics, words_all
