"""Utterance shards: which utterances a per-utterance step's job processes together."""

import pytest

from speechmorph.workflow_tools.shards import shard_rule, utterance_shards


def test_shards_are_consecutive_runs_of_the_sorted_ids():
    ids = [f"u{i:02d}" for i in range(7)][::-1]
    assert utterance_shards(ids, 3) == {"s00": ["u00", "u01", "u02"], "s01": ["u03", "u04", "u05"], "s02": ["u06"]}
    assert utterance_shards(ids, 7) == {"s00": sorted(ids)}
    assert utterance_shards([], 4) == {}


def test_names_sort_in_shard_order_beyond_a_hundred_shards():
    names = list(utterance_shards([f"u{i:04d}" for i in range(250)], 2))
    assert len(names) == 125 and names == sorted(names) and names[0] == "s000" and shard_rule("align", names[-1]) == "align_s124"


def test_a_shard_size_below_one_is_refused():
    with pytest.raises(ValueError, match="at least 1"):
        utterance_shards(["a"], 0)
