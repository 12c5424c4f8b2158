"""benchmarks/scaling.py: the runs of pipeline.py --json side by side."""

import importlib.util

from conftest import REPO

spec = importlib.util.spec_from_file_location("scaling", REPO / "benchmarks" / "scaling.py")
scaling = importlib.util.module_from_spec(spec)
spec.loader.exec_module(scaling)


def run(name: str, frames: int, wall: float, corpus_peak: float, mmm_peak: float) -> dict:
    stage = {"cpu_s": wall, "disk_mb": frames / 100}
    return {"corpus": name, "frames": frames,
            "stages": [{"stage": "corpus", "wall_s": wall / 2, "peak_mb": corpus_peak, **stage},
                       {"stage": "mmm", "wall_s": wall / 2, "peak_mb": mmm_peak, **stage}]}


def test_totals_and_growth_per_frame():
    small, large = scaling.summary(run("a", 1000, 100.0, 150, 900)), scaling.summary(run("b", 3000, 330.0, 150, 1800))
    assert small == {"corpus": "a", "frames": 1000, "wall_s": 100.0, "cpu_s": 200.0, "peak_mb": 900, "disk_mb": 20.0,
                     "per_utterance_peak_mb": 150}
    text = scaling.table([small, large])
    assert "| b | 3000 | 330 | 660 | 1800 | 60 | 110.0 | 220.0 | 20.0 | 150 |" in text
    assert "per frame, wall x1.10, CPU x1.10, disk x1.00; peak RSS x2.00, per-utterance stages' peak RSS x1.00" in text
