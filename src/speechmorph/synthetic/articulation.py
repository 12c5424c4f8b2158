"""Coarticulation of the synthetic talker: a damped second-order articulator driven by per-phone targets.

    x''(t) = omega(t)^2 (target(t) - x(t)) - 2 zeta omega(t) x'(t)

with the target and natural frequency omega of the phone being spoken at time t.
Stiff phones (closures) are reached, slack ones (vowels, silence) undershoot when
short: coarticulation emerges from the dynamics. This is deliberately neither the
thesis' regularised trajectory (eq. 7.6) nor the Cohen-Massaro dominance model,
so that neither learner is fitted to its own generator.
"""

from __future__ import annotations

import numpy as np

from ..alignment import Segment
from .phones import PHONES

#: Damping ratio (1 = critically damped).
DAMPING = 0.9
#: Integration step (s).
STEP_S = 0.001
#: Protrusion is slower than jaw and width by this factor on omega.
PROTRUSION_SLOWNESS = 0.7


def targets(phones: list[Segment], times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-time targets (N, 3) as (jaw, width, protrusion) and natural frequencies (N,) in rad/s."""
    ends = np.array([p.end for p in phones])
    idx = np.minimum(np.searchsorted(ends, times, side="right"), len(phones) - 1)
    table = np.array([[PHONES[p.label].jaw, PHONES[p.label].width, PHONES[p.label].protrusion] for p in phones])
    omega = np.array([PHONES[p.label].omega for p in phones])
    return table[idx], omega[idx]


def articulate(phones: list[Segment], frame_times: np.ndarray) -> np.ndarray:
    """Articulator state at ``frame_times`` (s), shaped (T, 3): jaw, width, protrusion.

    Integrated with semi-implicit Euler at :data:`STEP_S` from rest at the first
    phone's target, then sampled (linear interpolation) at the frame times.
    """
    end = max(phones[-1].end, float(frame_times[-1]) + STEP_S)
    t = np.arange(0.0, end + STEP_S, STEP_S)
    target, omega = targets(phones, t)
    omega = omega[:, None] * np.array([1.0, 1.0, PROTRUSION_SLOWNESS])
    x = np.empty_like(target)
    pos, vel = target[0].copy(), np.zeros(3)
    for i in range(len(t)):
        acc = omega[i] ** 2 * (target[i] - pos) - 2 * DAMPING * omega[i] * vel
        vel = vel + STEP_S * acc
        pos = pos + STEP_S * vel
        x[i] = pos
    return np.stack([np.interp(frame_times, t, x[:, k]) for k in range(3)], axis=1)
