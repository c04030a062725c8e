"""Where a sweep's points run: a local pool, or a Dask distributed cluster.

Both run ``sweep_point.run_task`` on PointTasks and yield outcomes as points finish, in
whatever order they finish (a task with variants yields one outcome per point of it). The
local pool is threads, each waiting on its own ``blursim run`` process, so N jobs means N
simulator processes at once (Python does no work worth a process of its own). On Dask each task
runs in a worker's thread; ``threads_per_worker=1`` for a LocalCluster so a worker runs one
simulator at a time. Remote workers must see the same paths (the binary, configs, scenes and
the output folder) through a shared filesystem.
"""

from __future__ import annotations

import contextlib
import logging
import os
from collections.abc import Iterator, Sequence
from concurrent.futures import ThreadPoolExecutor, as_completed
from typing import Any

from blursim.sweep_point import FAILED, Outcome, PointTask, run_task, terminate_running


def _crashed(task: PointTask, exc: BaseException) -> list[Outcome]:
    """A task that raised instead of returning (a lost worker, a bug): its points failed."""
    message = f"sweep: {type(exc).__name__}: {exc}"
    if type(exc).__name__ == "KilledWorker":
        message += (
            "\nsweep: every Dask worker that tried this point died (the scheduler retries a "
            "point on another worker a few times first); running the sweep again re-runs it"
        )
    return [Outcome(t.index, t.hash, FAILED, None, message) for t in (task, *task.variants)]


class LocalPool:
    """Up to ``jobs`` points at once on this machine (default: the number of cores)."""

    def __init__(self, jobs: int | None = None) -> None:
        self.jobs = jobs or os.cpu_count() or 1

    def describe(self) -> str:
        return f"local pool of {self.jobs} job{'s' if self.jobs != 1 else ''}"

    def parallelism(self) -> int:
        """How many tasks run at once."""
        return self.jobs

    def threads_per_point(self, points: int) -> int:
        """The cores shared out among the points that run at once, so that points times threads
        never exceeds the cores (results do not depend on it)."""
        return max(1, (os.cpu_count() or 1) // max(1, min(self.jobs, points)))

    def __enter__(self) -> LocalPool:
        return self

    def __exit__(self, *exc: object) -> None:
        return None

    def run(self, tasks: Sequence[PointTask]) -> Iterator[Outcome]:
        pool = ThreadPoolExecutor(max_workers=self.jobs, thread_name_prefix="blursim-point")
        futures = {pool.submit(run_task, task): task for task in tasks}
        finished = False
        try:
            for future in as_completed(futures):
                exc = future.exception()
                yield from _crashed(futures[future], exc) if exc else future.result()
            finished = True
        finally:
            if not finished:  # interrupted: do not start more, stop what is running
                for future in futures:
                    future.cancel()
                terminate_running()
            pool.shutdown(wait=True, cancel_futures=True)


class DaskPool:
    """Points as tasks on a Dask cluster: ``scheduler`` (``tcp://host:port``) or, with
    ``local_workers``, a LocalCluster of that many single-threaded worker processes."""

    def __init__(self, scheduler: str | None = None, local_workers: int | None = None) -> None:
        if (scheduler is None) == (local_workers is None):
            raise ValueError("give exactly one of scheduler and local_workers")
        self.scheduler = scheduler
        self.local_workers = local_workers
        self._stack = contextlib.ExitStack()
        self.client: Any = None

    def describe(self) -> str:
        if self.scheduler is not None:
            return f"Dask scheduler {self.scheduler}"
        return f"Dask LocalCluster of {self.local_workers} workers"

    def parallelism(self) -> int:
        """How many tasks run at once: a local cluster's workers; a remote cluster's are not
        known before it is reached, so this machine's cores stand in for them."""
        return self.local_workers or os.cpu_count() or 1

    def threads_per_point(self, points: int) -> int:
        """A local cluster shares this machine's cores out among its workers; on a remote
        scheduler a worker's host is unknown here, so each point runs on one thread, as each
        worker process has one."""
        if self.local_workers is None:
            return 1
        return max(1, (os.cpu_count() or 1) // max(1, min(self.local_workers, points)))

    def __enter__(self) -> DaskPool:
        try:
            from distributed import Client, LocalCluster
        except ImportError as exc:
            raise RuntimeError(
                "running on Dask needs the `distributed` package: pip install 'dask[distributed]'"
            ) from exc
        with self._stack:
            if self.scheduler is not None:
                self.client = self._stack.enter_context(Client(self.scheduler))
            else:
                cluster = self._stack.enter_context(
                    LocalCluster(
                        n_workers=self.local_workers,
                        threads_per_worker=1,
                        processes=True,
                        dashboard_address=None,
                        silence_logs=logging.ERROR,
                    )
                )
                self.client = self._stack.enter_context(Client(cluster))
            self._stack = self._stack.pop_all()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stack.close()

    def run(self, tasks: Sequence[PointTask]) -> Iterator[Outcome]:
        from distributed import as_completed as dask_as_completed

        futures = {}
        for task in tasks:
            future = self.client.submit(
                run_task,
                task,
                pure=False,
                key=f"blursim-point-{task.index}-{task.hash}-{os.urandom(4).hex()}",
            )
            futures[future.key] = (future, task)
        finished = False
        try:
            for future in dask_as_completed([f for f, _ in futures.values()]):
                task = futures[future.key][1]
                try:
                    outcomes = future.result()
                except Exception as exc:  # a worker died or the task could not run
                    outcomes = _crashed(task, exc)
                yield from outcomes
            finished = True
        finally:
            if not finished:
                self.client.cancel([f for f, _ in futures.values()])
