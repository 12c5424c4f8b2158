"""The background's chin following the synthetic mouth (render/jaw.py)."""

import numpy as np

from speechmorph.render.jaw import FALL, Jaw, follow


def mask() -> np.ndarray:
    out = np.zeros((40, 60), bool)
    out[8:30, 10:50] = True                          # last row 29, columns 10..49
    return out


def chin_frame() -> np.ndarray:
    """A 120 x 160 frame: a vertical ramp (its row, so a move shows as a change of value) and a
    dark chin line at frame row 78 (reference row 75 below the region's bottom, y = 30 + 40)."""
    frame = np.repeat(np.repeat(np.arange(120, dtype=np.uint8)[:, None], 160, 1)[..., None], 3, 2)
    frame[78] = 0
    return frame


def test_the_band_is_below_the_mouth_mask_in_its_middle_half():
    jaw = Jaw.of(mask(), (40, 30), 1.5)
    assert (jaw.rows.start, jaw.rows.stop) == (29, 40)
    assert (jaw.cols.start, jaw.cols.stop) == (20, 40)
    flows = np.zeros((2, 40, 60), np.float32)
    assert not np.any(jaw.displacement(flows, flows))
    moved = flows.copy()
    moved[1, 29:, 20:40] = 2.0                        # the skin below the lips 2 px lower
    moved[1, :29] = 50.0                              # outside the band: not read
    assert np.allclose(jaw.displacement(moved, flows), [0.0, 3.0])


def test_the_chin_moves_by_the_displacement_and_nothing_above_the_region_middle():
    jaw, frame = Jaw.of(mask(), (40, 30), 1.0), chin_frame()
    h = np.array([[1.0, 0, 3], [0, 1, 3], [0, 0, 1]])  # the head 3 px right and down
    out = jaw.moved(frame, h, np.array([0.0, 4.0]))
    assert np.array_equal(out[:3 + 30 + 20], frame[:53])          # above the region's middle row: its own pixels
    column = out[:, 3 + 40 + 30, 0].astype(int)                    # the region's centre column
    line = int(np.argmin(column[60:100])) + 60
    k = 1 - (75 - 70) / (FALL * 40)                                # the weight at the line's reference row
    assert abs(line - (78 + k * 4)) <= 1                           # the chin line moved down by k d
    assert np.array_equal(out[:, :8], frame[:, :8])               # far to the side: k = 0
    assert out is not frame and jaw.moved(frame, h, np.zeros(2)) is frame


def test_a_frame_without_its_analysis_keeps_its_chin():
    jaw, frame = Jaw.of(mask(), (40, 30), 1.0), chin_frame()

    class Flows:
        def synth_flow(self, alpha):
            flow = np.zeros((2, 40, 60), np.float32)
            flow[1] = alpha[0]
            return flow

    frames, h = np.stack([frame, frame]), np.stack([np.eye(3)] * 2)
    own = np.array([[0.0], [np.nan]])
    out = follow(jaw, Flows(), frames, h, np.array([[5.0], [5.0]]), own)
    assert not np.array_equal(out[0], frame) and np.array_equal(out[1], frame)
    assert np.array_equal(follow(jaw, Flows(), frames, h, np.array([[0.0], [0.0]]), own)[0], frame)


def test_the_footage_alpha_is_its_valid_analysed_frames_by_frame_number():
    from speechmorph.render.stage import Renderer

    renderer = Renderer.__new__(Renderer)                 # only the analysis' rows are needed here
    renderer.jaw = Jaw.of(mask(), (40, 30), 1.0)
    index = {"utterance": np.array(["a", "b", "b", "b", "b"]), "frame": np.array([0, 2, 0, 1, 3]),
             "valid": np.array([True, True, True, False, True])}
    renderer.analysed = index, np.arange(10.0).reshape(5, 2)
    got = renderer.background_alpha("b", 4)
    assert np.array_equal(got[[0, 2, 3]], [[4.0, 5.0], [2.0, 3.0], [8.0, 9.0]]) and np.isnan(got[1]).all()
    assert renderer.background_alpha("b", 2).shape == (2, 2)
    renderer.jaw = None
    assert renderer.background_alpha("b", 4) is None
