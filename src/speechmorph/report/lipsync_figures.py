"""The lip-sync figure: real and synthetic inner-lip openings (landmarks) of a few utterances."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from ..lipsync import measures  # noqa: E402
from . import save_figure  # noqa: E402


def plot_openings(real: dict, candidates: dict[str, dict], uids: list[str], *, out: str | Path, title: str) -> None:
    """One panel per utterance: the opening (IOD units) of the real clip and of each candidate
    (name -> landmarks per uid), all normalised into the real clip's canonical face."""
    fig, axes = plt.subplots(len(uids), 1, figsize=(9, 2.2 * len(uids)), squeeze=False)
    for ax, uid in zip(axes[:, 0], uids):
        canonical = measures.canonical_rigid(real[uid])
        ax.plot(measures.opening(measures.normalise(real[uid], canonical)), "k", lw=2, label="real")
        for name, lm in candidates.items():
            series = measures.normalise(measures.fit_length(lm[uid], len(real[uid])), canonical)
            ax.plot(measures.opening(series), lw=1.2, label=name)
        ax.set_ylabel(f"{uid}\nopening (IOD)", fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("frame")
    axes[0, 0].legend(fontsize=8, ncol=len(candidates) + 1)
    fig.suptitle(title, fontsize=9)
    save_figure(fig, out)


def plot_sets(real: dict, sets: dict, *, out: Path, corpus_name: str) -> None:
    """:func:`plot_openings` of the first 4 utterances of the from-audio renders (the held-out
    re-synthesis when there are none); ``sets`` as :func:`speechmorph.lipsync.stage.evaluate_sets` returns."""
    shown = "from_audio" if sets["from_audio"]["default"] else "heldout"
    uids = sorted(sets[shown]["default"])[:4]
    plot_openings(real, {"thesis-exact": sets[shown]["thesis"], "default": sets[shown]["default"]}, uids, out=out,
                  title=f"{corpus_name}: inner-lip opening, real and rendered ({shown.replace('_', ' ')})")
