"""Figures of chapter 7: 7-1 (histograms of one α parameter per phone) and 7-2 (one α and one β
trajectory of a held-out utterance: analysed, synthesised before and after training)."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import save_figure  # noqa: E402

#: Stand-ins, in order of preference, when a corpus lacks one of the thesis' phones.
ALTERNATIVES = {"w": ("w", "uw", "r"), "m": ("m", "b", "p"), "aa": ("aa", "ah", "ae", "ao"),
                "ow": ("ow", "uw", "ao", "oy")}


def nearest_phones(phones: np.ndarray, wanted: tuple[str, ...]) -> list[str]:
    """The thesis' phones, or their nearest stand-ins the corpus has (else its most frequent)."""
    counts = Counter(phones.tolist())
    chosen: list[str] = []
    for p in wanted:
        pick = next((a for a in ALTERNATIVES.get(p, (p,)) if counts.get(a) and a not in chosen), None)
        if pick is None:
            pick = next(q for q, _ in counts.most_common() if q not in chosen)
        chosen.append(pick)
    return chosen


def plot_histograms(values: np.ndarray, phones: np.ndarray, chosen: list[str], *, out: str | Path, title: str) -> None:
    """Figure 7-1: one histogram per chosen phone of ``values`` (one α per frame)."""
    fig, axes = plt.subplots(1, len(chosen), figsize=(3 * len(chosen), 2.8), sharex=True)
    bins = np.linspace(np.percentile(values, 0.5), np.percentile(values, 99.5), 30)
    for ax, p in zip(np.atleast_1d(axes), chosen):
        ax.hist(values[phones == p], bins=bins, color="tab:blue")
        ax.set_title(f"\\{p}\\ ({int((phones == p).sum())} frames)", fontsize=9)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    save_figure(fig, out)


def plot_trajectories(ex, out: str | Path, corpus: str) -> None:
    """Figure 7-2: analysed (line), before training (dots), after training (crosses), for α and
    β of the thesis method (top two panels); below, the default method's first shape coordinate:
    analysed, synthesised (trained) and as rendered (with the variance compensation). ``ex`` is
    the ``examples.npz`` of the trajectory stage."""
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    t = np.arange(len(ex["phones"]))
    for ax, kind in zip(axes, ("alpha", "beta")):
        ax.plot(t, ex[f"{kind}_analysed"], "-", color="tab:blue", label="analysed")
        ax.plot(t, ex[f"{kind}_untrained"], ".", color="tab:green", label="thesis: synthesised, before training")
        ax.plot(t, ex[f"{kind}_trained"], "x", color="tab:red", markersize=4, label="thesis: after training")
        ax.set_ylabel(f"{kind}_{int(ex[f'{kind}_dim']) + 1}")
    if "shape_analysed" in ex.files:
        ax = axes[2]
        ax.plot(t, ex["shape_analysed"], "-", color="tab:blue", label="analysed")
        model = (str(ex["default_model"]) if "default_model" in ex.files
                 else f"lambda {float(ex['default_lam']):g}, order {int(ex['default_order'])}")
        ax.plot(t, ex["shape_trained"], "--", color="tab:orange", label=f"default: synthesised ({model})")
        ax.plot(t, ex["shape_trained_gv"], "-", color="tab:red", lw=1.2, label="default: rendered (with GV)")
        ax.set_ylabel("shape u_1 (whitened)")
        ax.legend(fontsize=7)
    for _, a, b in _runs(ex["phones"]):
        axes[-1].text((a + b - 1) / 2, axes[-1].get_ylim()[0], str(ex["phones"][a]), fontsize=6, ha="center",
                      va="bottom")
    axes[0].legend(fontsize=7)
    axes[-1].set_xlabel("frame")
    fig.suptitle(f"{corpus}: held-out utterance {ex['id']} (thesis: lambda {float(ex['lam']):g}, "
                 f"order {int(ex['order'])})", fontsize=9)
    fig.tight_layout()
    save_figure(fig, out)


def _runs(phones):
    from ..trajectory.synthesis import segments

    return segments(list(phones))


def plot_figures(region: Path, analysis: Path, aligned: list[Path], examples: Path, *, histograms: Path,
                 trajectories: Path, corpus_name: str) -> list[str]:
    """Figures 7-1 (α_2 histograms of four phones of the training utterances) and 7-2 (the
    trajectories of ``examples``, the trajectory stage's ``examples.npz``); returns the phones shown."""
    from ..trajectory import data

    train, _, _ = data.split_usable(data.load(region, analysis, aligned))
    phones = np.concatenate([u.phones for u in train])
    alpha1 = np.concatenate([u.alpha[:, 1] if u.alpha.shape[1] > 1 else u.alpha[:, 0] for u in train])
    chosen = nearest_phones(phones, ("w", "m", "aa", "ow"))
    plot_histograms(alpha1, phones, chosen, out=histograms,
                    title=f"{corpus_name}: alpha_2 (the first prototype after I_1) per phone")
    plot_trajectories(np.load(examples), trajectories, corpus_name)
    return chosen
