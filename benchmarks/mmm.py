"""Benchmark of MMM synthesis and analysis on one core; prints the figures.

    .venv/bin/python benchmarks/mmm.py [--results results/grid_s1] [--frames 300] [--top-k 10]

Needs the MMM stages' outputs (``snakemake mmm``) under ``--results``. Reports, on one
core (numba, BLAS and OpenCV single-threaded):

- synthesis (6.7) with the top-K β, frames per second, from the analysed (α, β) of
  corpus frames;
- analysis (6.9 + the QP 6.11) frames per second, from frames and their flows straight from I_1
  (the concatenated correspondences the stage analyses are a temporary file, gone after the run;
  the analysis costs the same whatever the flow);
- the baseline measured in the same run: a bilinear backward warp of one region image
  with OpenCV (``cv2.remap``), and the ratios against it;
- the analysis' warps of the N prototypes (6.10), the reorientation's splat planned once
  (:class:`speechmorph.mmm.warping.SplatPlan`, as the stage runs them): ms a frame, the plan's
  cost, and on how many frames they equal the unplanned warps of one prototype at a time;
- the β QP alone on the consecutive frames of a few utterances: from the best vertex (cold) against
  from the previous frame's support (warm, as the analysis stage solves it), and on how many frames
  both give the same β, bit for bit;
- the wall time and peak memory of the flows stage, from Snakemake's benchmark file.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import csv  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from speechmorph.artifacts import Analysis, Flows, Prototypes, Region  # noqa: E402
from speechmorph.flow import FlowEstimator  # noqa: E402
from speechmorph.mmm import qp  # noqa: E402
from speechmorph.mmm.flows import direct  # noqa: E402
from speechmorph.mmm.model import load_model  # noqa: E402
from speechmorph.mmm.warping import SplatPlan, warp_prototype, warp_prototypes  # noqa: E402

REPO = Path(__file__).resolve().parents[1]


def _rate(fn, items) -> float:
    t0 = time.perf_counter()
    for item in items:
        fn(item)
    return len(items) / (time.perf_counter() - t0)


def planned_warps(model, alpha: np.ndarray, rows: np.ndarray) -> tuple[float, float, int]:
    """(ms a frame of the analysis' warps, ms to make the reorientation's plan once, frames on
    which the warps equal :func:`~speechmorph.mmm.warping.warp_prototype`'s, one prototype at a
    time without a plan, bit for bit)."""
    synth = [model.synth_flow(alpha[r]) for r in rows]
    t0 = time.perf_counter()
    plan = SplatPlan(model.flows)
    plan_ms = 1000 * (time.perf_counter() - t0)
    t0 = time.perf_counter()
    warps = [warp_prototypes(model.images, model.flows, s, fill=True, plan=plan)[0] for s in synth]
    ms = 1000 * (time.perf_counter() - t0) / len(synth)
    same = sum(all(np.array_equal(w[i], warp_prototype(model.images[i], s, model.flows[i], fill=True)[0])
                   for i in range(model.count)) for w, s in zip(warps, synth))
    return ms, plan_ms, same


def qp_starts(model, frames, alpha: np.ndarray, utterances: np.ndarray, count: int) -> tuple[float, float, int, int]:
    """(ms per solve cold, warm, frames with the same β, frames) over every frame of the first
    ``count`` utterances of the region index' ``utterances`` column."""
    problems, cold_s, warm_s, same = [], 0.0, 0.0, 0
    for uid in list(dict.fromkeys(utterances.tolist()))[:count]:
        for n, r in enumerate(np.flatnonzero(utterances == uid)):
            a = model.warped_prototypes(alpha[r]).reshape(model.count, -1)
            image = np.asarray(frames[r], np.float32).ravel() / 255
            problems.append((n == 0, (a @ a.T).astype(np.float64), (a @ image).astype(np.float64)))
    support = None
    for first, gram, c in problems:
        t0 = time.perf_counter()
        cold = qp.solve_active_set(gram, c)
        t1 = time.perf_counter()
        warm = qp.solve_active_set(gram, c, warm=None if first else support)
        cold_s, warm_s = cold_s + t1 - t0, warm_s + time.perf_counter() - t1
        same += bool(np.array_equal(cold, warm))
        support = np.flatnonzero(warm > 1e-9)
    return 1000 * cold_s / len(problems), 1000 * warm_s / len(problems), same, len(problems)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", type=Path, default=REPO / "results" / "grid_s1")
    ap.add_argument("--frames", type=int, default=300)
    ap.add_argument("--top-k", type=int, default=10)
    args = ap.parse_args()
    cv2.setNumThreads(1)
    r = args.results
    model = load_model(Flows.of(r).path)
    frames = Region.of(r).frames()
    alpha, beta = Analysis.of(r).alpha(), Analysis.of(r).beta()
    rows = np.linspace(0, len(frames) - 1, min(args.frames, len(frames))).round().astype(int)
    images = [np.asarray(frames[r], np.float32) / 255 for r in rows]
    backend = json.loads(Flows.of(r).graph_path.read_text())["flow_backend"]       # the flows stage's
    flows = list(direct(frames, root=int(Prototypes.of(r).rows()[0]), rows=rows, est=FlowEstimator(backend)))
    h, w = images[0].shape[:2]
    print(f"MMM of {args.results.name}: {model.count} prototypes, region {w}x{h}, {len(rows)} frames")

    model.synthesize(alpha[rows[0]], beta[rows[0]], args.top_k)          # compile the kernels first
    model.analyze(images[0], flows[0])
    mx, my = np.meshgrid(np.arange(w, dtype=np.float32), np.arange(h, dtype=np.float32))
    base = _rate(lambda k: cv2.remap(images[k], mx + flows[k][0], my + flows[k][1], cv2.INTER_LINEAR),
                 range(len(rows)))
    synth = _rate(lambda k: model.synthesize(alpha[rows[k]], beta[rows[k]], args.top_k), range(len(rows)))
    analysis = _rate(lambda k: model.analyze(images[k], flows[k]), range(len(rows)))
    print(f"baseline, one cv2.remap of a region image: {base:.0f} frames/s")
    print(f"synthesis, top-{args.top_k} beta: {synth:.1f} frames/s on one core ({base / synth:.1f}x the baseline time)")
    print(f"analysis (alpha, {model.count} warps, beta QP): {analysis:.1f} frames/s on one core "
          f"({base / analysis:.1f}x the baseline time)")
    warps_ms, plan_ms, same = planned_warps(model, alpha, rows)
    print(f"analysis' {model.count} warps: {warps_ms:.2f} ms a frame (the reorientation's plan made once: "
          f"{plan_ms:.1f} ms); equal to one warp_prototype at a time on {same} of {len(rows)} frames")
    cold, warm, same, solved = qp_starts(model, frames, alpha, Region.of(r).index()["utterance"], 4)
    print(f"beta QP on the {solved} consecutive frames of 4 utterances: {cold:.2f} ms cold, {warm:.2f} ms from the "
          f"previous frame's support ({warm / cold:.2f}x); the same beta on {same} of {solved}")
    bench = args.results / "benchmarks" / "compute_flows" / "job.tsv"
    if bench.exists():
        with open(bench) as fh:
            row = next(csv.DictReader(fh, delimiter="\t"))
        timed = json.loads((args.results / "timing" / "compute_flows" / "job.json").read_text())
        print(f"flows stage: {timed['frames']} frames, wall {float(row['s']):.1f} s, peak RSS {float(row['max_rss']):.0f} MB "
              f"(graph {timed['graph_s']} s, {timed['flows_per_s_one_core']} flows/s)")


if __name__ == "__main__":
    main()
