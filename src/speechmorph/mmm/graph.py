"""The corpus graph and its shortest-path tree from the reference (thesis 6.2.3).

Nodes are the S corpus frames; each is joined to its k nearest frames in the
Mahalanobis metric (squared Euclidean on whitened PCA coefficients, the quantity of
6.2), with that distance as the edge weight; the graph is symmetrised (an edge exists
when either end chose the other). Dijkstra from the reference I_1 gives a parent per
frame: the tree's edges are the only flows that must be computed, and each frame's
correspondence C^novel is the concatenation along its path.

A graph that does not reach every frame from I_1 is made connected by bridges: the
shortest edge between the reached frames and the others is added (repeatedly, one
component at a time), and the number of bridges is reported.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from .prototypes import squared_distances

log = logging.getLogger(__name__)
#: Added to every weight: scipy's sparse graphs drop explicit zeros (identical frames).
_EPS = 1e-9


@dataclass
class Tree:
    """``parent`` (S,) int (-1 at the root), ``distance`` (S,) path length, ``depth`` (S,) hops,
    ``order`` (S,) frames by increasing distance (parents before children), ``bridges`` count."""

    root: int
    parent: np.ndarray
    distance: np.ndarray
    depth: np.ndarray
    order: np.ndarray
    bridges: int


def knn_edges(points: np.ndarray, k: int, chunk: int = 1024) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(rows, cols, weights) of each frame's k nearest other frames; weights are squared distances."""
    n = len(points)
    k = min(k, n - 1)
    rows, cols, weights = [], [], []
    for start in range(0, n, chunk):
        block = points[start:start + chunk]
        d = squared_distances(block, points)
        d[np.arange(len(block)), np.arange(start, start + len(block))] = np.inf
        nearest = np.argpartition(d, k - 1, axis=1)[:, :k]
        rows.append(np.repeat(np.arange(start, start + len(block)), k))
        cols.append(nearest.ravel())
        weights.append(np.take_along_axis(d, nearest, 1).ravel())
    return np.concatenate(rows), np.concatenate(cols), np.concatenate(weights)


def _graph(n: int, rows: np.ndarray, cols: np.ndarray, weights: np.ndarray):
    w = coo_matrix((weights + _EPS, (rows, cols)), shape=(n, n)).tocsr()
    return w.maximum(w.T)


def shortest_path_tree(points: np.ndarray, k: int, root: int) -> Tree:
    """The k-NN corpus graph of whitened ``points`` (S, D), bridged if needed, and its Dijkstra
    tree from ``root``."""
    n = len(points)
    rows, cols, weights = knn_edges(points, k)
    bridges = 0
    while True:
        dist, parent = dijkstra(_graph(n, rows, cols, weights), directed=False, indices=root,
                                return_predecessors=True)
        unreached = np.flatnonzero(~np.isfinite(dist))
        if not unreached.size:
            break
        reached = np.flatnonzero(np.isfinite(dist))
        d = np.concatenate([squared_distances(points[unreached[i:i + 1024]], points[reached])
                            for i in range(0, len(unreached), 1024)])
        u, r = np.unravel_index(int(d.argmin()), d.shape)
        log.warning("corpus graph: %d frames unreachable from the reference; bridging frame %d to %d",
                    unreached.size, unreached[u], reached[r])
        rows, cols = np.append(rows, unreached[u]), np.append(cols, reached[r])
        weights = np.append(weights, d[u, r])
        bridges += 1
    parent = np.where(parent < 0, -1, parent)
    order = np.argsort(dist, kind="stable")
    depth = np.zeros(n, int)
    for node in order[1:]:
        depth[node] = depth[parent[node]] + 1
    return Tree(root, parent, dist, depth, order, bridges)


def path(tree: Tree, node: int) -> list[int]:
    """Frames from the root to ``node`` inclusive."""
    out = [node]
    while tree.parent[out[-1]] >= 0:
        out.append(int(tree.parent[out[-1]]))
    return out[::-1]
