"""The align stage: the vocabulary check and the per-utterance alignment folders.

Per utterance ``<out>/`` holds

- ``alignment.TextGrid``: ``words`` and ``phones`` tiers used downstream: the
  corpus' own phone alignment when it ships one (synthetic), else pocketsphinx's;
- ``pocketsphinx.TextGrid``: what the aligner found (always run, as a check);
- ``frame_phones.tsv``: ``frame, time_s, phone`` per video frame (the phone
  covering the frame's centre);
- ``record.json``: ``status``, ``source``, ``frames``, ``audio_s``, and ``check_error`` if the
  aligner failed on a corpus that ships its own alignment (the aligner's wall time goes to the
  shard's timing file).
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
from .. import timing
from ..timing import untimed
from ..espeak import SpeechError
from .aligner import AlignmentFailed, ForcedAligner, frame_phones
from .pronunciations import espeak_pronunciations, missing_words, normalise, oov_message, read_pronunciations

log = logging.getLogger(__name__)


def load_aligner(extra_path: str | None) -> ForcedAligner:
    return ForcedAligner(read_pronunciations(extra_path) if extra_path else None)


def pronounce_missing(transcripts: dict[str, str], aligner: ForcedAligner) -> tuple[dict[str, str], dict, str]:
    """Give ``aligner`` eSpeak NG's pronunciations of the words of ``transcripts`` (``{id: text}``)
    that it lacks. Returns (``{word: "PH ON ES"}`` added, ``{word: [ids]}`` still without one,
    why eSpeak gave none: '' or its error)."""
    missing = missing_words(transcripts, aligner.knows)
    if not missing:
        return {}, {}, ""
    try:
        found, why = espeak_pronunciations(list(missing)), ""
    except SpeechError as err:
        found, why = {}, str(err)
    aligner.add(found)
    return found, {w: ids for w, ids in missing.items() if w not in found}, why


def _unpronounceable(still: dict[str, list[str]], why: str) -> str:
    return oov_message(still) + (f"\n(eSpeak NG could not pronounce them: {why})" if why else "")


def check_vocabulary(manifest_rows: list[dict], aligner: ForcedAligner, manifest_path: str, *,
                     on_error: str = "fail") -> dict:
    """Every transcript word must have a pronunciation: the dictionary's, the user's file's, or else
    eSpeak NG's. Words without any fail the stage in one InputError listing them all; with
    ``on_error == "skip"`` the utterances using them are listed (``unpronounceable``) instead,
    and the align jobs skip them."""
    transcripts = {r["id"]: r["transcript"] for r in manifest_rows}
    found, still, why = pronounce_missing(transcripts, aligner)
    if still and on_error != "skip":
        raise InputError(manifest_path, _unpronounceable(still, why))
    words = sorted({w for t in transcripts.values() for w in normalise(t)})
    return {"utterances": len(transcripts), "distinct_words": len(words), "words": words,
            "pronounced_by_espeak": found, "unpronounceable": still}


def check_shard_vocabulary(ingest_dirs: list[str | Path], aligner: ForcedAligner, *,
                           on_error: str = "fail") -> dict[str, str]:
    """:func:`check_vocabulary` for the ingested utterances ``ingest_dirs`` (skipped ones aside),
    before any of them is aligned: ``aligner`` gets eSpeak's pronunciations of the words it lacks.
    Words still without one raise an InputError naming the record of the first utterance that uses
    one and every such word of the shard; with ``on_error == "skip"``, returns ``{id: reason}`` of
    the utterances to skip instead."""
    ingests = {d.name: d for d in map(IngestedUtterance, ingest_dirs) if d.ok}
    found, still, why = pronounce_missing({uid: d.record["transcript"] for uid, d in ingests.items()}, aligner)
    if found:
        log.warning("eSpeak NG pronounced the words the dictionary lacks: %s",
                    ", ".join(f"{w} ({p})" for w, p in found.items()))
    if still and on_error != "skip":
        raise InputError(ingests[next(iter(still.values()))[0]].record_path, _unpronounceable(still, why))
    skip: dict[str, list[str]] = {}
    for word, ids in still.items():
        for uid in ids:
            skip.setdefault(uid, []).append(word)
    return {uid: f"no pronunciation for {', '.join(map(repr, words))}" + (f" ({why})" if why else "")
            for uid, words in skip.items()}


def _write_frames(path: Path, labels: list[str], fps: float) -> None:
    lines = ["frame\ttime_s\tphone"] + [f"{i}\t{(i + 0.5) / fps:.4f}\t{p}" for i, p in enumerate(labels)]
    path.write_text("\n".join(lines) + "\n")


def _skipped(out_dir: str | Path, uid: str, path, reason: str) -> dict:
    record = {"id": uid, "status": "skipped", "path": None if path is None else str(path), "reason": reason}
    with atomic_dir(out_dir) as tmp:
        Alignment(tmp).write_record(record)
    return record


def align_utterance(ingest_dir: str | Path, *, out_dir: str | Path, aligner: ForcedAligner, on_error: str,
                    skip_reason: str | None = None) -> dict:
    """Align one ingested utterance into ``out_dir``; returns its record (with ``align_s``, the
    aligner's wall time, which the written record leaves out: see :mod:`speechmorph.timing`).
    ``skip_reason``: why the utterance cannot be aligned (see :func:`check_shard_vocabulary`); it
    is then skipped."""
    ingest = IngestedUtterance(ingest_dir)
    rec = ingest.record
    if not ingest.ok:
        return _skipped(out_dir, rec["id"], rec.get("path"), f"skipped at ingest: {rec.get('reason')}")
    if skip_reason:
        return _skipped(out_dir, rec["id"], ingest.record_path, skip_reason)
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
                return _skipped(out_dir, rec["id"], audio_path, f"alignment failed: {err}")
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
        out.write_record(untimed(record))
    return record


def align_shard(ids: list[str], ingest_dirs: list[Path], out_dirs: list[Path], *, extra: str | None, on_error: str,
                timing_out: Path) -> dict[str, dict]:
    """The job of ``align_utterance_<shard>``: the shard's words checked (eSpeak NG pronouncing those
    the dictionary lacks), then each utterance aligned (:func:`align_utterance`); the aligner's
    times to the timing file ``timing_out``. Returns the records by id."""
    aligner = load_aligner(extra)
    unpronounceable = check_shard_vocabulary(ingest_dirs, aligner, on_error=on_error)
    records = {}
    for uid, ingest_dir, out_dir in zip(ids, ingest_dirs, out_dirs):
        records[uid] = r = align_utterance(ingest_dir, out_dir=out_dir, aligner=aligner, on_error=on_error,
                                           skip_reason=unpronounceable.get(uid))
        log.info("%s: %s", uid, r.get("reason") or f"aligned ({r['source']}) in {r['align_s']:.3f} s")
    timing.write(timing_out, timing.of_records(records, keys=("audio_s", "align_s")))
    return records
