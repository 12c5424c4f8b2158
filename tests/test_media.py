"""Video and audio I/O: lossless FFV1 videos, WAV files, decoding real GRID clips."""

import numpy as np
import pytest

from speechmorph import media
from speechmorph.errors import InputError

from conftest import make_clip


def test_ffv1_video_is_lossless(tmp_path):
    frames = make_clip(tmp_path / "c.mkv", n_frames=7, size=(30, 44))
    back = media.read_frames(tmp_path / "c.mkv")
    assert back.dtype == np.uint8 and back.shape == frames.shape
    assert np.array_equal(back, frames)


def test_decode_clip_reports_rate_and_audio(tmp_path):
    make_clip(tmp_path / "c.mkv", n_frames=25, fps=25)
    clip = media.decode_clip(tmp_path / "c.mkv")
    assert clip.fps == 25 and len(clip.frames) == 25
    assert clip.audio_rate == 16000 and clip.audio.shape[0] == 1
    assert abs(clip.audio_duration - 1.0) < 0.07


def test_wav_round_trip(tmp_path):
    audio = (0.5 * np.sin(np.linspace(0, 200, 8000)))[None].astype(np.float32)
    media.write_wav(tmp_path / "a.wav", audio, 8000)
    back, rate = media.read_wav(tmp_path / "a.wav")
    assert rate == 8000 and back.shape == audio.shape
    assert np.abs(back - audio).max() < 1 / 32767 + 1e-6


def test_real_grid_clip_decodes(grid_root):
    clip = media.decode_clip(grid_root / "video" / "bbaf3s.mpg")
    assert clip.frames.shape == (75, 288, 360, 3)
    assert clip.fps == 25 and clip.audio_rate == 44100 and clip.audio.shape[0] == 2
    mono = media.to_mono_16k(grid_root / "video" / "bbaf3s.mpg")
    assert mono.ndim == 1 and abs(len(mono) / 16000 - clip.audio_duration) < 0.01
    # the stages decode the corpus' videos where they need them: every decode gives the same frames
    assert np.array_equal(media.read_frames(grid_root / "video" / "bbaf3s.mpg"), clip.frames)
    some = media.frames_at(grid_root / "video" / "bbaf3s.mpg", [74, 3, 40])
    assert all(np.array_equal(some[i], clip.frames[i]) for i in (3, 40, 74))


@pytest.mark.parametrize("content, reason", [(b"", "file is empty"), (b"not a video" * 50, "unreadable video")])
def test_bad_files_name_the_file(tmp_path, content, reason):
    path = tmp_path / "bad.mp4"
    path.write_bytes(content)
    with pytest.raises(InputError) as err:
        media.decode_clip(path)
    assert err.value.path == str(path) and reason in err.value.reason


def test_missing_file(tmp_path):
    with pytest.raises(InputError, match="file does not exist"):
        media.decode_clip(tmp_path / "none.mpg")


def _mpeg2_with_b_frames(path, frames: np.ndarray) -> None:
    import av

    with av.open(str(path), "w") as out:
        stream = out.add_stream("mpeg2video", rate=25)
        stream.width, stream.height, stream.pix_fmt = frames.shape[2], frames.shape[1], "yuv420p"
        stream.codec_context.max_b_frames, stream.codec_context.gop_size = 2, 10
        for f in frames:
            out.mux(stream.encode(av.VideoFrame.from_ndarray(f, format="rgb24")))
        out.mux(stream.encode(None))


def test_every_nth_frame_is_the_frame_decoding_in_turn_gives(tmp_path):
    frames = make_clip(tmp_path / "c.mkv", n_frames=11, size=(20, 24), audio=False)
    got = list(media.iter_frames(tmp_path / "c.mkv", every=4))
    assert len(got) == 3 and all(np.array_equal(g, frames[i]) for g, i in zip(got, (0, 4, 8)))


def test_frames_at_equals_decoding_in_turn(tmp_path):
    """The frame cache (keyframes every 12 frames) decodes only the GOPs of the wanted frames;
    a stream with B-frames (packets out of display order) is decoded in turn; both give the
    frames that decoding in turn gives."""
    frames = make_clip(tmp_path / "cache.mkv", n_frames=40, audio=False)
    want = [0, 5, 12, 13, 30, 39, 40, 100]
    got = media.frames_at(tmp_path / "cache.mkv", want)
    assert sorted(got) == [0, 5, 12, 13, 30, 39] and all(np.array_equal(got[i], frames[i]) for i in got)
    _mpeg2_with_b_frames(tmp_path / "b.mkv", frames)
    decoded = media.read_frames(tmp_path / "b.mkv")
    got = media.frames_at(tmp_path / "b.mkv", [3, 17, 39])
    assert sorted(got) == [3, 17, 39] and all(np.array_equal(got[i], decoded[i]) for i in got)
    with pytest.raises(InputError, match="has no frame 40"):
        media.frame_at(tmp_path / "cache.mkv", 40)
