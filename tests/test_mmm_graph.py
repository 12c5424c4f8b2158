"""Prototypes by Mahalanobis k-means, and the corpus graph's shortest-path tree."""

import numpy as np

from speechmorph.mmm import graph, prototypes


def test_whitening_turns_mahalanobis_into_euclidean():
    rng = np.random.default_rng(0)
    var = np.array([9.0, 1.0, 0.25])
    p = rng.standard_normal((2, 3)) * np.sqrt(var)
    z = prototypes.whiten(p, var)
    maha = (p[0] - p[1]) @ np.diag(1 / var) @ (p[0] - p[1])
    assert np.isclose(((z[0] - z[1]) ** 2).sum(), maha)


def test_kmeans_finds_separated_clusters_and_prototypes_are_real_frames():
    rng = np.random.default_rng(1)
    centres = rng.uniform(-20, 20, (5, 3))
    pts = np.concatenate([c + rng.normal(0, 0.3, (40, 3)) for c in centres])
    found, labels = prototypes.kmeans(pts, k=5, seed=0)
    assert np.sort(np.linalg.norm(found[:, None] - centres[None], axis=2).min(0)).max() < 0.3
    assert len(np.unique(labels)) == 5
    chosen = prototypes.choose(pts, np.ones(len(pts), bool), count=5, reference_row=83, seed=0)
    assert len(set(chosen["rows"].tolist())) == 5
    assert chosen["rows"][0] // 40 == 83 // 40           # I_1 is in the reference frame's cluster
    assert (chosen["labels"][83] == 0)


def test_only_candidate_frames_become_prototypes():
    rng = np.random.default_rng(2)
    pts = rng.standard_normal((100, 2))
    cand = np.arange(100) % 3 != 0
    rows = prototypes.choose(pts, cand, count=6, reference_row=1, seed=0)["rows"]
    assert cand[rows].all()


def test_tree_follows_the_chain_of_small_steps():
    """Points on a line: each frame's shortest path to the root runs through its neighbours."""
    pts = np.linspace(0, 10, 50)[:, None]
    tree = graph.shortest_path_tree(pts, k=3, root=0)
    assert graph.path(tree, 49) == list(range(50))
    assert tree.bridges == 0 and tree.depth[49] == 49
    assert (tree.parent[tree.order[1:]] >= 0).all()
    seen = {0}
    for node in tree.order[1:]:                             # parents come before their children
        assert tree.parent[node] in seen
        seen.add(node)


def test_a_disconnected_graph_is_bridged_and_reported():
    pts = np.r_[np.linspace(0, 1, 10), np.linspace(100, 101, 10)][:, None]
    tree = graph.shortest_path_tree(pts, k=3, root=0)
    assert tree.bridges == 1
    assert np.isfinite(tree.distance).all()
    assert graph.path(tree, 19)[:10] == list(range(10))   # across the bridge from frame 9 to 10
