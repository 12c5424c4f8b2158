"""The camera-noise model of thesis 8.1.

Synthetic mouths are cleaner than camera images. Over ``count`` corpus frames, the
difference original - synthetic (analysis then synthesis, in the MMM region, [0, 1]
scale; see :func:`speechmorph.render.stage.fit_noise`) gives a per-pixel mean and
standard deviation (H, W, 3). Inside the mouth the
difference is mostly synthesis error, not noise, so there the values are replaced by
those of the cheeks (the region outside the grown mouth mask, averaged per channel),
blended through the feathered mouth mask. Noise is added as mean + std * N(0, 1).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

CHEEK_GROW_PX = 6


@dataclass
class NoiseModel:
    """``mean``, ``std`` (H, W, 3) float32 after the mouth replacement; ``raw_mean``, ``raw_std`` before."""

    mean: np.ndarray
    std: np.ndarray
    raw_mean: np.ndarray
    raw_std: np.ndarray

    def add(self, image: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """``image`` (H, W, 3) float in [0, 1] with noise added, clipped to [0, 1]."""
        noise = self.mean + self.std * rng.standard_normal(image.shape).astype(np.float32)
        return np.clip(image + noise, 0, 1).astype(np.float32)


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
    """Write a noise model as .npz (``mean``, ``std``, ``raw_mean``, ``raw_std``)."""
    np.savez(path, mean=model.mean, std=model.std, raw_mean=model.raw_mean, raw_std=model.raw_std)


def load(path) -> NoiseModel:
    """Read a noise model written by :func:`save`."""
    z = np.load(path)
    return NoiseModel(z["mean"], z["std"], z["raw_mean"], z["raw_std"])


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
