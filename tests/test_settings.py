"""A rule's settings (exactly the keys it reads, in one order) and the recorder that checks them."""

import json
import os

import pytest

from speechmorph.workflow_tools import param_use
from speechmorph.workflow_tools.settings import canonical, pick

BLOCK = {"sweep": {"orders": [3, 1], "folds": 5, "lambdas": [1, 10]}, "lambda": None, "iterations": 10}


def test_pick_keeps_only_the_named_keys_nested_and_sorted():
    got = pick(BLOCK, "sweep.folds", "iterations")
    assert got == {"iterations": 10, "sweep": {"folds": 5}}
    assert list(got) == ["iterations", "sweep"]
    assert pick(BLOCK, "sweep") == {"sweep": {"folds": 5, "lambdas": [1, 10], "orders": [3, 1]}}  # lists keep order
    with pytest.raises(KeyError):
        pick(BLOCK, "sweep.nosuch")


def test_canonical_makes_the_key_order_irrelevant():
    a = {"b": 1, "a": {"d": [{"y": 1, "x": 2}], "c": 3}}
    b = {"a": {"c": 3, "d": [{"x": 2, "y": 1}]}, "b": 1}
    assert repr(canonical(a)) == repr(canonical(b))
    assert repr(a) != repr(b)


class _Params:
    """A stand-in for Snakemake's params namedlist."""

    def __init__(self, **values):
        self.__dict__.update(values)

    def keys(self):
        return list(self.__dict__)


class _Job:
    rule = "sweep_point"

    @property
    def params(self):                       # read-only, as Snakemake's script object has it
        return self._params


def _recorded(monkeypatch, tmp_path, read):
    """Run ``read(params)`` on a job whose reads are recorded; the recorded document."""
    monkeypatch.setenv(param_use.ENV, str(tmp_path))
    job = _Job()
    job._params = _Params(trajectory={"sweep": {"folds": 5, "lambdas": [1]}, "iterations": 10}, seed=1,
                          code="abc", masks_digest="d")
    registered = []
    monkeypatch.setattr(param_use.atexit, "register", registered.append)
    param_use.record(job)
    read(job.params)
    registered[0]()
    return json.loads(next(tmp_path.glob("sweep_point-*.json")).read_text())


def test_the_recorder_counts_keys_looked_up_and_dicts_iterated(monkeypatch, tmp_path):
    def read(p):
        assert p.trajectory["sweep"]["folds"] == 5 and p.seed == 1
    doc = _recorded(monkeypatch, tmp_path, read)
    assert ["trajectory", "sweep", "lambdas"] in doc["declared"]
    assert sorted(doc["read"]) == [["seed"], ["trajectory", "sweep", "folds"]]
    assert param_use.unread(tmp_path) == {"sweep_point": ["trajectory.iterations", "trajectory.sweep.lambdas"]}


def test_iterating_a_dict_reads_all_of_it_and_digests_are_triggers(monkeypatch, tmp_path):
    def read(p):
        dict(p.trajectory["sweep"]), p.trajectory.get("iterations"), p.seed
    _recorded(monkeypatch, tmp_path, read)
    assert param_use.unread(tmp_path) == {}                  # code and masks_digest: triggers, not read


def test_without_the_variable_nothing_is_recorded(monkeypatch, tmp_path):
    monkeypatch.delenv(param_use.ENV, raising=False)
    job = _Job()
    job._params = _Params(seed=1)
    param_use.record(job)
    assert job.params.seed == 1 and type(job) is _Job and not os.listdir(tmp_path)
