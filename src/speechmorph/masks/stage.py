"""The masks stage: choose the reference frame, derive the masks, validate them on the synthetic corpus.

``masks.npz`` holds, on the reference frame, (H, W) bool ``head``, ``mouth``,
``eyes``, ``background`` and their feathered versions ``*_soft`` (float32 in
[0, 1]), plus ``reference`` (H, W, 3) uint8.
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

import cv2
import numpy as np

from ..alignment import SILENCE
from ..artifacts import Alignment, IngestedUtterance, SyntheticTruth
from ..atomic import write_npz
from ..errors import InputError
from ..media import frame_at, iter_frames
from ..logs import Progress
from ..parallel import ordered_map
from . import auto

log = logging.getLogger(__name__)
NAMES = ("head", "mouth", "eyes", "background")


def load_image_mask(path: str | Path, shape: tuple[int, int]) -> np.ndarray:
    """A mask given as an image file: non-zero pixels are inside; must match the frame size."""
    img = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
    if img is None:
        raise InputError(path, "unreadable mask image")
    if img.shape != shape:
        raise InputError(path, f"mask is {img.shape[1]}x{img.shape[0]}, frames are {shape[1]}x{shape[0]}")
    return img > 127


def derive(reference: np.ndarray, utterances: list[tuple[Path, Path]], max_utterances: int,
           threads: int = 1) -> dict[str, np.ndarray]:
    """Automatic masks on ``reference`` from the motion of up to ``max_utterances`` utterances (evenly spread).

    ``utterances``: (video, frame_phones.tsv) per usable utterance; ``threads`` of them are
    aligned at once (:func:`speechmorph.parallel.ordered_map`; the sums are taken in the
    utterances' order, so the masks do not depend on it).
    """
    background = auto.background_mask(reference)
    head = auto.head_mask(background)
    energy = auto.MotionEnergy(reference, head)
    pick = np.unique(np.round(np.linspace(0, len(utterances) - 1, min(max_utterances, len(utterances)))))
    progress = Progress(log, "motion energy, utterances", len(pick))

    def deviations(i: int) -> tuple[np.ndarray, list[bool]]:
        frames, phones = utterances[i]
        labels = [r.split("\t")[2] != SILENCE for r in Path(phones).read_text().splitlines()[1:]]
        return energy.deviations(iter_frames(frames), labels)

    for dev, talking in ordered_map(deviations, pick.astype(int), threads):
        energy.add(dev, talking)
        progress.step()
    mouth = auto.mouth_mask(energy, head)
    eyes = auto.eye_mask(energy, head, mouth)
    return {"head": head, "mouth": mouth, "eyes": eyes, "background": background}


def save(path: str | Path, masks: dict[str, np.ndarray], reference: np.ndarray, *, feather_px: float) -> None:
    arrays = {k: v for k, v in masks.items()}
    arrays.update({f"{k}_soft": auto.feather(v, feather_px) for k, v in masks.items()})
    write_npz(path, compressed=True, reference=reference, **arrays)


def truth_iou(masks: dict[str, np.ndarray], truth: SyntheticTruth, reference: dict) -> dict[str, float]:
    """IoU of each mask with the synthetic ground truth moved to the head pose of the reference
    frame (``reference.json``: ``id``, ``frame``)."""
    face = truth.face()
    pose = truth.of_utterance(reference["id"])["homographies"][reference["frame"]]
    h, w = masks["head"].shape

    def moved(m):
        return cv2.warpPerspective(m.astype(np.float32), pose, (w, h)) > 0.5

    out = {k: auto.iou(masks[k], moved(face[f"mask_{k}"])) for k in ("head", "mouth", "eyes")}
    out["background"] = auto.iou(masks["background"], ~moved(~face["mask_background"]))
    return {k: round(v, 4) for k, v in out.items()}


def read_reference(path: str | Path) -> dict:
    return json.loads(Path(path).read_text())


def masks_of_corpus(reference: dict, ingest_dirs: list[Path], align_dirs: list[Path], *, cfg: dict,
                    truth: SyntheticTruth | None, out: Path, threads: int = 1) -> dict:
    """Masks on the reference frame (``reference.json``) of the corpus, written to ``out`` (see
    :func:`save`); returns the metrics (areas; IoU with the truth of the synthetic corpus).
    ``cfg``: the ``masks`` params block; the folders pairwise, in the same order; ``threads``: as
    :func:`derive`'s."""
    ingests = {d.name: d for d in map(IngestedUtterance, ingest_dirs)}
    aligned = {d.name: d for d in map(Alignment, align_dirs)}
    frame = frame_at(ingests[reference["id"]].frames, reference["frame"])
    usable = [(d.frames, aligned[uid].frame_phones) for uid, d in ingests.items() if aligned[uid].ok]
    if cfg["source"] == "files":
        masks = {k: load_image_mask(cfg["files"][k], frame.shape[:2]) for k in NAMES}
    else:
        masks = derive(frame, usable, cfg["utterances"], threads)
    save(out, masks, frame, feather_px=cfg["feather_px"])
    metrics = {"source": cfg["source"], "area_px": {k: int(v.sum()) for k, v in masks.items()}}
    if truth is not None:
        metrics["iou_with_truth"] = truth_iou(masks, truth, reference)
    return metrics
