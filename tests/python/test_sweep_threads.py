"""Points and threads share the cores: a sweep never runs more threads than there are cores,
and a lone point gets them all."""

from __future__ import annotations

from pathlib import Path

import pytest

from blursim import sweep_pool
from blursim.sweep_point import PointTask


@pytest.fixture
def eight_cores(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(sweep_pool.os, "cpu_count", lambda: 8)


def test_the_local_pool_divides_the_cores_among_the_points_at_once(eight_cores: None) -> None:
    assert sweep_pool.LocalPool(8).threads_per_point(100) == 1
    assert sweep_pool.LocalPool(2).threads_per_point(100) == 4
    assert sweep_pool.LocalPool(8).threads_per_point(2) == 4  # only two points left to run
    assert sweep_pool.LocalPool(8).threads_per_point(1) == 8
    assert sweep_pool.LocalPool(3).threads_per_point(100) == 2  # never more than the cores
    assert sweep_pool.LocalPool(16).threads_per_point(100) == 1  # at least one


def test_dask_pools_share_local_cores_and_give_remote_points_one_thread(eight_cores: None) -> None:
    assert sweep_pool.DaskPool(local_workers=4).threads_per_point(100) == 2
    assert sweep_pool.DaskPool(scheduler="tcp://head:8786").threads_per_point(100) == 1


def test_a_point_passes_its_thread_count_to_the_run(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    from blursim import sweep_point

    seen: list[list[str]] = []

    def fake_run(command: list[str], cwd: str, timeout: float | None) -> tuple[int, str]:
        seen.append(command)
        return 2, "refused"

    monkeypatch.setattr(sweep_point, "_run", fake_run)
    task = PointTask(0, "abc", "blursim", "c.yaml", (), ".", str(tmp_path / "points"), threads=3)
    sweep_point.run_point(task)
    assert seen and seen[0][-2:] == ["--threads", "3"]
    # a sweep's images are stored uncompressed unless it asks otherwise
    at = seen[0].index("--image-compression")
    assert seen[0][at + 1] == "none"
