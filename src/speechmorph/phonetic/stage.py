"""The align stage: the vocabulary check and the per-utterance alignment folders.

Per utterance ``<out>/`` holds

- ``alignment.TextGrid``: ``words`` and ``phones`` tiers used downstream: the
  corpus' own phone alignment when it ships one (synthetic), else pocketsphinx's;
- ``pocketsphinx.TextGrid``: what the aligner found (always run, as a check);
- ``frame_phones.tsv``: ``frame, time_s, phone`` per video frame (the phone
  covering the frame's centre);
- ``record.json``: ``status``, ``source``, ``frames``, ``audio_s``, ``align_s``
  (aligner wall time), and ``check_error`` if the aligner failed on a corpus that
  ships its own alignment.
"""

from __future__ import annotations

import logging
import time
from pathlib import Path


from .. import media
from ..alignment import read_textgrid, write_textgrid
from ..artifacts import Alignment, IngestedUtterance
from ..atomic import atomic_dir
from ..errors import InputError
from .aligner import AlignmentFailed, ForcedAligner, frame_phones
from .pronunciations import missing_words, normalise, oov_message, read_pronunciations

log = logging.getLogger(__name__)


def load_aligner(extra_path: str | None) -> ForcedAligner:
    return ForcedAligner(read_pronunciations(extra_path) if extra_path else None)


def check_vocabulary(manifest_rows: list[dict], aligner: ForcedAligner, manifest_path: str) -> dict:
    """Every transcript word must have a pronunciation; else one InputError lists them all."""
    transcripts = {r["id"]: r["transcript"] for r in manifest_rows}
    missing = missing_words(transcripts, aligner.knows)
    if missing:
        raise InputError(manifest_path, oov_message(missing))
    words = sorted({w for t in transcripts.values() for w in normalise(t)})
    return {"utterances": len(transcripts), "distinct_words": len(words), "words": words}


def check_shard_vocabulary(ingest_dirs: list[str | Path], aligner: ForcedAligner) -> None:
    """:func:`check_vocabulary` for the ingested utterances ``ingest_dirs`` (skipped ones aside),
    before any of them is aligned; the error names the record of the first utterance that uses a
    word without a pronunciation, and lists every such word of the shard."""
    ingests = {d.name: d for d in map(IngestedUtterance, ingest_dirs) if d.ok}
    missing = missing_words({uid: d.record["transcript"] for uid, d in ingests.items()}, aligner.knows)
    if missing:
        raise InputError(ingests[next(iter(missing.values()))[0]].record_path, oov_message(missing))


def _write_frames(path: Path, labels: list[str], fps: float) -> None:
    lines = ["frame\ttime_s\tphone"] + [f"{i}\t{(i + 0.5) / fps:.4f}\t{p}" for i, p in enumerate(labels)]
    path.write_text("\n".join(lines) + "\n")


def align_utterance(ingest_dir: str | Path, *, out_dir: str | Path, aligner: ForcedAligner, on_error: str) -> dict:
    """Align one ingested utterance into ``out_dir``; returns its record."""
    ingest = IngestedUtterance(ingest_dir)
    rec = ingest.record
    if not ingest.ok:
        record = {"id": rec["id"], "status": "skipped", "path": rec.get("path"),
                  "reason": f"skipped at ingest: {rec.get('reason')}"}
        with atomic_dir(out_dir) as tmp:
            Alignment(tmp).write_record(record)
        return record
    audio_path = ingest.audio_16k
    audio, _ = media.read_wav(audio_path)
    words = normalise(rec["transcript"])
    shipped = None
    if ingest.alignment.exists():
        tiers, _ = read_textgrid(ingest.alignment)
        shipped = tiers if "phones" in tiers and "words" in tiers else None
    t0 = time.perf_counter()
    check_error = None
    try:
        ps_words, ps_phones = aligner.align(audio[0], words)
    except AlignmentFailed as err:
        if shipped is None:
            if on_error == "skip":
                record = {"id": rec["id"], "status": "skipped", "path": str(audio_path),
                          "reason": f"alignment failed: {err}"}
                with atomic_dir(out_dir) as tmp:
                    Alignment(tmp).write_record(record)
                return record
            raise InputError(audio_path, f"alignment failed: {err}") from err
        ps_words = ps_phones = None
        check_error = str(err)
    align_s = time.perf_counter() - t0
    use_words, use_phones = (shipped["words"], shipped["phones"]) if shipped else (ps_words, ps_phones)
    record = {"id": rec["id"], "status": "ok", "source": "corpus" if shipped else "pocketsphinx",
              "frames": rec["frames"], "audio_s": round(audio.shape[1] / 16000, 4), "align_s": round(align_s, 4)}
    if check_error:
        record["check_error"] = check_error
    with atomic_dir(out_dir) as tmp:
        out = Alignment(tmp)
        end = max(rec["duration_s"], use_phones[-1].end, use_words[-1].end)
        write_textgrid(out.textgrid, {"words": use_words, "phones": use_phones}, end)
        if ps_words is not None:
            end = max(rec["duration_s"], ps_phones[-1].end, ps_words[-1].end)
            write_textgrid(out.pocketsphinx, {"words": ps_words, "phones": ps_phones}, end)
        _write_frames(out.frame_phones, frame_phones(use_phones, rec["frames"], rec["fps"]), rec["fps"])
        out.write_record(record)
    return record
