"""Masks derived automatically from the corpus (replacing the thesis' one manual step).

- background: pixels whose chromaticity matches the frame border (both corpora are
  shot against a plain background), connected to the top or sides of the frame;
- head: the foreground blob at the centre, cut at the neck (its first narrowest
  row below its widest);
- mouth: where the face moves most during speech, after a rigid alignment of
  every other frame to the reference (a robust homography fitted to the optical
  flow inside the head); the blob where the face changes more while speaking
  than at rest (the alignment's silence frames), in the lower 35% of the head;
- eyes: the two blobs of largest mean deviation (blinks, gaze) between the upper
  30% of the head and the mouth.

Masks are (H, W) bool on the reference frame; :func:`feather` softens edges.
"""

from __future__ import annotations

import cv2
import numpy as np

BORDER_PX = 8
#: Rows at the bottom of the foreground that cannot be the neck.
NECK_MARGIN_PX = 4
#: Mouth and eyes are searched this share of the head height inside the head outline.
INSET = 0.05
#: Squared Mahalanobis distance in chromaticity below which a pixel is background.
BACKGROUND_D2 = 16.0
#: Blob thresholds, relative to the peak score.
MOUTH_LEVEL = 0.2
EYE_LEVEL = 0.35
#: Scales relative to the head height: smoothing of the motion maps, growth of the blobs.
MOUTH_SMOOTH, MOUTH_GROW = 0.045, 0.02
EYE_SMOOTH, EYE_GROW = 0.015, 0.03


def _chroma(frame: np.ndarray) -> np.ndarray:
    f = frame.astype(np.float32) + 1.0
    return (f / f.sum(axis=2, keepdims=True))[..., :2]


def background_mask(frame: np.ndarray) -> np.ndarray:
    """Background of an (H, W, 3) uint8 frame: border-like chromaticity, connected to the top or sides."""
    c = _chroma(frame)
    b = BORDER_PX
    border = np.concatenate([c[:b].reshape(-1, 2), c[:, :b].reshape(-1, 2), c[:, -b:].reshape(-1, 2)])
    mu = np.median(border, axis=0)
    cov = np.cov((border - mu).T) + 1e-6 * np.eye(2)
    d = c - mu
    d2 = np.einsum("hwi,ij,hwj->hw", d, np.linalg.inv(cov), d)
    candidate = (d2 < BACKGROUND_D2).astype(np.uint8)
    candidate = cv2.morphologyEx(candidate, cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
    n, labels = cv2.connectedComponents(candidate)
    touching = set(np.unique(labels[:b])) | set(np.unique(labels[:, :b])) | set(np.unique(labels[:, -b:]))
    touching.discard(0)
    bg = (np.isin(labels, list(touching)) & (candidate > 0)).astype(np.uint8)
    return cv2.morphologyEx(bg, cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8)).astype(bool)


def _fill_holes(mask: np.ndarray) -> np.ndarray:
    m = mask.astype(np.uint8)
    flood = m.copy()
    h, w = m.shape
    ff = np.zeros((h + 2, w + 2), np.uint8)
    cv2.floodFill(flood, ff, (0, 0), 1)
    return (m | (1 - flood)).astype(bool)


def head_mask(background: np.ndarray) -> np.ndarray:
    """The head: the central foreground blob with holes filled, cut at the narrowest row below its widest."""
    fg = (~background).astype(np.uint8)
    fg = cv2.morphologyEx(fg, cv2.MORPH_CLOSE, np.ones((5, 5), np.uint8))
    n, labels, stats, _ = cv2.connectedComponentsWithStats(fg)
    if n < 2:
        raise ValueError("no foreground found: the frame looks like background only")
    h, w = background.shape
    centre = labels[h // 2, w // 2]
    label = centre if centre != 0 else 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    blob = _fill_holes(labels == label)
    width = blob.sum(axis=1).astype(float)
    width = np.convolve(np.pad(width, 2, mode="edge"), np.ones(5) / 5, mode="valid")
    rows = np.nonzero(width > 0)[0]
    top = rows[0]
    widest = top + int(np.argmax(width[top: top + int(0.7 * (rows[-1] - top)) + 1]))
    # the neck: the first narrowest row below the widest (the frame's last rows excluded)
    low = rows[-1] - NECK_MARGIN_PX
    neck = widest + int(np.argmin(width[widest:low])) if low > widest else rows[-1] + 1
    head = blob.copy()
    head[neck:] = False
    return head


class MotionEnergy:
    """Accumulates, over utterances, how much each reference pixel changes, during speech and at rest.

    Every other frame of an utterance is aligned to the reference by a robust
    homography (RANSAC then least squares on the flow inside the head mask, so
    that the moving mouth and eyes are outliers) and compared with the
    utterance's own temporal median. ``speech`` and ``rest`` average that
    absolute deviation over the frames labelled as speech and as silence:
    what the head's own motion leaves (parallax of the nose, hair) shows in both,
    the articulators only in ``speech``; ``mean`` averages all frames (blinks).
    """

    def __init__(self, reference: np.ndarray, head: np.ndarray, step: int = 2):
        from ..flow import FlowEstimator, to_grey
        from ..parallel import PerThread

        self._grey = to_grey
        self.ref = to_grey(reference)
        self.head = head
        self.step = step
        self.sums = {k: np.zeros(head.shape, np.float64) for k in ("speech", "rest", "all")}
        self.counts = {k: 0 for k in self.sums}
        self.utterances = 0
        self.flow = PerThread(lambda: FlowEstimator("dis"))       # one per thread: DIS keeps state

    def _aligned(self, frame: np.ndarray) -> np.ndarray:
        from ..stabilize import homography, warp

        grey = self._grey(frame)
        h, _ = homography.fit(*homography.correspondences(self.flow.get()(self.ref, grey), self.head))
        return warp.to_reference(grey, h).astype(np.float32)

    def deviations(self, frames, speaking: list[bool]) -> tuple[np.ndarray, list[bool]]:
        """Of one utterance (``frames``: its (H, W, 3) uint8 frames; ``speaking``: per frame, not
        silence), every ``step``-th frame's absolute deviation from the utterance's temporal median,
        aligned to the reference, (n, H, W) float32, and whether it is speech (n,). Safe to call from
        several threads at once."""
        keep = [(f, speaking[i]) for i, f in enumerate(frames) if i % self.step == 0 and i < len(speaking)]
        aligned = np.stack([self._aligned(f) for f, _ in keep])
        return np.abs(aligned - np.median(aligned, axis=0)), [t for _, t in keep]

    def add(self, dev: np.ndarray, talking: list[bool]) -> None:
        """One utterance's :meth:`deviations` added to the sums."""
        for d, t in zip(dev, talking):
            for key in ("speech" if t else "rest", "all"):
                self.sums[key] += d
                self.counts[key] += 1
        self.utterances += 1

    def add_utterance(self, frames, speaking: list[bool]) -> None:
        """``frames``: the (H, W, 3) uint8 frames of one utterance; ``speaking``: per frame, not silence."""
        self.add(*self.deviations(frames, speaking))

    def average(self, key: str) -> np.ndarray:
        return (self.sums[key] / max(self.counts[key], 1)).astype(np.float32)


def _largest_blob_at(score: np.ndarray, region: np.ndarray, level: float) -> np.ndarray:
    s = np.where(region, score, 0.0)
    peak = np.unravel_index(np.argmax(s), s.shape)
    n, labels = cv2.connectedComponents((s >= level * s[peak]).astype(np.uint8))
    return labels == labels[peak]


def _hull(mask: np.ndarray, grow_px: int) -> np.ndarray:
    pts = cv2.findNonZero(mask.astype(np.uint8))
    out = np.zeros(mask.shape, np.uint8)
    cv2.fillConvexPoly(out, cv2.convexHull(pts), 1)
    if grow_px:
        out = cv2.dilate(out, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * grow_px + 1, 2 * grow_px + 1)))
    return out.astype(bool)


def _head_rows(head: np.ndarray) -> tuple[int, int]:
    rows = np.nonzero(head.any(axis=1))[0]
    return int(rows[0]), int(rows[-1])


def _inside(head: np.ndarray) -> np.ndarray:
    """The head mask shrunk sideways and from the top by :data:`INSET` of its height (the outline moves
    against the background); the bottom (chin) is kept."""
    top, bottom = _head_rows(head)
    r = max(1, round(INSET * (bottom - top)))
    shrunk = cv2.erode(head.astype(np.uint8), np.ones((1, 2 * r + 1), np.uint8)) > 0
    shrunk[: top + r] = False
    return shrunk


def mouth_mask(energy: MotionEnergy, head: np.ndarray) -> np.ndarray:
    """The blob of largest speech motion in the lower 35% of the head, as a grown convex hull."""
    top, bottom = _head_rows(head)
    size = bottom - top
    region = _inside(head)
    region[: top + int(0.65 * size)] = False
    contrast = np.clip(energy.average("speech") - energy.average("rest"), 0, None)
    score = cv2.GaussianBlur(contrast, (0, 0), MOUTH_SMOOTH * size)
    return _hull(_largest_blob_at(score, region, MOUTH_LEVEL), round(MOUTH_GROW * size)) & head


def eye_mask(energy: MotionEnergy, head: np.ndarray, mouth: np.ndarray) -> np.ndarray:
    """The two blobs of largest motion (blinks, gaze) between the upper 30% of the head and the mouth."""
    top, bottom = _head_rows(head)
    size = bottom - top
    grow_px = round(EYE_GROW * size)
    mouth_top = int(np.nonzero(mouth.any(axis=1))[0][0])
    region = _inside(head)
    region[: top + int(0.3 * size)] = False
    region[mouth_top - 2 * grow_px:] = False
    score = cv2.GaussianBlur(energy.average("all"), (0, 0), EYE_SMOOTH * size)
    first = _largest_blob_at(score, region, EYE_LEVEL)
    cols = np.nonzero(first.any(axis=0))[0]
    other_side = region.copy()
    other_side[:, max(cols[0] - 2, 0): cols[-1] + 3] = False   # the other eye is beside the first
    second = _largest_blob_at(score, other_side, EYE_LEVEL)
    return (_hull(first, grow_px) | _hull(second, grow_px)) & head


def feather(mask: np.ndarray, px: float) -> np.ndarray:
    """(H, W) float32 in [0, 1]: the mask with edges blurred over about ``px`` pixels."""
    m = mask.astype(np.float32)
    return m if px <= 0 else np.clip(cv2.GaussianBlur(m, (0, 0), px / 2.0), 0, 1)


def iou(a: np.ndarray, b: np.ndarray) -> float:
    """Intersection over union of two boolean masks."""
    union = np.logical_or(a, b).sum()
    return float(np.logical_and(a, b).sum() / union) if union else 1.0
