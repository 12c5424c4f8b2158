"""Stabilization figure: a frame before and after, and the mean and standard deviation of the stabilized corpus."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import save_figure  # noqa: E402


def plot_stabilization(raw: np.ndarray, stable: np.ndarray, mean: np.ndarray, std: np.ndarray,
                       *, out: str | Path, title: str) -> None:
    """Four panels; ``raw``/``stable`` uint8 RGB, ``mean``/``std`` float RGB on the 0-255 scale."""
    fig, axes = plt.subplots(1, 4, figsize=(13, 3.3))
    std_grey = std.mean(axis=2)
    panels = [(raw, "raw frame"), (stable, "stabilized (cropped, eyes pasted)"),
              (np.clip(mean / 255, 0, 1), "mean of the stabilized corpus"),
              (std_grey / max(np.percentile(std_grey, 99.5), 1e-6), "standard deviation")]
    for ax, (img, label) in zip(axes, panels):
        ax.imshow(np.clip(img, 0, 1) if img.dtype != np.uint8 else img, cmap="magma" if img.ndim == 2 else None)
        ax.set_title(label, fontsize=9)
        ax.set_axis_off()
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    save_figure(fig, out)


def plot_summary(images: dict, residual: dict, *, out: str | Path, corpus_name: str) -> None:
    """The figure of :func:`speechmorph.stabilize.stage.summarize_corpus`'s ``images``, titled with
    the median residual head motion (``residual``: the metrics' ``residual_motion_px``)."""
    within, to_ref = residual["within_utterance"], residual["to_reference"]
    plot_stabilization(images["raw"], images["stable"], images["mean"], images["std"], out=out,
                       title=f"{corpus_name}: {images['worst_id']} frame {images['frame']}; "
                             "median residual head motion "
                       f"within utterances {within['before']['median']} -> {within['after']['median']} px, "
                       f"to the reference {to_ref['before']['median']} -> {to_ref['after']['median']} px")
