"""Histogram of word-boundary errors of the aligner against the corpus' own alignment."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import save_figure  # noqa: E402


def plot_boundary_errors(errors_s: np.ndarray, *, out: str | Path, corpus_name: str, fps: float) -> None:
    """Histogram (10 ms bins) of |boundary error| in ms, with the median and one video frame marked."""
    fig, ax = plt.subplots(figsize=(5, 3.2))
    ms = np.asarray(errors_s) * 1e3
    if ms.size:
        top = max(100.0, float(np.percentile(ms, 99)))
        ax.hist(np.clip(ms, 0, top), bins=np.arange(0, top + 10, 10), color="steelblue")
        ax.axvline(np.median(ms), color="k", ls="--", label=f"median {np.median(ms):.0f} ms")
        ax.axvline(1e3 / fps, color="r", ls=":", label=f"one frame ({1e3 / fps:.0f} ms)")
        ax.legend(fontsize=8)
        ax.set_title(f"{corpus_name}: {ms.size} word boundaries, pocketsphinx vs corpus", fontsize=9)
    else:
        ax.set_title(f"{corpus_name}: the corpus ships no word alignment to compare with", fontsize=9)
    ax.set_xlabel("|boundary error| (ms)")
    ax.set_ylabel("boundaries")
    fig.tight_layout()
    save_figure(fig, out)
