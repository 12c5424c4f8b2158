"""Figures of chapter 6: 6-1 (the prototypes, I_1 first), 6-3 (original and synthetic mouths),
6-4 (the analysed α and β of one frame). Images are (H, W, 3) float in [0, 1]."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import save_figure  # noqa: E402
from ..artifacts import Flows, Prototypes  # noqa: E402


def plot_prototypes(images: np.ndarray, info: list[dict], *, out: str | Path, title: str) -> None:
    """Figure 6-1: every prototype in a grid, labelled with its utterance and frame."""
    n = len(images)
    cols = min(8, n)
    rows = math.ceil(n / cols)
    h, w = images.shape[1:3]
    fig, axes = plt.subplots(rows, cols, figsize=(1.5 * cols * w / max(h, w) + 0.4, 1.5 * rows * h / max(h, w) + 0.8),
                             squeeze=False)
    for k, ax in enumerate(axes.ravel()):
        ax.set_axis_off()
        if k >= n:
            continue
        ax.imshow(np.clip(images[k], 0, 1))
        ax.set_title(f"{k + 1}: {info[k]['utterance']}:{info[k]['frame']}", fontsize=6)
        if k == 0:
            ax.add_patch(plt.Rectangle((0, 0), w - 1, h - 1, fill=False, edgecolor="red", linewidth=2))
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    save_figure(fig, out)


def plot_reconstructions(originals: np.ndarray, synthetic: np.ndarray, *, out: str | Path, title: str) -> None:
    """Figure 6-3: originals on the top row, their synthetic reconstructions below."""
    n = len(originals)
    fig, axes = plt.subplots(2, n, figsize=(2.0 * n, 3.2), squeeze=False)
    for k in range(n):
        for row, (img, label) in enumerate(((originals[k], "original"), (synthetic[k], "synthetic"))):
            ax = axes[row, k]
            ax.imshow(np.clip(img, 0, 1))
            ax.set_axis_off()
            if k == 0:
                ax.set_title(label, fontsize=8, loc="left")
    fig.suptitle(title, fontsize=8)
    fig.tight_layout()
    save_figure(fig, out)


def plot_parameters(alpha: np.ndarray, beta: np.ndarray, *, out: str | Path, title: str) -> None:
    """Figure 6-4: α (top) and β (bottom) of one frame, per prototype."""
    idx = np.arange(1, len(alpha) + 1)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 4.2), sharex=True)
    top.bar(idx, alpha, color="tab:blue")
    top.set_ylabel("alpha (shape)")
    bottom.bar(idx, beta, color="tab:orange")
    bottom.set_ylabel("beta (texture)")
    bottom.set_xlabel("prototype")
    bottom.set_title(f"{int((beta > 1e-6).sum())} of {len(beta)} beta non-zero", fontsize=8)
    for ax in (top, bottom):
        ax.axhline(0, color="k", linewidth=0.5)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    save_figure(fig, out)


def plot_figures(flows_dir: Path, prototypes_dir: Path, examples_path: Path, metrics: dict, *, prototypes_out: Path,
                 reconstructions_out: Path, parameters_out: Path, corpus_name: str) -> None:
    """Figures 6-1, 6-3 and 6-4 from the MMM stages' outputs (``metrics``: ``metrics/mmm.json``)."""
    images = Flows(flows_dir).arrays()["images"]
    examples = np.load(examples_path)
    plot_prototypes(images, Prototypes(prototypes_dir).info()["prototypes"], out=prototypes_out,
                    title=f"{corpus_name}: the {len(images)} prototypes (I_1 first, outlined)")
    mmm = metrics["reconstruction"]["mmm"]
    plot_reconstructions(examples["original"], examples["synthetic"], out=reconstructions_out,
                         title=f"{corpus_name}: held-out frames (top) and their MMM reconstructions (bottom); PSNR "
                         f"{mmm['psnr_mean_db']:.1f} dB, SSIM {mmm['ssim_mean']:.3f} on "
                         f"{metrics['evaluated_frames']} frames")
    plot_parameters(examples["alpha"][0], examples["beta"][0], out=parameters_out,
                    title=f"{corpus_name}: analysed parameters of held-out frame (row {int(examples['rows'][0])})")
