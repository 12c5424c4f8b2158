"""Head motion (a homography per frame) and eye blinks of the synthetic talker."""

from __future__ import annotations

import numpy as np

#: Frequencies (Hz) of the slow sway that drives every head-motion parameter.
SWAY_HZ = (0.15, 0.9)
BLINK_S = 0.2


def _sway(rng: np.random.Generator, times: np.ndarray, amplitude: float) -> np.ndarray:
    """A smooth random signal: a per-utterance offset plus two sinusoids, peak about ``amplitude``."""
    out = np.full_like(times, rng.uniform(-0.5, 0.5) * amplitude)
    for _ in range(2):
        f = rng.uniform(*SWAY_HZ)
        out += 0.35 * amplitude * np.sin(2 * np.pi * f * times + rng.uniform(0, 2 * np.pi))
    return out


def head_homographies(rng: np.random.Generator, times: np.ndarray, centre: tuple[float, float],
                      *, translation_px: float) -> np.ndarray:
    """Smooth head motion as homographies (T, 3, 3), reference -> frame coordinates.

    Each is a similarity about ``centre`` (translation up to about
    ``translation_px``, rotation up to about 0.4 x that many degrees, scale up to
    about 0.4 x that many percent) with a small perspective term, normalised so
    that H[2, 2] = 1.
    """
    cx, cy = centre
    tx = _sway(rng, times, translation_px)
    ty = _sway(rng, times, translation_px)
    rot = np.deg2rad(_sway(rng, times, 0.4 * translation_px))
    scale = 1.0 + _sway(rng, times, 0.004 * translation_px)
    px = _sway(rng, times, 1.5e-5 * translation_px)
    py = _sway(rng, times, 1.5e-5 * translation_px)
    out = np.empty((len(times), 3, 3))
    to_centre = np.array([[1, 0, -cx], [0, 1, -cy], [0, 0, 1.0]])
    back = np.array([[1, 0, cx], [0, 1, cy], [0, 0, 1.0]])
    for i in range(len(times)):
        c, s = np.cos(rot[i]) * scale[i], np.sin(rot[i]) * scale[i]
        m = np.array([[c, -s, tx[i]], [s, c, ty[i]], [px[i], py[i], 1.0]])
        h = back @ m @ to_centre
        out[i] = h / h[2, 2]
    return out


def blinks(rng: np.random.Generator, times: np.ndarray, rate_hz: float) -> np.ndarray:
    """Eyelid closure (T,) in [0, 1]: blinks at Poisson times, each a 0.2 s triangle."""
    closure = np.zeros_like(times)
    if rate_hz <= 0 or len(times) == 0:
        return closure
    t, end = float(rng.exponential(1 / rate_hz)) - 0.5, float(times[-1])
    while t < end:
        closure = np.maximum(closure, np.clip(1 - np.abs(times - t) / (BLINK_S / 2), 0, 1))
        t += BLINK_S + float(rng.exponential(1 / rate_hz))
    return closure
