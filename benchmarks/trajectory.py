"""Benchmark of trajectory synthesis and training on one core; prints the figures.

    .venv/bin/python benchmarks/trajectory.py [--results results/grid_s1]

Needs the MMM analysis and the alignment under ``--results``. Reports:

- synthesis (7.6) of a 3 s utterance (75 frames at 25 fps) for α and β (N dimensions
  each) with the banded solver, against the dense Gaussian elimination of the same
  system (``numpy.linalg.solve``, the thesis' method) as the baseline in the same run;
- the time of one training run (sample models + online gradient descent with the
  params' η and iterations, α and β) on the corpus' training utterances: each kind alone (the
  baseline) and both in one system per step (:func:`speechmorph.trajectory.training.train_together`,
  as the sweep trains them), and whether both give the same models.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import yaml  # noqa: E402

from speechmorph.artifacts import Alignment, Analysis, Region  # noqa: E402
from speechmorph.trajectory import data, synthesis, training  # noqa: E402

REPO = Path(__file__).resolve().parents[1]


def dense(phones, m: training.PhoneModels, lam: float, order: int) -> np.ndarray:
    t = len(phones)
    idx = np.array([m.index[p] for p in phones])
    w = synthesis.duration_weights(phones)
    wn = synthesis.difference_operator(t, order)
    k = lam * wn.T @ wn
    out = np.empty((t, m.means.shape[1]))
    for d in range(m.means.shape[1]):
        a = w / m.variances[idx, d]
        out[:, d] = np.linalg.solve(np.diag(a) + k, a * m.means[idx, d])
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", type=Path, default=REPO / "results" / "grid_s1")
    ap.add_argument("--repeats", type=int, default=20)
    args = ap.parse_args()
    params = yaml.safe_load((REPO / "params.yaml").read_text())["trajectory"]
    lam, order = 1000.0, 4
    r = args.results
    utts = data.load(Region.of(r), Analysis.of(r), Alignment.every(r))
    train, _, _ = data.split_usable(utts)
    n = train[0].alpha.shape[1]
    models = {k: training.fit_sample([(u.phones, u.params(k)) for u in train]) for k in ("alpha", "beta")}
    utt = min(train, key=lambda u: abs(len(u.phones) - 75))
    phones = (utt.phones * 2)[:75]
    for m in models.values():                                    # compile the kernel first
        synthesis.synthesize(phones, m.means, m.variances, m.index, lam=lam, order=order)
    t0 = time.perf_counter()
    for _ in range(args.repeats):
        for m in models.values():
            banded = synthesis.synthesize(phones, m.means, m.variances, m.index, lam=lam, order=order)
    banded_ms = (time.perf_counter() - t0) / args.repeats * 1000
    t0 = time.perf_counter()
    for _ in range(args.repeats):
        for m in models.values():
            ref = dense(phones, m, lam, order)
    dense_ms = (time.perf_counter() - t0) / args.repeats * 1000
    assert np.allclose(banded, ref, atol=1e-8 * max(1.0, np.abs(ref).max()))
    print(f"synthesis of a 75-frame (3 s) utterance, alpha and beta ({n} dimensions each), lambda {lam:g}, "
          f"order {order}: banded {banded_ms:.2f} ms, dense Gaussian elimination {dense_ms:.2f} ms "
          f"(the dense solve takes {dense_ms / banded_ms:.1f}x the banded time)")
    steps = {"learning_rate": params["learning_rate"], "iterations": params["iterations"]}
    starts = [training.fit_sample([(u.phones, u.params(k)) for u in train]) for k in data.KINDS]
    t0 = time.perf_counter()
    alone = [training.train(s, [(u.phones, u.params(k)) for u in train], lam=lam, order=order, **steps)
             for s, k in zip(starts, data.KINDS)]
    alone_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    both = training.train_together(starts, [(u.phones, [u.params(k) for k in data.KINDS]) for u in train], lam=lam,
                                   order=order, **steps)
    both_s = time.perf_counter() - t0
    same = all(np.array_equal(a.means, b.means) and np.array_equal(a.variances, b.variances) and ha == hb
               for (a, ha), (b, hb) in zip(alone, both))
    frames = sum(len(u.phones) for u in train)
    print(f"training on {len(train)} utterances ({frames} frames), {params['iterations']} iterations, alpha and beta: "
          f"each alone {alone_s:.1f} s, together (one system per step, as the sweep trains them) {both_s:.1f} s "
          f"({both_s / alone_s:.2f}x); the same models: {same}")


if __name__ == "__main__":
    main()
