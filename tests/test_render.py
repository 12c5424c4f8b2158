"""Rendering: noise model, compositing, mp4 output."""

import av
import numpy as np

from speechmorph.render import composite, encode, noise


def test_noise_model_replaces_the_mouth_by_the_cheeks():
    rng = np.random.default_rng(0)
    mouth = np.zeros((20, 30), bool)
    mouth[8:12, 10:20] = True
    diffs = rng.normal(0.0, 0.01, (200, 20, 30, 3)).astype(np.float32)
    diffs[:, mouth] += rng.normal(0.2, 0.1, (200, int(mouth.sum()), 3)).astype(np.float32)   # synthesis error
    model = noise.fit(diffs, mouth, mouth.astype(np.float32))
    assert model.raw_std[mouth].mean() > 0.05 and np.allclose(model.std[mouth], 0.01, atol=0.003)
    assert np.abs(model.mean[mouth]).max() < 0.01
    noisy = model.add(np.full((20, 30, 3), 0.5, np.float32), rng)
    assert 0.007 < (noisy - 0.5).std() < 0.013


def test_compositing_own_region_back_leaves_the_frame_unchanged_and_pastes_a_new_mouth():
    rng = np.random.default_rng(1)
    frame = (rng.uniform(0.2, 0.8, (60, 80, 3)) * 255).astype(np.uint8)
    box = {"x": 20, "y": 25, "width": 30, "height": 20, "margin_px": 2}
    corner = composite.corner_of(box)
    h = np.array([[1, 0, 1.0], [0, 1, -2.0], [0, 0, 1]])                 # the head moved by (1, -2)
    own = composite.background_region(frame, corner=corner, h=h, shape=(20, 30))
    region_ref = frame[corner[1] - 2: corner[1] - 2 + 20, corner[0] + 1: corner[0] + 31].astype(np.float32) / 255
    assert np.abs(own - region_ref).max() < 1e-5
    mouth = np.zeros((20, 30), np.float32)
    mouth[6:14, 8:22] = 1
    same = composite.composite(frame, region_ref, mouth, corner=corner, h=h)
    assert np.abs(same.astype(int) - frame.astype(int)).max() <= 1
    dark = region_ref.copy()
    dark[6:14, 8:22] = 0.0
    out = composite.composite(frame, dark, mouth, corner=corner, h=h)
    y, x = corner[1] - 2 + 10, corner[0] + 1 + 15                         # the mouth centre in the frame
    assert out[y, x].max() < 10 and np.array_equal(out[:10], frame[:10])


def test_colour_transform_maps_one_lighting_onto_another():
    rng = np.random.default_rng(2)
    synth = rng.uniform(0.2, 0.6, (5, 10, 12, 3)).astype(np.float32)
    background = synth * np.array([1.3, 0.9, 1.1], np.float32) + np.array([0.05, -0.02, 0.0], np.float32)
    ring = np.ones((10, 12), bool)
    gain, offset = composite.colour_transform(synth, background, ring)
    assert np.allclose(synth * gain + offset, background, atol=1e-5)


def test_mp4_decodes_back_with_the_frame_count_and_audio_length(tmp_path):
    frames = [np.full((48, 64, 3), 10 * k, np.uint8) for k in range(20)]
    rate = 16000
    audio = (0.1 * np.sin(np.arange(int(0.8 * rate)) / 5.0))[None].astype(np.float32)   # 0.8 s = 20 frames
    n = encode.write_mp4(tmp_path / "clip.mp4", iter(frames), fps=25, size=(48, 64), audio=audio, audio_rate=rate)
    assert n == 20
    with av.open(str(tmp_path / "clip.mp4")) as c:
        video = [f for f in c.decode(video=0)]
    with av.open(str(tmp_path / "clip.mp4")) as c:
        astream, vstream = c.streams.audio[0], c.streams.video[0]
        assert astream.codec_context.name == "aac" and vstream.codec_context.name == "h264"
        audio_s = float(astream.duration * astream.time_base)
        assert float(vstream.duration * vstream.time_base) == 0.8
    assert len(video) == 20 and video[0].format.name == "yuv420p"
    assert 0.8 <= audio_s <= 0.8 + 1024 / rate                        # AAC pads to whole 1024-sample frames
