"""Correspondences from the reference I_1 to every corpus frame (thesis 6.2.3, Appendix A).

Along the shortest-path tree of :mod:`.graph`, each tree edge parent -> child gets one
optical flow between the two region images; a frame's correspondence is its parent's
concatenated with that edge flow (:func:`.concatenate.concatenate`), so frames are
visited parents first. The prototype flows C_i are the correspondences of the
prototype frames. :func:`direct` gives the single-flow alternative the thesis argues
against (flow straight from I_1), for comparison.

Frames are (S, H, W, 3) uint8 RGB region images; flows (2, H, W) float32, package
convention (I_1 pixel p corresponds to p + C(p)).
"""

from __future__ import annotations

import numpy as np

from ..flow import FlowEstimator, to_grey
from .concatenate import concatenate
from .graph import Tree


def correspondences(frames: np.ndarray, tree: Tree, est: FlowEstimator, *, out: np.ndarray, progress=None) -> None:
    """Fill ``out`` (S, 2, H, W) float32 (e.g. a memmap) with C^novel of every frame."""
    out[tree.root] = 0
    for node in tree.order[1:]:
        parent = tree.parent[node]
        edge = est(to_grey(frames[parent]), to_grey(frames[node]))
        out[node] = concatenate(np.asarray(out[parent]), edge)
        if progress is not None:
            progress.step()
    out[tree.root] = 0
    if progress is not None:
        progress.step()


def direct(frames: np.ndarray, *, root: int, rows: np.ndarray, est: FlowEstimator) -> np.ndarray:
    """Flows straight from frame ``root`` to each of ``rows``; (len(rows), 2, H, W) float32."""
    ref = to_grey(frames[root])
    return np.stack([est(ref, to_grey(frames[r])) if r != root else
                     np.zeros((2,) + ref.shape, np.float32) for r in rows])
