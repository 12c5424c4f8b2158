"""Fitting the window regression (``articulation.model: window``) on a finished run's training
utterances: X'X and X'Z accumulated from the active columns (:func:`speechmorph.trajectory.window.fit`)
against forming each utterance's one-hot X and multiplying it out, in the same run; prints both
times, their ratio and the largest difference of the weights and trajectories.

    .venv/bin/python benchmarks/window.py [--results results/grid_s1]

The trajectory sweep fits the regression once per fold and (λ, order) point (5 x 20 on GRID).
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from speechmorph import config  # noqa: E402
from speechmorph.artifacts import Alignment, Analysis, Flows, Pca, Region  # noqa: E402
from speechmorph.trajectory import context, data, joint, window  # noqa: E402

REPO = Path(__file__).resolve().parents[1]


def dense_fit(pairs: list[tuple[list[str], np.ndarray]], half_width: int, ridge: float) -> np.ndarray:
    """The baseline: the weights from X'X and X'Z of each utterance's explicit one-hot X."""
    vocabulary = sorted({p for labels, _ in pairs for p in labels})
    gram, cross = 0.0, 0.0
    for labels, z in pairs:
        x = window.features(labels, vocabulary, half_width)
        gram, cross = gram + x.T @ x, cross + x.T @ z
    return np.linalg.solve(gram + ridge * np.eye(len(gram)), cross)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", type=Path, default=REPO / "results" / "grid_s1")
    args = ap.parse_args()
    cfg = config.load([REPO / "params.yaml"], root=REPO)["articulation"]
    half_width, ridge = cfg["window_frames"], cfg["window_ridge"]
    r = args.results
    utts = data.load(Region.of(r), Analysis.of(r), Alignment.every(r), pca_dir=Pca.of(r))
    train, _, _ = data.split_usable(utts)
    space = joint.fit(Flows.of(r).arrays()["flows"], train, train, shape_dims=cfg["shape_dims"],
                      appearance_dims=cfg["appearance_dims"], per_utterance=cfg["session_normalise"])
    labeller = context.ContextLabeller(cfg["states"], cfg["min_frames"]).fit([u.phones for u in train])
    pairs = [(labeller.labels(u.phones), space.normalised(space.coordinates(u.alpha, u.coeffs))) for u in train]

    t0 = time.perf_counter()
    dense = dense_fit(pairs, half_width, ridge)
    t_dense = time.perf_counter() - t0
    t0 = time.perf_counter()
    model = window.fit(pairs, half_width=half_width, ridge=ridge)
    t_active = time.perf_counter() - t0
    z_active = np.vstack([model.trajectory(labels) for labels, _ in pairs])
    z_dense = np.vstack([window.features(labels, model.labels, half_width) @ dense for labels, _ in pairs])
    print(f"{r.name}: {len(pairs)} training utterances, {sum(len(p) for p, _ in pairs)} frames, "
          f"{model.weights.shape[0]} columns, {model.weights.shape[1]} dimensions")
    print(f"fit from explicit one-hot X: {t_dense:.2f} s; from the active columns: {t_active:.2f} s "
          f"({t_dense / t_active:.1f}x)")
    print(f"largest difference: weights {np.abs(dense - model.weights).max():.1e}, "
          f"trajectories {np.abs(z_dense - z_active).max():.1e}")


if __name__ == "__main__":
    main()
