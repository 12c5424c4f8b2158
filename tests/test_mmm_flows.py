"""Correspondences concatenated along the shortest-path tree recover a large known motion."""

import cv2
import numpy as np

from speechmorph.mmm import flows, graph
from speechmorph.flow import FlowEstimator


def _texture(h=64, w=80, seed=0):
    rng = np.random.default_rng(seed)
    return cv2.GaussianBlur(rng.uniform(0, 255, (h, w + 40)), (0, 0), 2.0)


def test_chain_of_small_steps_concatenates_to_the_whole_shift():
    base = _texture()
    frames = np.stack([np.repeat(base[:, 20 - k: 100 - k, None], 3, 2) for k in range(0, 13, 2)]).astype(np.uint8)
    # frame k shows the texture moved k px to the right: I_1 pixel p is at p + (k, 0) in frame k
    pts = np.arange(len(frames), dtype=float)[:, None]
    tree = graph.shortest_path_tree(pts, k=1, root=0)
    assert list(tree.parent[1:]) == list(range(len(frames) - 1))
    out = np.zeros((len(frames), 2, 64, 80), np.float32)
    flows.correspondences(frames, tree, "dis", out=out)
    inner = np.s_[16:-16, 24:-24]
    for k in range(len(frames)):
        assert abs(np.median(out[k, 0][inner]) - 2 * k) < 0.2 and abs(np.median(out[k, 1][inner])) < 0.2
    direct = flows.direct(frames, root=0, rows=np.array([0, len(frames) - 1]), est=FlowEstimator("dis"))
    assert np.abs(direct[0]).max() == 0


def test_edge_flows_in_two_threads_give_the_serial_correspondences():
    rng = np.random.default_rng(3)
    base = _texture(seed=1)
    frames = np.stack([np.repeat(base[:, 20 - k: 100 - k, None], 3, 2) for k in rng.integers(0, 20, 12)])
    tree = graph.shortest_path_tree(rng.normal(size=(12, 3)), k=3, root=0)
    serial, threaded = (np.zeros((12, 2, 64, 80), np.float32) for _ in range(2))
    flows.correspondences(frames.astype(np.uint8), tree, "dis", out=serial)
    flows.correspondences(frames.astype(np.uint8), tree, "dis", out=threaded, workers=2)
    assert np.abs(serial).max() > 1 and np.array_equal(serial, threaded)
