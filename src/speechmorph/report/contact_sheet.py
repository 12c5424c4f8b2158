"""The corpus contact sheet: frames spread over each utterance, with ground-truth overlays when known."""

from __future__ import annotations

from pathlib import Path

import cv2
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import save_figure  # noqa: E402
from ..artifacts import IngestedUtterance, SyntheticTruth  # noqa: E402
from ..corpus.manifest import read_manifest  # noqa: E402
from ..media import iter_frames  # noqa: E402

MASK_COLOURS = {"mouth": "lime", "eyes": "cyan", "head": "yellow"}
ARROW_STEP_PX = 6
ARROW_MIN_PX = 0.5


def pick_frames(n_frames: int, k: int) -> np.ndarray:
    """``k`` frame indices spread evenly from the first to the last frame (fewer if the clip is shorter)."""
    return np.unique(np.round(np.linspace(0, n_frames - 1, k)).astype(int))


def _frames_at(path: Path, wanted: np.ndarray) -> dict[int, np.ndarray]:
    out, wanted_set = {}, set(int(i) for i in wanted)
    for i, frame in enumerate(iter_frames(path)):
        if i in wanted_set:
            out[i] = frame
        if i >= wanted.max():
            break
    return out


def _apply_h(h: np.ndarray, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    pts = h @ np.stack([x, y, np.ones_like(x)])
    return pts[0] / pts[2], pts[1] / pts[2]


def _overlay_truth(ax, face: dict, truth: dict, t: int) -> None:
    """Masks moved by the true homography, and the true mouth field (2x) as arrows."""
    hom = truth["homographies"][t]
    h, w = face["neutral"].shape[:2]
    for name, colour in MASK_COLOURS.items():
        moved = cv2.warpPerspective(face[f"mask_{name}"].astype(np.float32), hom, (w, h))
        ax.contour(moved, levels=[0.5], colors=colour, linewidths=0.6)
    d = truth["displacement"][t]
    ys, xs = np.mgrid[0:h:ARROW_STEP_PX, 0:w:ARROW_STEP_PX]
    dx, dy = d[0][ys, xs], d[1][ys, xs]
    keep = np.hypot(dx, dy) > ARROW_MIN_PX
    if keep.any():
        x0, y0 = _apply_h(hom, xs[keep].astype(float), ys[keep].astype(float))
        x1, y1 = _apply_h(hom, xs[keep] + dx[keep], ys[keep] + dy[keep])
        ax.quiver(x0, y0, 2 * (x1 - x0), 2 * (y1 - y0), color="red", angles="xy", scale_units="xy",
                  scale=1, width=0.006, headwidth=3)
    jaw, width, protr = truth["articulation"][t]
    ax.set_title(f"{truth['phones'][t]}  j={jaw:.2f} w={width:+.2f} p={protr:.2f}", fontsize=6)


def plot_contact_sheet(manifest: str | Path, utterance_dirs: list[str | Path], *, out: str | Path,
                       corpus_name: str, n_utterances: int, frames_per_utterance: int,
                       truth: SyntheticTruth | None = None) -> None:
    """Draw the contact sheet of the first ``n_utterances`` utterances of the manifest as a PNG.

    With ``truth`` (synthetic corpus) the ground truth is drawn on every frame.
    """
    rows = read_manifest(manifest)[:n_utterances]
    dirs = {d.name: d for d in map(IngestedUtterance, utterance_dirs)}
    face = truth.face() if truth else None
    k = frames_per_utterance
    aspect = rows[0]["height"] / rows[0]["width"]
    width, height = 1.2 + 1.6 * k, (1.6 * aspect + 0.25) * len(rows) + 0.6
    fig, axes = plt.subplots(len(rows), k, figsize=(width, height), squeeze=False)
    fig.subplots_adjust(left=1.2 / width, right=0.995, bottom=0.005, top=1 - 0.6 / height, wspace=0.04,
                        hspace=0.25 / (1.6 * aspect))
    for r, row in enumerate(rows):
        idx = pick_frames(row["frames"], k)
        frames = _frames_at(dirs[row["id"]].frames, idx)
        known = truth.of_utterance(row["id"]) if truth else None
        for c in range(k):
            ax = axes[r, c]
            ax.set_axis_off()
            if c >= len(idx):
                continue
            t = int(idx[c])
            ax.imshow(frames[t])
            if known is not None:
                _overlay_truth(ax, face, known, t)
            else:
                ax.set_title(f"frame {t}", fontsize=6)
        axes[r, 0].text(-0.05, 0.5, f"{row['id']}\n{row['transcript']}", transform=axes[r, 0].transAxes,
                        ha="right", va="center", fontsize=6, wrap=True)
    fig.suptitle(f"Corpus {corpus_name}: {len(rows)} utterances", fontsize=8)
    save_figure(fig, out)
