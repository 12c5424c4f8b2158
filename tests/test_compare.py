"""Comparing two results folders, timings aside."""

import json

import numpy as np

from speechmorph.workflow_tools import compare


def _results(root, *, seconds, rate, value, log):
    (root / "metrics").mkdir(parents=True)
    (root / "logs").mkdir()
    (root / "metrics" / "m.json").write_text(json.dumps({"psnr": value, "fit_s": seconds, "r": float("nan"),
                                                         "speed": {"frames_per_second": rate}}))
    np.savez(root / "r.npz", frames=np.arange(4), seconds=np.array(seconds))
    (root / "logs" / "job.log").write_text(log)
    (root / "frames.bin").write_bytes(b"\x01\x02")


def test_timings_logs_and_nans_do_not_count_but_values_do(tmp_path):
    _results(tmp_path / "a", seconds=1.5, rate=10.0, value=30.0, log="first")
    _results(tmp_path / "b", seconds=2.5, rate=12.0, value=30.0, log="second")
    _results(tmp_path / "c", seconds=1.5, rate=10.0, value=30.5, log="first")
    a, b, c = (compare.outputs(tmp_path / n) for n in "abc")
    assert sorted(a) == ["frames.bin", "metrics/m.json", "r.npz"]
    assert compare.differences(a, b) == []
    assert compare.differences(a, c) == ["metrics/m.json"]
    (tmp_path / "b" / "frames.bin").write_bytes(b"\x01\x03")
    (tmp_path / "b" / "extra.txt").write_text("x")
    assert compare.differences(a, compare.outputs(tmp_path / "b")) == ["extra.txt", "frames.bin"]
    assert compare.main([str(tmp_path / "a"), str(tmp_path / "c")]) == 1
