"""Lip-sync measures on 68-point landmark sequences (see :mod:`.landmarks` for the points).

Every frame's landmarks are first brought into a canonical face: the least-squares
similarity (rotation, uniform scale, translation) that maps the frame's rigid points (eye
corners and nose, which do not move with speech) onto a canonical rigid shape whose eye
centres are one unit apart. Distances are therefore in units of the inter-ocular distance
(IOD), independent of head position, zoom and in-plane rotation.

- opening (T,): the mean of the three inner-lip gaps |p61 - p67|, |p62 - p66|, |p63 - p65|.
- LMD (landmark distance, Chen et al. 2018): the 20 mouth points (48-67) of each frame,
  centred on their own mean, compared point by point with the reference clip's; the mean
  Euclidean distance over points and frames, in % of the IOD.
- amplitude ratio: std of the candidate's opening / std of the reference's.
- correlation of the openings at zero lag, and the lag in frames (|lag| <= ``max_lag``) of
  the best correlation; a positive lag means the candidate is late.

Frames where either clip has no face are left out of every measure and counted.
"""

from __future__ import annotations

import numpy as np

RIGID = np.r_[27:36, 36, 39, 42, 45]          # nose bridge and base, eye corners
LEFT_EYE, RIGHT_EYE = np.arange(36, 42), np.arange(42, 48)
MOUTH = np.arange(48, 68)
INNER_GAPS = ((61, 67), (62, 66), (63, 65))


def similarity(src: np.ndarray, dst: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    """Least-squares similarity (Umeyama) mapping points ``src`` (K, 2) onto ``dst`` (K, 2):
    (scale, rotation (2, 2), translation (2,)) with dst ≈ scale * R @ src + t."""
    mu_s, mu_d = src.mean(0), dst.mean(0)
    a, b = src - mu_s, dst - mu_d
    u, sig, vt = np.linalg.svd(b.T @ a)
    sign = np.diag([1.0, np.sign(np.linalg.det(u @ vt)) or 1.0])
    rot = u @ sign @ vt
    scale = float((sig * np.diag(sign)).sum() / (a ** 2).sum())
    return scale, rot, mu_d - scale * rot @ mu_s


def eye_normalised(points: np.ndarray) -> np.ndarray:
    """``points`` (68, 2) moved so that the eye centres lie at (-0.5, 0) and (0.5, 0)."""
    left, right = points[LEFT_EYE].mean(0), points[RIGHT_EYE].mean(0)
    d = right - left
    iod = float(np.hypot(*d))
    c, s = d / iod
    rot = np.array([[c, s], [-s, c]])
    return (points - (left + right) / 2) @ rot.T / iod


def canonical_rigid(landmarks: np.ndarray) -> np.ndarray:
    """The canonical rigid shape (len(RIGID), 2): the mean over the frames with a face of the
    eye-normalised rigid points of ``landmarks`` (T, 68, 2)."""
    found = ~np.isnan(landmarks).any((1, 2))
    if not found.any():
        raise ValueError("lip-sync: no frame with a face to build the canonical shape from")
    return np.mean([eye_normalised(p)[RIGID] for p in landmarks[found]], 0)


def normalise(landmarks: np.ndarray, canonical: np.ndarray) -> np.ndarray:
    """``landmarks`` (T, 68, 2) mapped into the canonical face (units of the IOD); NaN frames stay NaN."""
    out = np.full_like(landmarks, np.nan, dtype=np.float64)
    for t, p in enumerate(landmarks):
        if not np.isnan(p).any():
            scale, rot, shift = similarity(p[RIGID], canonical)
            out[t] = scale * p @ rot.T + shift
    return out


def opening(normalised: np.ndarray) -> np.ndarray:
    """Inner-lip opening (T,) of canonical landmarks (T, 68, 2), in IOD units."""
    return np.mean([np.hypot(*(normalised[:, a] - normalised[:, b]).T) for a, b in INNER_GAPS], 0)


def centred_mouth(normalised: np.ndarray) -> np.ndarray:
    """The 20 mouth points (T, 20, 2), each frame centred on its own mean."""
    m = normalised[:, MOUTH]
    return m - m.mean(1, keepdims=True)


def lmd(reference: np.ndarray, candidate: np.ndarray) -> float:
    """Mean distance (% of the IOD) between centred mouth points (T, 20, 2) of two clips."""
    return float(100 * np.hypot(*(reference - candidate).transpose(2, 0, 1)).mean())


def lagged_correlation(reference: np.ndarray, candidate: np.ndarray, max_lag: int) -> tuple[float, int, float]:
    """(correlation at lag 0, best lag, correlation at the best lag) of two series (T,)."""
    def corr(lag: int) -> float:
        a, b = (reference[:len(reference) - lag], candidate[lag:]) if lag >= 0 else \
            (reference[-lag:], candidate[:len(candidate) + lag])
        if len(a) < 3 or a.std() == 0 or b.std() == 0:
            return float("nan")
        return float(np.corrcoef(a, b)[0, 1])
    lags = range(-max_lag, max_lag + 1)
    values = np.array([corr(k) for k in lags])
    if np.isnan(values).all():
        return corr(0), 0, float("nan")
    best = int(np.nanargmax(values))
    return corr(0), lags[best], float(values[best])


def compare(reference: np.ndarray, candidate: np.ndarray, max_lag: int = 5) -> dict:
    """Lip-sync measures of ``candidate`` against ``reference``, both canonical landmarks
    (T, 68, 2) of the same length (see the module text)."""
    if reference.shape != candidate.shape:
        raise ValueError(f"lip-sync: clips of {len(reference)} and {len(candidate)} frames")
    both = ~(np.isnan(reference).any((1, 2)) | np.isnan(candidate).any((1, 2)))
    if both.sum() < 3:
        raise ValueError(f"lip-sync: only {int(both.sum())} frames with a face in both clips")
    ref, cand = reference[both], candidate[both]
    o_ref, o_cand = opening(ref), opening(cand)
    r0, lag, r_best = lagged_correlation(o_ref, o_cand, max_lag)
    return {"frames": int(len(reference)), "frames_without_face": int((~both).sum()),
            "opening_r": r0, "best_lag": lag, "opening_r_best_lag": r_best,
            "lmd": lmd(centred_mouth(ref), centred_mouth(cand)),
            "amplitude_ratio": float(o_cand.std() / o_ref.std()) if o_ref.std() > 0 else float("nan"),
            "opening_mean_reference": float(o_ref.mean()), "opening_mean_candidate": float(o_cand.mean())}


def frozen(reference: np.ndarray) -> np.ndarray:
    """The frozen-mouth baseline for canonical ``reference`` landmarks (T, 68, 2): every frame's
    mouth replaced by the reference's mean mouth (the best constant mouth; NaN frames kept)."""
    out = reference.copy()
    found = ~np.isnan(reference).any((1, 2))
    mean = np.nanmean(reference[found][:, MOUTH], 0)
    out[np.ix_(found, MOUTH)] = mean
    return out


def fit_length(landmarks: np.ndarray, length: int) -> np.ndarray:
    """``landmarks`` (T, 68, 2) cut, or padded with NaN frames, to ``length`` frames."""
    if len(landmarks) >= length:
        return landmarks[:length]
    return np.concatenate([landmarks, np.full((length - len(landmarks), *landmarks.shape[1:]), np.nan)])
