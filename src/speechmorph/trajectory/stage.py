"""The trajectory stage's jobs on the MMM and align stages' outputs: one sweep point of the
cross-validation, the baselines, the sweep table, and the final models of both articulation
methods with their held-out errors (``metrics/trajectory.json``) and the examples of figure 7-2."""

from __future__ import annotations

import csv
import json
import logging
import time
from pathlib import Path

import numpy as np

from ..artifacts import Flows, SyntheticTruth
from .. import timing
from ..timing import untimed
from ..atomic import atomic_file, read_json, write_csv, write_json, write_npz, write_text
from . import articulation, articulator, crossval, data, final, report

log = logging.getLogger(__name__)


def training_split(region: Path, analysis: Path, aligned: list[Path], *, pca: Path | None = None):
    """(training utterances, held-out utterances, ids left out for a blank frame); see :func:`.data.split_usable`."""
    return data.split_usable(data.load(region, analysis, aligned, pca_dir=pca))


def sweep_order(region: Path, analysis: Path, aligned: list[Path], pca: Path, flows: Path, *, lams: list[float],
                order: int, cfg: dict, articulation_cfg: dict, seed: int, points: list[Path]) -> list[dict]:
    """Every cross-validation fold of the thesis' models and the default's at each λ of ``lams``
    and one smoothness ``order`` (``cfg``: the ``trajectory`` params, ``articulation_cfg`` the
    ``articulation`` params), each λ's written to its file of ``points`` (without its times); the
    data are read once, and a fold's default articulator is fitted once when it does not depend on
    (λ, order). Returns one result per λ, each with its ``seconds``."""
    train, _, bad = training_split(region, analysis, aligned, pca=pca)
    folds = data.folds([u.id for u in train], cfg["sweep"]["folds"], seed)
    prototype_flows, fitted, results = Flows(flows).arrays()["flows"], {}, []
    for lam, point in zip(lams, points, strict=True):
        t0 = time.perf_counter()
        result = crossval.evaluate_setting(train, folds, lam=lam, order=order, learning_rate=cfg["learning_rate"],
                                           iterations=cfg["iterations"])
        result["shape"] = crossval.evaluate_shape_setting(train, folds, prototype_flows, cfg=articulation_cfg, lam=lam,
                                                          order=order, learning_rate=cfg["learning_rate"],
                                                          iterations=cfg["iterations"], fitted=fitted)
        results.append(result | {"seconds": round(time.perf_counter() - t0, 2), "utterances": len(train),
                                 "left_out_blank": bad})
        write_json(point, untimed(results[-1]))
        log.info("lambda %g order %d: %d folds in %.1f s", lam, order, len(folds), results[-1]["seconds"])
    return results


def baselines(region: Path, analysis: Path, aligned: list[Path], *, folds: int, seed: int) -> dict:
    """The Cohen-Massaro and constant baselines on the sweep's ``folds`` folds."""
    train, _, _ = training_split(region, analysis, aligned)
    return crossval.evaluate_baselines(train, data.folds([u.id for u in train], folds, seed))


def summarize_sweep(point_files: list[Path], baseline_file: Path, *, table: Path, markdown: Path,
                    optimum: Path) -> dict:
    """The sweep table (CSV, Markdown) and the chosen optimum (written, and returned)."""
    points = [read_json(p) for p in point_files]
    rows = crossval.table(points, read_json(baseline_file))
    best = crossval.optimum(rows)
    write_csv(table, rows)
    write_text(markdown, crossval.markdown(rows, best))
    best = best | {"folds": len(points[0]["folds"]), "utterances": points[0]["utterances"]}
    write_json(optimum, best)
    return best


def chosen_settings(cfg: dict, optimum: dict) -> dict:
    """λ and order of each method: pinned in ``cfg`` (the ``trajectory`` params) or the sweep's optimum."""
    return {m: {"lambda": cfg["lambda"] if cfg["lambda"] is not None else best["lambda"],
                "order": cfg["order"] if cfg["order"] is not None else best["order"]}
            for m, best in (("thesis", optimum), ("default", optimum["default"]))}


def train_final(region: Path, analysis: Path, aligned: list[Path], pca: Path, flows: Path, *, optimum: dict,
                sweep_rows: list[dict], truth: SyntheticTruth | None, cfg: dict, articulation_cfg: dict) -> dict:
    """The final models of both methods at their chosen λ and order, tested on the held-out
    utterances. Returns {"models", "articulator", "lambda", "order", "ablation" (Markdown),
    "metrics", "examples"} (``examples``: the arrays of figure 7-2)."""
    chosen = chosen_settings(cfg, optimum)
    lam, order = chosen["thesis"]["lambda"], chosen["thesis"]["order"]
    train, test, bad = training_split(region, analysis, aligned, pca=pca)
    if not test:
        raise ValueError("trajectory: no held-out utterance to test on (set mmm.holdout_every)")
    result = final.fit_and_test(train, test, lam=lam, order=order, learning_rate=cfg["learning_rate"],
                                iterations=cfg["iterations"])
    default = final.fit_and_test_default(train, test, Flows(flows).arrays()["flows"], cfg=articulation_cfg,
                                         lam=chosen["default"]["lambda"], order=chosen["default"]["order"],
                                         learning_rate=cfg["learning_rate"], iterations=cfg["iterations"])
    stats = report.space_statistics(train, default["articulator"])
    table = report.rows(stats, sweep_rows, thesis=chosen["thesis"], default=chosen["default"],
                        model=default["articulator"].describe())
    pinned = cfg["lambda"] is not None or cfg["order"] is not None
    metrics = {"lambda": lam, "order": order, "default_lambda": chosen["default"]["lambda"],
               "default_order": chosen["default"]["order"],
               "chosen": "pinned in params" if pinned else optimum["rule"],
               "training_utterances": len(train), "heldout_utterances": len(test), "left_out_blank": bad,
               "heldout_rms": result["heldout_rms"], "default_heldout_rms": default["heldout_rms"],
               "training_seconds": result["training_seconds"] | {"default": default["training_seconds"]},
               "training_sse_history": {k: [round(h, 4) for h in m["history"]] for k, m in result["models"].items()},
               "spaces": stats, "articulation_table": table, "sweep_optimum": optimum, "sweep_rows": len(sweep_rows)}
    if truth is not None:
        known = {u.id: truth.of_utterance(u.id)["articulation"] for u in train + test}
        synth = {u.id: result["synth"][u.id] | {"default": default["synth"][u.id]} for u in test}
        metrics["articulation_rms_vs_truth"] = articulation.heldout_errors(train, test, synth, known)
    return {"models": result, "articulator": default["articulator"], "lambda": lam, "order": order,
            "ablation": report.markdown(table, stats, chosen["thesis"], chosen["default"], folds=optimum["folds"]),
            "metrics": metrics, "examples": _examples(test, result, default, chosen)}


def _examples(test: list, result: dict, default: dict, chosen: dict) -> dict:
    """The arrays of figure 7-2: the longest held-out utterance, analysed and synthesised."""
    example = max(test, key=lambda u: len(u.phones))
    s, shape = result["synth"][example.id], default["shape"][example.id]
    dims = {k: int(np.argmax(example.params(k).var(0))) for k in ("alpha", "beta")}
    return dict(id=example.id, phones=np.array(example.phones), lam=chosen["thesis"]["lambda"],
                order=chosen["thesis"]["order"], default_lam=chosen["default"]["lambda"],
                default_order=chosen["default"]["order"], default_model=default["articulator"].describe(),
                **{f"{k}_dim": dims[k] for k in dims},
                **{f"{k}_{m}": (example.params(k) if m == "analysed" else s[m][k])[:, dims[k]]
                   for k in dims for m in ("analysed", "untrained", "trained", "dominance", "constant")},
                **{f"shape_{m}": v[:, 0] for m, v in shape.items()},
                default_alpha=default["synth"][example.id]["alpha"][:, dims["alpha"]],
                default_beta=default["synth"][example.id]["beta"][:, dims["beta"]])


def save_final(trained: dict, *, models: Path, articulator_path: Path, ablation: Path, metrics: Path,
               examples: Path, timing_out: Path) -> None:
    """Write :func:`train_final`'s result (the metrics' ``training_seconds`` to the timing file
    ``timing_out``)."""
    timing.write(timing_out, {"training_s": trained["metrics"]["training_seconds"]})
    with atomic_file(models) as tmp:
        final.save_models(tmp, trained["models"], lam=trained["lambda"], order=trained["order"])
    with atomic_file(articulator_path) as tmp:
        articulator.save(tmp, trained["articulator"])
    write_text(ablation, trained["ablation"])
    write_json(metrics, untimed(trained["metrics"]))
    log.info("trajectory: %s", json.dumps(trained["metrics"], indent=1))
    write_npz(examples, **trained["examples"])


def read_sweep_rows(path: Path) -> list[dict]:
    """The sweep table (``metrics/trajectory_sweep.csv``) as rows of strings."""
    with open(path) as fh:
        return list(csv.DictReader(fh))


