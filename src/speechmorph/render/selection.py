"""Trajectory-guided sample selection (Wang et al. 2010), a baseline beside MMM synthesis: each
frame's mouth is a real training frame, chosen along a synthesised trajectory, and warped to the
trajectory's shape.

The bank is every training frame with its session-normalised coordinates z (M, d) in the
default method's space (:mod:`speechmorph.trajectory.joint`), its region row, its utterance and
its analysed α. For a trajectory z (T, d) put into a session with mean s (d,) (both in units of
the space's ``scale``), a Viterbi search over the ``candidates`` bank frames nearest to each z_t
minimises

    Σ_t ||z_t - z_j(t)||² + session_weight ||s_j(t) - s||²
        + Σ_t [j(t) is not the frame after j(t-1)] (jump_cost + join_weight ||z_next(j(t-1)) - z_j(t)||²)

(s_j the session mean of frame j's utterance; z_next(j) the frame after j in its utterance, j
itself after the last): frames close to the trajectory, from sessions
like the footage's, in runs of consecutive frames of one utterance. Each chosen frame I_j is then
warped from its own analysed shape C(α_j) to the trajectory's C(α_t) as the MMM warps a
prototype (6.4-6.5, holes filled). The regions keep the real frames' camera noise, so none is added.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..mmm.model import MMM
from ..mmm.warping import warp_prototype


@dataclass(frozen=True)
class Costs:
    """The search's settings (module text)."""

    candidates: int = 40
    jump_cost: float = 2.0
    join_weight: float = 1.0
    session_weight: float = 1.0


@dataclass
class SampleBank:
    """``z`` (M, d) session-normalised coordinates, ``rows`` (M,) region rows, ``utterance`` (M,)
    index into ``sessions`` (U, d) (each utterance's mean coordinates) and ``ids`` (U,), ``alpha``
    (M, N) analysed α; coordinates in units of the space's scale."""

    z: np.ndarray
    rows: np.ndarray
    utterance: np.ndarray
    sessions: np.ndarray
    ids: list[str]
    alpha: np.ndarray

    @classmethod
    def of(cls, art, index: dict, alpha: np.ndarray) -> "SampleBank":
        """The training frames of a default articulator (``bank_x``, in the order of its training
        utterances: those of the region ``index`` with every frame valid and not held out) and
        their analysed ``alpha`` (S, N) (rows as in the index)."""
        ids, starts = np.unique(index["utterance"], return_index=True)
        rows_of = {str(i): np.flatnonzero(index["utterance"] == i) for i in ids[np.argsort(starts)]}
        train = [i for i, rows in rows_of.items() if index["valid"][rows].all() and not index["holdout"][rows[0]]]
        rows = np.concatenate([rows_of[i] for i in train]) if train else np.zeros(0, int)
        space = art.space
        if set(train) != set(space.offsets) - {"__mean__"} or len(rows) != len(art.bank_x):
            raise ValueError(f"sample selection: the articulator was trained on {len(art.bank_x)} frames of "
                             f"{len(space.offsets) - 1} utterances, the region has {len(rows)} training frames of "
                             f"{len(train)}: the articulator is not of this region")
        which = np.concatenate([np.full(len(rows_of[i]), k) for k, i in enumerate(train)])
        sessions = np.stack([space.offsets[i] for i in train]) / space.scale
        own = sessions[which] if space.per_utterance else space.offsets["__mean__"] / space.scale
        return cls(art.bank_x - own, rows, which, sessions, train, np.asarray(alpha[rows], np.float64))

    def successor(self) -> np.ndarray:
        """(M,) the bank index of each frame's next frame in its utterance, -1 for the last."""
        nxt = np.arange(1, len(self.z) + 1)
        nxt[np.r_[self.utterance[1:] != self.utterance[:-1], True]] = -1
        return nxt


def select(bank: SampleBank, z: np.ndarray, session: np.ndarray, costs: Costs = Costs()) -> np.ndarray:
    """Bank indices (T,) for trajectory ``z`` (T, d) in a session of mean ``session`` (d,) (module text)."""
    target = ((z ** 2).sum(1)[:, None] - 2 * z @ bank.z.T + (bank.z ** 2).sum(1)[None]
              + costs.session_weight * ((bank.sessions - session) ** 2).sum(1)[bank.utterance][None])
    k = min(costs.candidates, len(bank.z))
    cand = np.argpartition(target, k - 1, axis=1)[:, :k]
    cost = np.take_along_axis(target, cand, 1)
    nxt = bank.successor()
    total, back = cost[0].copy(), np.zeros(cand.shape, int)
    for t in range(1, len(z)):
        after = nxt[cand[t - 1]]
        ahead = bank.z[np.where(after >= 0, after, cand[t - 1])]
        join = costs.jump_cost + costs.join_weight * ((ahead[:, None] - bank.z[cand[t]][None]) ** 2).sum(2)
        join[after[:, None] == cand[t][None]] = 0.0
        paths = total[:, None] + join
        back[t] = paths.argmin(0)
        total = paths.min(0) + cost[t]
    best = np.zeros(len(z), int)
    best[-1] = int(total.argmin())
    for t in range(len(z) - 1, 0, -1):
        best[t - 1] = back[t, best[t]]
    return cand[np.arange(len(z)), best]


def regions(bank: SampleBank, chosen: np.ndarray, frames: np.ndarray, mmm: MMM, alpha: np.ndarray) -> np.ndarray:
    """The chosen bank frames (``frames``: the region's (S, h, w, 3) uint8) warped from their own
    shape to α (T, N); (T, h, w, 3) float32 in [0, 1]."""
    out = [warp_prototype(np.asarray(frames[bank.rows[j]], np.float32) / 255, mmm.synth_flow(alpha[t]),
                          mmm.synth_flow(bank.alpha[j]), fill=True)[0] for t, j in enumerate(chosen)]
    return np.clip(np.stack(out), 0, 1).astype(np.float32)


@dataclass
class Selector:
    """Sample selection for a default articulator: its ``bank``, the region's ``frames`` (S, h, w, 3)
    uint8, the ``mmm`` whose flows warp them, the search's ``costs``."""

    bank: SampleBank
    frames: np.ndarray
    mmm: MMM
    costs: Costs

    def mouths(self, art, phones, session: str | None) -> np.ndarray:
        """Regions (T, h, w, 3) float32 of ``phones`` (T,) rendered onto footage of ``session``:
        frames chosen along ``art``'s trajectory, warped to its α."""
        return self.along(art, art.trajectory(phones), session)

    def along(self, art, z: np.ndarray, session: str | None) -> np.ndarray:
        """Regions (T, h, w, 3) float32 along the trajectory ``z`` (T, d) of ``art``'s space, in
        the session of ``session``."""
        mean = art.space.place(np.zeros((1, z.shape[1])), session)[0] / art.space.scale
        return regions(self.bank, select(self.bank, z, mean, self.costs), self.frames, self.mmm,
                       art.parameters_of(z, session)[0])
