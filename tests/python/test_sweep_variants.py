"""``share_rasterization: true``: points that differ only in their caches and shading run as one
``blursim run --variants`` and give the same table and point folders as points run one by one;
what cannot share a rasterization (cycle mode) runs alone; a group resumes point by point; a
failing group fails each of its points."""

from __future__ import annotations

import io
import json
from pathlib import Path
from typing import Any

import pandas
import pytest

from blursim import results
from blursim.sweep_exec import PlannedPoint, group_variants, run_sweep
from blursim.sweep_point import PointTask
from blursim.sweep_spec import Point, SweepSpecError, load_spec

REPO = Path(__file__).resolve().parents[2]
QUICK = REPO / "configs" / "quick.yaml"
MOTION = REPO / "traces" / "scenes" / "tests" / "motion_only.yaml"


def spec_file(folder: Path, grouped: bool) -> Path:
    path = folder / ("grouped.yaml" if grouped else "alone.yaml")
    path.write_text(
        f"name: variants\nbase: {QUICK}\n"
        f"set: {{frame.width: 48, frame.height: 32, frame.spp: 4, output.heatmap: true, "
        f"output.cache_trace: true}}\nscenes: [{MOTION}]\n"
        "axes:\n  shading.mode: [ds, aas]\n  cache.capacity_quads: [8, 64, 1024]\n"
        "points:\n  - {shading.mode: supersample, cache.capacity_quads: null}\n"
        "  - {shading.mode: cps, cache.capacity_quads: 64}\n"
        "  - {shading.mode: texture_space, cache.capacity_quads: 64}\n"
        "  - {timing.mode: cycle, cache.capacity_quads: 64}\n"
        "  - {timing.mode: cycle, cache.capacity_quads: 8}\n"
        + ("share_rasterization: true\n" if grouped else "")
    )
    return path


def sweep(spec: Path, out: Path, jobs: int = 2) -> tuple[Any, str]:
    log = io.StringIO()
    result = run_sweep(spec, out=out, stream=log, progress=True, jobs=jobs)
    return result, log.getvalue()


# What a group's points share (MODEL.md §8: sim.runs_in_process).
SHARED = ["sim.runs_in_process", "sim.memory_estimate_bytes"]


def model_stats(folder: Path) -> dict[str, Any]:
    stats = json.loads((folder / "stats.json").read_text())["stats"]
    stats.pop("sim")
    return stats


def test_grouped_points_give_what_points_run_alone_give(tmp_path: Path, real_env: Path) -> None:
    grouped, log = sweep(spec_file(tmp_path, True), tmp_path / "grouped", jobs=1)
    alone, _ = sweep(spec_file(tmp_path, False), tmp_path / "alone", jobs=1)
    assert grouped.exit_code == 0, log
    assert alone.exit_code == 0
    table_g = results.drop_volatile(results.load(tmp_path / "grouped"))
    table_a = results.drop_volatile(results.load(tmp_path / "alone"))
    assert len(table_g) == 11
    pandas.testing.assert_frame_equal(table_g.drop(columns=SHARED), table_a.drop(columns=SHARED))
    # ds and aas, three capacities each: a group apiece; supersample, cps and texture_space,
    # alone at that, one group of three shadings; cycle mode alone
    shared = dict(zip(table_g["point.hash"], table_g["sim.runs_in_process"], strict=True))
    assert sorted(shared.values()) == [1, 1] + [3] * 9
    assert set(table_a["sim.runs_in_process"]) == {1}
    for h in table_g["point.hash"]:
        g, a = tmp_path / "grouped" / "points" / h, tmp_path / "alone" / "points" / h
        assert model_stats(g) == model_stats(a), h
        for name in ("image.exr", "shading_heatmap.exr", "cache_trace.csv"):
            assert (g / name).read_bytes() == (a / name).read_bytes(), (h, name)
        assert not any(p.name == "variants.json" for p in g.iterdir())


def test_a_group_resumes_point_by_point(tmp_path: Path, real_env: Path) -> None:
    spec = spec_file(tmp_path, True)
    out = tmp_path / "out"
    first, log = sweep(spec, out)
    assert first.exit_code == 0, log
    table = results.load(out)
    ds = table[table["config.shading.mode"] == "ds"]["point.hash"].tolist()
    for h in ds[:2]:  # two of a group of three gone: they run again as a group of two
        for f in (out / "points" / h).iterdir():
            f.unlink()
        (out / "points" / h).rmdir()
    second, log = sweep(spec, out, jobs=1)  # one job: the two run as one group
    assert second.exit_code == 0, log
    assert second.count("ok") == 2 and second.count("done") == 9
    again = results.load(out)
    pandas.testing.assert_frame_equal(
        results.drop_volatile(again).drop(columns=SHARED),
        results.drop_volatile(table).drop(columns=SHARED),
    )
    rerun = again.set_index("point.hash").loc[ds[:2], "sim.runs_in_process"]
    assert rerun.tolist() == [2, 2]
    assert not list((out / "points").glob(".tmp-*"))


def test_a_failing_group_fails_each_of_its_points(tmp_path: Path, real_env: Path) -> None:
    spec = spec_file(tmp_path, True)
    # a scene that `config check` accepts but no run can build: every point fails at run time
    broken = tmp_path / "broken.yaml"
    broken.write_text("instances: 3\n")
    spec.write_text(spec.read_text().replace(str(MOTION), str(broken)))
    result, log = sweep(spec, tmp_path / "out")
    assert result.exit_code != 0
    assert result.count("failed") == 11
    assert not list((tmp_path / "out" / "points").glob("*"))


def planned(index: int, **cfg: Any) -> PlannedPoint:
    resolved = {
        "scene": "s.yaml",
        "seed": cfg.pop("seed", 1),
        "shading": {"mode": cfg.pop("mode", "ds")},
        "timing": {"mode": cfg.pop("timing", "functional")},
        "cache": {"capacity_quads": cfg.pop("capacity", 64), "ways": 0, "policy": "lru"},
    }
    return PlannedPoint(Point(index, {}, None, None), f"h{index}", resolved)


def task(index: int) -> PointTask:
    return PointTask(index, f"h{index}", "blursim", "c.yaml", (), ".", "points")


def test_grouping_gathers_cache_then_shading_variants_and_keeps_the_cores_busy() -> None:
    points = [
        planned(0, capacity=16),
        planned(1, capacity=64),
        planned(2, capacity=256, mode="aas"),
        planned(3, capacity=1024),
        planned(4, mode="supersample"),
        planned(5, timing="cycle", capacity=16),
        planned(6, timing="cycle", capacity=64),
        planned(7, capacity=64, seed=2),  # another seed: another group
        planned(8, mode="supersample", capacity=16),  # a second supersampled point: alone
    ]
    tasks = [task(i) for i in range(len(points))]
    groups = group_variants(tasks, points, jobs=1)
    # the DS capacities; then what is left alone in one raster group (aas and supersample)
    assert [(g.index, [v.index for v in g.variants]) for g in groups] == [
        (0, [1, 3]),
        (2, [4]),
        (5, []),
        (6, []),
        (7, []),
        (8, []),
    ]
    # fewer tasks than jobs: the largest group is halved until each job has one
    points = [planned(i, capacity=c) for i, c in enumerate([16, 64, 256, 1024])]
    halves = group_variants(tasks[:4], points, jobs=2)
    assert [(g.index, [v.index for v in g.variants]) for g in halves] == [(0, [1]), (2, [3])]


def test_the_key_takes_a_boolean(tmp_path: Path) -> None:
    path = tmp_path / "s.yaml"
    path.write_text(f"base: {QUICK}\nshare_rasterization: 3\n")
    with pytest.raises(SweepSpecError, match="true or false"):
        load_spec(path)
    path.write_text(f"base: {QUICK}\nshare_rasterization: true\n")
    assert load_spec(path).share_rasterization
    path.write_text(f"base: {QUICK}\ngroup_cache_variants: true\n")  # its old name
    with pytest.raises(SweepSpecError, match="now `share_rasterization`"):
        load_spec(path)
