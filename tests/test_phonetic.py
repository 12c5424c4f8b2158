"""Forced alignment with pocketsphinx: a real GRID clip, out-of-vocabulary words, per-frame phones."""

import shutil

import numpy as np
import pytest

from speechmorph import media
from speechmorph.alignment import Segment, read_grid_align
from speechmorph.errors import InputError
from speechmorph.espeak import SpeechError
from speechmorph import words
from speechmorph.align import pronunciations, stage
from speechmorph.align.aligner import ForcedAligner, boundary_errors, frame_phones


@pytest.fixture(scope="module")
def aligner():
    return ForcedAligner()


def test_real_grid_clip_aligns_close_to_its_align_file(grid_root, aligner):
    audio = media.to_mono_16k(grid_root / "video" / "bbaf3s.mpg")
    words, phones = aligner.align(audio, "bin blue at f three soon".split())
    assert [w.label for w in words if w.label != "sil"] == "bin blue at f three soon".split()
    errors = boundary_errors(read_grid_align(grid_root / "align" / "bbaf3s.align"), words)
    assert np.median(errors) <= 0.02 and errors.max() <= 0.06     # measured: median 5 ms, max 40 ms
    assert [p.label for p in phones[1:4]] == ["b", "ih", "n"]
    assert all(a.end <= b.start + 1e-9 for a, b in zip(phones, phones[1:]))


def test_an_alignment_does_not_depend_on_the_utterances_aligned_before(grid_root):
    """One aligner for many utterances (a shard of the align step, the renders from audio) gives
    each the alignment a fresh aligner gives (pocketsphinx's noise removal would otherwise carry
    its noise floor over: bbaz6p after bbaf3s came out 20 ms off)."""
    clips = {u: media.to_mono_16k(grid_root / "video" / f"{u}.mpg") for u in ("bbaf3s", "bbaz6p")}
    first, then = ("bin blue at f three soon".split(), "bin blue at z six please".split())
    alone = ForcedAligner().align(clips["bbaz6p"], then)
    reused = ForcedAligner()
    reused.align(clips["bbaf3s"], first)
    assert reused.align(clips["bbaz6p"], then) == alone


@pytest.fixture
def no_espeak(monkeypatch):
    """eSpeak NG as if it were not installed."""
    def missing(words, voice="en-us"):
        raise SpeechError("espeak-ng is not installed: run `make espeak` (apt-get install espeak-ng)")
    monkeypatch.setattr(stage, "espeak_pronunciations", missing)


def test_out_of_vocabulary_words_are_all_listed_before_alignment(no_espeak):
    rows = [{"id": "u1", "transcript": "bin blue zorblax"}, {"id": "u2", "transcript": "Zorblax again, quuxle!"}]
    with pytest.raises(InputError) as err:
        stage.check_vocabulary(rows, ForcedAligner(), "manifest.tsv")
    msg = str(err.value)
    assert msg.startswith("manifest.tsv: 2 word(s) have no pronunciation")
    assert "word(s) have no pronunciation; add them to the file named by align.dictionary_extra" in msg
    assert "'quuxle': u2" in msg and "'zorblax': u1, u2" in msg and "align.dictionary_extra" in msg
    assert "eSpeak NG could not pronounce them: espeak-ng is not installed" in msg


def _ingested(tmp_path, utterances):
    from speechmorph.artifacts import Recorded
    dirs = []
    for uid, status, text in utterances:
        dirs.append(tmp_path / uid)
        dirs[-1].mkdir()
        Recorded(dirs[-1]).write_record({"id": uid, "status": status, "transcript": text})
    return dirs


def test_a_shard_checks_its_own_words_before_aligning(no_espeak, tmp_path):
    dirs = _ingested(tmp_path, (("u1", "ok", "bin blue"), ("u2", "ok", "place zorblax now"), ("u3", "skipped", "")))
    with pytest.raises(InputError) as err:
        stage.check_shard_vocabulary(dirs, ForcedAligner())
    assert err.value.path == str(dirs[1] / "record.json") and "'zorblax': u2" in err.value.reason
    assert stage.check_shard_vocabulary([dirs[0], dirs[2]], ForcedAligner()) == {}   # known words, a skipped one


def test_with_skip_an_unpronounceable_utterance_is_skipped_not_the_stage(no_espeak, tmp_path):
    """At 8766ae5 a word without a pronunciation failed the whole align stage even with
    ``corpus.on_error: skip``; now only its utterance is skipped, its words named."""
    dirs = _ingested(tmp_path, (("u1", "ok", "bin blue"), ("u2", "ok", "place zorblax now")))
    skip = stage.check_shard_vocabulary(dirs, ForcedAligner(), on_error="skip")
    assert list(skip) == ["u2"] and skip["u2"].startswith("no pronunciation for 'zorblax' (espeak-ng is not installed")
    summary = stage.check_vocabulary([{"id": "u1", "transcript": "bin"}, {"id": "u2", "transcript": "zorblax"}],
                                     ForcedAligner(), "m", on_error="skip")
    assert summary["unpronounceable"] == {"zorblax": ["u2"]}
    record = stage.align_utterance(dirs[1], out_dir=tmp_path / "aligned", aligner=ForcedAligner(), on_error="skip",
                                   skip_reason=skip["u2"])
    assert record["status"] == "skipped" and record["reason"] == skip["u2"]


@pytest.mark.skipif(shutil.which("espeak-ng") is None, reason="espeak-ng is not installed (make espeak)")
def test_words_outside_the_dictionary_get_espeak_pronunciations(tmp_path):
    dirs = _ingested(tmp_path, (("u1", "ok", "place zorblax now"),))
    aligner = ForcedAligner()
    assert stage.check_shard_vocabulary(dirs, aligner) == {} and aligner.knows("zorblax")
    summary = stage.check_vocabulary([{"id": "u1", "transcript": "zorblax"}], ForcedAligner(), "m")
    assert summary["unpronounceable"] == {} and summary["pronounced_by_espeak"]["zorblax"].startswith("Z AO R")


def test_transcripts_are_read_with_their_accents_folded_and_symbols_named():
    """At 8766ae5 'héllo wörld' became 'hllo wrld' (no pronunciation), and 'naïve café' 'nave caf'."""
    assert words.normalise("Héllo wörld, a naïve CAFÉ owner’s 🙂") == ["hello", "world", "a", "naive", "cafe",
                                                                                 "owner's"]
    assert words.dropped_symbols("Héllo wörld, a naïve café — 🙂 50% #1!") == ["🙂", "%", "#"]
    assert words.dropped_symbols("Bin blue at F two, now.") == []


def test_a_pronunciation_file_adds_words(tmp_path):
    extra = tmp_path / "extra.dict"
    extra.write_text("# made-up words\nzorblax Z AO1 R B L AE2 K S\nquuxle K W AH K S AH L\n")
    with_extra = stage.load_aligner(str(extra))
    summary = stage.check_vocabulary([{"id": "u1", "transcript": "zorblax quuxle"}], with_extra, "m")
    assert summary["distinct_words"] == 2
    assert pronunciations.read_pronunciations(extra)["zorblax"] == "Z AO R B L AE K S"


def test_a_bad_pronunciation_file_is_named(tmp_path):
    bad = tmp_path / "bad.dict"
    bad.write_text("lonely\n")
    with pytest.raises(InputError, match="bad.dict: line 1: expected 'word PH ON ES'"):
        pronunciations.read_pronunciations(bad)


def test_frame_phones_label_each_frame_by_its_centre():
    phones = [Segment(0.0, 0.05, "sil"), Segment(0.05, 0.1, "m"), Segment(0.1, 0.2, "aa")]
    # frames of 40 ms: centres at 20, 60, 100, 140, 180, 220 ms
    assert frame_phones(phones, 6, 25) == ["sil", "m", "aa", "aa", "aa", "sil"]


def test_boundary_errors_need_the_same_words():
    a = [Segment(0, 1, "sil"), Segment(1, 2, "hi")]
    assert boundary_errors(a, [Segment(0, 1.01, "sil"), Segment(1.01, 2.03, "hi")]) == pytest.approx([0.01, 0.03])
    with pytest.raises(ValueError):
        boundary_errors(a, [Segment(1, 2, "ho")])
