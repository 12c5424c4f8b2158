"""Utterance shards: the per-utterance steps run one job per shard, not one per utterance.

A job pays ~1 s of process start, imports and model loading before its first frame (on
GRID s1 that was ~1,500 s of the ~3,000 s the five per-utterance steps took), so each step
processes ``corpus.shard_size`` utterances per job. Shards are consecutive runs of the
sorted ids, named ``s00``, ``s01``, ...: every step shards the same way, so a changed
utterance redoes its own shard in each step (adding utterances can move the boundaries of
the shards after them).
"""

from __future__ import annotations


def utterance_shards(ids: list[str], size: int) -> dict[str, list[str]]:
    """Shard name -> its ids (sorted), ``size`` ids per shard (the last one may hold fewer)."""
    if size < 1:
        raise ValueError(f"shard size must be at least 1, not {size}")
    ordered = sorted(ids)
    count = -(-len(ordered) // size)
    width = max(2, len(str(count - 1)))
    return {f"s{k:0{width}d}": ordered[k * size:(k + 1) * size] for k in range(count)}


def shard_rule(family: str, shard: str) -> str:
    """The rule name of one shard of a per-utterance step (``ingest_utterance_s03``)."""
    return f"{family}_{shard}"
