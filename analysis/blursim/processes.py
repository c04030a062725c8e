"""Python work spread over worker processes.

The comparisons' FLIP and the report's figures (matplotlib) are Python and C extensions that
hold the GIL, so threads run them one at a time: on two cores the quick study's FLIP and its
nine figures took a core each for about 35 s while the other idled. Worker processes run them
side by side. Workers are started with ``spawn``, not ``fork``, so no lock or thread of the
parent (a pool, a progress bar) is copied into them half-held. A worker imports what the
function needs (about a second), so one worker or one item runs in this process instead.

Each worker is one core's share, so it runs OpenMP code (FLIP's) on one thread: with a thread
per core in every worker the threads outnumber the cores, and FLIP alone spends more CPU on two
threads than on one (a 640x360 pair: 0.60 CPU-s against 0.46).
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from typing import TypeVar

T = TypeVar("T")
R = TypeVar("R")


def workers_for(jobs: int | None) -> int:
    """The worker processes for ``jobs`` (None: one per core)."""
    return max(1, jobs or os.cpu_count() or 1)


def map_in_processes(fn: Callable[[T], R], items: Sequence[T], *, workers: int) -> list[R]:
    """``[fn(x) for x in items]``, in order, on up to ``workers`` processes (here, in this
    process, for one worker or one item). ``fn`` and the items must pickle: ``fn`` a module's
    function, or a functools.partial of one. An exception in a worker is raised here."""
    workers = min(workers, len(items))
    if workers <= 1:
        return [fn(x) for x in items]
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(
        max_workers=workers, mp_context=context, initializer=_one_thread
    ) as pool:
        return list(pool.map(fn, items))


def _one_thread() -> None:
    """A worker's start, before it imports the function's modules (OpenMP reads this once)."""
    os.environ["OMP_NUM_THREADS"] = "1"
