"""map_in_processes: the results of a serial map, in order, from worker processes; a worker's
exception reaches the caller; one worker or one item stays in this process."""

from __future__ import annotations

import functools
import math
import os

import pytest

from blursim.processes import map_in_processes, workers_for


def test_results_come_back_in_order_from_the_workers() -> None:
    items = list(range(40))
    # pow(2, x) on the workers; os.getpid says where each one ran.
    assert map_in_processes(functools.partial(pow, 2), items, workers=3) == [2**x for x in items]
    pids = set(map_in_processes(_pid, items, workers=3))
    assert os.getpid() not in pids


def test_workers_run_openmp_on_one_thread(monkeypatch: pytest.MonkeyPatch) -> None:
    # Whatever this process asks for, which the workers would otherwise inherit.
    monkeypatch.setenv("OMP_NUM_THREADS", "4")
    assert map_in_processes(_env, ["a", "b"], workers=2) == ["1", "1"]


def test_a_workers_exception_is_raised_here() -> None:
    with pytest.raises(ValueError, match="math domain error"):
        map_in_processes(math.sqrt, [4.0, -1.0, 9.0], workers=2)


@pytest.mark.parametrize(("workers", "items"), [(1, [1.0, 4.0]), (4, [9.0]), (4, [])])
def test_one_worker_or_item_runs_here(workers: int, items: list[float]) -> None:
    assert map_in_processes(math.sqrt, items, workers=workers) == [math.sqrt(x) for x in items]
    assert all(p == os.getpid() for p in map_in_processes(_pid, items, workers=workers))


def test_workers_default_to_the_cores() -> None:
    assert workers_for(None) == (os.cpu_count() or 1)
    assert workers_for(3) == 3
    assert workers_for(0) == (os.cpu_count() or 1)


def _pid(_item: object) -> int:
    return os.getpid()


def _env(_item: object) -> str | None:
    return os.environ.get("OMP_NUM_THREADS")
