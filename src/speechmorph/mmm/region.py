"""The image region the MMM models, and the corpus frames cut to it.

The region is a box in stabilized (cropped) frame coordinates (:mod:`speechmorph.region_box`):
the bounding box of the mouth mask (``region: mouth``, the default; the thesis notes that the
MMM "need only be performed on the region around the mouth") or of the head mask (``face``),
grown by ``grow`` times its size on every side and clipped to the frame. The stabilize stage
keeps its pixels of every frame; :func:`extract` gathers them.

``region.json`` holds the box (``x``, ``y``, ``width``, ``height``; px, stabilized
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
from ..artifacts import Region, StabilizedUtterance
from ..atomic import atomic_file, write_json
from ..logs import Progress

log = logging.getLogger(__name__)

MIN_TEXTURE_SHARE = 0.25


def extract(stable_dirs: list[Path], box: dict, holdout: set[str], *, out_dir: Path) -> int:
    """Write ``frames.npy``, ``index.tsv`` and ``region.json`` (see the module text) from the
    stabilized utterance folders, whose frames are cut to ``box`` already (skipped ones are left
    out); returns the frame count S."""
    ok = [d for d in map(StabilizedUtterance, stable_dirs) if d.ok]
    if not ok:
        raise ValueError("region: no stabilized utterance to take frames from")
    for d in ok:
        if d.record.get("box") != box:
            raise ValueError(f"{d.record_path}: cut to the box {d.record.get('box')}, not the region's {box}: "
                             "the stabilize stage is out of date")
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
            for i, image in enumerate(media.iter_frames(d.region)):
                if i >= n:
                    raise ValueError(f"{d.region}: more frames than its {d.record_path.name} says ({n})")
                frames[start + i] = image
                texture.append(float(image.mean(2).std()))
                rows.append([len(rows), d.name, i, int(d.name in holdout)])
            if len(rows) != start + n:
                raise ValueError(f"{d.region}: {len(rows) - start} frames, {d.record_path.name} says {n}")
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
