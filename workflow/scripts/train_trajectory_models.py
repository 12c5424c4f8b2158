"""Rule train_trajectory_models: the final models of both articulation methods at their chosen
(or pinned) lambda and order, their held-out errors against the baselines, the articulation
table, metrics/trajectory.json, the examples of figure 7-2."""

import csv
import json
from pathlib import Path

import numpy as np

from speechmorph.atomic import atomic_file, write_json, write_text
from speechmorph.trajectory import articulation, articulator, data, final, report
from speechmorph.workflow_tools.logs import log_to

sm = snakemake  # noqa: F821 (injected by Snakemake)
log = log_to(sm.log[0])
cfg, art_cfg = sm.params.trajectory, sm.params.articulation
optimum = json.loads(Path(sm.input.optimum).read_text())
pinned = cfg["lambda"] is not None or cfg["order"] is not None
chosen = {m: {"lambda": cfg["lambda"] if cfg["lambda"] is not None else best["lambda"],
              "order": cfg["order"] if cfg["order"] is not None else best["order"]}
          for m, best in (("thesis", optimum), ("default", optimum["default"]))}
lam, order = chosen["thesis"]["lambda"], chosen["thesis"]["order"]
train, test, bad = data.split_usable(data.load(Path(sm.input.region), Path(sm.input.analysis),
                                               Path(sm.params.align_dir),
                                               Path(sm.input.pca)))
if not test:
    raise ValueError("trajectory: no held-out utterance to test on (set mmm.holdout_every)")
flows = np.load(Path(sm.input.flows) / "model.npz")["flows"]
result = final.fit_and_test(train, test, lam, order, cfg["learning_rate"], cfg["iterations"])
default = final.fit_and_test_default(train, test, flows, art_cfg, chosen["default"]["lambda"],
                                     chosen["default"]["order"], cfg["learning_rate"], cfg["iterations"])
with atomic_file(sm.output.models) as tmp:
    final.save_models(tmp, result, lam, order)
with atomic_file(sm.output.articulator) as tmp:
    articulator.save(tmp, default["articulator"])
with open(sm.input.table) as fh:
    sweep = list(csv.DictReader(fh))
stats = report.space_statistics(train, default["articulator"])
table = report.rows(stats, sweep, chosen["thesis"], chosen["default"])
write_text(sm.output.ablation, report.markdown(table, stats, chosen["thesis"], chosen["default"], optimum["folds"]))
metrics = {"lambda": lam, "order": order, "default_lambda": chosen["default"]["lambda"],
           "default_order": chosen["default"]["order"],
           "chosen": "pinned in params" if pinned else optimum["rule"],
           "training_utterances": len(train), "heldout_utterances": len(test), "left_out_blank": bad,
           "heldout_rms": result["heldout_rms"], "default_heldout_rms": default["heldout_rms"],
           "training_seconds": result["training_seconds"] | {"default": default["training_seconds"]},
           "training_sse_history": {k: [round(h, 4) for h in m["history"]] for k, m in result["models"].items()},
           "spaces": stats, "articulation_table": table, "sweep_optimum": optimum, "sweep_rows": len(sweep)}
if sm.params.truth_dir:
    truth = {u.id: np.load(Path(sm.params.truth_dir) / f"{u.id}.npz")["articulation"] for u in train + test}
    synth = {u.id: result["synth"][u.id] | {"default": default["synth"][u.id]} for u in test}
    metrics["articulation_rms_vs_truth"] = articulation.heldout_errors(train, test, synth, truth)
write_json(sm.output.metrics, metrics)
example = max(test, key=lambda u: len(u.phones))
s, shape = result["synth"][example.id], default["shape"][example.id]
dims = {k: int(np.argmax(example.params(k).var(0))) for k in ("alpha", "beta")}
with atomic_file(sm.output.examples) as tmp:
    np.savez(tmp, id=example.id, phones=np.array(example.phones), lam=lam, order=order,
             default_lam=chosen["default"]["lambda"], default_order=chosen["default"]["order"],
             **{f"{k}_dim": dims[k] for k in dims},
             **{f"{k}_{m}": (example.params(k) if m == "analysed" else s[m][k])[:, dims[k]]
                for k in dims for m in ("analysed", "untrained", "trained", "dominance", "constant")},
             **{f"shape_{m}": v[:, 0] for m, v in shape.items()},
             default_alpha=default["synth"][example.id]["alpha"][:, dims["alpha"]],
             default_beta=default["synth"][example.id]["beta"][:, dims["beta"]])
log.info("trajectory: %s", json.dumps(metrics, indent=1))
