"""What a viewer sees of a mouth, measured per frame from the frame and its 68 landmarks.

The regions (pixels of the frame, from the landmarks of :mod:`.landmarks`):

- the *inner mouth*: the inner-lip polygon (points 60-67);
- the *lip ring*: the outer-lip polygon (48-59) minus the inner mouth;
- the *mouth box*: the outer-lip polygon's bounding box grown by :data:`BOX_GROW_PX` on every side.

Per frame (OpenCV's 0-255 scales: luminance = ``RGB2GRAY``, saturation = HSV's S):

- ``teeth``: the share of the outer-lip polygon's pixels that are teeth: inner-mouth pixels
  brighter than the lip ring's median luminance + :data:`TEETH_LUMINANCE_MARGIN` and less
  saturated than :data:`TEETH_SATURATION_SHARE` x its median saturation (teeth are about 100,
  lips about 136 in saturation on GRID);
- ``sharpness``: the variance of the Laplacian of the luminance over the mouth box;
- ``lip_lab``: the mean CIELAB colour of the lip ring (L in 0-100, a and b signed), for the
  colour difference ΔE (CIE76) between two clips;
- ``change``: the mean absolute luminance difference (0-1) from the previous frame over the
  clip's *fixed* box (the mouth boxes of every frame joined), NaN on the first frame.

Frames without landmarks (NaN) give NaN everywhere. A frame *shows teeth* when ``teeth`` exceeds
:data:`SHOWS_TEETH` (2 % of the mouth).
"""

from __future__ import annotations

import cv2
import numpy as np

OUTER, INNER = np.arange(48, 60), np.arange(60, 68)
BOX_GROW_PX = 4
TEETH_LUMINANCE_MARGIN = 5.0
TEETH_SATURATION_SHARE = 0.85
SHOWS_TEETH = 0.02
KEYS = ("teeth", "sharpness", "lip_lab", "change")


def _polygon(points: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    mask = np.zeros(shape, np.uint8)
    cv2.fillPoly(mask, [np.round(points).astype(np.int32)], 1)
    return mask.astype(bool)


def mouth_box(points: np.ndarray, shape: tuple[int, int]) -> tuple[int, int, int, int]:
    """(x0, y0, x1, y1), exclusive ends, of the outer lips of ``points`` (K >= 60, 2) grown by
    :data:`BOX_GROW_PX`, clipped to the frame ``shape`` (H, W)."""
    lo = np.floor(points[OUTER].min(0)).astype(int) - BOX_GROW_PX
    hi = np.ceil(points[OUTER].max(0)).astype(int) + BOX_GROW_PX + 1
    return max(lo[0], 0), max(lo[1], 0), min(hi[0], shape[1]), min(hi[1], shape[0])


def frame_measures(image: np.ndarray, points: np.ndarray) -> dict:
    """``teeth``, ``sharpness`` and ``lip_lab`` (module text) of one frame (H, W, 3) uint8 RGB
    with its landmarks ``points`` (68, 2) px."""
    shape = image.shape[:2]
    x0, y0, x1, y1 = mouth_box(points, shape)
    crop = np.ascontiguousarray(image[y0:y1, x0:x1])
    local = points - [x0, y0]
    outer, inner = _polygon(local[OUTER], crop.shape[:2]), _polygon(local[INNER], crop.shape[:2])
    ring = outer & ~inner
    grey = cv2.cvtColor(crop, cv2.COLOR_RGB2GRAY).astype(np.float32)
    saturation = cv2.cvtColor(crop, cv2.COLOR_RGB2HSV)[..., 1].astype(np.float32)
    if ring.any():
        bright = grey > np.median(grey[ring]) + TEETH_LUMINANCE_MARGIN
        pale = saturation < TEETH_SATURATION_SHARE * np.median(saturation[ring])
        teeth = float((inner & bright & pale).sum() / max(outer.sum(), 1))
        lab = cv2.cvtColor(crop.astype(np.float32) / 255, cv2.COLOR_RGB2LAB)[ring].mean(0)
    else:
        teeth, lab = float("nan"), np.full(3, np.nan)
    return {"teeth": teeth, "sharpness": float(cv2.Laplacian(grey, cv2.CV_32F).var()), "lip_lab": lab}


def clip_measures(frames: list[np.ndarray], landmarks: np.ndarray) -> dict[str, np.ndarray]:
    """Per frame of a clip (``frames``: T images (H, W, 3) uint8 RGB; ``landmarks`` (T, 68, 2)):
    ``teeth`` (T,), ``sharpness`` (T,), ``lip_lab`` (T, 3), ``change`` (T,); NaN without a face."""
    n = len(frames)
    out = {"teeth": np.full(n, np.nan), "sharpness": np.full(n, np.nan), "lip_lab": np.full((n, 3), np.nan),
           "change": np.full(n, np.nan)}
    found = ~np.isnan(landmarks).any((1, 2)) if n else np.zeros(0, bool)
    for t in np.flatnonzero(found):
        m = frame_measures(frames[t], landmarks[t])
        out["teeth"][t], out["sharpness"][t], out["lip_lab"][t] = m["teeth"], m["sharpness"], m["lip_lab"]
    if found.any():
        shape = frames[0].shape[:2]
        boxes = np.array([mouth_box(landmarks[t], shape) for t in np.flatnonzero(found)])
        x0, y0 = boxes[:, :2].min(0)
        x1, y1 = boxes[:, 2:].max(0)
        grey = np.stack([cv2.cvtColor(np.ascontiguousarray(f[y0:y1, x0:x1]), cv2.COLOR_RGB2GRAY) for f in frames])
        step = np.abs(np.diff(grey.astype(np.float32) / 255, axis=0)).mean((1, 2))
        out["change"][1:] = np.where(found[1:] & found[:-1], step, np.nan)
    return out


def delta_e(lab_a: np.ndarray, lab_b: np.ndarray) -> float:
    """Mean CIE76 colour difference of two clips' per-frame lip colours (T, 3) over the frames where
    both have one; the clips may differ in length (the shorter counts)."""
    n = min(len(lab_a), len(lab_b))
    d = np.linalg.norm(lab_a[:n] - lab_b[:n], axis=1)
    return float(np.nanmean(d)) if np.isfinite(d).any() else float("nan")


def compare(real: dict[str, np.ndarray], candidate: dict[str, np.ndarray],
            colour_reference: dict[str, np.ndarray] | None = None) -> dict:
    """A candidate clip's appearance against the real clip of its utterance (both :func:`clip_measures`),
    frame by frame over the frames both have: the frames that show teeth in each, the mean teeth
    share, sharpness and change of each, and the lip colour ΔE against ``colour_reference``'s
    mean lip colour (default: the real clip's frames)."""
    n = min(len(real["teeth"]), len(candidate["teeth"]))
    r, c = real["teeth"][:n], candidate["teeth"][:n]
    both = np.isfinite(r) & np.isfinite(c)
    shows_r, shows_c = both & (r > SHOWS_TEETH), both & (c > SHOWS_TEETH)
    if colour_reference is None:
        colour = delta_e(real["lip_lab"], candidate["lip_lab"])
    else:
        mean = np.nanmean(colour_reference["lip_lab"], 0)
        colour = float(np.nanmean(np.linalg.norm(candidate["lip_lab"] - mean, axis=1)))
    return {"frames": int(both.sum()), "real_teeth_frames": int(shows_r.sum()), "teeth_frames": int(shows_c.sum()),
            "teeth_in_both": int((shows_r & shows_c).sum()),
            "real_teeth": float(np.nanmean(r[both])) if both.any() else float("nan"),
            "teeth": float(np.nanmean(c[both])) if both.any() else float("nan"),
            "real_sharpness": float(np.nanmean(real["sharpness"][:n][both])) if both.any() else float("nan"),
            "sharpness": float(np.nanmean(candidate["sharpness"][:n][both])) if both.any() else float("nan"),
            "real_change": float(np.nanmean(real["change"][:n])), "change": float(np.nanmean(candidate["change"][:n])),
            "lip_delta_e": colour}


def summary(rows: list[dict]) -> dict:
    """Pooled over a set's utterances (:func:`compare` rows): teeth recall (real frames showing teeth
    where the candidate shows them too) and precision, and the candidate / real ratios of the mean
    teeth share, sharpness and frame-to-frame change (means over utterances, each weighted by its
    frames), the mean lip ΔE."""
    def pooled(key: str) -> float:
        w = np.array([r["frames"] for r in rows], float)
        v = np.array([r[key] for r in rows], float)
        ok = np.isfinite(v) & (w > 0)
        return float((v[ok] * w[ok]).sum() / w[ok].sum()) if ok.any() else float("nan")

    real_teeth, teeth = sum(r["real_teeth_frames"] for r in rows), sum(r["teeth_frames"] for r in rows)
    both = sum(r["teeth_in_both"] for r in rows)
    ratio = {k: pooled(k) / pooled(f"real_{k}") if pooled(f"real_{k}") else float("nan")
             for k in ("teeth", "sharpness", "change")}
    return {"teeth_recall": both / real_teeth if real_teeth else float("nan"),
            "teeth_precision": both / teeth if teeth else float("nan"),
            "real_teeth_frames": real_teeth, "teeth_frames": teeth,
            "teeth_ratio": ratio["teeth"], "sharpness_ratio": ratio["sharpness"], "change_ratio": ratio["change"],
            "lip_delta_e": float(np.nanmean([r["lip_delta_e"] for r in rows])) if rows else float("nan")}


def frozen(real: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The frozen floor: the real clip's first frame with a face held for the whole clip (no teeth
    where the first frame has none, no change)."""
    found = np.flatnonzero(np.isfinite(real["teeth"]))
    t0 = found[0] if len(found) else 0
    n = len(real["teeth"])
    return {"teeth": np.full(n, real["teeth"][t0]), "sharpness": np.full(n, real["sharpness"][t0]),
            "lip_lab": np.tile(real["lip_lab"][t0], (n, 1)), "change": np.r_[np.nan, np.zeros(max(n - 1, 0))]}


def markdown(summaries: dict[str, dict], order: list[str], notes: dict[str, str]) -> str:
    """The appearance table: per setting the clip kinds of ``order`` (those present), ``notes`` naming each."""
    lines = ["| setting | clip | teeth recall | teeth precision | teeth share / real | sharpness / real | "
             "frame change / real | lip ΔE |", "|---|---|---:|---:|---:|---:|---:|---:|"]

    def num(v, fmt=".2f"):
        return "—" if v is None or not np.isfinite(v) else format(v, fmt)

    for setting, kinds in summaries.items():
        for name in order:
            if name in kinds:
                s = kinds[name]
                lines.append(f"| {setting} | {name}: {notes.get(name, '')} | {num(s['teeth_recall'])} | "
                             f"{num(s['teeth_precision'])} | {num(s['teeth_ratio'])} | {num(s['sharpness_ratio'])} | "
                             f"{num(s['change_ratio'])} | {num(s['lip_delta_e'], '.1f')} |")
    return "\n".join(lines) + "\n"
