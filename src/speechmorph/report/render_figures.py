"""Figures of chapter 8: 8-1 (the noise model before and after the mouth replacement), 8-2
(compositing: background, synthetic mouth, composite), and held-out frames side by side."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import save_figure  # noqa: E402


def plot_noise(model, out: str | Path, title: str) -> None:
    """Figure 8-1: mean and standard deviation of original - synthetic, before and after."""
    panels = [(model.raw_mean, "mean, before"), (model.raw_std, "std, before"), (model.mean, "mean, after"),
              (model.std, "std, after")]
    fig, axes = plt.subplots(1, 4, figsize=(12, 2.6))
    for ax, (img, label) in zip(axes, panels):
        grey = img.mean(2)
        lim = max(float(np.abs(grey).max()), 1e-6)
        shown = ax.imshow(grey, cmap="coolwarm" if "mean" in label else "magma",
                          vmin=-lim if "mean" in label else 0, vmax=lim)
        fig.colorbar(shown, ax=ax, fraction=0.046)
        ax.set_title(label, fontsize=9)
        ax.set_axis_off()
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    save_figure(fig, out)


def plot_compositing(background: np.ndarray, synthetic: np.ndarray, composite: np.ndarray, *, out: str | Path,
                     title: str) -> None:
    """Figure 8-2: the background frame (uint8), the synthetic mouth (float), the composite (uint8)."""
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.2), gridspec_kw={"width_ratios": [3, 1.2, 3]})
    for ax, img, label in zip(axes, (background, np.clip(synthetic, 0, 1), composite),
                              ("background", "synthetic mouth", "composite")):
        ax.imshow(img)
        ax.set_title(label, fontsize=9)
        ax.set_axis_off()
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    save_figure(fig, out)


def plot_side_by_side(real: list, synthetic: list, labels: list[str], *, out: str | Path, title: str) -> None:
    """Real (top) and synthetic (bottom) region frames of several utterances."""
    n = len(real)
    fig, axes = plt.subplots(2, n, figsize=(2.1 * n, 3.0), squeeze=False)
    for k in range(n):
        for row, img in enumerate((real[k], synthetic[k])):
            axes[row, k].imshow(np.clip(img, 0, 1))
            axes[row, k].set_axis_off()
        axes[0, k].set_title(labels[k], fontsize=7)
    fig.suptitle(title, fontsize=8)
    fig.tight_layout()
    save_figure(fig, out)


def plot_heldout(result: dict, method: str, *, frames_out: Path, compositing_out: Path, corpus_name: str) -> None:
    """The side-by-side figure of held-out frames and figure 8-2 from
    :func:`speechmorph.render.stage.evaluate_heldout`'s ``result`` (the chosen ``method``)."""
    from ..media import frame_at

    parts, s = result["parts"], result["summaries"][method]
    plot_side_by_side([p["real_example"] for p in parts][:6], [p["synthetic_example"] for p in parts][:6],
                      [str(p["id"]) for p in parts][:6], out=frames_out,
                      title=f"{corpus_name}: held-out frames, real (top) and re-synthesised from the alignment by the "
                      f"{method} method (bottom); PSNR {s['psnr_db_mean']:.1f} dB, SSIM {s['ssim_mean']:.3f}")
    first = parts[0]
    mid = len(first["psnr_db"]) // 2
    composite = frame_at(result["video"], mid)
    plot_compositing(first["background"], first["synthetic_example"], composite, out=compositing_out,
                     title=f"{corpus_name}: {first['id']} frame {mid}: background, synthetic mouth, composite")
