"""A job's own threads: a function mapped over items by a few worker threads, results in order.

For work whose heavy part releases the GIL (OpenCV, numba ``nogil`` kernels). On GRID it pays for
the edge flows of ``compute_flows``; two BLAS-heavy computations side by side (the EM-PCA fit and
its validation) did not (README "Where a job uses both cores"). A rule declared with
``threads: n`` passes n as ``workers``; OpenCV itself stays
single-threaded in every job (:func:`speechmorph.logs.start_job`), so each worker's calls give
the same numbers as a serial run. Objects that must not be shared between threads (an OpenCV
DIS flow object keeps state) come from :class:`PerThread`.
"""

from __future__ import annotations

import threading
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ThreadPoolExecutor
from typing import Generic, TypeVar

T = TypeVar("T")
R = TypeVar("R")


class PerThread(Generic[T]):
    """One ``factory()`` object per thread, made on first use: ``get()``."""

    def __init__(self, factory: Callable[[], T]):
        self._factory, self._local = factory, threading.local()

    def get(self) -> T:
        if not hasattr(self._local, "value"):
            self._local.value = self._factory()
        return self._local.value


def ordered_map(fn: Callable[[T], R], items: Iterable[T], workers: int, ahead: int | None = None) -> Iterator[R]:
    """``fn(item)`` for each item, yielded in the items' order; computed by ``workers`` threads
    with at most ``ahead`` (default 2 x workers) results waiting, so that memory stays bounded.
    One worker: a plain serial map in the calling thread."""
    if workers <= 1:
        yield from map(fn, items)
        return
    ahead = ahead or 2 * workers
    with ThreadPoolExecutor(workers) as pool:
        pending: deque = deque()
        for item in items:
            pending.append(pool.submit(fn, item))
            if len(pending) >= ahead:
                yield pending.popleft().result()
        while pending:
            yield pending.popleft().result()
