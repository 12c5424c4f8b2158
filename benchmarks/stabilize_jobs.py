"""Cost of the stabilize stage's per-utterance jobs on one core; prints the figures.

    .venv/bin/python benchmarks/stabilize_jobs.py [--configfile configs/grid_s1.yaml] [--results DIR]
        [--clips 6] [--step 1] [--rounds 2]

Needs a finished run (the ingested clips, masks and crop of ``results/<corpus>``). Times, on the
first ``--clips`` utterances (every ``--step``-th), the two jobs of an utterance
(``estimate_motion``, then ``stabilize_utterance``) with the residual motion measured on every
``metric_every``-th frame (``metric_phases`` 1) and on the params' share of them, and with the
tracking flow at full resolution (``tracking_flow_scale`` 0) and at the params' level, with the
residual motion each gives (median over the measured frames, within the utterance and against the
reference, and the frames held), alternately ``--rounds`` times (the machine's speed varies; the
best time of each is printed), and the region's pixels made both
ways: the whole frame warped, eyes pasted, cropped and cut, against the box alone
(:func:`speechmorph.stabilize.stage.stabilized_region`), checked equal.
"""

from __future__ import annotations

import argparse
import dataclasses
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

from speechmorph import config, media
from speechmorph.artifacts import CorpusMasks, IngestedUtterance, Motion
from speechmorph.atomic import read_json
from speechmorph.region_box import box_for, cut
from speechmorph.stabilize import stage, warp

REPO = Path(__file__).resolve().parents[1]


@dataclasses.dataclass
class Clips:
    ingests: list[Path]
    masks: dict
    box: dict
    frames: int


def time_jobs(clips: Clips, cfg: dict) -> tuple[float, dict]:
    """Seconds for both jobs of every clip with the ``stabilize`` params ``cfg``, and the residual
    motion they measured (px, medians over the measured frames) and the frames held."""
    within, against, held = [], [], 0
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        for ingest in clips.ingests:
            motion = Path(tmp) / "motion" / ingest.name
            held += stage.estimate_motion(ingest, clips.masks, cfg=cfg, out_dir=motion)["held_frames"]
            out = stage.stabilize_utterance(ingest, motion, clips.masks, cfg=cfg,
                                            out_dir=Path(tmp) / "stable" / ingest.name, box=clips.box)
            within, against = within + out["within_after_px"], against + out["residual_after_px"]
        seconds = time.perf_counter() - t0
    return seconds, {"within": float(np.median(within)), "against": float(np.median(against)), "held": held}


def time_region(clips: Clips, r: Path) -> tuple[float, float]:
    """Seconds to make the clips' region pixels from the whole warped frame and from the box alone."""
    whole = box_only = 0.0
    for ingest in clips.ingests:
        homs = np.load(Motion.of(r, uid=ingest.name).homographies)
        for i, frame in enumerate(media.iter_frames(IngestedUtterance(ingest).frames)):
            t0 = time.perf_counter()
            a = cut(stage.stabilized(warp.to_reference(frame, homs[i]), clips.masks, clips.box["margin_px"]), clips.box)
            t1 = time.perf_counter()
            b = stage.stabilized_region(frame, homs[i], clips.masks, clips.box)
            whole, box_only = whole + t1 - t0, box_only + time.perf_counter() - t1
            if not np.array_equal(a, b):
                raise SystemExit(f"{ingest.name} frame {i}: the box-only region differs from the whole frame's")
    return whole, box_only


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--configfile", action="append", default=[], help="overlays on params.yaml, as for snakemake")
    ap.add_argument("--results", type=Path, default=None, help="the finished run (default results/<corpus.name>)")
    ap.add_argument("--clips", type=int, default=6)
    ap.add_argument("--step", type=int, default=1, help="take every n-th utterance")
    ap.add_argument("--rounds", type=int, default=2)
    args = ap.parse_args()
    cv2.setNumThreads(1)
    params = config.load([REPO / "params.yaml", *args.configfile], root=REPO)
    r = args.results or REPO / "results" / params["corpus"]["name"]
    masks = CorpusMasks.of(r).arrays()
    box = box_for(masks, {k: params["mmm"][k] for k in ("region", "region_grow")},
                  read_json(r / "stabilize" / "crop.json")["margin_px"])
    usable = [p for p in sorted((r / "corpus" / "utterances").iterdir()) if IngestedUtterance(p).ok]
    ingests = usable[:: args.step][: args.clips]
    clips = Clips(ingests, masks, box, sum(IngestedUtterance(p).record["frames"] for p in ingests))
    cfg = params["stabilize"]
    variants = {"metric_phases 1": dict(cfg, metric_phases=1), f"metric_phases {cfg['metric_phases']}": cfg,
                "tracking_flow_scale 0": dict(cfg, tracking_flow_scale=0),
                f"tracking_flow_scale {cfg['tracking_flow_scale']}": cfg}
    print(f"{len(ingests)} clips of {r.name}, {clips.frames} frames; residual motion on every "
          f"{cfg['metric_every']}th frame, or a 1/{cfg['metric_phases']} share of them")
    best, residual = {name: np.inf for name in variants}, {}
    for _ in range(args.rounds):
        for name, variant in variants.items():
            seconds, residual[name] = time_jobs(clips, variant)
            best[name] = min(best[name], seconds)
    for name in variants:
        got = residual[name]
        print(f"motion + stabilize jobs, {name}: {best[name]:.2f} s, {1000 * best[name] / clips.frames:.1f} ms per "
              f"frame; residual within the utterance {got['within']:.4f} px, against the reference "
              f"{got['against']:.4f} px, {got['held']} frames held")
    names = list(variants)
    print(f"ratios: metric_phases {best[names[1]] / best[names[0]]:.2f}, "
          f"tracking_flow_scale {best[names[3]] / best[names[2]]:.2f}")
    whole, box_only = time_region(clips, r)
    print(f"region pixels: whole frame warped then cut {1000 * whole / clips.frames:.2f} ms per frame, "
          f"the box alone {1000 * box_only / clips.frames:.2f} ms ({whole / box_only:.1f}x); equal on every frame")


if __name__ == "__main__":
    main()
