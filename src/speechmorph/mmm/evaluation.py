"""Evaluation of the MMM on held-out frames: reconstruction against baselines, flow error
against the synthetic ground truth, and the β solver against cvxpy.

Reconstruction (analysis, then synthesis) of frames of held-out utterances, in the MMM
region, PSNR (dB, images in [0, 1]) and SSIM (scikit-image, colour), for

- ``mmm``: the MMM with Dijkstra-concatenated flows and the top-K β (chapter 9);
- ``mmm_all_beta``: the same with every non-zero β;
- ``mmm_direct_flow``: prototype flows and C^novel computed straight from I_1 (what 6.2.3
  argues against), analysed and synthesised the same way;
- ``blend_no_flow``: β from the QP on the unwarped prototypes, Σ β_i I_i (a
  Cosatto & Graf-style sample blend, thesis 2.1.2);
- ``nearest_prototype``: the prototype nearest in the Mahalanobis metric.
"""

from __future__ import annotations

import logging
import time
from pathlib import Path
from dataclasses import dataclass
from typing import Callable

import cv2
import numpy as np

from ..artifacts import Analysis, Correspondences, Flows, Pca, Prototypes, Region, SyntheticTruth
from .. import timing
from ..timing import untimed
from ..atomic import read_json, write_csv, write_json, write_npz, write_text
from ..image_metrics import psnr, ssim
from ..logs import Progress
from . import qp
from .model import MMM, load_model

log = logging.getLogger(__name__)

METHODS = {
    "mmm": "MMM, Dijkstra flows, top-K beta",
    "mmm_all_beta": "MMM, Dijkstra flows, all beta",
    "mmm_direct_flow": "MMM, direct flows from I_1",
    "blend_no_flow": "beta blend without flow (Cosatto & Graf)",
    "nearest_prototype": "nearest prototype",
}


@dataclass
class Truth:
    """Synthetic corpus only: ``flow(row)`` is the true correspondence (2, H, W) from I_1 to a
    frame, ``mouth`` (H, W) bool the region's mouth mask where its error is measured."""

    flow: Callable[[int], np.ndarray]
    mouth: np.ndarray


def blend_no_flow(model: MMM, image: np.ndarray) -> np.ndarray:
    """Σ β_i I_i with β from the QP on the unwarped prototypes."""
    beta = model.beta(image, model.images)
    return np.tensordot(beta, model.images, axes=1).astype(np.float32)


def reconstruct(model: MMM, direct_model: MMM, image: np.ndarray, alpha: np.ndarray, beta: np.ndarray,
                direct_flow: np.ndarray, *, nearest: int, top_k: int) -> dict:
    """Every method's reconstruction of ``image`` (H, W, 3) float32; α, β from the analysis stage."""
    a_d, b_d = direct_model.analyze(image, direct_flow)
    return {"mmm": model.synthesize(alpha, beta, top_k),
            "mmm_all_beta": model.synthesize(alpha, beta, None),
            "mmm_direct_flow": direct_model.synthesize(a_d, b_d, top_k),
            "blend_no_flow": blend_no_flow(model, image),
            "nearest_prototype": model.images[nearest]}


def summary_table(scores: dict) -> list[dict]:
    """Rows (method, description, frames, PSNR mean/median, SSIM mean/median) from
    ``scores[method] = [(psnr, ssim), ...]``, best PSNR first."""
    rows = []
    for method, values in scores.items():
        v = np.array(values)
        rows.append({"method": method, "description": METHODS[method], "frames": len(v),
                     "psnr_mean_db": round(float(v[:, 0].mean()), 3), "psnr_median_db": round(float(np.median(v[:, 0])), 3),
                     "ssim_mean": round(float(v[:, 1].mean()), 4), "ssim_median": round(float(np.median(v[:, 1])), 4)})
    return sorted(rows, key=lambda r: -r["psnr_mean_db"])


def markdown(rows: list[dict]) -> str:
    """The reconstruction table as Markdown."""
    lines = ["| method | frames | PSNR mean (dB) | PSNR median (dB) | SSIM mean | SSIM median |",
             "|---|---:|---:|---:|---:|---:|"]
    lines += [f"| {r['description']} | {r['frames']} | {r['psnr_mean_db']:.2f} | {r['psnr_median_db']:.2f} | "
              f"{r['ssim_mean']:.4f} | {r['ssim_median']:.4f} |" for r in rows]
    return "\n".join(lines) + "\n"


def solver_agreement(model: MMM, images: list[np.ndarray], alphas: list[np.ndarray]) -> dict:
    """The default QP solver against cvxpy + CLARABEL on the same problems: largest |Δβ|, largest
    relative objective difference (positive: the default is worse), time per solve (after one
    warm-up solve that compiles the cvxpy problem)."""
    diffs, gaps, t_fast, t_ref = [], [], 0.0, 0.0
    for n, (image, alpha) in enumerate(zip(images, alphas)):
        warped = model.warped_prototypes(alpha)
        a = warped.reshape(model.count, -1).astype(np.float64)
        gram, c = a @ a.T, a @ image.ravel().astype(np.float64)
        if n == 0:
            qp.solve_cvxpy(gram, c)
        t0 = time.perf_counter()
        fast = qp.solve_active_set(gram, c)
        t1 = time.perf_counter()
        ref = qp.solve_cvxpy(gram, c)
        t_fast, t_ref = t_fast + t1 - t0, t_ref + time.perf_counter() - t1
        y2 = float(image.ravel().astype(np.float64) @ image.ravel())

        def cost(b):
            return float(b @ gram @ b - 2 * c @ b + y2)

        diffs.append(float(np.abs(fast - ref).max()))
        gaps.append((cost(fast) - cost(ref)) / max(cost(ref), 1e-12))
    count = max(len(images), 1)
    return {"frames": len(images), "max_abs_beta_difference": max(diffs, default=0.0),
            "max_relative_objective_difference": max(gaps, default=0.0),
            "ms_per_solve": {"active_set": round(1000 * t_fast / count, 3),
                             "cvxpy_clarabel": round(1000 * t_ref / count, 3)}}


def _sample(field: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Bilinear samples (2, ...) of a (2, H, W) field at float32 coordinates."""
    return np.stack([cv2.remap(field[k], x, y, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE) for k in range(2)])


def _apply(h: np.ndarray, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    w = h[2, 0] * x + h[2, 1] * y + h[2, 2]
    return (h[0, 0] * x + h[0, 1] * y + h[0, 2]) / w, (h[1, 0] * x + h[1, 1] * y + h[1, 2]) / w


def true_correspondence(d_first: np.ndarray, d_frame: np.ndarray, ref_pose: np.ndarray, *, box: dict) -> np.ndarray:
    """Synthetic corpus: the true flow (2, h, w) from I_1 to a frame, on the region grid.

    ``d_first``, ``d_frame``: the true mouth fields (2, H, W) of I_1's frame and of the frame
    (neutral face coordinates: q moves to q + d(q)); ``ref_pose``: the true homography of the
    stabilization reference frame (neutral -> frame); stabilized coordinates s relate to the
    articulated face x by s = ref_pose(x). For each region pixel s1 of I_1, the neutral point
    q with ref_pose(q + d_first(q)) = s1 is found by fixed-point iteration; the flow is
    ref_pose(q + d_frame(q)) - s1.
    """
    m = box["margin_px"]
    ys, xs = np.mgrid[0:box["height"], 0:box["width"]].astype(np.float64)
    sx, sy = xs + box["x"] + m, ys + box["y"] + m
    x1, y1 = _apply(np.linalg.inv(ref_pose), sx, sy)
    qx, qy = x1.copy(), y1.copy()
    for _ in range(30):
        d = _sample(d_first, qx.astype(np.float32), qy.astype(np.float32))
        qx, qy = x1 - d[0], y1 - d[1]
    d = _sample(d_frame, qx.astype(np.float32), qy.astype(np.float32))
    tx, ty = _apply(ref_pose, qx + d[0], qy + d[1])
    return np.stack([tx - sx, ty - sy]).astype(np.float32)


def endpoint_error(flow: np.ndarray, truth: np.ndarray, mask: np.ndarray) -> float:
    """Mean endpoint error (px) of a flow against the truth over ``mask``."""
    return float(np.hypot(*(flow - truth)[:, mask]).mean())


def evaluate(frames: np.ndarray, index: dict, whitened: np.ndarray, prototype_rows: np.ndarray,
             model: MMM, direct_model: MMM, correspondences: np.ndarray, alpha: np.ndarray, beta: np.ndarray,
             est, *, cfg: dict, top_k: int, truth: Truth | None = None, examples: int = 6) -> dict:
    """The evaluation on every ``cfg['evaluate_every']``-th valid frame of the held-out utterances.

    ``frames`` (S, H, W, 3) uint8; ``index`` from :func:`speechmorph.artifacts.read_index`; ``whitened`` (S, D)
    PCA coefficients; ``prototype_rows`` (N,), I_1 first; ``correspondences`` (S, 2, H, W) (read
    only with a ``truth``); ``alpha``,
    ``beta`` (S, N) from the analysis; ``est`` the flow estimator for direct flows; ``truth``:
    the synthetic corpus' :class:`Truth`. Returns {"table", "solver", "flow_error",
    "examples"}.
    """
    from .flows import direct
    from .prototypes import squared_distances

    held = np.flatnonzero(index["holdout"] & index["valid"])
    rows = held[::cfg["evaluate_every"]]
    if not rows.size:
        raise ValueError("MMM evaluation: no held-out frames (the corpus has fewer utterances than "
                         "mmm.holdout_every; set it smaller)")
    nearest = squared_distances(whitened[rows], whitened[prototype_rows]).argmin(1)
    direct_flows = direct(frames, root=int(prototype_rows[0]), rows=rows, est=est)
    scores = {m: [] for m in METHODS}
    pick = set(rows[np.linspace(0, len(rows) - 1, min(examples, len(rows))).round().astype(int)].tolist())
    shown = {"rows": [], "original": [], "synthetic": [], "alpha": [], "beta": []}
    epe = {"dijkstra": [], "direct": [], "zero_flow": []}
    progress = Progress(log, "held-out frames reconstructed", len(rows))
    for n, r in enumerate(rows):
        image = np.asarray(frames[r], np.float32) / 255
        recon = reconstruct(model, direct_model, image, alpha[r], beta[r], direct_flows[n], nearest=int(nearest[n]),
                            top_k=top_k)
        for m, out in recon.items():
            scores[m].append((psnr(out, image), ssim(out, image)))
        if r in pick:
            for k, v in (("rows", int(r)), ("original", image), ("synthetic", recon["mmm"]),
                         ("alpha", alpha[r]), ("beta", beta[r])):
                shown[k].append(v)
        if truth is not None:
            t = truth.flow(int(r))
            epe["dijkstra"].append(endpoint_error(np.asarray(correspondences[r]), t, truth.mouth))
            epe["direct"].append(endpoint_error(direct_flows[n], t, truth.mouth))
            epe["zero_flow"].append(endpoint_error(np.zeros_like(t), t, truth.mouth))
        progress.step()
    check = rows[: cfg["solver_check_frames"]]
    solver = solver_agreement(model, [np.asarray(frames[r], np.float32) / 255 for r in check],
                              [alpha[r] for r in check])
    flow_error = ({k: {"mean_px": round(float(np.mean(v)), 4), "median_px": round(float(np.median(v)), 4)}
                   for k, v in epe.items()} | {"frames": len(rows), "where": "mouth mask"}) if truth else None
    return {"table": summary_table(scores), "solver": solver, "flow_error": flow_error,
            "examples": {k: np.array(v) for k, v in shown.items()}, "frames": int(len(rows))}


def _truth_of(truth: SyntheticTruth, reference: dict, index: dict, first_row: int, box: dict,
              mouth: np.ndarray) -> Truth:
    """The :class:`Truth` of the synthetic corpus: true correspondences from I_1 (row ``first_row``)."""
    ref_pose = truth.of_utterance(reference["id"])["homographies"][reference["frame"]]
    fields = {}

    def field(r):
        uid = str(index["utterance"][r])
        if uid not in fields:
            fields[uid] = truth.of_utterance(uid)["displacement"]
        return fields[uid][index["frame"][r]]

    first = field(first_row)
    return Truth(lambda r: true_correspondence(first, field(r), ref_pose, box=box), mouth)


def evaluate_outputs(region_dir: Path, pca_dir: Path, prototypes_dir: Path, flows_dir: Path, analysis_dir: Path, *,
                     reference: dict, truth: SyntheticTruth | None, correspondences: Path | None, flow_backend: str,
                     cfg: dict, top_k: int) -> dict:
    """:func:`evaluate` on the outputs of the MMM stages; ``reference``: ``reference.json``; ``cfg``:
    the ``mmm.analysis`` params; ``correspondences``: the concatenated ones, read only with a
    ``truth`` to measure them against. Returns {"table", "examples", "metrics", "timing"}
    (``metrics``: what ``metrics/mmm.json`` holds; ``timing``: the solvers' ms per solve)."""
    from ..flow import FlowEstimator

    region, flows, analysis = Region(region_dir), Flows(flows_dir), Analysis(analysis_dir)
    index, box, rows = region.index(), region.box(), Prototypes(prototypes_dir).rows()
    known = None if truth is None else _truth_of(truth, reference, index, int(rows[0]), box, region.masks()["mouth"])
    corr = None if truth is None else Correspondences(correspondences).array()
    result = evaluate(region.frames(), index, Pca(pca_dir).whitened(), rows, load_model(flows_dir),
                      load_model(flows_dir, direct=True), corr, analysis.alpha(), analysis.beta(),
                      FlowEstimator(flow_backend), cfg=cfg, top_k=top_k, truth=known)
    table = result["table"]
    metrics = {"region": {k: box[k] for k in ("x", "y", "width", "height")}, "frames": box["frames"],
               "evaluated_frames": result["frames"], "held_out_utterances": len(box["holdout_utterances"]),
               "pca": read_json(Pca(pca_dir).validation_path), "graph": read_json(flows.graph_path),
               "analysis": read_json(analysis.info_path),
               "reconstruction": {r["method"]: {k: r[k] for k in ("psnr_mean_db", "ssim_mean")} for r in table},
               "beta_solver_vs_cvxpy": untimed(result["solver"])}
    if result["flow_error"]:
        metrics["flow_error_vs_truth"] = result["flow_error"]
    return {"table": table, "examples": result["examples"], "metrics": metrics,
            "timing": {"ms_per_solve": result["solver"]["ms_per_solve"]}}


def save_evaluation(result: dict, *, table: Path, markdown_path: Path, examples: Path, metrics: Path,
                    timing_out: Path) -> None:
    """Write :func:`evaluate_outputs`' result: the table (CSV, Markdown), the examples (.npz), the
    metrics, and the solvers' times to the timing file ``timing_out``."""
    timing.write(timing_out, result["timing"])
    write_csv(table, result["table"])
    write_text(markdown_path, markdown(result["table"]))
    log.info("MMM evaluation:\n%s", markdown(result["table"]))
    write_npz(examples, **result["examples"])
    write_json(metrics, result["metrics"])
