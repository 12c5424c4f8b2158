"""Figures and tables regenerated from results (the thesis' figures, per stage)."""

from __future__ import annotations

from pathlib import Path

from ..atomic import atomic_file

DPI = 130


def save_figure(fig, out: str | Path) -> None:
    """Write a matplotlib figure as PNG atomically (never a half-written file), then close it."""
    import matplotlib.pyplot as plt

    with atomic_file(out) as tmp:
        fig.savefig(tmp, dpi=DPI)
    plt.close(fig)
