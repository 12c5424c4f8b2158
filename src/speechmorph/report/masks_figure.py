"""Figure 5-1: the head, mouth, eye and background masks on the reference frame."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import save_figure  # noqa: E402

COLOURS = {"head": (1.0, 0.9, 0.0), "mouth": (0.0, 1.0, 0.0), "eyes": (0.0, 0.9, 1.0), "background": (1.0, 0.0, 1.0)}


def plot_masks(masks_npz: str | Path, out: str | Path, title: str) -> None:
    """Four panels: each feathered mask tinted over the reference frame, its outline drawn."""
    data = np.load(masks_npz)
    ref = data["reference"].astype(np.float32) / 255
    fig, axes = plt.subplots(1, 4, figsize=(12, 3.4))
    for ax, name in zip(axes, COLOURS):
        soft = data[f"{name}_soft"][..., None]
        tint = ref * (1 - 0.45 * soft) + 0.45 * soft * np.array(COLOURS[name])
        ax.imshow(np.clip(tint, 0, 1))
        ax.contour(data[name], levels=[0.5], colors=[COLOURS[name]], linewidths=0.8)
        ax.set_title(f"{name} mask", fontsize=9)
        ax.set_axis_off()
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    save_figure(fig, out)
