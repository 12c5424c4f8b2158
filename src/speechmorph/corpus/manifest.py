"""The corpus manifest and its metrics, from the per-utterance ingest records."""

from __future__ import annotations

import csv
import io
from collections import Counter
from pathlib import Path

from ..artifacts import IngestedUtterance
from ..atomic import write_json, write_text
from ..errors import InputError

MANIFEST_COLUMNS = ("id", "frames", "fps", "duration_s", "height", "width",
                    "audio_rate", "audio_channels", "transcript")


def read_records(ingest_dirs: list[str | Path]) -> list[dict]:
    """The records of the ingested utterance folders, in the given order."""
    return [IngestedUtterance(d).record for d in ingest_dirs]


def check_frame_sizes(records: list[dict], on_error: str) -> list[dict]:
    """Every usable utterance must share one frame size (the most common one).

    With ``on_error == "skip"`` the others become skipped records; otherwise an
    :class:`InputError` names them.
    """
    ok = [r for r in records if r["status"] == "ok"]
    if not ok:
        return records
    sizes = Counter((r["height"], r["width"]) for r in ok)
    (h, w), _ = sizes.most_common(1)[0]
    odd = [r for r in ok if (r["height"], r["width"]) != (h, w)]
    if odd and on_error != "skip":
        shown = ", ".join(f"{r['source_video']} ({r['width']}x{r['height']})" for r in odd[:5])
        raise InputError(odd[0]["source_video"], f"frame size differs from the corpus' {w}x{h}: {shown}")
    out = []
    for r in records:
        if r in odd:
            r = {"id": r["id"], "status": "skipped", "path": r["source_video"],
                 "reason": f"frame size {r['width']}x{r['height']} differs from the corpus' {w}x{h}"}
        out.append(r)
    return out


def manifest_tsv(records: list[dict]) -> str:
    """The manifest of the usable utterances as TSV text, one row per utterance."""
    buf = io.StringIO()
    writer = csv.writer(buf, delimiter="\t", lineterminator="\n")
    writer.writerow(MANIFEST_COLUMNS)
    for r in records:
        if r["status"] == "ok":
            writer.writerow([r[c] for c in MANIFEST_COLUMNS])
    return buf.getvalue()


def read_manifest(path: str | Path) -> list[dict]:
    """Rows of a manifest TSV as dicts, numbers converted."""
    rows = []
    with open(path, newline="") as fh:
        for row in csv.DictReader(fh, delimiter="\t"):
            for key in ("frames", "height", "width", "audio_rate", "audio_channels"):
                row[key] = int(row[key])
            for key in ("fps", "duration_s"):
                row[key] = float(row[key])
            rows.append(row)
    return rows


def summary(records: list[dict]) -> dict:
    """Counts and totals for the validation report and the DVC metrics."""
    ok = [r for r in records if r["status"] == "ok"]
    skipped = [r for r in records if r["status"] != "ok"]
    return {
        "utterances": len(records),
        "ok": len(ok),
        "skipped": len(skipped),
        "frames": sum(r["frames"] for r in ok),
        "duration_s": round(sum(r["duration_s"] for r in ok), 3),
        "frame_size": sorted({f"{r['width']}x{r['height']}" for r in ok}),
        "fps": sorted({r["fps"] for r in ok}),
    }


def write_outputs(corpus_name: str, *, records: list[dict], on_error: str, manifest: str | Path,
                  metrics: str | Path) -> dict:
    """Check frame sizes and write the manifest and the metrics (the validation report comes after the
    alignment: :mod:`.validation`)."""
    records = check_frame_sizes(records, on_error)
    s = summary(records)
    if s["ok"] == 0:
        raise InputError(corpus_name, "no utterance could be ingested; see the reasons in the log")
    write_text(manifest, manifest_tsv(records))
    write_json(metrics, {k: v for k, v in s.items() if isinstance(v, (int, float))})
    return s
