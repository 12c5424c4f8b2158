"""Ingesting utterances: outputs, every kind of bad input with its message, skip mode, the manifest."""

import hashlib
import json
import re
import shutil

import pytest

from speechmorph import media
from speechmorph.artifacts import IngestedUtterance
from speechmorph.corpus import ingest, manifest, sources, validation
from speechmorph.errors import InputError

from conftest import make_clip


def _source(kind, root, uid):
    return {u.uid: u for u in sources.scan(kind, root)}[uid]


def test_ingest_real_grid_utterance(grid_subset, tmp_path):
    out = tmp_path / "out" / "bbaf3s"
    record = ingest.ingest(_source("grid", grid_subset, "bbaf3s"), 25, out)
    assert record["frames"] == 75 and record["fps"] == 25 and (record["width"], record["height"]) == (360, 288)
    assert record["transcript"] == "bin blue at f three soon"
    assert record["audio_rate"] == 44100 and record["audio_channels"] == 2
    assert sorted(p.name for p in out.iterdir()) == [
        "alignment.TextGrid", "audio_16k.wav", "audio_orig.wav", "record.json"]
    video = grid_subset / "video" / "bbaf3s.mpg"
    assert record["source_sha256"] == hashlib.sha256(video.read_bytes()).hexdigest()
    assert IngestedUtterance(out).frames == video.absolute()
    moved = tmp_path / "elsewhere"                       # the folder and the corpus moved together
    shutil.copytree(tmp_path, moved, symlinks=True)
    assert IngestedUtterance(moved / "out" / "bbaf3s").frames == moved / video.relative_to(tmp_path)
    audio, rate = media.read_wav(out / "audio_16k.wav")
    assert rate == 16000 and audio.shape[0] == 1 and abs(audio.shape[1] / 16000 - 2.978) < 0.01
    assert json.loads((out / "record.json").read_text()) == record


def _expect_error(src, out, path, reason, fps=25):
    with pytest.raises(InputError) as err:
        ingest.ingest(src, fps, out)
    assert err.value.path == str(path)
    assert reason in err.value.reason
    assert not out.exists(), "a failed ingest must leave no output"
    return err.value.reason


def test_truncated_video(grid_subset, tmp_path):
    video = grid_subset / "video" / "bbal6n.mpg"
    data = video.read_bytes()
    video.write_bytes(data[: len(data) // 2])
    reason = _expect_error(_source("grid", grid_subset, "bbal6n"), tmp_path / "o", video, "truncated: the alignment runs to")
    assert re.fullmatch(r"truncated: the alignment runs to [0-9.]+ s but the video has \d+ frames \([0-9.]+ s\)", reason)


def test_unreadable_video(grid_subset, tmp_path):
    video = grid_subset / "video" / "bbal6n.mpg"
    video.write_bytes(b"\x00garbage" * 100)
    _expect_error(_source("grid", grid_subset, "bbal6n"), tmp_path / "o", video, "unreadable video")


def test_missing_transcript(grid_subset, tmp_path):
    (grid_subset / "align" / "bbal6n.align").unlink()
    _expect_error(_source("grid", grid_subset, "bbal6n"), tmp_path / "o", grid_subset / "video" / "bbal6n.mpg",
                  "missing transcript")


def test_duplicate_ids(tmp_path):
    corpus = tmp_path / "c"
    corpus.mkdir()
    make_clip(corpus / "u1.mp4")
    make_clip(corpus / "u1.mkv")
    (corpus / "u1.txt").write_text("hello")
    _expect_error(_source("folder", corpus, "u1"), tmp_path / "o", corpus, "duplicate id 'u1': u1.mkv, u1.mp4")


def test_no_audio_stream(tmp_path):
    make_clip(tmp_path / "u.mkv", audio=False)
    (tmp_path / "u.txt").write_text("hello")
    _expect_error(_source("folder", tmp_path, "u"), tmp_path / "o", tmp_path / "u.mkv", "no audio stream")


def test_other_frame_rate(tmp_path):
    make_clip(tmp_path / "u.mkv", fps=30)
    (tmp_path / "u.txt").write_text("hello")
    _expect_error(_source("folder", tmp_path, "u"), tmp_path / "o", tmp_path / "u.mkv",
                  "frame rate 30 fps differs from the corpus' 25 fps (corpus.fps)")


def test_audio_and_video_of_different_lengths(tmp_path):
    make_clip(tmp_path / "u.mkv", n_frames=10, audio_s=2.0)
    (tmp_path / "u.txt").write_text("hello")
    reason = _expect_error(_source("folder", tmp_path, "u"), tmp_path / "o", tmp_path / "u.mkv", "audio lasts")
    assert reason == "audio lasts 2.00 s but video 0.40 s (10 frames): truncated or out of sync"


def test_clip_with_no_frames(tmp_path):
    make_clip(tmp_path / "u.mkv", n_frames=0, audio_s=1.0)
    (tmp_path / "u.txt").write_text("hello")
    _expect_error(_source("folder", tmp_path, "u"), tmp_path / "o", tmp_path / "u.mkv", "video stream has no frames")


def test_empty_transcript(tmp_path):
    make_clip(tmp_path / "u.mkv")
    (tmp_path / "u.txt").write_text("  \n")
    _expect_error(_source("folder", tmp_path, "u"), tmp_path / "o", tmp_path / "u.txt", "transcript is empty")


def test_skip_mode_writes_a_skipped_record_and_the_report_lists_it(grid_subset, tmp_path):
    video = grid_subset / "video" / "bbal6n.mpg"
    video.write_bytes(video.read_bytes()[:20000])
    records = []
    for src in sources.scan("grid", grid_subset):
        records.append(ingest.ingest_or_skip(src, fps=25, out_dir=tmp_path / "u" / src.uid, on_error="skip"))
    assert [r["status"] for r in records] == ["ok", "skipped", "ok"]
    assert sorted(p.name for p in (tmp_path / "u" / "bbal6n").iterdir()) == ["record.json"]
    m = tmp_path / "m"
    summary = manifest.write_outputs("t", records=records, on_error="skip", manifest=m / "manifest.tsv",
                                     metrics=m / "metrics.json")
    assert (summary["ok"], summary["skipped"]) == (2, 1)
    rows = manifest.read_manifest(m / "manifest.tsv")
    assert [r["id"] for r in rows] == ["bbaf3s", "bgaa6n"] and rows[0]["frames"] == 75
    assert json.loads((m / "metrics.json").read_text())["skipped"] == 1
    aligned = [{"id": "bbaf3s", "status": "skipped", "path": "a.wav", "reason": "alignment failed: no alignment"},
               {"id": "bbal6n", "status": "skipped", "reason": "skipped at ingest: truncated"},
               {"id": "bgaa6n", "status": "ok"}]
    doc = validation.write_report("t", ingest_records=records, align_records=aligned,
                                  vocabulary={"pronounced_by_espeak": {"zorblax": "Z AO R B L AE K S"}},
                                  on_error="skip", report_json=m / "v.json", report_md=m / "v.md")
    assert [(r["id"], r["stage"]) for r in doc["skipped"]] == [("bbaf3s", "align"), ("bbal6n", "ingest")]
    assert doc["summary"]["aligned"] == 1
    report = (m / "v.md").read_text()
    assert "| bbal6n | ingest |" in report and str(video) in report and "truncated" in report
    assert "| bbaf3s | align | a.wav | alignment failed" in report and report.count("| bbal6n |") == 1
    assert "'zorblax' is not in the dictionary; eSpeak NG pronounced it Z AO R B L AE K S" in report


def test_fail_mode_raises(grid_subset, tmp_path):
    (grid_subset / "video" / "bbal6n.mpg").write_bytes(b"junk" * 10)
    with pytest.raises(InputError):
        ingest.ingest_or_skip(_source("grid", grid_subset, "bbal6n"), fps=25, out_dir=tmp_path / "o", on_error="fail")


def test_frame_size_must_agree(tmp_path):
    ok = {"status": "ok", "frames": 3, "duration_s": 0.1, "fps": 25.0, "height": 10, "width": 12,
          "source_video": "a.mkv", "id": "a"}
    odd = dict(ok, id="b", source_video="b.mkv", height=20)
    with pytest.raises(InputError, match="frame size differs from the corpus' 12x10: b.mkv"):
        manifest.check_frame_sizes([ok, dict(ok, id="c"), odd], "fail")
    out = manifest.check_frame_sizes([ok, dict(ok, id="c"), odd], "skip")
    assert out[2]["status"] == "skipped" and "12x20 differs" in out[2]["reason"]


def test_an_existing_output_is_replaced_only_when_complete(grid_subset, tmp_path):
    out = tmp_path / "o"
    ingest.ingest(_source("grid", grid_subset, "bbaf3s"), 25, out)
    before = (out / "record.json").read_text()
    shutil.copy(grid_subset / "video" / "bbaf3s.mpg", tmp_path / "keep.mpg")
    (grid_subset / "video" / "bbaf3s.mpg").write_bytes(b"junk" * 10)
    with pytest.raises(InputError):
        ingest.ingest(_source("grid", grid_subset, "bbaf3s"), 25, out)
    assert (out / "record.json").read_text() == before


def test_a_video_cut_short_without_an_alignment_is_found_by_its_header(tmp_path):
    """A Matroska clip cut to its first 30 % of bytes, no TextGrid: at 8766ae5 ingested as ok with
    the frames that still decoded; its header still declares the whole duration."""
    make_clip(tmp_path / "u.mkv", n_frames=50)
    (tmp_path / "u.txt").write_text("hello world")
    data = (tmp_path / "u.mkv").read_bytes()
    (tmp_path / "u.mkv").write_bytes(data[: int(len(data) * 0.3)])
    reason = _expect_error(_source("folder", tmp_path, "u"), tmp_path / "o", tmp_path / "u.mkv", "truncated: its")
    assert re.fullmatch(r"truncated: its container header declares 2.00 s but only \d+ frames \([0-9.]+ s\) decode",
                        reason), reason


def test_a_clip_shorter_than_min_frames(tmp_path):
    """A 1-frame clip: at 8766ae5 ingested as ok, then skipped at alignment but still held out."""
    make_clip(tmp_path / "u.mkv", n_frames=1)
    (tmp_path / "u.txt").write_text("hello")
    with pytest.raises(InputError) as err:
        ingest.ingest(_source("folder", tmp_path, "u"), 25, tmp_path / "o", min_frames=10)
    assert err.value.reason == "too short: 1 frames, fewer than corpus.min_frames (10)"
    assert ingest.ingest(_source("folder", tmp_path, "u"), 25, tmp_path / "o", min_frames=1)["frames"] == 1


def test_transcript_symbols_are_named_and_a_transcript_without_words_refused(tmp_path):
    make_clip(tmp_path / "u.mkv")
    (tmp_path / "u.txt").write_text("Héllo wörld 🙂 #1")
    record = ingest.ingest(_source("folder", tmp_path, "u"), 25, tmp_path / "o")
    assert record["transcript"] == "Héllo wörld 🙂 #1" and record["dropped_symbols"] == ["🙂", "#"]
    (tmp_path / "u.txt").write_text("🙂 🎉")
    _expect_error(_source("folder", tmp_path, "u"), tmp_path / "o2", tmp_path / "u.txt", "no word in the transcript")
