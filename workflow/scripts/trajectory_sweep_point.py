"""Rule trajectory_sweep_point: one (lambda, order) of the sweep, every cross-validation fold."""

import time
from pathlib import Path

import numpy as np

from speechmorph.atomic import write_json
from speechmorph.trajectory import crossval, data
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
cfg = sm.params.trajectory
train, _, bad = data.split_usable(data.load(Path(sm.input.region), Path(sm.input.analysis), Path(sm.params.align_dir),
                                            Path(sm.input.pca)))
folds = data.folds([u.id for u in train], cfg["sweep"]["folds"], sm.params.seed)
lam, order = float(sm.wildcards.lam), int(sm.wildcards.order)
t0 = time.perf_counter()
result = crossval.evaluate_setting(train, folds, lam, order, cfg["learning_rate"], cfg["iterations"])
flows = np.load(Path(sm.input.flows) / "model.npz")["flows"]
result["shape"] = crossval.evaluate_shape_setting(train, folds, flows, sm.params.articulation, lam, order,
                                                  cfg["learning_rate"], cfg["iterations"])
result |= {"seconds": round(time.perf_counter() - t0, 2), "utterances": len(train), "left_out_blank": bad}
write_json(sm.output.point, result)
log.info("lambda %g order %d: %d folds in %.1f s", lam, order, len(folds), result["seconds"])
