"""Fetching a corpus from a folder, a file:// URL or archives, with checksum verification."""

import hashlib
import tarfile
import zipfile

import pytest

from speechmorph.corpus import fetch
from speechmorph.errors import InputError

from conftest import GRID_IDS


def _listing(root, rels):
    lines = [f"{hashlib.sha256((root / r).read_bytes()).hexdigest()}  {r}" for r in rels]
    return "\n".join(lines) + "\n"


@pytest.fixture
def listing(grid_subset, tmp_path):
    rels = [f"video/{u}.mpg" for u in GRID_IDS] + [f"align/{u}.align" for u in GRID_IDS]
    path = tmp_path / "SUMS"
    path.write_text(_listing(grid_subset, rels))
    return path


@pytest.mark.parametrize("as_url", [False, True])
def test_fetch_from_a_folder(grid_subset, listing, tmp_path, as_url):
    source = grid_subset.as_uri() if as_url else str(grid_subset)
    dest = tmp_path / "dest"
    assert fetch.fetch(source, archives=[], checksums=listing, dest=dest) == 6
    for u in GRID_IDS:
        assert (dest / "video" / f"{u}.mpg").read_bytes() == (grid_subset / "video" / f"{u}.mpg").read_bytes()
    assert (dest / "SHA256SUMS").read_text() == listing.read_text()


def test_fetch_from_archives_by_url(grid_subset, listing, tmp_path):
    """Archives laid out like the official ones: s1/*.mpg in a zip, alignments/s1/*.align in a tar."""
    arch = tmp_path / "archives"
    arch.mkdir()
    with zipfile.ZipFile(arch / "s1.zip", "w") as zf:
        for u in GRID_IDS:
            zf.write(grid_subset / "video" / f"{u}.mpg", f"s1/{u}.mpg")
        zf.writestr("s1/extra.mpg", b"not listed, not extracted")
    with tarfile.open(arch / "alignments.tar.gz", "w:gz") as tf:
        for u in GRID_IDS:
            tf.add(grid_subset / "align" / f"{u}.align", f"alignments/s1/{u}.align")
    dest = tmp_path / "dest"
    fetch.fetch(arch.as_uri(), archives=["s1.zip", "alignments.tar.gz"], checksums=listing, dest=dest)
    assert sorted(p.name for p in (dest / "video").iterdir()) == sorted(f"{u}.mpg" for u in GRID_IDS)
    assert (dest / "align" / "bbaf3s.align").read_text() == (grid_subset / "align" / "bbaf3s.align").read_text()


def test_a_checksum_mismatch_leaves_nothing(grid_subset, listing, tmp_path):
    (grid_subset / "align" / "bbal6n.align").write_text("0 1 sil\n")
    dest = tmp_path / "dest"
    with pytest.raises(InputError, match=r"\(align/bbal6n.align\): checksum mismatch: expected [0-9a-f]{64}, got [0-9a-f]{64}"):
        fetch.fetch(str(grid_subset), archives=[], checksums=listing, dest=dest)
    assert not dest.exists()
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".dest")] == []


def test_a_missing_file_is_named(grid_subset, listing, tmp_path):
    (grid_subset / "video" / "bgaa6n.mpg").unlink()
    with pytest.raises(InputError, match="listed in the checksums but missing from the source"):
        fetch.fetch(str(grid_subset), archives=[], checksums=listing, dest=tmp_path / "dest")


def test_archive_lacking_files(grid_subset, listing, tmp_path):
    with zipfile.ZipFile(tmp_path / "s1.zip", "w") as zf:
        zf.write(grid_subset / "video" / "bbaf3s.mpg", "s1/bbaf3s.mpg")
    with pytest.raises(InputError, match="5 listed files are in none of the archives s1.zip"):
        fetch.fetch(str(tmp_path), archives=["s1.zip"], checksums=listing, dest=tmp_path / "dest")


def test_corrupt_archive(listing, tmp_path):
    (tmp_path / "s1.zip").write_bytes(b"PK\x03\x04 broken")
    with pytest.raises(InputError) as err:
        fetch.fetch(str(tmp_path), archives=["s1.zip"], checksums=listing, dest=tmp_path / "dest")
    assert err.value.path == str(tmp_path / "s1.zip")
