"""Rule train_trajectory_models: final models at the chosen (or pinned) lambda and order, their
held-out errors against the baselines, metrics/trajectory.json, the examples of figure 7-2."""

import csv
import json
from pathlib import Path

import numpy as np

from speechmorph.atomic import atomic_file, write_json
from speechmorph.trajectory import articulation, data, final
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
cfg = sm.params.trajectory
optimum = json.loads(Path(sm.input.optimum).read_text())
lam = cfg["lambda"] if cfg["lambda"] is not None else optimum["lambda"]
order = cfg["order"] if cfg["order"] is not None else optimum["order"]
train, test, bad = data.split_usable(data.load(Path(sm.input.region), Path(sm.input.analysis),
                                               Path(sm.params.align_dir)))
if not test:
    raise ValueError("trajectory: no held-out utterance to test on (set mmm.holdout_every)")
result = final.fit_and_test(train, test, lam, order, cfg["learning_rate"], cfg["iterations"])
with atomic_file(sm.output.models) as tmp:
    final.save_models(tmp, result, lam, order)
with open(sm.input.table) as fh:
    sweep = list(csv.DictReader(fh))
metrics = {"lambda": lam, "order": order,
           "chosen": "pinned in params" if cfg["lambda"] is not None or cfg["order"] is not None else optimum["rule"],
           "training_utterances": len(train), "heldout_utterances": len(test), "left_out_blank": bad,
           "heldout_rms": result["heldout_rms"], "training_seconds": result["training_seconds"],
           "training_sse_history": {k: [round(h, 4) for h in m["history"]] for k, m in result["models"].items()},
           "sweep_optimum": optimum, "sweep_rows": len(sweep)}
if sm.params.truth_dir:
    truth = {u.id: np.load(Path(sm.params.truth_dir) / f"{u.id}.npz")["articulation"] for u in train + test}
    metrics["articulation_rms_vs_truth"] = articulation.heldout_errors(train, test, result["synth"], truth)
write_json(sm.output.metrics, metrics)
example = max(test, key=lambda u: len(u.phones))
s = result["synth"][example.id]
dims = {k: int(np.argmax(example.params(k).var(0))) for k in ("alpha", "beta")}
with atomic_file(sm.output.examples) as tmp:
    np.savez(tmp, id=example.id, phones=np.array(example.phones), lam=lam, order=order,
             **{f"{k}_dim": dims[k] for k in dims},
             **{f"{k}_{m}": (example.params(k) if m == "analysed" else s[m][k])[:, dims[k]]
                for k in dims for m in ("analysed", "untrained", "trained", "dominance", "constant")})
log.info("trajectory: %s", json.dumps(metrics, indent=1))
