"""The articulation table: per configuration, how much of its trajectory space the phones explain
(phone R², :mod:`.diagnostics`), how smooth the analysed trajectories are, and the cross-validated
error against the constant trajectory (from the sweep rows at each method's optimum)."""

from __future__ import annotations

import numpy as np

from . import diagnostics
from .articulator import ShapeArticulator
from .data import Utterance


def space_statistics(utts: list[Utterance], art: ShapeArticulator) -> dict:
    """Phone R² and lag-1 autocorrelation over ``utts`` of α, β, the default's coordinates x and
    its session-normalised space z (plain phone labels; for z also its context-dependent labels)."""
    phones = np.concatenate([u.phones for u in utts])
    xs = [art.space.coordinates(u.alpha, u.coeffs) for u in utts]
    zs = [art.space.normalised(x) for x in xs]
    labels = np.concatenate([art.labeller.labels(u.phones) for u in utts])
    out = {}
    for name, values in (("alpha", [u.alpha for u in utts]), ("beta", [u.beta for u in utts]),
                         ("default_raw", xs), ("default", zs)):
        out[name] = {"phone_r2": round(diagnostics.phone_r2(np.concatenate(values), phones), 4),
                     "lag1_autocorrelation": round(diagnostics.lag1_autocorrelation(values), 4)}
    out["default"]["context_label_r2"] = round(diagnostics.phone_r2(np.concatenate(zs), labels), 4)
    out["default"]["labels"] = int(len(set(labels.tolist())))
    out["default"]["dims"] = {"shape": art.space.shape.dims, "appearance": art.space.appearance_dims}
    out["default"]["explained_flow_variance"] = round(
        art.space.shape.explained(np.concatenate([u.alpha for u in utts])), 4)
    return out


def rows(stats: dict, sweep: list[dict], *, thesis: dict, default: dict, model: str) -> list[dict]:
    """Table rows: (configuration, space, phone R², CV RMS, constant RMS, reduction) at the optima
    ``thesis`` and ``default`` ({lambda, order}) of the sweep rows (CSV rows as dicts); ``model``
    names the default's trajectory model (:meth:`.ShapeArticulator.describe`)."""
    def at(best):
        return next(r for r in sweep if float(r["lambda"]) == float(best["lambda"])
                    and int(r["order"]) == int(best["order"]))
    t, d = at(thesis), at(default)
    out = []
    for kind in ("alpha", "beta"):
        out.append({"configuration": f"thesis: plain-phone Gaussians on {kind} (6.9 / 6.11)", "space": kind,
                    "phone_r2": stats[kind]["phone_r2"], "cv_rms": float(t[f"{kind}_trained"]),
                    "constant_rms": float(t[f"{kind}_constant"])})
    for key, name in (("shape_phones", "session-normalised shape + appearance, plain-phone Gaussians"),
                      ("shape_untrained", "+ context-dependent sub-phone labels (untrained)"),
                      ("shape_trained", f"the default's model: {model}"),
                      ("shape_trained_gv", "+ global-variance compensation (what is rendered)")):
        out.append({"configuration": name, "space": "default", "phone_r2": stats["default"]["phone_r2"],
                    "cv_rms": float(d[key]), "constant_rms": float(d["shape_constant"])})
    for r in out:
        r["reduction"] = round(1 - r["cv_rms"] / r["constant_rms"], 4)
    return out


def markdown(table: list[dict], stats: dict, thesis: dict, default: dict, *, folds: int) -> str:
    """The articulation table as Markdown (``folds``: of the sweep's cross-validation)."""
    lines = [f"Cross-validated RMS per frame ({folds} folds over the training utterances); thesis at λ = {thesis['lambda']:g}, "
             f"order {thesis['order']}; default at λ = {default['lambda']:g}, order {default['order']}. Phone R²: "
             "one-way ANOVA of the space's values on the plain phone labels, pooled over dimensions.", "",
             "| configuration | space | phone R² | CV RMS | constant RMS | below constant |",
             "|---|---|---:|---:|---:|---:|"]
    lines += [f"| {r['configuration']} | {r['space']} | {r['phone_r2']:.3f} | {r['cv_rms']:.5f} | "
              f"{r['constant_rms']:.5f} | {100 * r['reduction']:.1f}% |" for r in table]
    s = stats["default"]
    lines += ["", f"Default space: {s['dims']['shape']} flow-shape and {s['dims']['appearance']} appearance dimensions "
              f"({s['explained_flow_variance']:.1%} of the flow variance); phone R² before the session normalisation "
              f"{stats['default_raw']['phone_r2']:.3f}, after {s['phone_r2']:.3f}; {s['labels']} context-dependent "
              f"labels (R² {s['context_label_r2']:.3f}). Lag-1 autocorrelation within utterances (median): "
              f"α {stats['alpha']['lag1_autocorrelation']:.3f}, β {stats['beta']['lag1_autocorrelation']:.3f}, "
              f"default {s['lag1_autocorrelation']:.3f}."]
    return "\n".join(lines) + "\n"
