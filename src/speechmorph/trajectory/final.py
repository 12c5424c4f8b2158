"""The final trajectory models: trained on every training utterance at the chosen (λ, order),
tested on the utterances held out of the MMM (never trained on).

``models.npz`` keys, for kind in (alpha, beta): ``{kind}_phones`` (P,), ``{kind}_means``,
``{kind}_variances`` (P, N) trained, ``{kind}_sample_means``, ``{kind}_sample_variances``
(the untrained start), ``{kind}_floor``, ``{kind}_pooled_mean``, ``{kind}_pooled_variance``
(N,); and ``lambda``, ``order``.
"""

from __future__ import annotations

import time

import numpy as np

from . import articulator, dominance, training
from .data import KINDS, pairs
from ..atomic import write_npz
from .data import Utterance


def _rms(pairs) -> float:
    pairs = list(pairs)
    return float(np.sqrt(sum(float(((a - b) ** 2).sum()) for a, b in pairs) / sum(len(a) for a, _ in pairs)))


def fit_and_test(train: list[Utterance], test: list[Utterance], *, lam: float, order: int, learning_rate: float,
                 iterations: int) -> dict:
    """Models per kind (``start``, ``trained``), held-out RMS errors per method (and the
    ``dominance`` and ``constant`` baselines of :mod:`.crossval`),
    training time, and per test utterance the synthesised trajectories (``synth``)."""
    out = {"models": {}, "heldout_rms": {}, "training_seconds": {}, "synth": {u.id: {} for u in test}}
    for kind in KINDS:
        data = pairs(train, kind)
        start = training.fit_sample(data)
        t0 = time.perf_counter()
        trained, history = training.train(start, data, lam=lam, order=order, learning_rate=learning_rate,
                                          iterations=iterations)
        out["training_seconds"][kind] = round(time.perf_counter() - t0, 2)
        dom = dominance.fit(data)
        out["models"][kind] = {"start": start, "trained": trained, "history": history}
        ys = {"untrained": [], "trained": [], "dominance": [], "constant": []}
        for u in test:
            ys["untrained"].append(start.trajectory(u.phones, lam, order))
            ys["trained"].append(trained.trajectory(u.phones, lam, order))
            ys["dominance"].append(dom.synthesize(u.phones))
            ys["constant"].append(np.tile(start.pooled[0], (len(u.phones), 1)))
            for method in ys:
                out["synth"][u.id].setdefault(method, {})[kind] = ys[method][-1]
        out["heldout_rms"][kind] = {method: round(_rms(zip([u.params(kind) for u in test], y)), 6)
                                    for method, y in ys.items()}
    return out


def save_models(path, result: dict, *, lam: float, order: int) -> None:
    """Write ``models.npz`` (see the module text)."""
    arrays = {"lambda": lam, "order": order}
    for kind, m in result["models"].items():
        s, t = m["start"], m["trained"]
        arrays |= {f"{kind}_phones": np.array(t.phones), f"{kind}_means": t.means, f"{kind}_variances": t.variances,
                   f"{kind}_sample_means": s.means, f"{kind}_sample_variances": s.variances, f"{kind}_floor": t.floor,
                   f"{kind}_pooled_mean": s.pooled[0], f"{kind}_pooled_variance": s.pooled[1]}
    write_npz(path, **arrays)


def fit_and_test_default(train: list[Utterance], test: list[Utterance], flows, *, cfg: dict, lam: float, order: int,
                         learning_rate: float, iterations: int) -> dict:
    """The default articulator (:mod:`.articulator`) fitted on every training utterance (with the
    sessions of the training and test utterances); its held-out RMS in its own space for the
    constant trajectory, the trained models, and the trained models with the variance
    compensation; per test utterance the synthesised α and β rendered onto its own session
    (``synth``) and the trajectories in the space (``shape``)."""
    t0 = time.perf_counter()
    art = articulator.fit(train, flows, cfg=cfg, lam=lam, order=order, learning_rate=learning_rate,
                          iterations=iterations, every=train + test)
    seconds = round(time.perf_counter() - t0, 2)
    z = {u.id: art.space.normalised(art.space.coordinates(u.alpha, u.coeffs)) for u in test}
    trained = {u.id: art.smooth_trajectory(u.phones) for u in test}
    ys = {"constant": {u.id: np.zeros_like(z[u.id]) for u in test}, "trained": trained,
          "trained_gv": {u.id: articulator.compensate(trained[u.id], art.gv_gain) for u in test}}
    rms = {m: round(_rms((z[u.id], y[u.id]) for u in test), 6) for m, y in ys.items()}
    synth = {u.id: dict(zip(("alpha", "beta"), art.parameters_of(ys["trained_gv"][u.id], u.id))) for u in test}
    return {"articulator": art, "heldout_rms": rms, "training_seconds": seconds, "synth": synth,
            "shape": {u.id: {"analysed": z[u.id], **{m: ys[m][u.id] for m in ys}} for u in test}}
