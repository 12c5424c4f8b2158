"""Finding the utterances of grid and folder corpora, and what the file names alone show is wrong."""

import pytest

from speechmorph.corpus import sources
from speechmorph.errors import InputError

from conftest import GRID_IDS, make_clip


def test_scan_grid(grid_subset):
    found = sources.scan("grid", grid_subset)
    assert [u.uid for u in found] == sorted(GRID_IDS)
    assert all(u.problem is None and u.video.suffix == ".mpg" and u.transcript.suffix == ".align" for u in found)


def test_grid_missing_transcript_and_missing_video(grid_subset):
    (grid_subset / "align" / "bbaf3s.align").unlink()
    (grid_subset / "video" / "bgaa6n.mpg").unlink()
    by_id = {u.uid: u for u in sources.scan("grid", grid_subset)}
    assert by_id["bbaf3s"].problem.startswith("missing transcript:") and "bbaf3s.align" in by_id["bbaf3s"].problem
    assert by_id["bgaa6n"].problem == "no video for this alignment"
    assert by_id["bbal6n"].problem is None


def test_folder_duplicates_and_missing_transcript(tmp_path):
    make_clip(tmp_path / "a.mp4")
    make_clip(tmp_path / "a.mkv")
    make_clip(tmp_path / "b.mkv")
    make_clip(tmp_path / "c.mkv")
    (tmp_path / "a.txt").write_text("hello")
    (tmp_path / "c.txt").write_text("hello")
    (tmp_path / "c.TextGrid").write_text("")
    by_id = {u.uid: u for u in sources.scan("folder", tmp_path)}
    assert by_id["a"].problem == "duplicate id 'a': a.mkv, a.mp4"
    assert by_id["b"].problem == f"missing transcript: {tmp_path / 'b.txt'} does not exist"
    assert by_id["c"].problem is None and by_id["c"].alignment.name == "c.TextGrid"


def test_missing_corpus_folder(tmp_path):
    with pytest.raises(InputError) as err:
        sources.scan("grid", tmp_path / "nowhere")
    assert err.value.path == str(tmp_path / "nowhere") and "corpus folder does not exist" in err.value.reason


def test_grid_folder_without_align(tmp_path):
    (tmp_path / "video").mkdir()
    with pytest.raises(InputError, match=r"align: GRID corpus folder lacks this sub-folder \(expected video/ and align/\)"):
        sources.scan("grid", tmp_path)


def test_empty_folder_corpus(tmp_path):
    with pytest.raises(InputError, match=r"no utterances found for corpus kind 'folder' \(expected"):
        sources.scan("folder", tmp_path)


def test_id_lists(tmp_path, grid_root):
    ids = sources.read_id_list(grid_root / "SHA256SUMS")
    assert len(ids) == 300 and ids[0] == "bbaf3s"
    plain = tmp_path / "ids.txt"
    plain.write_text("# a comment\nbbal6n\n\nbbaf3s\n")
    assert sources.read_id_list(plain) == ["bbal6n", "bbaf3s"]


def test_select_reports_unknown_ids(grid_subset):
    found = sources.scan("grid", grid_subset)
    assert [u.uid for u in sources.select(found, ["bgaa6n"], "x")] == ["bgaa6n"]
    with pytest.raises(InputError, match="1 listed ids are not in the corpus: zzzz"):
        sources.select(found, ["bgaa6n", "zzzz"], "ids.txt")
