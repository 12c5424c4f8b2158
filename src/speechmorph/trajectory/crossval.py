"""Cross-validated evaluation of trajectory synthesis (thesis 7.2) and its baselines.

Utterances are split into K folds; for each fold the models are fitted on the other
folds and tested on it (test utterances are never seen in training). The error is the
Euclidean error of 7.7, reported as the root mean square per frame,
sqrt(Σ ||z_t - y_t||² / frames), for α and β separately.

Methods: ``untrained`` (sample means and variances), ``trained`` (after the gradient
descent of :func:`.training.train`), and two baselines that do not depend on λ and the
order: ``dominance`` (the Cohen-Massaro model of :mod:`.dominance`) and ``constant`` (the
mean of all training frames at every frame: what a model that ignores the phones gets).
"""

from __future__ import annotations

import logging

import numpy as np

from ..logs import Progress
from . import articulator, dominance, training
from .data import KINDS, Utterance, pairs

log = logging.getLogger(__name__)

def sse(models: training.PhoneModels, utts: list[Utterance], *, kind: str, lam: float, order: int) -> float:
    """Σ ||z - y||² over the utterances' frames (unseen phones backed off to the pooled Gaussian)."""
    total = 0.0
    for u in utts:
        total += float(((u.params(kind) - models.trajectory(u.phones, lam, order)) ** 2).sum())
    return total


def split(utts: list[Utterance], test: set[str]) -> tuple[list[Utterance], list[Utterance]]:
    return [u for u in utts if u.id not in test], [u for u in utts if u.id in test]


def evaluate_setting(utts: list[Utterance], test_sets: list[set[str]], *, lam: float, order: int,
                     learning_rate: float, iterations: int) -> dict:
    """Per fold and parameter kind: frames, untrained and trained squared error sums, training history."""
    folds = []
    progress = Progress(log, f"thesis models at λ={lam:g}, order {order}: folds", len(test_sets))
    for k, test in enumerate(test_sets):
        train_u, test_u = split(utts, test)
        fold = {"fold": k, "test_utterances": len(test_u), "frames": int(sum(len(u.phones) for u in test_u))}
        starts = [training.fit_sample(pairs(train_u, kind)) for kind in KINDS]
        both = training.train_together(starts, [(u.phones, [u.params(kind) for kind in KINDS]) for u in train_u],
                                       lam=lam, order=order, learning_rate=learning_rate, iterations=iterations)
        for kind, start, (trained, history) in zip(KINDS, starts, both):
            fold[kind] = {"untrained_sse": sse(start, test_u, kind=kind, lam=lam, order=order),
                          "trained_sse": sse(trained, test_u, kind=kind, lam=lam, order=order),
                          "training_sse_history": [round(h, 6) for h in history]}
        folds.append(fold)
        progress.step()
    return {"lambda": lam, "order": order, "folds": folds}


def evaluate_baselines(utts: list[Utterance], test_sets: list[set[str]]) -> dict:
    """The Cohen-Massaro and constant baselines on the same folds."""
    folds = []
    for k, test in enumerate(test_sets):
        train_u, test_u = split(utts, test)
        fold = {"fold": k, "frames": int(sum(len(u.phones) for u in test_u))}
        for kind in KINDS:
            model = dominance.fit(pairs(train_u, kind))
            total = sum(float(((u.params(kind) - model.synthesize(u.phones)) ** 2).sum()) for u in test_u)
            constant = sum(float(((u.params(kind) - model.fallback) ** 2).sum()) for u in test_u)
            fold[kind] = {"sse": total, "constant_sse": constant, "rate": model.rate, "power": model.power}
        folds.append(fold)
    return {"folds": folds}


def rms(folds: list[dict], kind: str, key: str) -> float:
    """Root mean square error per frame over all folds."""
    return float(np.sqrt(sum(f[kind][key] for f in folds) / sum(f["frames"] for f in folds)))


def table(settings: list[dict], baseline: dict) -> list[dict]:
    """One row per (λ, order) with the untrained and trained test RMS of α and β, and the
    baselines' (the same on every row)."""
    rows = []
    for s in settings:
        row = {"lambda": s["lambda"], "order": s["order"]}
        for kind in KINDS:
            row[f"{kind}_untrained"] = round(rms(s["folds"], kind, "untrained_sse"), 6)
            row[f"{kind}_trained"] = round(rms(s["folds"], kind, "trained_sse"), 6)
            row[f"{kind}_dominance"] = round(rms(baseline["folds"], kind, "sse"), 6)
            row[f"{kind}_constant"] = round(rms(baseline["folds"], kind, "constant_sse"), 6)
        if "shape" in s:
            row |= {f"shape_{m}": v for m, v in shape_rms(s["shape"]).items()}
        rows.append(row)
    return sorted(rows, key=lambda r: (r["order"], r["lambda"]))


def optimum(rows: list[dict]) -> dict:
    """The (λ, order) with the lowest trained test error, α and β errors summed in quadrature
    (the thesis method); under ``default``, the lowest trained error in the shape space."""
    best = min(rows, key=lambda r: r["alpha_trained"] ** 2 + r["beta_trained"] ** 2)
    out = {"lambda": best["lambda"], "order": best["order"],
           "rule": "lowest sqrt(alpha_trained^2 + beta_trained^2) over the cross-validated sweep"}
    if "shape_trained" in rows[0]:
        shape = min(rows, key=lambda r: r["shape_trained"])
        out["default"] = {"lambda": shape["lambda"], "order": shape["order"],
                          "rule": "lowest shape_trained (the default's whitened units) over the sweep"}
    return out


THESIS_COLUMNS = [(f"{sym} {m}", f"{kind}_{m}") for kind, sym in (("alpha", "α"), ("beta", "β"))
                  for m in ("untrained", "trained", "dominance", "constant")]
SHAPE_COLUMNS = [("constant", "shape_constant"), ("plain phones", "shape_phones"),
                 ("context untrained", "shape_untrained"), ("default's model", "shape_trained"),
                 ("model + GV", "shape_trained_gv")]


def sweep_markdown(rows: list[dict], best: dict, columns: list[tuple[str, str]]) -> str:
    """Rows of the sweep as a Markdown table of ``columns`` (header, key), ``best``'s (λ, order) marked."""
    lines = ["| λ | order | " + " | ".join(h for h, _ in columns) + " |", "|---:|---:|" + "---:|" * len(columns)]
    for r in rows:
        mark = " **(optimum)**" if (r["lambda"], r["order"]) == (best["lambda"], best["order"]) else ""
        lines.append(f"| {r['lambda']:g}{mark} | {r['order']} | " + " | ".join(f"{r[k]:.5f}" for _,
                                                                               k in columns) + " |")
    return "\n".join(lines) + "\n"


def markdown(rows: list[dict], best: dict) -> str:
    """The sweep table as Markdown, the optimum marked (and the default method's part when present)."""
    text = sweep_markdown(rows, best, THESIS_COLUMNS)
    if "default" in best:
        text += ("\nDefault method (the model that articulation.model names, over the context-dependent labels, in the "
                 "session-normalised shape + appearance space; "
                 "RMS per frame in its whitened units):\n\n" + sweep_markdown(rows, best["default"], SHAPE_COLUMNS))
    return text


SHAPE_METHODS = ("constant", "phones", "untrained", "trained", "trained_gv")


def evaluate_shape_setting(utts: list[Utterance], test_sets: list[set[str]], flows: np.ndarray, *, cfg: dict,
                           lam: float, order: int, learning_rate: float, iterations: int,
                           fitted: dict | None = None) -> dict:
    """The default method's cross-validation in its own space (:mod:`.joint`, session-normalised,
    whitened units): per fold the space and the models are fitted on the training part;
    squared errors of the constant trajectory (the utterance's own mean: z = 0), plain-phone
    Gaussians (``phones``, trained), the context models untrained and trained, and trained with
    the global-variance compensation (``trained_gv``). ``fitted``: a dict kept across calls on the
    same folds, where each fold's articulator is kept and reused for another (λ, order) when it does
    not depend on them (``articulation.model`` window)."""
    folds = []
    progress = Progress(log, f"default models at λ={lam:g}, order {order}: folds", len(test_sets))
    fitted = {} if fitted is None else fitted
    for k, test in enumerate(test_sets):
        train_u, test_u = split(utts, test)
        key = (k,) if cfg["model"] == "window" else (k, lam, order)
        if key not in fitted:
            fitted[key] = articulator.fit(train_u, flows, cfg=cfg, lam=lam, order=order, learning_rate=learning_rate,
                                          iterations=iterations)
        art = fitted[key]
        space = art.space
        z_of = {u.id: space.normalised(space.coordinates(u.alpha, u.coeffs)) for u in train_u + test_u}
        plain_pairs = [(u.phones, z_of[u.id]) for u in train_u]
        plain, _ = training.train(training.fit_sample(plain_pairs), plain_pairs, lam=lam, order=order,
                                  learning_rate=learning_rate,
                                  iterations=iterations)
        untrained = training.fit_sample([(art.labeller.labels(u.phones), z_of[u.id]) for u in train_u])
        sse = dict.fromkeys(SHAPE_METHODS, 0.0)
        for u in test_u:
            z = z_of[u.id]
            trained = art.smooth_trajectory(u.phones)
            preds = {"constant": np.zeros_like(z), "phones": plain.trajectory(u.phones, lam, order),
                     "untrained": untrained.trajectory(art.labeller.labels(u.phones), lam, order),
                     "trained": trained, "trained_gv": articulator.compensate(trained, art.gv_gain)}
            for m, y in preds.items():
                sse[m] += float(((z - y) ** 2).sum())
        folds.append({"fold": k, "frames": int(sum(len(u.phones) for u in test_u)), "shape": sse, "dims": space.dims})
        progress.step()
    return {"lambda": lam, "order": order, "folds": folds}


def shape_rms(result: dict) -> dict:
    """RMS per frame over all folds of each method of :func:`evaluate_shape_setting`."""
    frames = sum(f["frames"] for f in result["folds"])
    return {m: round(float(np.sqrt(sum(f["shape"][m] for f in result["folds"]) / frames)), 6) for m in SHAPE_METHODS}
