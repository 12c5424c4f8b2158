"""The stabilize stage: per-utterance head motion, the crop, stabilized frames, metrics.

Rigid region: the head mask less the (grown) mouth and eye masks; flow
correspondences are taken there only, and residual motion is measured there.

Per utterance, ``motion/<id>/`` holds ``homographies.npy`` (T, 3, 3) float64
(reference -> frame), ``own_reference.npy`` (the utterance's first non-blank frame warped onto
the reference, grey uint8: what its frames are tracked against) and ``record.json``;
``utterances/<id>/`` holds ``region.mkv`` (the stabilized frames -- warped, reference eyes
pasted, cropped -- cut to the MMM region: the only stabilized pixels later stages read),
``homographies.npy`` and ``record.json`` (with the region ``box``). Whole stabilized frames are
made where they are needed (:func:`stabilized`, the summary's figure), not stored.

Residual motion (median flow magnitude over the rigid region, px, on the frames of
:func:`measured_frames`: every ``metric_every``-th frame of the corpus, each utterance taking
one of ``metric_phases`` interleaved shares of them) is measured two ways: against the corpus
reference (``residual_before_px`` for the raw frame, ``residual_after_px`` for the stabilized one; across recording
sessions this includes what flow makes of changed hair and lighting), and within the
utterance (``within_before_px``: raw frame against that raw frame;
``within_after_px``: stabilized frame against the utterance's own reference), which
measures the jitter that stabilization must remove.
"""

from __future__ import annotations

import logging
import math
import time
import zlib
from pathlib import Path

import cv2
import numpy as np

from .. import media
from ..artifacts import IngestedUtterance, Motion, Recorded, StabilizedUtterance, SyntheticTruth
from ..atomic import atomic_dir
from ..region_box import cut_reference
from .. import timing
from ..timing import untimed
from . import homography, warp
from ..flow import FlowEstimator, to_grey
from .register import Registrar
from .track import HeadTracker, Window, matcher, median_motion, track_frames, window_flow

log = logging.getLogger(__name__)
GROW_PX = 3
#: A frame whose head window varies less than this share of the reference's is blank.
MIN_TEXTURE_SHARE = 0.5
#: The crop margin never exceeds this share of the smaller frame side.
MAX_MARGIN_SHARE = 0.1


def rigid_region(masks: dict) -> np.ndarray:
    """Head mask without the mouth and eyes (grown by a few pixels): where the head moves rigidly."""
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * GROW_PX + 1, 2 * GROW_PX + 1))
    moving = cv2.dilate((masks["mouth"] | masks["eyes"]).astype(np.uint8), kernel).astype(bool)
    return masks["head"] & ~moving


def head_box(head: np.ndarray) -> np.ndarray:
    """Corners (4, 2) of the head mask's bounding box, x then y."""
    ys, xs = np.nonzero(head)
    return np.array([[xs.min(), ys.min()], [xs.max(), ys.min()], [xs.min(), ys.max()], [xs.max(), ys.max()]], float)


def _skipped(out_dir, ingest: IngestedUtterance) -> dict:
    record = {"id": ingest.record["id"], "status": "skipped", "reason": f"skipped at ingest: {ingest.skip_reason}"}
    with atomic_dir(out_dir) as tmp:
        return Recorded(tmp).write_record(record)


def _rounded(values) -> list[float]:
    return [round(float(v), 4) for v in values]


def measured_frames(uid: str, frames: int, cfg: dict) -> range:
    """Frame indices at which utterance ``uid`` (``frames`` long) measures its residual motion:
    every (n * k)-th frame from n * phase, n = ``cfg["metric_every"]``, k = ``cfg["metric_phases"]``,
    the phase in [0, k) set by the CRC-32 of the id. Over many utterances the phases are equally
    common, so the corpus samples every n-th frame in equal shares (frame 0, where the
    within-utterance residual is ~0, keeps the weight it has when k = 1) with k times fewer flows."""
    every, phases = cfg["metric_every"], cfg["metric_phases"]
    return range(every * (zlib.crc32(uid.encode()) % phases), frames, every * phases)


def own_reference_frame(greys: list[np.ndarray], ref: np.ndarray, window: Window) -> int:
    """Index of the utterance's first frame with texture in the head window (grey standard
    deviation at least :data:`MIN_TEXTURE_SHARE` of the reference's): a decoder can emit a
    blank first frame (one GRID clip does)."""
    need = MIN_TEXTURE_SHARE * float(window.cut(ref).std())
    for i, grey in enumerate(greys):
        if float(window.cut(grey).std()) >= need:
            return i
    raise ValueError("every frame is blank in the head window")


def estimate_motion(ingest_dir: Path, masks: dict, *, cfg: dict, out_dir: Path) -> dict:
    """Head pose (a homography per frame, reference -> frame) of one utterance; write ``out_dir``.

    The utterance's first non-blank frame is registered to the reference by its face core
    (:mod:`.register`; a similarity, robust across recording sessions), refined by flow against
    the reference when that fit is plausible (same session); that frame, warped onto the
    reference, is then the image every frame is tracked against (:mod:`.track`), by a flow whose
    finest level is ``tracking_flow_scale`` (the registration's flow and the residual measure's are
    full resolution), on every ``track_every``-th frame, the poses between interpolated unless the
    head moved more than ``retrack_above_px`` (:func:`.track.track_frames`). ``cfg`` is the
    ``stabilize`` params block.
    """
    ingest = IngestedUtterance(ingest_dir)
    if not ingest.ok:
        return _skipped(out_dir, ingest)
    rec = ingest.record
    ref = to_grey(masks["reference"])
    region = rigid_region(masks)
    window = Window.around(region)
    est = FlowEstimator(cfg["flow_backend"])
    box = head_box(masks["head"])
    jump = cfg["max_jump_share"] * min(ref.shape)
    iterations = cfg["refine_iterations"]
    greys = [to_grey(f) for f in media.iter_frames(ingest.frames)]
    t0 = time.perf_counter()
    first = greys[own_reference_frame(greys, ref, window)]
    similarity, score = Registrar(ref, masks["eyes"], masks["mouth"])(first)
    kind = cfg["correspondences"]
    start = HeadTracker(matcher(kind, est, ref, region), box, iterations, jump, start=similarity)(first)
    own_ref = warp.to_reference(first, start.h)
    tracking = FlowEstimator(cfg["flow_backend"], finest_scale=cfg["tracking_flow_scale"])
    tracker = HeadTracker(matcher(kind, tracking, own_ref, region), box, iterations, jump, start=start.h)
    first_region = cv2.warpPerspective(region.astype(np.uint8), start.h, region.shape[::-1]).astype(bool)
    first_window = Window.around(first_region)
    poses = track_frames(tracker, greys, every=cfg["track_every"], retrack_above_px=cfg["retrack_above_px"],
                         points=window.corners())
    before, within = [], []
    for i in measured_frames(rec["id"], len(greys), cfg):
        grey = greys[i]
        before.append(median_motion(window_flow(est, ref, grey, region=region, window=window), region, window))
        within.append(median_motion(window_flow(est, first, grey, region=first_region, window=first_window),
                                    first_region, first_window))
    seconds = time.perf_counter() - t0
    homs = np.stack([p.h for p in poses])
    shifts = [float(np.linalg.norm(homography.apply(h, box) - box, axis=1).max()) for h in homs]
    how = [p.how for p in poses]
    record = {"id": rec["id"], "status": "ok", "frames": len(homs), "seconds": round(seconds, 3),
              "registration": {"correlation": round(score, 4),
                               "how": "flow" if start.how == "tracked" else "face core"},
              "residual_before_px": _rounded(before), "within_before_px": _rounded(within),
              "max_head_shift_px": round(max(shifts), 3),
              "min_inlier_share": round(min(p.inlier_share for p in poses if p.how != "interpolated"), 4),
              "restarted_frames": how.count("restarted"), "held_frames": how.count("held"),
              "interpolated_frames": how.count("interpolated")}
    with atomic_dir(out_dir) as tmp:
        out = Motion(tmp)
        np.save(out.homographies, homs)
        np.save(out.own_reference, own_ref)
        out.write_record(untimed(record))
    return record


def choose_crop(motion_records: list[dict], margin_px: int | None, frame_size: tuple[int, int]) -> dict:
    """Crop margin: the given one, or the largest shift of a head-box corner in the corpus rounded
    up plus one pixel, at most :data:`MAX_MARGIN_SHARE` of the smaller frame side."""
    shifts = [r["max_head_shift_px"] for r in motion_records if r["status"] == "ok"]
    largest = max(shifts) if shifts else 0.0
    cap = int(MAX_MARGIN_SHARE * min(frame_size))
    if margin_px is not None:
        return {"margin_px": margin_px, "max_head_shift_px": largest, "chosen": "given"}
    margin = int(math.ceil(largest)) + 1
    return {"margin_px": min(margin, cap), "max_head_shift_px": largest,
            "chosen": "measured" if margin <= cap else f"capped at {MAX_MARGIN_SHARE:.0%} of the frame"}


def stabilized(warped: np.ndarray, masks: dict, margin: int) -> np.ndarray:
    """A frame already warped onto the reference (H, W, 3) uint8 with the reference eyes pasted
    (``masks["eyes_soft"]``) and ``margin`` px cropped on every side: (H - 2m, W - 2m, 3) uint8."""
    return warp.crop(warp.paste(warped, masks["reference"], masks["eyes_soft"]), margin)


def stabilized_region(frame: np.ndarray, h: np.ndarray, masks: dict, box: dict) -> np.ndarray:
    """``cut(stabilized(warp.to_reference(frame, h), masks, box["margin_px"]), box)``, computed on
    the box alone: (height, width, 3) uint8."""
    m = box["margin_px"]
    region = warp.box_to_reference(frame, h, x0=m + box["x"], y0=m + box["y"], width=box["width"],
                                   height=box["height"])
    return warp.paste(region, cut_reference(masks["reference"], box), cut_reference(masks["eyes_soft"], box))


def stabilize_utterance(ingest_dir: Path, motion_dir: Path, masks: dict, *, cfg: dict, out_dir: Path,
                        box: dict) -> dict:
    """Warp every frame onto the reference, paste the reference eyes, crop by ``box["margin_px"]``,
    cut to the MMM region ``box`` (stabilized coordinates, see :mod:`speechmorph.region_box`):
    :func:`stabilized_region`; write ``out_dir``.
    ``cfg``: the ``stabilize`` params block (``flow_backend``; ``metric_every`` and
    ``metric_phases``: residual motion is measured on the frames of :func:`measured_frames`)."""
    ingest, motion = IngestedUtterance(ingest_dir), Motion(motion_dir)
    if not ingest.ok:
        return _skipped(out_dir, ingest)
    rec = ingest.record
    homs = np.load(motion.homographies)
    own_ref = np.load(motion.own_reference)
    region = rigid_region(masks)
    window = Window.around(region)
    ref_grey = to_grey(masks["reference"])
    est, measured = FlowEstimator(cfg["flow_backend"]), measured_frames(rec["id"], len(homs), cfg)
    after, within = [], []
    t0 = time.perf_counter()

    def frames():
        for i, frame in enumerate(media.iter_frames(ingest.frames)):
            if i in measured:
                grey = to_grey(warp.to_reference(frame, homs[i]))
                for motion, to in ((after, ref_grey), (within, own_ref)):
                    motion.append(median_motion(window_flow(est, to, grey, region=region, window=window), region, window))
            yield stabilized_region(frame, homs[i], masks, box)

    with atomic_dir(out_dir) as tmp:
        out = StabilizedUtterance(tmp)
        media.write_video(out.region, frames(), fps=rec["fps"], size=(box["height"], box["width"]))
        np.save(out.homographies, homs)
        record = {"id": rec["id"], "status": "ok", "frames": len(homs), "margin_px": box["margin_px"], "box": box,
                  "seconds": round(time.perf_counter() - t0, 3), "residual_after_px": _rounded(after),
                  "within_after_px": _rounded(within)}
        out.write_record(untimed(record))
    return record


def each_utterance(job, ids: list[str], *folders: list[Path], timing_out: Path) -> dict[str, dict]:
    """A per-utterance shard job: ``job(*each)`` for each utterance (``folders``: lists of the
    utterances' folders, pairwise with ``ids``), its frames and seconds logged and written to the
    shard's timing file ``timing_out``. Returns the records by id."""
    records = {}
    for uid, *each in zip(ids, *folders):
        records[uid] = r = job(*each)
        log.info("%s: %s", uid, r.get("reason") or f"{r['frames']} frames in {r['seconds']} s")
    timing.write(timing_out, timing.of_records(records))
    return records


def truth_corner_errors(motion_dirs: list[Path], truth: SyntheticTruth, reference: dict,
                        *, size: tuple[int, int]) -> np.ndarray:
    """Synthetic corpus: per frame, the mean corner distance (px) between the recovered homography
    and the true one relative to the reference frame's pose (H_t H_ref^-1); ``reference`` is
    ``reference.json`` (``id``, ``frame``)."""
    ref_pose = truth.of_utterance(reference["id"])["homographies"][reference["frame"]]
    inv_ref = np.linalg.inv(ref_pose)
    errors = []
    for d in map(Motion, motion_dirs):
        if not d.ok:
            continue
        est = np.load(d.homographies)
        true = truth.of_utterance(d.name)["homographies"]
        errors += [homography.corner_error(e, t @ inv_ref, size).mean() for e, t in zip(est, true)]
    return np.array(errors)


class MeanStd:
    """Streaming per-pixel mean and standard deviation of uint8 images (exact integer sums:
    the same images in any order give the same result)."""

    def __init__(self):
        self.n, self.total, self.squares = 0, None, None

    def add(self, img: np.ndarray) -> None:
        if self.total is None:
            self.total, self.squares = np.zeros(img.shape, np.uint64), np.zeros(img.shape, np.uint64)
        self.n += 1
        self.total += img
        wide = img.astype(np.uint16)
        self.squares += wide * wide

    def result(self) -> tuple[np.ndarray, np.ndarray]:
        mean = self.total / self.n
        return mean, np.sqrt(np.maximum(self.squares / self.n - mean ** 2, 0))


def summarize(motion_dirs: list[Path], stable_dirs: list[Path], ingests: dict[str, IngestedUtterance], masks: dict,
              crop: dict, *, cfg: dict) -> tuple[dict, dict]:
    """Stabilization metrics (``cfg``: the ``stabilize`` params block), and the images of the figure:
    the per-pixel ``mean`` and ``std`` of every ``metric_every``-th stabilized frame, and
    ``worst_id``, the utterance of largest head motion. The
    folders pairwise, in order; ``ingests`` by utterance id."""
    motion = [Motion(d).record for d in motion_dirs]
    stable = [StabilizedUtterance(d).record for d in stable_dirs]
    ok = [(m, s, StabilizedUtterance(d)) for m, s, d in zip(motion, stable, stable_dirs) if s["status"] == "ok"]
    def stats(values: list) -> dict:
        v = np.concatenate(values)
        return {"median": round(float(np.median(v)), 4), "p90": round(float(np.percentile(v, 90)), 4)}

    every = cfg["metric_every"]
    frames = sum(s["frames"] for _, s, _ in ok)
    metrics = {
        "utterances": len(stable), "stabilized": len(ok), "skipped": len(stable) - len(ok), "frames": frames,
        "crop": crop,
        "residual_motion_px": {
            "measured_frames": int(sum(len(s["residual_after_px"]) for _, s, _ in ok)), "every_nth_frame": every,
            "phases": cfg["metric_phases"],
            "to_reference": {"before": stats([m["residual_before_px"] for m, _, _ in ok]),
                             "after": stats([s["residual_after_px"] for _, s, _ in ok])},
            "within_utterance": {"before": stats([m["within_before_px"] for m, _, _ in ok]),
                                 "after": stats([s["within_after_px"] for _, s, _ in ok])}},
        "registration": {"refined_by_flow": sum(m["registration"]["how"] == "flow" for m, _, _ in ok),
                         "face_core_only": sum(m["registration"]["how"] != "flow" for m, _, _ in ok),
                         "correlation_min": min(m["registration"]["correlation"] for m, _, _ in ok)},
        "tracking": {"restarted_frames": sum(m["restarted_frames"] for m, _, _ in ok),
                     "held_frames": sum(m["held_frames"] for m, _, _ in ok),
                     "interpolated_frames": sum(m["interpolated_frames"] for m, _, _ in ok)},
    }
    acc = MeanStd()
    for _, _, d in ok:
        homs = np.load(d.homographies)
        for i, frame in zip(range(0, len(homs), every), media.iter_frames(ingests[d.name].frames, every)):
            acc.add(stabilized(warp.to_reference(frame, homs[i]), masks, crop["margin_px"]))
    mean, std = acc.result()
    worst_m, _, worst_d = max(ok, key=lambda t: t[0]["max_head_shift_px"])
    return metrics, {"worst_id": worst_d.name, "mean": mean, "std": std}


def summarize_corpus(motion_dirs: list[Path], stable_dirs: list[Path], ingest_dirs: list[Path], masks: dict,
                     crop: dict, reference: dict, truth: SyntheticTruth | None, *, cfg: dict) -> tuple[dict, dict]:
    """:func:`summarize`, with the homography corner error against the truth of the synthetic corpus,
    and the frames of the figure: the raw and stabilized frame of largest head motion (``raw``,
    ``stable``, ``worst_id``, ``frame``) besides ``mean`` and ``std``. The folders pairwise, in order."""
    ingests = {d.name: d for d in map(IngestedUtterance, ingest_dirs)}
    metrics, images = summarize(motion_dirs, stable_dirs, ingests, masks, crop, cfg=cfg)
    if truth is not None:
        size = media.frame_at(next(iter(ingests.values())).frames, 0).shape[:2]
        err = truth_corner_errors(motion_dirs, truth, reference, size=size)
        metrics["homography_corner_error_px"] = {"frames": int(err.size), "mean": round(float(err.mean()), 4),
                                                 "max": round(float(err.max()), 4)}
    worst = images["worst_id"]
    homs = np.load({d.name: d for d in map(Motion, motion_dirs)}[worst].homographies)
    images["frame"] = int(np.argmax([np.abs(h - np.eye(3)).sum() for h in homs]))
    images["raw"] = media.frame_at(ingests[worst].frames, images["frame"])
    images["stable"] = stabilized(warp.to_reference(images["raw"], homs[images["frame"]]), masks, crop["margin_px"])
    return metrics, images
