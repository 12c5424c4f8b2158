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

import numpy as np

from . import dominance, training
from .data import Utterance

KINDS = ("alpha", "beta")


def _pairs(utts: list[Utterance], kind: str) -> list[tuple[list[str], np.ndarray]]:
    return [(u.phones, u.params(kind)) for u in utts]


def sse(models: training.PhoneModels, utts: list[Utterance], kind: str, lam: float, order: int) -> float:
    """Σ ||z - y||² over the utterances' frames (unseen phones backed off to the pooled Gaussian)."""
    total = 0.0
    for u in utts:
        total += float(((u.params(kind) - models.trajectory(u.phones, lam, order)) ** 2).sum())
    return total


def split(utts: list[Utterance], test: set[str]) -> tuple[list[Utterance], list[Utterance]]:
    return [u for u in utts if u.id not in test], [u for u in utts if u.id in test]


def evaluate_setting(utts: list[Utterance], test_sets: list[set[str]], lam: float, order: int,
                     learning_rate: float, iterations: int) -> dict:
    """Per fold and parameter kind: frames, untrained and trained squared error sums, training history."""
    folds = []
    for k, test in enumerate(test_sets):
        train_u, test_u = split(utts, test)
        fold = {"fold": k, "test_utterances": len(test_u), "frames": int(sum(len(u.phones) for u in test_u))}
        for kind in KINDS:
            start = training.fit_sample(_pairs(train_u, kind))
            trained, history = training.train(start, _pairs(train_u, kind), lam, order, learning_rate, iterations)
            fold[kind] = {"untrained_sse": sse(start, test_u, kind, lam, order),
                          "trained_sse": sse(trained, test_u, kind, lam, order),
                          "training_sse_history": [round(h, 6) for h in history]}
        folds.append(fold)
    return {"lambda": lam, "order": order, "folds": folds}


def evaluate_baselines(utts: list[Utterance], test_sets: list[set[str]]) -> dict:
    """The Cohen-Massaro and constant baselines on the same folds."""
    folds = []
    for k, test in enumerate(test_sets):
        train_u, test_u = split(utts, test)
        fold = {"fold": k, "frames": int(sum(len(u.phones) for u in test_u))}
        for kind in KINDS:
            model = dominance.fit(_pairs(train_u, kind))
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
        rows.append(row)
    return sorted(rows, key=lambda r: (r["order"], r["lambda"]))


def optimum(rows: list[dict]) -> dict:
    """The (λ, order) with the lowest trained test error, α and β errors summed in quadrature."""
    best = min(rows, key=lambda r: r["alpha_trained"] ** 2 + r["beta_trained"] ** 2)
    return {"lambda": best["lambda"], "order": best["order"],
            "rule": "lowest sqrt(alpha_trained^2 + beta_trained^2) over the cross-validated sweep"}


def markdown(rows: list[dict], best: dict) -> str:
    """The sweep table as Markdown, the optimum marked."""
    head = ("| λ | order | α untrained | α trained | α dominance | α constant | β untrained | β trained | "
            "β dominance | β constant |\n|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n")
    lines = []
    for r in rows:
        mark = " **(optimum)**" if (r["lambda"], r["order"]) == (best["lambda"], best["order"]) else ""
        lines.append(f"| {r['lambda']:g}{mark} | {r['order']} | {r['alpha_untrained']:.5f} | {r['alpha_trained']:.5f} | "
                     f"{r['alpha_dominance']:.5f} | {r['alpha_constant']:.5f} | {r['beta_untrained']:.5f} | "
                     f"{r['beta_trained']:.5f} | {r['beta_dominance']:.5f} | {r['beta_constant']:.5f} |")
    return head + "\n".join(lines) + "\n"
