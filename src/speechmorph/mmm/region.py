"""The image region the MMM models, and the corpus frames cut to it.

The region is a box in stabilised (cropped) frame coordinates: the bounding box of the
mouth mask (``region: mouth``, the default; the thesis notes that the MMM "need only be
performed on the region around the mouth") or of the head mask (``face``), grown by
``grow`` times its size on every side and clipped to the frame.

``region.json`` holds the box (``x``, ``y``, ``width``, ``height``; px, stabilised
coordinates; add the crop margin for reference-frame coordinates). ``frames.npy`` holds
every corpus frame cut to the box, (S, height, width, 3) uint8 RGB, in the row order of
``index.tsv`` (``row``, ``utterance``, ``frame``, ``holdout``, ``valid``). A frame is not
*valid* when its region is nearly flat (grey standard deviation below
:data:`MIN_TEXTURE_SHARE` of the corpus median: a blank decoder frame); invalid frames
take no part in PCA, prototypes, or evaluation.
"""

from __future__ import annotations

import csv
import logging
from pathlib import Path

import numpy as np

from .. import media
from ..artifacts import Region, StabilisedUtterance
from ..atomic import atomic_file, write_json
from ..logs import Progress

log = logging.getLogger(__name__)

MIN_TEXTURE_SHARE = 0.25


def box_of(mask: np.ndarray, grow: float, margin: int) -> dict:
    """Box around ``mask`` (reference-frame (H, W) bool), grown and moved into the coordinates of
    frames cropped by ``margin`` px; even width and height."""
    if not mask.any():
        raise ValueError("region: the mask is empty")
    ys, xs = np.nonzero(mask)
    h, w = mask.shape[0] - 2 * margin, mask.shape[1] - 2 * margin
    gx, gy = grow * (xs.max() - xs.min() + 1), grow * (ys.max() - ys.min() + 1)
    x0 = max(0, int(np.floor(xs.min() - gx)) - margin)
    y0 = max(0, int(np.floor(ys.min() - gy)) - margin)
    x1 = min(w, int(np.ceil(xs.max() + 1 + gx)) - margin)
    y1 = min(h, int(np.ceil(ys.max() + 1 + gy)) - margin)
    x1 -= (x1 - x0) % 2
    y1 -= (y1 - y0) % 2
    return {"x": x0, "y": y0, "width": x1 - x0, "height": y1 - y0, "margin_px": margin}


def cut(image: np.ndarray, box: dict) -> np.ndarray:
    """``image`` (H, W, ...) in stabilised coordinates cut to ``box``."""
    return image[box["y"]: box["y"] + box["height"], box["x"]: box["x"] + box["width"]]


def cut_reference(image: np.ndarray, box: dict) -> np.ndarray:
    """A reference-frame (uncropped) image cut to ``box``."""
    m = box["margin_px"]
    return cut(image[m: image.shape[0] - m, m: image.shape[1] - m] if m else image, box)


def extract(stable_dirs: list[Path], box: dict, holdout: set[str], *, out_dir: Path) -> int:
    """Write ``frames.npy``, ``index.tsv`` and ``region.json`` (see the module text) from the
    stabilised utterance folders (skipped ones are left out); returns the frame count S."""
    ok = [d for d in map(StabilisedUtterance, stable_dirs) if d.ok]
    if not ok:
        raise ValueError("region: no stabilised utterance to take frames from")
    counts = [d.record["frames"] for d in ok]
    total = sum(counts)
    out = Region(out_dir)
    with atomic_file(out.frames_path) as tmp:
        frames = np.lib.format.open_memmap(tmp, mode="w+", dtype=np.uint8,
                                           shape=(total, box["height"], box["width"], 3))
        rows, texture = [], []
        progress = Progress(log, f"region {box['width']}x{box['height']} cut from utterances", len(ok))
        for d, n in zip(ok, counts):
            start = len(rows)
            for i, frame in enumerate(media.iter_frames(d.frames)):
                if i >= n:
                    raise ValueError(f"{d.frames}: more frames than its {d.record_path.name} says ({n})")
                image = cut(frame, box)
                frames[start + i] = image
                texture.append(float(image.mean(2).std()))
                rows.append([len(rows), d.name, i, int(d.name in holdout)])
            if len(rows) != start + n:
                raise ValueError(f"{d.frames}: {len(rows) - start} frames, {d.record_path.name} says {n}")
            progress.step()
        frames.flush()
        del frames
    valid = np.array(texture) >= MIN_TEXTURE_SHARE * np.median(texture)
    with atomic_file(out.index_path) as tmp:
        with open(tmp, "w", newline="") as fh:
            w = csv.writer(fh, delimiter="\t", lineterminator="\n")
            w.writerow(["row", "utterance", "frame", "holdout", "valid"])
            w.writerows(r + [int(v)] for r, v in zip(rows, valid))
    write_json(out.box_path, {**box, "frames": total, "utterances": len(ok),
                                         "invalid_frames": [f"{r[1]}:{r[2]}" for r, v in zip(rows, valid) if not v],
                                         "holdout_utterances": sorted(holdout & {d.name for d in ok})})
    return total


def read_index(path: Path) -> dict:
    """``index.tsv`` as arrays: utterance (S,) str, frame (S,) int, holdout and valid (S,) bool."""
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh, delimiter="\t"))
    return {"utterance": np.array([r["utterance"] for r in rows]),
            "frame": np.array([int(r["frame"]) for r in rows]),
            "holdout": np.array([r["holdout"] == "1" for r in rows]),
            "valid": np.array([r["valid"] == "1" for r in rows])}
