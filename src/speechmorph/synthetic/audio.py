"""A formant rendering of the synthetic talker's voice, timed to the phones.

A glottal pulse train (voiced phones) and/or noise (fricatives, bursts) passes
through three cascaded resonators at the phone's formants, which glide smoothly
across phone boundaries. Good enough to align and to hear the rhythm; not speech
quality.
"""

from __future__ import annotations

import numpy as np

from ..alignment import Segment
from .phones import PHONES

GLIDE_S = 0.03
BANDWIDTHS_HZ = (80.0, 110.0, 160.0)
GAIN = {"voiced": 1.0, "mixed": 0.5, "unvoiced": 0.25, "stop": 0.0, "vstop": 0.05, "silence": 0.0}


def _moving_average(x: np.ndarray, width: int) -> np.ndarray:
    """Centred moving average along axis 0, edges padded with the end values."""
    if width <= 1:
        return x
    pad = [(width // 2, width - 1 - width // 2)] + [(0, 0)] * (x.ndim - 1)
    c = np.cumsum(np.pad(x, pad, mode="edge"), axis=0, dtype=np.float64)
    c = np.concatenate([np.zeros((1,) + x.shape[1:]), c])
    return (c[width:] - c[:-width]) / width


def _resonate(x: np.ndarray, a1: np.ndarray, a2: np.ndarray, gain: np.ndarray) -> np.ndarray:
    """Two-pole filter y[n] = g[n] x[n] - a1[n] y[n-1] - a2[n] y[n-2] with per-sample coefficients."""
    y = np.zeros(len(x))
    y1 = y2 = 0.0
    xs, a1s, a2s, gs = x.tolist(), a1.tolist(), a2.tolist(), gain.tolist()
    for n in range(len(xs)):
        v = gs[n] * xs[n] - a1s[n] * y1 - a2s[n] * y2
        y[n] = v
        y2, y1 = y1, v
    return y


def _per_sample(phones: list[Segment], n: int, rate: int):
    t = np.arange(n) / rate
    ends = np.array([p.end for p in phones])
    idx = np.minimum(np.searchsorted(ends, t, side="right"), len(phones) - 1)
    return t, idx


def synthesize(phones: list[Segment], *, duration: float, rate: int, rng: np.random.Generator) -> np.ndarray:
    """Mono audio (N,) float32 in [-1, 1] of ``duration`` seconds at ``rate`` Hz."""
    n = int(round(duration * rate))
    t, idx = _per_sample(phones, n, rate)
    info = [PHONES[p.label] for p in phones]
    source_kind = np.array([i.source for i in info])[idx]
    start = np.array([p.start for p in phones])[idx]
    end = np.array([p.end for p in phones])[idx]
    frac = (t - start) / np.maximum(end - start, 1e-6)
    # voicing: pulse train with falling pitch, weighted by phone gain
    f0 = 125.0 - 20.0 * t / max(duration, 1e-6) + 3.0 * np.sin(2 * np.pi * 3.1 * t)
    phase = np.cumsum(f0 / rate)
    pulses = (np.diff(np.floor(phase), prepend=0.0) > 0).astype(np.float64)
    ones = np.ones(n)
    glottal = _resonate(pulses, -1.9 * ones, 0.9025 * ones, ones)  # two poles at 0.95: -12 dB/octave
    glottal /= np.abs(glottal).max() + 1e-9
    voiced_gain = np.vectorize(GAIN.get)(source_kind).astype(np.float64)
    noise = rng.standard_normal(n)
    noise_gain = np.isin(source_kind, ["unvoiced", "mixed"]) * 0.35 + (np.isin(source_kind, ["stop", "vstop"]) & (frac > 0.75)) * 0.6
    win = max(1, int(GLIDE_S * rate))
    voiced_gain = _moving_average(voiced_gain, win)
    noise_gain = _moving_average(noise_gain.astype(np.float64), win // 3 or 1)
    excitation = voiced_gain * glottal + noise_gain * noise * 0.3
    # formants glide: per-block resonator coefficients from smoothed formant tracks
    formants = np.array([i.formants for i in info])[idx]
    formants = _moving_average(formants.astype(np.float64), win)
    out = excitation
    for k, bw in enumerate(BANDWIDTHS_HZ):
        r = np.exp(-np.pi * bw / rate)
        a1 = -2 * r * np.cos(2 * np.pi * formants[:, k] / rate)
        a2 = np.full(n, r * r)
        out = _resonate(out, a1, a2, 1.0 + a1 + a2)  # unit gain at 0 Hz
    out = np.diff(out, prepend=0.0)  # lip radiation
    peak = np.abs(out).max()
    return (0.5 * out / peak if peak > 0 else out).astype(np.float32)
