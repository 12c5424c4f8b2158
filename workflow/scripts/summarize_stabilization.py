"""Rule summarize_stabilization: residual motion, speed, (synthetic) homography error, and the figure."""

import json
from pathlib import Path

import numpy as np

from speechmorph.atomic import write_json
from speechmorph.media import iter_frames
from speechmorph.report.stabilization_figure import plot_stabilization
from speechmorph.stabilize.stage import summarize, truth_corner_errors
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
crop = json.loads(Path(sm.input.crop).read_text())
metrics, images = summarize(sm.input.motion, sm.input.stable, crop, sm.params.stabilize["metric_every"])
if sm.params.truth_dir:
    ref = json.loads(Path(sm.input.reference).read_text())
    first = next(iter_frames(Path(sm.input.utterances[0]) / "frames.mkv"))
    err = truth_corner_errors(sm.input.motion, Path(sm.params.truth_dir), ref["id"], ref["frame"], first.shape[:2])
    metrics["homography_corner_error_px"] = {"frames": int(err.size), "mean": round(float(err.mean()), 4),
                                             "max": round(float(err.max()), 4)}
write_json(sm.output.metrics, metrics)
worst = images["worst_id"]
homs = np.load(Path(sm.input.motion[0]).parent / worst / "homographies.npy")
frame_index = int(np.argmax([np.abs(h - np.eye(3)).sum() for h in homs]))
raw = next(f for i, f in enumerate(iter_frames(Path(sm.input.utterances[0]).parent / worst / "frames.mkv")) if i == frame_index)
stable = next(f for i, f in enumerate(iter_frames(Path(sm.input.stable[0]).parent / worst / "frames.mkv")) if i == frame_index)
res = metrics["residual_motion_px"]
plot_stabilization(raw, stable, images["mean"], images["std"], sm.output.figure,
                   f"{sm.params.corpus_name}: {worst} frame {frame_index}; median residual head motion "
                   f"within utterances {res['within_utterance']['before']['median']} -> "
                   f"{res['within_utterance']['after']['median']} px, to the reference "
                   f"{res['to_reference']['before']['median']} -> {res['to_reference']['after']['median']} px")
log.info("stabilisation: %s", metrics)
