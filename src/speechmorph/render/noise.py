"""The camera-noise model of thesis 8.1.

Synthetic mouths are cleaner than camera images. Over ``count`` corpus frames, the
difference original - synthetic (analysis then synthesis, in the MMM region, [0, 1]
scale; see :func:`speechmorph.render.renderer.fit_noise`) gives a per-pixel mean and
standard deviation (H, W, 3). Inside the mouth the
difference is mostly synthesis error, not noise, so there the values are replaced by
those of the cheeks (the region outside the grown mouth mask, averaged per channel),
blended through the feathered mouth mask. Noise is added as mean + std * N(0, 1).

That is the thesis-exact model: independent from frame to frame, and as strong as the
MMM's reconstruction error, which is stronger than the camera's. The default (``temporal``)
keeps the mean and the spatial pattern of the std but takes the level and the temporal
correlation from real video (:func:`fine_noise`, :func:`frame_change`, :func:`fit_temporal`): the noise is
an AR(1) process per pixel, n_t = ρ n_{t-1} + sqrt(1 - ρ²) ε_t (ε independent N(0, 1)),
added as mean + scale * std * n_t, so that on the cheeks the synthetic clip's fine spatial
noise and frame-to-frame change match the real video's; ``render.noise_level`` scales
that level for the whole region. Before the noise, the default also raises the clip's temporal
contrast (``render.temporal_contrast`` c): each pixel's deviation from its mean over the
clip is scaled by 1 + c, since the blend of prototypes averages away part of how much a pixel
changes as the mouth moves (:meth:`NoiseModel.add_to_clip`; README "Articulation").
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from ..atomic import write_npz

CHEEK_GROW_PX = 6


@dataclass
class NoiseModel:
    """``mean``, ``std`` (H, W, 3) float32 after the mouth replacement; ``raw_mean``, ``raw_std`` before;
    the noise's ``scale`` and temporal correlation ``rho``; the clip's temporal ``contrast``."""

    mean: np.ndarray
    std: np.ndarray
    raw_mean: np.ndarray
    raw_std: np.ndarray
    scale: float = 1.0
    rho: float = 0.0
    contrast: float = 0.0

    def add(self, image: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """``image`` (H, W, 3) float in [0, 1] with one frame of noise added, clipped to [0, 1]."""
        return self.add_sequence([image], rng)[0]

    def add_sequence(self, images, rng: np.random.Generator) -> np.ndarray:
        """Frames (T, H, W, 3) float in [0, 1] with the AR(1) noise of ``scale`` and ``rho`` added
        (with scale 1 and rho 0: independent per frame, the thesis' noise)."""
        out, state = [], None
        for image in images:
            eps = rng.standard_normal(image.shape).astype(np.float32)
            state = eps if state is None else np.float32(self.rho) * state + np.float32(
                np.sqrt(1 - self.rho ** 2)) * eps
            out.append(np.clip(image + self.mean + np.float32(self.scale) * self.std * state, 0, 1))
        return np.stack(out).astype(np.float32)

    def add_to_clip(self, clip: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """A whole clip (T, H, W, 3) float in [0, 1]: each pixel's deviation from its mean over the
        clip scaled by 1 + ``contrast`` (clipped to [0, 1]), then :meth:`add_sequence`."""
        clip = np.asarray(clip, np.float32)
        if self.contrast:
            mean = clip.mean(0, keepdims=True)
            clip = np.clip(mean + np.float32(1 + self.contrast) * (clip - mean), 0, 1)
        return self.add_sequence(clip, rng)

    def temporal(self, scale: float, rho: float, contrast: float = 0.0) -> "NoiseModel":
        """This model with another level, temporal correlation and temporal contrast."""
        return NoiseModel(self.mean, self.std, self.raw_mean, self.raw_std, float(scale), float(rho), float(contrast))


def grown_mouth(mouth: np.ndarray) -> np.ndarray:
    """The mouth mask (H, W) bool grown by CHEEK_GROW_PX: outside it, the region shows skin."""
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * CHEEK_GROW_PX + 1,) * 2)
    return cv2.dilate(mouth.astype(np.uint8), kernel).astype(bool)


def cheeks(mouth: np.ndarray) -> np.ndarray:
    """Region pixels (H, W) bool outside the grown mouth mask, level with it."""
    grown = grown_mouth(mouth)
    rows = np.flatnonzero(mouth.any(1))
    level = np.zeros_like(mouth)
    level[rows.min(): rows.max() + 1] = True
    return level & ~grown


def save(path, model: NoiseModel) -> None:
    """Write a noise model as .npz (``mean``, ``std``, ``raw_mean``, ``raw_std``, ``scale``, ``rho``,
    ``contrast``), atomically."""
    write_npz(path, mean=model.mean, std=model.std, raw_mean=model.raw_mean, raw_std=model.raw_std,
              scale=model.scale, rho=model.rho, contrast=model.contrast)


def load(path) -> NoiseModel:
    """Read a noise model written by :func:`save`."""
    z = np.load(path)
    return NoiseModel(z["mean"], z["std"], z["raw_mean"], z["raw_std"], float(z["scale"]), float(z["rho"]),
                      float(z["contrast"]) if "contrast" in z else 0.0)      # files of before the contrast: none


def fine_noise(frames: np.ndarray, sel: np.ndarray) -> float:
    """Mean variance (per pixel and channel) on ``sel`` (H, W) of frames (T, H, W, 3) minus their 3x3 box blur."""
    return float(np.mean([((f - cv2.blur(f, (3, 3)))[sel] ** 2).mean() for f in frames]))


def frame_change(clips: list[np.ndarray], sel: np.ndarray) -> float:
    """Mean squared frame-to-frame difference on ``sel`` over clips (T, H, W, 3)."""
    return float(np.mean([((c[1:] - c[:-1])[:, sel] ** 2).mean() for c in clips if len(c) > 1]))


#: Variance of (n - 3x3 box mean of n) for unit white noise n: 1 - 2/9 + 1/9.
WHITE_FINE_SHARE = 8 / 9


def fit_temporal(model: NoiseModel, real_clips: list[np.ndarray], clean_clips: list[np.ndarray],
                 mouth: np.ndarray) -> tuple[float, float]:
    """(scale, rho) of the temporal noise: on the cheeks, real clips (T, H, W, 3) float have fine
    noise f_real and frame change v_real; the noise-free syntheses ``clean_clips`` of the same
    frames have f_clean. Added noise of std s = scale * std gives WHITE_FINE_SHARE * s² of fine
    noise and 2 s² (1 - rho) of frame change, so scale² = (f_real - f_clean) / (8/9 * mean std²)
    and 1 - rho = v_real / (2 s²); rho is kept in [0, 0.98], scale in [0.05, 1]."""
    cheek = cheeks(mouth)
    level = float((model.std[cheek] ** 2).mean())
    f_real = np.mean([fine_noise(c, cheek) for c in real_clips])
    f_clean = np.mean([fine_noise(c, cheek) for c in clean_clips])
    scale = float(np.clip(np.sqrt(max(f_real - f_clean, 0.0) / (WHITE_FINE_SHARE * level)), 0.05, 1.0))
    rho = 1 - frame_change(real_clips, cheek) / (2 * scale ** 2 * level)
    return scale, float(np.clip(rho, 0.0, 0.98))


def fit(differences: np.ndarray, mouth: np.ndarray, mouth_soft: np.ndarray) -> NoiseModel:
    """Noise model from ``differences`` (K, H, W, 3) original - synthetic and the region's masks."""
    raw_mean = differences.mean(0).astype(np.float32)
    raw_std = differences.std(0).astype(np.float32)
    cheek = cheeks(mouth)
    if not cheek.any():
        raise ValueError("noise model: no cheek pixels beside the mouth in the region")
    alpha = mouth_soft[..., None].astype(np.float32)
    mean = raw_mean * (1 - alpha) + raw_mean[cheek].mean(0) * alpha
    std = raw_std * (1 - alpha) + raw_std[cheek].mean(0) * alpha
    return NoiseModel(mean.astype(np.float32), std.astype(np.float32), raw_mean, raw_std)
