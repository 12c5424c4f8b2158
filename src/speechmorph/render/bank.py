"""The default method's texture bank on disk (:class:`speechmorph.artifacts.TextureBank`): each
training utterance's Lanczos regions (:func:`.texture.texture_regions`) as one lossless video
(FFV1, :func:`speechmorph.media.write_video`, every frame a keyframe; on GRID 177 MB against 501 MB
as one uint8 array), and :class:`FrameBank`, which reads rows of it as an array's rows are read."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from .. import media
from ..artifacts import TextureBank
from ..atomic import write_json
from ..errors import InputError


def write_utterance(folder: Path, uid: str, rows: np.ndarray, regions: np.ndarray, fps: float) -> dict:
    """Write utterance ``uid``'s ``regions`` (n, h, w, 3) uint8, the bank's region ``rows`` (n,), into
    the bank ``folder``; returns its entry of the bank's index."""
    if len(rows) != len(regions):
        raise ValueError(f"texture bank: {uid}: {len(regions)} regions for {len(rows)} rows")
    media.write_video(TextureBank(folder).video(uid), list(regions), fps=fps, size=regions.shape[1:3],
                      keyframe_interval=1)
    return {uid: [int(r) for r in rows]}


def write_index(folder: Path, *, rows: int, height: int, width: int, utterances: dict) -> None:
    """The bank's ``bank.json``: the region's row count and size, and each utterance's rows in order."""
    write_json(TextureBank(folder).index_path, {"rows": rows, "height": height, "width": width,
                                                "utterances": utterances})


class FrameBank:
    """A texture bank read like the (S, h, w, 3) uint8 array of the region's rows: ``bank[rows]`` (an
    int, or an int array (n,)) decodes just those frames, (h, w, 3) or (n, h, w, 3). Only rows of
    training frames are in it (the held-out and blank ones are not)."""

    def __init__(self, folder: TextureBank):
        self.folder = folder
        index = json.loads(folder.index_path.read_text())
        self.shape = (index["rows"], index["height"], index["width"], 3)
        self.where = {row: (uid, k) for uid, rows in index["utterances"].items() for k, row in enumerate(rows)}

    def __len__(self) -> int:
        return self.shape[0]

    def __getitem__(self, rows) -> np.ndarray:
        wanted = np.atleast_1d(np.asarray(rows)).astype(int)
        missing = [int(r) for r in wanted if int(r) not in self.where]
        if missing:
            raise KeyError(f"{self.folder.path}: rows {missing[:5]} hold no training frame")
        out = np.empty((len(wanted), *self.shape[1:]), np.uint8)
        by_utterance: dict[str, list[tuple[int, int]]] = {}
        for i, r in enumerate(wanted):
            uid, k = self.where[int(r)]
            by_utterance.setdefault(uid, []).append((i, k))
        for uid, pairs in by_utterance.items():
            path = self.folder.video(uid)
            found = media.frames_at(path, [k for _, k in pairs])
            for i, k in pairs:
                if k not in found:
                    raise InputError(path, f"has no frame {k}: the texture bank is incomplete")
                out[i] = found[k]
        return out[0] if np.ndim(rows) == 0 else out
