"""Rule evaluate_mmm: reconstruction of held-out frames against baselines, flow error against the
synthetic truth, the beta solver against cvxpy; metrics/mmm.json and the reconstruction table."""

import csv
import json
from pathlib import Path

import cv2
import numpy as np

from speechmorph.atomic import atomic_file, write_json, write_text
from speechmorph.mmm import evaluation, region
from speechmorph.mmm.prototypes import whiten
from speechmorph.mmm.stage import load_model, read_json
from speechmorph.stabilize.flow import FlowEstimator
from speechmorph.workflow_tools.logs import log_to

cv2.setNumThreads(1)
sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
region_dir, flows_dir = Path(sm.input.region), Path(sm.input.flows)
frames = np.load(region_dir / "frames.npy", mmap_mode="r")
index = region.read_index(region_dir / "index.tsv")
pca = np.load(Path(sm.input.pca) / "pca.npz")
z = whiten(np.load(Path(sm.input.pca) / "coefficients.npy"), pca["variances"])
rows = np.load(Path(sm.input.prototypes) / "prototypes.npz")["rows"]
alpha = np.load(Path(sm.input.analysis) / "alpha.npy")
beta = np.load(Path(sm.input.analysis) / "beta.npy")
corr = np.load(flows_dir / "correspondences.npy", mmap_mode="r")
box = read_json(region_dir / "region.json")

truth = None
if sm.params.truth_dir:
    truth_dir = Path(sm.params.truth_dir)
    ref = read_json(sm.input.reference)
    ref_pose = np.load(truth_dir / f"{ref['id']}.npz")["homographies"][ref["frame"]]
    fields = {}

    def field(r):
        uid = str(index["utterance"][r])
        if uid not in fields:
            fields[uid] = np.load(truth_dir / f"{uid}.npz")["displacement"]
        return fields[uid][index["frame"][r]]

    first = field(int(rows[0]))

    truth = evaluation.Truth(lambda r: evaluation.true_correspondence(first, field(r), ref_pose, box),
                             np.load(region_dir / "masks.npz")["mouth"])

result = evaluation.evaluate(frames, index, z, rows, load_model(flows_dir), load_model(flows_dir, direct=True), corr,
                             alpha, beta, FlowEstimator(sm.params.flow_backend), sm.params.analysis, sm.params.top_k,
                             truth)
table = result["table"]
with atomic_file(sm.output.table) as tmp:
    with open(tmp, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(table[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(table)
write_text(sm.output.markdown, evaluation.markdown(table))
with atomic_file(sm.output.examples) as tmp:
    np.savez(tmp, **result["examples"])
analysis = read_json(Path(sm.input.analysis) / "analysis.json")
graph = read_json(flows_dir / "graph.json")
metrics = {"region": {k: box[k] for k in ("x", "y", "width", "height")}, "frames": box["frames"],
           "evaluated_frames": result["frames"], "held_out_utterances": len(box["holdout_utterances"]),
           "pca": read_json(Path(sm.input.pca) / "validation.json"), "graph": graph,
           "analysis": analysis, "reconstruction": {r["method"]: {k: r[k] for k in ("psnr_mean_db", "ssim_mean")}
                                                    for r in table},
           "beta_solver_vs_cvxpy": result["solver"]}
if result["flow_error"]:
    metrics["flow_error_vs_truth"] = result["flow_error"]
write_json(sm.output.metrics, metrics)
log.info("MMM evaluation:\n%s\n%s", evaluation.markdown(table), json.dumps(metrics, indent=1))
