"""The MMM stages: region frames, EM-PCA, prototypes, Dijkstra flows, analysis.

Outputs (folders under ``results/<corpus>/mmm/``):

- ``region/``: see :mod:`.region`; plus ``masks.npz`` (the reference-frame masks cut
  to the region, ``mouth``, ``mouth_soft``, ...).
- ``pca/``: ``pca.npz`` (``mean`` (d,), ``components`` (D, d), ``variances`` (D,);
  d = height x width x 3 values in [0, 1]), ``coefficients.npy`` (S, D) float32 of every
  frame, ``validation.json`` (principal angles, degrees, between EM-PCA and exact PCA
  fitted to the same subset of frames).
- ``prototypes/``: ``prototypes.npz`` (``rows`` (N,) into the region frames, I_1 first;
  ``centres`` (N, D) whitened k-means centres), ``prototypes.json`` (their utterance and
  frame, and the rule that chose I_1).
- ``correspondences.npy`` (S, 2, H, W) float32, C^novel of every frame from I_1 by
  concatenation along the shortest-path tree (a temporary file: see :class:`~speechmorph.artifacts.Correspondences`).
- ``flows/``: ``model.npz`` (``images`` (N, H, W, 3)
  float32 and ``flows`` (N, 2, H, W) float32 of the MMM, ``direct_flows`` (N, 2, H, W)
  straight from I_1); ``tree.npz`` (``parent``, ``distance``, ``depth``, ``order``);
  ``graph.json`` (bridges, path lengths, timing).
- ``analysis/``: ``alpha.npy``, ``beta.npy`` (S, N) float64 of every frame; ``analysis.json``.
"""

from __future__ import annotations

import json
import logging
import time
from pathlib import Path

import numpy as np

from ..artifacts import Alignment, Analysis, Correspondences, Flows, Pca, Prototypes, Region, StabilizedUtterance
from ..split import training_subset
from ..timing import untimed
from ..atomic import atomic_dir, atomic_file, write_json, write_npz
from ..flow import FlowEstimator
from .. import region_box
from ..logs import Progress
from ..npy_rows import NpyRows
from . import empca, flows, graph, prototypes, region
from .candidates import Candidates
from .model import load_model

log = logging.getLogger(__name__)
#: Frames per EM-PCA chunk.
CHUNK_FRAMES = 256


def extract_region(stable_dirs: list[Path], aligned_dirs: list[Path], masks: dict, out_dir: Path, *, margin: int,
                   cfg: dict, holdout: set[str], seed: int, keep: list[str] = ()) -> dict:
    """Cut every stabilized frame of the utterances that were aligned (the two lists pairwise) to the
    MMM region (``cfg`` = the ``mmm`` params block): an utterance skipped at alignment takes no
    part in any later stage, not even as a held-out one. With ``cfg["training_utterances"]`` set,
    only that seeded subset of the usable training utterances is cut (and the held-out ones); it
    includes the training utterances of ``keep`` (see :func:`..split.training_subset`)."""
    box = region_box.box_for(masks, cfg, margin)
    aligned = [s for s, a in zip(stable_dirs, map(Alignment, aligned_dirs)) if a.ok]
    usable = [d.name for d in map(StabilizedUtterance, aligned) if d.ok]
    kept = (holdout & set(usable)) | training_subset(usable, holdout, cfg["training_utterances"], seed, keep)
    aligned = [s for s in aligned if StabilizedUtterance(s).name in kept]
    with atomic_dir(out_dir) as tmp:
        total = region.extract(aligned, box, holdout, out_dir=tmp)
        write_npz(Region(tmp).masks_path, compressed=True,
                  **{k: region_box.cut_reference(v, box) for k, v in masks.items() if k != "reference"})
    log.info("region %dx%d at (%d, %d): %d frames; held out: %s", box["width"], box["height"], box["x"], box["y"],
             total, ", ".join(Region(out_dir).box()["holdout_utterances"]))
    return box


def _training_chunks(frames: np.ndarray, keep: np.ndarray) -> empca.Chunks:
    def gen():
        for start in range(0, len(frames), CHUNK_FRAMES):
            sel = keep[start:start + CHUNK_FRAMES]
            if sel.any():
                block = np.asarray(frames[start:start + CHUNK_FRAMES])[sel]
                yield block.reshape(len(block), -1).astype(np.float32) / 255
    return gen


def fit_pca(region_dir: Path, out_dir: Path, *, cfg: dict, seed: int) -> dict:
    """EM-PCA on the training frames, every frame projected, and the validation on a subset
    (the frames read block by block: see :mod:`..npy_rows`)."""
    with NpyRows.open(Region(region_dir).frames_path) as frames:
        return _fit_pca(frames, Region(region_dir).index(), out_dir, cfg=cfg, seed=seed)


def _fit_pca(frames: NpyRows, index: dict, out_dir: Path, *, cfg: dict, seed: int) -> dict:
    train = ~index["holdout"] & index["valid"]
    if cfg["components"] >= train.sum():
        raise ValueError(f"pca.components: {cfg['components']} components, but the corpus has {int(train.sum())} "
                         f"valid training frames; set it below that")
    t0 = time.perf_counter()
    model = empca.fit(_training_chunks(frames, train), components=cfg["components"], iterations=cfg["em_iterations"],
                      seed=seed)
    fit_s = time.perf_counter() - t0
    coeffs = np.concatenate([model.project(y) for y in empca.chunks_of(frames, CHUNK_FRAMES)()]).astype(np.float32)
    rng = np.random.default_rng(seed)
    pool = np.flatnonzero(train)
    subset = np.sort(rng.choice(pool, min(cfg["validation_frames"], len(pool)), replace=False))
    sub = np.asarray(frames[subset]).reshape(len(subset), -1)
    k = min(cfg["components"], len(subset) - 1)
    em_sub = empca.fit(empca.chunks_of(sub, CHUNK_FRAMES), components=k, iterations=cfg["em_iterations"], seed=seed)
    scaled = sub.astype(np.float32)
    scaled /= 255
    scaled, sub = scaled.astype(np.float64), None          # one copy of the subset alive in the SVD
    exact = empca.exact(scaled, k, overwrite=True)
    angles = empca.principal_angles_deg(em_sub.components, exact.components)
    validation = {"frames": int(len(subset)), "components": k, "iterations": cfg["em_iterations"],
                  "principal_angles_deg": [round(float(a), 4) for a in angles],
                  "max_angle_deg": round(float(angles.max()), 4),
                  "variance_ratio_em_over_exact": [round(float(a / b), 5) for a, b in
                                                   zip(em_sub.variances, exact.variances)],
                  "explained_variance_share": round(float(model.variances.sum() / _total_variance(frames, train,
                                                                                                 model.mean)), 4),
                  "fit_seconds": round(fit_s, 2), "training_frames": int(train.sum())}
    with atomic_dir(out_dir) as tmp:
        out = Pca(tmp)
        write_npz(out.model_path, mean=model.mean, components=model.components, variances=model.variances)
        np.save(out.coefficients_path, coeffs)
        write_json(out.validation_path, untimed(validation))
    return validation


def _total_variance(frames: np.ndarray, keep: np.ndarray, mean: np.ndarray) -> float:
    total, n = 0.0, 0
    for y in _training_chunks(frames, keep)():
        total += float(((y - mean) ** 2).sum())
        n += len(y)
    return total / n


def reference_row(index: dict, reference: dict) -> int:
    """Row of the stabilization reference frame (utterance id and frame of ``reference.json``)."""
    hit = np.flatnonzero((index["utterance"] == reference["id"]) & (index["frame"] == reference["frame"]))
    if not hit.size:
        raise ValueError(f"reference frame {reference['id']}:{reference['frame']} is not in the region frames")
    return int(hit[0])


def choose_prototypes(region_dir: Path, pca_dir: Path, reference: dict, *, out_dir: Path, count: int,
                      seed: int) -> dict:
    """k-means prototypes among the training frames; I_1 nearest to the stabilization reference."""
    index = Region(region_dir).index()
    training = int((~index["holdout"] & index["valid"]).sum())
    if count > training:
        raise ValueError(f"prototypes.count: {count} prototypes, but the corpus has {training} valid training "
                         f"frames; set it at most {training}")
    z = Pca(pca_dir).whitened()
    ref_row = reference_row(index, reference)
    chosen = prototypes.choose(z, ~index["holdout"] & index["valid"], count=count, reference_row=ref_row, seed=seed)
    rows = chosen["rows"]
    info = {"count": int(count), "reference_rule": "the prototype nearest (Mahalanobis) to the stabilization "
                                                   "reference frame (neutral, closed mouth)",
            "stabilization_reference": {"id": reference["id"], "frame": reference["frame"]},
            "prototypes": [{"row": int(r), "utterance": str(index["utterance"][r]), "frame": int(index["frame"][r]),
                            "cluster_size": int((chosen["labels"] == i).sum())} for i, r in enumerate(rows)]}
    with atomic_dir(out_dir) as tmp:
        out = Prototypes(tmp)
        write_npz(out.arrays_path, rows=rows, centres=chosen["centres"])
        write_json(out.info_path, info)
    return info


def compute_flows(region_dir: Path, pca_dir: Path, prototypes_dir: Path, *, out_dir: Path, correspondences: Path,
                  cfg: dict, workers: int = 1) -> dict:
    """Corpus graph, Dijkstra tree from I_1 and the prototype flows (``out_dir``), concatenated
    correspondences of every frame (the file ``correspondences``); the edge flows computed by
    ``workers`` threads. Returns ``graph.json``'s figures with the times it leaves out (``seconds``,
    ``flows_per_second``: per core, frames over the flow loop's CPU time)."""
    z = Pca(pca_dir).whitened()
    rows = Prototypes(prototypes_dir).rows()
    t0 = time.perf_counter()
    tree = graph.shortest_path_tree(z, cfg["neighbours"], int(rows[0]))
    graph_s = time.perf_counter() - t0
    est = FlowEstimator(cfg["flow_backend"])
    with (atomic_dir(out_dir) as tmp, atomic_file(correspondences) as tmp_corr,
          NpyRows.open(Region(region_dir).frames_path) as frames):
        written = Flows(tmp)
        with NpyRows.create(tmp_corr, (len(frames), 2) + frames.shape[1:3], np.float32) as out:
            t1, cpu1 = time.perf_counter(), time.process_time()
            flows.correspondences(frames, tree, cfg["flow_backend"], out=out, workers=workers,
                                  progress=Progress(log, "concatenated flows", len(frames)))
            flow_s, flow_cpu = time.perf_counter() - t1, time.process_time() - cpu1
            model_flows = out[rows]
        images = np.asarray(frames[rows], np.float32) / 255
        direct = flows.direct(frames, root=int(rows[0]), rows=rows, est=est)
        write_npz(written.model_path, images=images, flows=model_flows, direct_flows=direct, rows=rows)
        write_npz(written.tree_path, parent=tree.parent, distance=tree.distance, depth=tree.depth, order=tree.order)
        info = {"frames": int(len(frames)), "neighbours": cfg["neighbours"], "bridges": tree.bridges,
                "flow_backend": cfg["flow_backend"],
                "path_hops": {"median": float(np.median(tree.depth)), "max": int(tree.depth.max()),
                              "prototypes_median": float(np.median(tree.depth[rows])),
                              "prototypes_max": int(tree.depth[rows].max())},
                "seconds": {"graph": round(graph_s, 2), "flows": round(flow_s, 2)},
                "flows_per_second": round(len(frames) / max(flow_cpu, 1e-9), 1), "workers": workers}
        write_json(written.graph_path, untimed(info))
    return info


def shard_rows(total: int, shards: int, shard: int) -> np.ndarray:
    """Rows of analysis shard ``shard`` (0-based) of ``shards``: contiguous, near-equal blocks."""
    bounds = np.linspace(0, total, shards + 1).round().astype(int)
    return np.arange(bounds[shard], bounds[shard + 1])


def analyze_shard(region_dir: Path, flows_dir: Path, correspondences: Path, out: Path, *, shard: int, shards: int,
                  solver: str, candidates: int | None = None) -> dict:
    """α, β of one block of frames; ``out`` is an .npz (``rows``, ``alpha``, ``beta``, ``seconds``).
    ``candidates``: ``analysis.candidates`` (:mod:`.candidates`; None: the thesis' full QP)."""
    region = Region(region_dir)
    utterances = region.index()["utterance"]
    model = load_model(flows_dir)
    among = Candidates(model.count, candidates)
    with (NpyRows.open(region.frames_path) as frames,          # read row by row: RSS stays bounded
          NpyRows.open(Correspondences(correspondences).path) as corr):
        rows = shard_rows(len(frames), shards, shard)
        alpha = np.zeros((len(rows), model.count))
        beta = np.zeros((len(rows), model.count))
        progress = Progress(log, f"analysis shard {shard + 1}/{shards}", len(rows))
        t0 = time.perf_counter()
        for n, r in enumerate(rows):
            among.next_frame(utterances[r])
            alpha[n], beta[n] = model.analyze(frames[r].astype(np.float32) / 255, corr[r], solver, among)
            progress.step()
        seconds = time.perf_counter() - t0
    write_npz(out, rows=rows, alpha=alpha, beta=beta, seconds=seconds)
    return {"frames": int(len(rows)), "seconds": round(seconds, 2)}


def merge_analysis(shard_files: list[Path], total: int, out_dir: Path) -> dict:
    """Concatenate the shards into ``alpha.npy``, ``beta.npy`` (S, N) and ``analysis.json``; returns
    its figures with the speed it leaves out (``frames_per_second_one_core``)."""
    parts = [np.load(p) for p in shard_files]
    rows = np.concatenate([p["rows"] for p in parts])
    if not np.array_equal(np.sort(rows), np.arange(total)):
        raise ValueError(f"analysis shards cover {len(np.unique(rows))} of {total} frames")
    alpha = np.concatenate([p["alpha"] for p in parts])[np.argsort(rows)]
    beta = np.concatenate([p["beta"] for p in parts])[np.argsort(rows)]
    seconds = float(sum(p["seconds"] for p in parts))
    nonzero = (beta > 1e-6).sum(1)
    info = {"frames": int(total), "prototypes": int(beta.shape[1]),
            "frames_per_second_one_core": round(total / max(seconds, 1e-9), 1),
            "beta_nonzero_per_frame": {"mean": round(float(nonzero.mean()), 2), "median": float(np.median(nonzero)),
                                       "max": int(nonzero.max())},
            "beta_sum_error_max": float(np.abs(beta.sum(1) - 1).max())}
    with atomic_dir(out_dir) as tmp:
        out = Analysis(tmp)
        np.save(out.alpha_path, alpha)
        np.save(out.beta_path, beta)
        write_json(out.info_path, untimed(info))
    return info


def read_json(path: Path) -> dict:
    return json.loads(Path(path).read_text())
