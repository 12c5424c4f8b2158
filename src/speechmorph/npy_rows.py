"""Rows of a large .npy file read and written with positioned file I/O instead of a memory map.

A memory map of a file a job reads in full (the region frames, 0.5 GB on GRID) or writes in full
(the concatenated correspondences, 1.3 GB) keeps every page it touched in the process's
resident memory; :class:`NpyRows` reads and writes one row (or a block of rows) at a time, so the
data passes through the page cache only and a job's peak RSS stays bounded by what it holds.

Rows are the first axis of a C-ordered array of a fixed-size dtype; the file is a standard
.npy (``np.load`` reads it).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np


class NpyRows:
    """An (S, ...) .npy file opened for row access: ``rows[i]``, ``rows[a:b]`` (step 1) and
    ``rows[int_array]`` read; ``rows[i] = value`` writes (files from :meth:`create`)."""

    def __init__(self, path: Path, fd: int, shape: tuple, dtype: np.dtype, offset: int):
        self.path, self._fd, self.shape, self.dtype, self._offset = Path(path), fd, tuple(shape), np.dtype(dtype), offset
        self._row_shape = self.shape[1:]
        self._row_bytes = int(np.prod(self._row_shape, dtype=np.int64)) * self.dtype.itemsize

    @classmethod
    def open(cls, path: Path) -> "NpyRows":
        """An existing .npy file, read-only."""
        with open(path, "rb") as fh:
            major, _ = np.lib.format.read_magic(fh)
            read_header = np.lib.format.read_array_header_1_0 if major == 1 else np.lib.format.read_array_header_2_0
            shape, fortran, dtype = read_header(fh)
            offset = fh.tell()
        if fortran or dtype.hasobject:
            raise ValueError(f"{path}: rows can be read only from a C-ordered array of plain values")
        return cls(path, os.open(path, os.O_RDONLY), shape, dtype, offset)

    @classmethod
    def create(cls, path: Path, shape: tuple, dtype) -> "NpyRows":
        """A new .npy file of ``shape`` and ``dtype`` (contents zero), open for reading and writing."""
        with open(path, "wb") as fh:
            np.lib.format.write_array_header_1_0(fh, {"descr": np.lib.format.dtype_to_descr(np.dtype(dtype)),
                                                      "fortran_order": False, "shape": tuple(shape)})
            offset = fh.tell()
            fh.truncate(offset + int(np.prod(shape, dtype=np.int64)) * np.dtype(dtype).itemsize)
        return cls(path, os.open(path, os.O_RDWR), shape, dtype, offset)

    def __len__(self) -> int:
        return self.shape[0]

    def _read(self, start: int, count: int) -> np.ndarray:
        out = np.empty((count,) + self._row_shape, self.dtype)
        got = os.preadv(self._fd, [memoryview(out).cast("B")], self._offset + start * self._row_bytes) if count else 0
        if got != out.nbytes:
            raise ValueError(f"{self.path}: rows {start}..{start + count} lie beyond the end of the file")
        return out

    def __getitem__(self, key):
        if isinstance(key, slice):
            start, stop, step = key.indices(len(self))
            if step != 1:
                raise IndexError(f"{self.path}: row slices with a step are not supported")
            return self._read(start, max(stop - start, 0))
        if np.ndim(key) == 0:
            return self._read(self._row(key), 1)[0]
        return np.stack([self[i] for i in np.asarray(key)]) if len(key) else self._read(0, 0)

    def _row(self, key) -> int:
        i = int(key) + (len(self) if int(key) < 0 else 0)
        if not 0 <= i < len(self):
            raise IndexError(f"{self.path}: row {key} of {len(self)}")
        return i

    def __setitem__(self, key, value) -> None:
        i = self._row(key)
        row = np.ascontiguousarray(np.broadcast_to(np.asarray(value, self.dtype), self._row_shape))
        os.pwrite(self._fd, row.tobytes(), self._offset + i * self._row_bytes)

    def close(self) -> None:
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1

    def __enter__(self) -> "NpyRows":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
