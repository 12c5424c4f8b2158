"""The corpus validation report: every utterance left out of the run, once, with the stage that left
it out (ingest, the manifest's frame-size check, or alignment), its file and the reason; and the
warnings about transcripts (symbols that are not words, words pronounced by eSpeak NG).

``validation.json``: ``{"corpus", "summary", "skipped": [{id, stage, path, reason}], "warnings":
{"dropped_symbols": {id: [symbols]}, "pronounced_by_espeak": {word: "PH ON ES"}}}``;
``validation.md``: the same as tables.
"""

from __future__ import annotations

from pathlib import Path

from ..atomic import write_json, write_text
from .manifest import check_frame_sizes, summary


def skipped(ingest_records: list[dict], align_records: list[dict], on_error: str) -> list[dict]:
    """Every utterance left out, in the ingest records' order: ``{id, stage, path, reason}``."""
    checked = check_frame_sizes(ingest_records, on_error)
    aligned = {r["id"]: r for r in align_records}
    out = []
    for before, after in zip(ingest_records, checked):
        if after["status"] != "ok":
            stage = "ingest" if before["status"] != "ok" else "manifest"
            out.append({"id": after["id"], "stage": stage, "path": after.get("path"), "reason": after["reason"]})
        elif aligned.get(after["id"], {}).get("status", "ok") != "ok":
            r = aligned[after["id"]]
            out.append({"id": r["id"], "stage": "align", "path": r.get("path"), "reason": r["reason"]})
    return out


def write_report(corpus_name: str, *, ingest_records: list[dict], align_records: list[dict], vocabulary: dict,
                 on_error: str, report_json: str | Path, report_md: str | Path) -> dict:
    """Write ``validation.json`` and ``validation.md`` (see the module text); returns the JSON document."""
    left_out = skipped(ingest_records, align_records, on_error)
    counts = summary(check_frame_sizes(ingest_records, on_error))
    counts["aligned"] = counts["ok"] - sum(s["stage"] == "align" for s in left_out)
    warnings = {"dropped_symbols": {r["id"]: r["dropped_symbols"] for r in ingest_records if r.get("dropped_symbols")},
                "pronounced_by_espeak": vocabulary.get("pronounced_by_espeak", {})}
    doc = {"corpus": corpus_name, "summary": counts, "skipped": left_out, "warnings": warnings}
    write_json(report_json, doc)
    write_text(report_md, markdown(doc))
    return doc


def markdown(doc: dict) -> str:
    """The human-readable validation report of :func:`write_report`'s document."""
    s = doc["summary"]
    lines = [f"# Corpus validation: {doc['corpus']}", "",
             f"- utterances found: {s['utterances']}",
             f"- ingested: {s['ok']}, aligned: {s['aligned']}, left out: {len(doc['skipped'])}",
             f"- frames: {s['frames']} ({s['duration_s'] / 60:.2f} min); frame size {', '.join(s['frame_size']) or '-'}; "
             f"fps {', '.join(f'{f:g}' for f in s['fps']) or '-'}", ""]
    if doc["skipped"]:
        lines += ["## Left out", "", "| id | stage | file | reason |", "|---|---|---|---|"]
        lines += [f"| {r['id']} | {r['stage']} | {r['path']} | {r['reason'].replace('|', '/')} |"
                  for r in doc["skipped"]]
        lines.append("")
    dropped, espeak = doc["warnings"]["dropped_symbols"], doc["warnings"]["pronounced_by_espeak"]
    if dropped or espeak:
        lines += ["## Warnings", ""]
        lines += [f"- {uid}: the transcript's {' '.join(symbols)} are not words and were left out"
                  for uid, symbols in dropped.items()]
        lines += [f"- '{word}' is not in the dictionary; eSpeak NG pronounced it {phones}" for word, phones in espeak.items()]
        lines.append("")
    return "\n".join(lines)
