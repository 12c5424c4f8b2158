"""Row access to .npy files without a memory map."""

import numpy as np
import pytest

from speechmorph.npy_rows import NpyRows


def test_rows_read_as_numpy_reads_them(tmp_path):
    data = np.random.default_rng(0).integers(0, 255, (7, 3, 4, 3), dtype=np.uint8)
    np.save(tmp_path / "a.npy", data)
    with NpyRows.open(tmp_path / "a.npy") as rows:
        assert len(rows) == 7 and rows.shape == data.shape and rows.dtype == np.uint8
        assert np.array_equal(rows[2], data[2]) and np.array_equal(rows[-1], data[-1])
        assert np.array_equal(rows[1:5], data[1:5]) and np.array_equal(rows[5:99], data[5:])
        assert np.array_equal(rows[np.array([6, 0, 3])], data[[6, 0, 3]])
        with pytest.raises(IndexError, match="row 7 of 7"):
            rows[7]


def test_written_rows_make_the_file_np_save_would(tmp_path):
    data = np.random.default_rng(1).standard_normal((5, 2, 3, 4)).astype(np.float32)
    with NpyRows.create(tmp_path / "b.npy", data.shape, np.float32) as out:
        for i in (3, 0, 4, 1, 2):                      # any order, as the tree visits frames
            out[i] = data[i]
        assert np.array_equal(out[3], data[3])
    np.save(tmp_path / "c.npy", data)
    assert (tmp_path / "b.npy").read_bytes() == (tmp_path / "c.npy").read_bytes()


def test_unwritten_rows_are_zero_and_a_truncated_file_is_named(tmp_path):
    with NpyRows.create(tmp_path / "d.npy", (3, 2), np.float64) as out:
        out[1] = [1.0, 2.0]
    assert np.array_equal(np.load(tmp_path / "d.npy"), [[0, 0], [1, 2], [0, 0]])
    raw = (tmp_path / "d.npy").read_bytes()
    (tmp_path / "e.npy").write_bytes(raw[:-8])
    with NpyRows.open(tmp_path / "e.npy") as rows, pytest.raises(ValueError, match="e.npy: rows 2..3 lie beyond"):
        rows[2]
