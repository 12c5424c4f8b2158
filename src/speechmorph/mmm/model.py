"""The multidimensional morphable model: synthesis (6.3, 6.7) and analysis (6.4).

An :class:`MMM` holds N prototype images I_i, (N, H, W, 3) float32 in [0, 1], and their
flows C_i from the reference I_1 = images[0], (N, 2, H, W) float32 (C_1 = 0).

Synthesis of (α, β), both (N,):  C_synth = Σ_j α_j C_j (6.3); for each prototype i kept
(the top-K β of chapter 9, renormalised to sum to 1), C_i^synth = W(C_synth - C_i, C_i)
(6.4) and I_i^warped = W(I_i, C_i^synth) (6.5); the warped images are blended by β with
post-blend hole filling (C.1).

Analysis of an image with its correspondence C^novel from I_1: α by least squares
against the prototype flows (6.8-6.9; minimum-norm, so α_1 = 0 since C_1 = 0), then β by
the QP 6.11 on the N warped, hole-filled prototypes (6.10).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..artifacts import Flows
from . import qp
from .warping import Blender, SplatPlan, warp_prototypes


def top_k(beta: np.ndarray, k: int | None) -> tuple[np.ndarray, np.ndarray]:
    """Indices of the ``k`` largest β that are non-zero (all non-zero when ``k`` is None) and
    their weights renormalised to sum to 1."""
    idx = np.flatnonzero(beta > 0)
    if k is not None and len(idx) > k:
        idx = idx[np.argsort(beta[idx])[::-1][:k]]
    if not len(idx):
        raise ValueError("MMM synthesis: beta has no positive weight")
    return idx, beta[idx] / beta[idx].sum()


@dataclass
class MMM:
    """Prototype ``images`` (N, H, W, 3) float32 and ``flows`` (N, 2, H, W) float32, I_1 first."""

    images: np.ndarray
    flows: np.ndarray
    _pinv: np.ndarray | None = field(default=None, repr=False)
    _plan: SplatPlan | None = field(default=None, repr=False)

    @property
    def count(self) -> int:
        return len(self.images)

    @property
    def plan(self) -> SplatPlan:
        """The :class:`.warping.SplatPlan` of the prototype flows (made on first use)."""
        if self._plan is None:
            self._plan = SplatPlan(self.flows)
        return self._plan

    def synth_flow(self, alpha: np.ndarray) -> np.ndarray:
        """C_synth = Σ α_j C_j (6.3); (2, H, W) float32."""
        n = self.count
        return (np.asarray(alpha, np.float32) @ self.flows.reshape(n, -1)).reshape(self.flows.shape[1:])

    def synthesize(self, alpha: np.ndarray, beta: np.ndarray, k: int | None = 10) -> np.ndarray:
        """I_morph(α, β) (6.7) with the top-``k`` β and post-blend hole filling; (H, W, 3) float32."""
        flow = self.synth_flow(alpha)
        idx, weights = top_k(np.asarray(beta, np.float64), k)
        warped, holes = warp_prototypes(self.images, self.flows, flow, fill=False, rows=idx, plan=self.plan)
        blend = Blender(self.images.shape[1:])
        for w, hole, b in zip(warped, holes, weights):
            blend.add(float(b), w, hole)
        return blend.result()

    def alpha(self, correspondence: np.ndarray) -> np.ndarray:
        """α (N,) minimising ||C^novel - Σ α_i C_i|| (6.9), minimum-norm."""
        if self._pinv is None:
            self._pinv = np.linalg.pinv(self.flows.reshape(self.count, -1).astype(np.float64).T)
        return self._pinv @ np.asarray(correspondence, np.float64).ravel()

    def warped_prototypes(self, alpha: np.ndarray, rows: np.ndarray | None = None) -> np.ndarray:
        """The N prototypes (or those of ``rows`` (M,)) warped to the shape α and hole-filled
        (6.10); (N or M, H, W, 3) float32."""
        return warp_prototypes(self.images, self.flows, self.synth_flow(alpha), fill=True, rows=rows, plan=self.plan)[0]

    def beta(self, image: np.ndarray, warped: np.ndarray, solver: str = "active_set",
             warm: np.ndarray | None = None) -> np.ndarray:
        """β (M,) of the QP 6.11 for ``image`` (H, W, 3) against ``warped`` (M, H, W, 3); ``warm``:
        rows likely in the support (:func:`.qp.solve_active_set`)."""
        a = warped.reshape(len(warped), -1)
        gram = (a @ a.T).astype(np.float64)
        c = (a @ np.asarray(image, np.float32).ravel()).astype(np.float64)
        return qp.solve(gram, c, solver, warm)

    def analyze(self, image: np.ndarray, correspondence: np.ndarray, solver: str = "active_set",
                among=None) -> tuple[np.ndarray, np.ndarray]:
        """(α, β) of ``image`` (H, W, 3) float32 with its correspondence (2, H, W) from I_1;
        ``among`` (:class:`.candidates.Candidates`, optional): the QP over its rows only, or, when it
        gives all rows, the full QP started from its previous frame's support (the same β, sooner)."""
        alpha = self.alpha(correspondence)
        rows = None if among is None else among(alpha)
        if rows is None:
            warm = None if among is None else among.support
            beta = self.beta(image, self.warped_prototypes(alpha), solver, warm)
        else:
            beta = np.zeros(self.count)
            beta[rows] = self.beta(image, self.warped_prototypes(alpha, rows), solver)
        if among is not None:
            among.solved(beta)
        return alpha, beta


def load_model(flows_dir: Path, direct: bool = False) -> MMM:
    """The MMM of the flows stage (with the direct prototype flows when ``direct``)."""
    m = Flows(flows_dir).arrays()
    return MMM(m["images"], m["direct_flows"] if direct else m["flows"])
