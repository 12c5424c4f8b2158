"""The mouth-detail figure: real | thesis-exact | default mouth crops, enlarged, of held-out frames
where the real mouth shows its teeth (the re-synthesis on the utterance's own frames, so that the
three crops show the same moment)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .. import media  # noqa: E402
from ..lipsync.appearance import SHOWS_TEETH, mouth_box  # noqa: E402
from . import save_figure  # noqa: E402

#: Frames shown (one per utterance, the frame of most teeth), and the crop's margin around the lips (px).
ROWS, MARGIN_PX = 5, 6


def chosen_frames(teeth: dict[str, np.ndarray], rows: int = ROWS) -> list[tuple[str, int]]:
    """(utterance, frame) of the frames to show: per utterance its frame of the largest teeth share
    if it shows teeth (> 2 %), the ``rows`` utterances of the largest such shares."""
    best = [(float(np.nanmax(t)), uid, int(np.nanargmax(t))) for uid, t in teeth.items()
            if np.isfinite(t).any() and np.nanmax(t) > SHOWS_TEETH]
    return [(uid, frame) for _, uid, frame in sorted(best, reverse=True)[:rows]]


def plot_mouth_detail(videos: dict[str, dict[str, Path]], landmarks: dict[str, np.ndarray],
                      teeth: dict[str, np.ndarray], *, out: Path, corpus_name: str) -> None:
    """``videos``: column name (real, thesis-exact, default) -> uid -> video; ``landmarks`` and
    ``teeth`` of the real clips (uid -> (T, 68, 2), (T,)). Crops are cut around the real lips,
    the same box in every column, and enlarged 4x without smoothing."""
    shown = [(uid, t) for uid, t in chosen_frames(teeth) if all(uid in v for v in videos.values())]
    if not shown:
        fig, ax = plt.subplots(figsize=(6, 1.5))
        ax.text(0.5, 0.5, "no held-out frame shows teeth", ha="center", va="center")
        ax.axis("off")
        save_figure(fig, out)
        return
    fig, axes = plt.subplots(len(shown), len(videos), figsize=(3.2 * len(videos), 2.2 * len(shown)), squeeze=False)
    for row, (uid, t) in enumerate(shown):
        for col, (name, clips) in enumerate(videos.items()):
            frames = media.read_frames(clips[uid])
            frame = frames[min(t, len(frames) - 1)]
            x0, y0, x1, y1 = mouth_box(landmarks[uid][t], frame.shape[:2])
            x0, y0 = max(x0 - MARGIN_PX, 0), max(y0 - MARGIN_PX, 0)
            crop = frame[y0:y1 + MARGIN_PX, x0:x1 + MARGIN_PX]
            ax = axes[row, col]
            ax.imshow(np.kron(crop, np.ones((4, 4, 1), np.uint8)), interpolation="nearest")
            ax.set_xticks([])
            ax.set_yticks([])
            if row == 0:
                ax.set_title(name, fontsize=10)
            if col == 0:
                ax.set_ylabel(f"{uid} frame {t}\nteeth {100 * teeth[uid][t]:.0f} %", fontsize=8)
    fig.suptitle(f"{corpus_name}: held-out mouths where the real one shows its teeth (enlarged 4x)", fontsize=10)
    fig.tight_layout()
    save_figure(fig, out)
