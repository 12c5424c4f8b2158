"""Forced alignment with pocketsphinx: a real GRID clip, out-of-vocabulary words, per-frame phones."""

import numpy as np
import pytest

from speechmorph import media
from speechmorph.alignment import Segment, read_grid_align
from speechmorph.errors import InputError
from speechmorph.phonetic import pronunciations, stage
from speechmorph.phonetic.aligner import ForcedAligner, boundary_errors, frame_phones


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


def test_out_of_vocabulary_words_are_all_listed_before_alignment(aligner):
    rows = [{"id": "u1", "transcript": "bin blue zorblax"}, {"id": "u2", "transcript": "Zorblax again, quuxle!"}]
    with pytest.raises(InputError) as err:
        stage.check_vocabulary(rows, aligner, "manifest.tsv")
    msg = str(err.value)
    assert msg.startswith("manifest.tsv: 2 word(s) have no pronunciation")
    assert "'quuxle': u2" in msg and "'zorblax': u1, u2" in msg and "align.dictionary_extra" in msg


def test_a_shard_checks_its_own_words_before_aligning(aligner, tmp_path):
    from speechmorph.artifacts import Recorded
    dirs = []
    for uid, status, text in (("u1", "ok", "bin blue"), ("u2", "ok", "place zorblax now"), ("u3", "skipped", "")):
        dirs.append(tmp_path / uid)
        dirs[-1].mkdir()
        Recorded(dirs[-1]).write_record({"id": uid, "status": status, "transcript": text})
    with pytest.raises(InputError) as err:
        stage.check_shard_vocabulary(dirs, aligner)
    assert err.value.path == str(dirs[1] / "record.json") and "'zorblax': u2" in err.value.reason
    stage.check_shard_vocabulary([dirs[0], dirs[2]], aligner)              # known words, a skipped one: no error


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
