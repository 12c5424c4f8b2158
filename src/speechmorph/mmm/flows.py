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
from ..parallel import PerThread, ordered_map
from .concatenate import concatenate
from .graph import Tree


def correspondences(frames: np.ndarray, tree: Tree, backend: str, *, out: np.ndarray, workers: int = 1,
                    progress=None) -> None:
    """Fill ``out`` (S, 2, H, W) float32 (e.g. a memmap) with C^novel of every frame; the edge
    flows (``backend`` of :class:`~speechmorph.flow.FlowEstimator`) are computed by ``workers``
    threads, the concatenation in tree order by the caller's."""
    estimators = PerThread(lambda: FlowEstimator(backend))

    def edge_flow(node: int) -> np.ndarray:
        return estimators.get()(to_grey(frames[tree.parent[node]]), to_grey(frames[node]))

    out[tree.root] = 0
    nodes = tree.order[1:]
    for node, edge in zip(nodes, ordered_map(edge_flow, nodes, workers)):
        out[node] = concatenate(np.asarray(out[tree.parent[node]]), edge)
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
