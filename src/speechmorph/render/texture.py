"""The default method's mouth texture from real frames, its shape from the model
(``render.texture: samples``; beyond the thesis, after Suwajanakorn et al. 2017).

MMM synthesis (6.7) blends up to K prototypes, each warped by a bilinear forward splat: the
blend averages the teeth away and every resampling softens the lips. Here each output frame t
of a trajectory (z_t in the default method's session-normalised space, its shape α_t) takes

1. the ``candidates`` training frames nearest to z_t in that space (the sample bank of
   :mod:`.selection`, with its session term), weighted w_j = exp(-d_j² / (2 s²)), s the median
   distance of the candidates;
2. each candidate's pixels from the *texture bank*: the training frames' regions resampled once
   from the camera frames with a Lanczos kernel (:func:`texture_regions`; the region frames of
   the MMM stages went through a bilinear warp, which keeps 0.69 of the lips' Laplacian energy
   on GRID, the Lanczos one 0.97);
3. each warped from its own analysed shape C(α_j) to C(α_t) by one backward Lanczos resampling
   (:func:`warp_to_shape`: the target pixel q takes the source at p + C(α_j)(p), p the point of
   the reference with p + C(α_t)(p) = q, found by fixed-point iteration);
4. the weighted per-pixel median of the warped candidates (:mod:`.median`), which keeps an edge
   (a tooth, the lip line) that most candidates agree on where a mean would blur it.

Shapes: regions (h, w, 3) float32 in [0, 1]; flows (2, h, w) float32 (dx, dy), the package's
convention (the pixel at p of the reference I_1 corresponds to p + C(p)).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from .. import media
from ..artifacts import IngestedUtterance, Motion, Region
from ..atomic import atomic_dir
from ..logs import Progress
from ..mmm.model import MMM
from ..region_box import cut_reference
from ..stabilize.warp import paste
from .bank import write_index, write_utterance
from .median import weighted_median
from .selection import SampleBank

log = logging.getLogger(__name__)

#: Fixed-point iterations that invert the target flow.
INVERSE_ITERATIONS = 3
#: Feathering (Gaussian standard deviation, px) of :func:`rigidity`'s map.
RIGID_FEATHER_PX = 2.0


def texture_regions(frames, homographies: np.ndarray, masks: dict, box: dict) -> np.ndarray:
    """The MMM region of each camera frame (``frames``: T images (H, W, 3) uint8, ``homographies``
    (T, 3, 3) reference -> frame) resampled once onto the reference with Lanczos-4, the reference
    eyes pasted as the stabilized regions have them: (T, height, width, 3) uint8, pixel for pixel
    where the stabilize stage's bilinear regions are."""
    m = box["margin_px"]
    corner = np.array([[1.0, 0.0, m + box["x"]], [0.0, 1.0, m + box["y"]], [0.0, 0.0, 1.0]])
    eyes, reference = cut_reference(masks["eyes_soft"], box), cut_reference(masks["reference"], box)
    out = [paste(cv2.warpPerspective(frame, h @ corner, (box["width"], box["height"]),
                                     flags=cv2.INTER_LANCZOS4 | cv2.WARP_INVERSE_MAP, borderMode=cv2.BORDER_REPLICATE),
                 reference, eyes) for frame, h in zip(frames, homographies)]
    return np.stack(out) if out else np.zeros((0, box["height"], box["width"], 3), np.uint8)


def write_bank(region_dir: Path, ingest_dirs: list[Path], motion_dirs: list[Path], masks: dict, out: Path) -> int:
    """Write the texture bank (:class:`speechmorph.artifacts.TextureBank`, :mod:`.bank`) of the region
    ``region_dir`` from the utterances' camera frames and head motion (folders by utterance, pairwise;
    ``masks``: the corpus masks); returns the number of training frames it holds."""
    region = Region(region_dir)
    index, box = region.index(), region.box()
    wanted = index["valid"] & ~index["holdout"]
    folders = {Path(i).name: (Path(i), Path(m)) for i, m in zip(ingest_dirs, motion_dirs)}
    uids = list(dict.fromkeys(index["utterance"][wanted].tolist()))
    progress = Progress(log, "texture bank: utterances resampled", len(uids))
    entries = {}
    with atomic_dir(out) as tmp:
        for uid in uids:
            rows = np.flatnonzero(wanted & (index["utterance"] == uid))
            ingest, motion = folders[uid]
            utterance = IngestedUtterance(ingest)
            frames = media.read_frames(utterance.frames)
            homs = np.load(Motion(motion).homographies)
            at = index["frame"][rows]
            regions = texture_regions(frames[at], homs[at], masks, box)
            entries |= write_utterance(tmp, uid, rows, regions, utterance.record["fps"])
            progress.step()
        write_index(tmp, rows=len(wanted), height=box["height"], width=box["width"], utterances=entries)
    return int(wanted.sum())


def _grid(h: int, w: int) -> tuple[np.ndarray, np.ndarray]:
    y, x = np.mgrid[0:h, 0:w].astype(np.float32)
    return x, y


def reference_points(flow: np.ndarray, iterations: int = INVERSE_ITERATIONS) -> tuple[np.ndarray, np.ndarray]:
    """For every pixel q of an image of shape ``flow`` (2, h, w), the reference point p (x, y maps
    (h, w) float32) with p + flow(p) = q (fixed-point iteration p <- q - flow(p))."""
    h, w = flow.shape[1:]
    qx, qy = _grid(h, w)
    px, py = qx - flow[0], qy - flow[1]
    for _ in range(iterations - 1):
        fx = cv2.remap(flow[0], px, py, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
        fy = cv2.remap(flow[1], px, py, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
        px, py = qx - fx, qy - fy
    return px, py


def rigidity(points: tuple[np.ndarray, np.ndarray], below: float) -> np.ndarray:
    """(h, w) float32 in [0, 1]: how much of its displacement each target pixel keeps, given its
    reference ``points`` (:func:`reference_points`): |det| of the Jacobian d p / d q over ``below``,
    clipped to 1 and feathered by a Gaussian of :data:`RIGID_FEATHER_PX`. Inside the opening lips the
    map to the reference's nearly closed lips squeezes an area into a thin strip (|det| << 1): the
    flows say nothing there, and the pixel keeps its place instead (the upper teeth sit still in
    stabilized coordinates)."""
    px, py = points
    det = np.abs(np.gradient(px, axis=1) * np.gradient(py, axis=0) - np.gradient(px, axis=0) * np.gradient(py, axis=1))
    keep = np.clip(det / below, 0, 1).astype(np.float32)
    return cv2.GaussianBlur(keep, (0, 0), RIGID_FEATHER_PX)


def warp_to_shape(image: np.ndarray, own: np.ndarray, target: np.ndarray,
                  points: tuple[np.ndarray, np.ndarray] | None = None, smoothing: float = 0.0,
                  keep: np.ndarray | None = None) -> np.ndarray:
    """``image`` (h, w, 3) of shape ``own`` (its flow from the reference, (2, h, w)) resampled to
    the shape ``target`` (2, h, w) by one Lanczos-4 remap; ``points``: :func:`reference_points`
    of ``target`` when computed already. What the flows cannot follow (the teeth inside the opening
    lips) is kept whole: ``keep`` (h, w), the target's :func:`rigidity`, scales the displacement
    (target pixel -> source pixel), and ``smoothing`` > 0 then smooths it by a Gaussian of that
    standard deviation (px). (h, w, 3) float32."""
    px, py = points if points is not None else reference_points(target)
    sx = px + cv2.remap(own[0], px, py, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    sy = py + cv2.remap(own[1], px, py, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    if smoothing > 0 or keep is not None:
        qx, qy = _grid(*sx.shape)
        dx, dy = sx - qx, sy - qy
        if keep is not None:
            dx, dy = dx * keep, dy * keep
        if smoothing > 0:
            dx = cv2.GaussianBlur(dx, (0, 0), smoothing, borderType=cv2.BORDER_REPLICATE)
            dy = cv2.GaussianBlur(dy, (0, 0), smoothing, borderType=cv2.BORDER_REPLICATE)
        sx, sy = qx + dx, qy + dy
    return cv2.remap(np.asarray(image, np.float32), sx, sy, cv2.INTER_LANCZOS4, borderMode=cv2.BORDER_REPLICATE)


@dataclass(frozen=True)
class TextureSettings:
    """``candidates``: training frames per output frame; ``session_weight``: the weight of the
    session term in the distance (as :class:`.selection.Costs`); ``window``: frame t also takes the
    candidates of frames t - window .. t + window (weights x 1 / (1 + |offset|)), so that its median
    does not jump from frame to frame as the nearest frames change; ``query_gain``: the
    trajectory's deviations from the space's mean are scaled by it to find the candidates (a
    predicted trajectory is smoother than a real one: its nearest frames open less and show fewer
    teeth); ``warp_smoothing``: :func:`warp_to_shape`'s ``smoothing`` (px); ``rigid_below`` > 0:
    its ``keep`` is the target's :func:`rigidity` below that. The ``render.samples`` params."""

    candidates: int = 1
    session_weight: float = 1.0
    window: int = 2
    query_gain: float = 2.0
    warp_smoothing: float = 2.0
    rigid_below: float = 0.5


def nearest(bank: SampleBank, z: np.ndarray, session: np.ndarray, settings: TextureSettings) -> tuple[np.ndarray, np.ndarray]:
    """Per frame of the trajectory ``z`` (T, d) in a session of mean ``session`` (d,): the indices
    (T, K) of the K bank frames nearest to ``settings.query_gain`` z and their weights (T, K),
    summing to 1 (module text)."""
    z = settings.query_gain * np.asarray(z, float)
    d2 = ((z ** 2).sum(1)[:, None] - 2 * z @ bank.z.T + (bank.z ** 2).sum(1)[None]
          + settings.session_weight * ((bank.sessions - session) ** 2).sum(1)[bank.utterance][None])
    k = min(settings.candidates, len(bank.z))
    idx = np.argpartition(d2, k - 1, axis=1)[:, :k]
    dist = np.take_along_axis(np.maximum(d2, 0), idx, 1)
    order = np.argsort(dist, axis=1)
    idx, dist = np.take_along_axis(idx, order, 1), np.take_along_axis(dist, order, 1)
    scale = np.maximum(np.median(dist, axis=1, keepdims=True), 1e-9)
    w = np.exp(-dist / (2 * scale))
    return idx, w / w.sum(1, keepdims=True)


def textures(bank: SampleBank, frames: np.ndarray, mmm: MMM, z: np.ndarray, alpha: np.ndarray, session: np.ndarray,
             settings: TextureSettings = TextureSettings()) -> np.ndarray:
    """The mouths (T, h, w, 3) float32 in [0, 1] of a trajectory ``z`` (T, d) with shapes ``alpha``
    (T, N), from the texture bank ``frames`` ((S, h, w, 3) uint8, rows as the region's: an array or a
    :class:`.bank.FrameBank`, whose rows it reads once) (module text)."""
    idx, weights = nearest(bank, z, session, settings)
    used = np.unique(idx)                       # each candidate's pixels and shape, once per clip
    source = {j: (np.asarray(image, np.float32) / 255, mmm.synth_flow(bank.alpha[j]))
              for j, image in zip(used.tolist(), frames[bank.rows[used]])}
    out, w = [], settings.window
    for t in range(len(z)):
        target = mmm.synth_flow(alpha[t])
        points = reference_points(target)
        keep = rigidity(points, settings.rigid_below) if settings.rigid_below > 0 else None
        near = range(max(t - w, 0), min(t + w, len(z) - 1) + 1)
        chosen = np.concatenate([idx[s_] for s_ in near])
        weight = np.concatenate([weights[s_] / (1 + abs(s_ - t)) for s_ in near])
        chosen, inverse = np.unique(chosen, return_inverse=True)      # a frame nearest to several: warped once,
        weight = np.bincount(inverse, weights=weight)                 # its weights summed (the same median)
        warped = np.stack([warp_to_shape(*source[j], target, points, settings.warp_smoothing, keep) for j in chosen])
        out.append(weighted_median(warped, weight))
    return np.clip(np.stack(out), 0, 1).astype(np.float32)


@dataclass
class Texturer:
    """The default method's mouths from the texture bank (``render.synthesis: samples``): the sample
    ``bank`` of its training frames (:class:`.selection.SampleBank`), the texture bank's ``frames``
    (S, h, w, 3) uint8 (rows as the region's), the ``mmm`` whose flows shape them and the ``settings``."""

    bank: SampleBank
    frames: np.ndarray
    mmm: MMM
    settings: TextureSettings

    def mouths(self, art, phones, session: str | None) -> np.ndarray:
        """Regions (T, h, w, 3) float32 of ``phones`` (T,) rendered onto footage of ``session``."""
        return self.along(art, art.trajectory(phones), session)

    def along(self, art, z: np.ndarray, session: str | None) -> np.ndarray:
        """Regions (T, h, w, 3) float32 along the trajectory ``z`` (T, d) of ``art``'s space, in the
        session of ``session``."""
        mean = art.space.place(np.zeros((1, z.shape[1])), session)[0] / art.space.scale
        return textures(self.bank, self.frames, self.mmm, z, art.parameters_of(z, session)[0], mean, self.settings)
