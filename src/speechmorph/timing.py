"""Times measured inside jobs, kept out of the outputs they describe.

Every stage's outputs are tracked by DVC and compared byte for byte (the same inputs and
parameters give the same bytes), but a wall time differs on every run. A job that times its own
work (an alignment's seconds, a render's frames per second) therefore writes those figures to its
*timing file*, ``results/<corpus>/timing/<rule>/<name>.json``: a declared output of the job that
DVC does not track (``dvc.yaml`` leaves ``timing/`` out) and that the timing table reads
(:mod:`speechmorph.report.timing`). Keys name their unit: ``*_s`` seconds, ``*_per_s`` per second.
"""

from __future__ import annotations

from pathlib import Path

from .atomic import read_json, write_json


#: Keys of stage records and summaries that hold times or rates: the written file leaves them out
#: (:func:`untimed`), the job's timing file has them.
RECORD_TIMES = ("seconds", "align_s", "fit_seconds", "flows_per_second", "frames_per_second_one_core",
                "ms_per_solve", "training_seconds", "render_frames_per_second_one_core")


def untimed(record: dict) -> dict:
    """``record`` without its times (:data:`RECORD_TIMES`, at the top level): what is written to
    the output."""
    return {k: v for k, v in record.items() if k not in RECORD_TIMES}


def of_records(records: dict[str, dict], keys: tuple[str, ...] = ("frames", *RECORD_TIMES)) -> dict:
    """``{id: {key: value}}`` of the time keys (and the frame count) of per-utterance records
    (``{id: record}``), for a shard's timing file; records without times are left out."""
    return {uid: {k: r[k] for k in keys if k in r} for uid, r in records.items()
            if any(k in r for k in RECORD_TIMES)}


def write(path: str | Path, figures: dict) -> None:
    """Write a job's timing file (a JSON object of figures), atomically."""
    write_json(path, figures)


def read(paths: list[str | Path]) -> list[dict]:
    """The figures of each of the timing files ``paths``, in order."""
    return [read_json(p) for p in paths]
