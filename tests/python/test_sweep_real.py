"""`python -m blursim sweep` end to end, on small sweeps run by the real simulator: the folders
and table it writes, resuming after SIGKILL, a Dask LocalCluster, failing points, dry runs."""

from __future__ import annotations

import fcntl
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas
import pytest

from blursim import results
from blursim.sweep_point import COMPLETE_FILES, is_complete

REPO = Path(__file__).resolve().parents[2]
QUICK = REPO / "configs" / "quick.yaml"
TEST_SCENES = REPO / "traces" / "scenes" / "tests"
EXAMPLE = REPO / "configs" / "sweeps" / "cache_capacity.yaml"

# 3 scenes x 2 capacities x 2 seeds = 12 points of 0.05 to 0.5 s each: long enough to be killed
# part-way, short enough for a test.
MULTI = f"""\
name: multi
base: {QUICK}
set: {{frame.width: 320, frame.height: 180, frame.spp: 4}}
scenes:
  - {TEST_SCENES / "static_in_focus.yaml"}
  - {TEST_SCENES / "motion_only.yaml"}
  - {{name: defocus, path: {TEST_SCENES / "defocus_only.yaml"}}}
axes:
  cache.capacity_quads: [16, 256]
seeds: 2
"""
MULTI_POINTS = 12

TINY_SET = "set: {frame.width: 64, frame.height: 36, frame.spp: 1}"


def sweep(
    *args: str | os.PathLike[str], env: dict[str, str], timeout: float = 180
) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "blursim", "sweep", *map(str, args)],
        capture_output=True,
        text=True,
        env=env,
        timeout=timeout,
        check=False,
    )


def manifest(out: Path) -> dict:
    return json.loads((out / "sweep.json").read_text())


def point_dirs(out: Path) -> list[Path]:
    return sorted(p for p in (out / "points").iterdir() if not p.name.startswith("."))


def comparable(frame: pandas.DataFrame) -> pandas.DataFrame:
    return results.drop_volatile(frame).reset_index(drop=True)


@pytest.fixture(scope="module")
def env(real_blursim: Path) -> dict[str, str]:
    return {**os.environ, "BLURSIM_BIN": str(real_blursim)}


@pytest.fixture(scope="module")
def multi_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("spec") / "multi.yaml"
    path.write_text(MULTI)
    return path


@pytest.fixture(scope="module")
def reference(
    tmp_path_factory: pytest.TempPathFactory, multi_file: Path, env: dict[str, str]
) -> Path:
    """The multi sweep run once, uninterrupted, on the local pool."""
    out = tmp_path_factory.mktemp("reference")
    proc = sweep(multi_file, "--jobs", "2", "--out", out, env=env)
    assert proc.returncode == 0, proc.stderr
    return out


def test_one_complete_folder_and_one_row_per_point(reference: Path) -> None:
    table = results.load(reference)
    assert len(table) == MULTI_POINTS
    assert table["point.index"].tolist() == list(range(MULTI_POINTS))
    assert sorted(table["point.hash"]) == [p.name for p in point_dirs(reference)]
    assert all(is_complete(p) for p in point_dirs(reference))
    assert not [p for p in (reference / "points").iterdir() if p.name.startswith(".")]
    # The folder is named by the resolved config's hash, which the run records too.
    assert (table["point.hash"] == table["provenance.config_hash"]).all()
    # Scene outermost, then the product, then the seed.
    first = table.iloc[:5][["scene", "config.cache.capacity_quads", "seed"]]
    assert first.values.tolist() == [
        ["static_in_focus", 16, 1],
        ["static_in_focus", 16, 2],
        ["static_in_focus", 256, 1],
        ["static_in_focus", 256, 2],
        ["motion_only", 16, 1],
    ]
    assert table["scene"].iloc[-1] == "defocus"
    for column in (
        "shading.rate",
        "cache.hit_rate",
        "frame.samples",
        "provenance.host",
        "sim.wall_seconds",
    ):
        assert column in table.columns
    assert (table["frame.samples"] == 320 * 180 * 4).all()
    point = json.loads((reference / "points" / table["point.hash"][3] / "point.json").read_text())
    assert point["index"] == 3 and point["seed"] == 2
    assert point["values"] == {"cache.capacity_quads": 256}
    csv = results.load(reference / "results.csv")
    assert list(csv.columns) == list(table.columns) and len(csv) == MULTI_POINTS
    counts = manifest(reference)["counts"]
    assert counts == {"points": 12, "ran": 12, "already_done": 0, "failed": 0}


def test_running_again_runs_nothing(reference: Path, multi_file: Path, env: dict[str, str]) -> None:
    before = {p.name: (p / "stats.json").stat().st_mtime_ns for p in point_dirs(reference)}
    table = results.load(reference)
    proc = sweep(multi_file, "--out", reference, env=env)
    assert proc.returncode == 0, proc.stderr
    assert "12 already done" in proc.stderr
    assert {p.name: (p / "stats.json").stat().st_mtime_ns for p in point_dirs(reference)} == before
    pandas.testing.assert_frame_equal(results.load(reference), table)


def test_resume_after_sigkill_runs_each_point_once(
    reference: Path, multi_file: Path, env: dict[str, str], tmp_path: Path
) -> None:
    out = tmp_path / "killed"
    with (tmp_path / "log").open("w") as log:
        proc = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "blursim",
                "sweep",
                str(multi_file),
                "--jobs",
                "2",
                "--out",
                str(out),
            ],
            stdout=log,
            stderr=log,
            env=env,
        )
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None:
            if (out / "points").is_dir() and len(
                [p for p in point_dirs(out) if is_complete(p)]
            ) >= 2:
                break
            time.sleep(0.01)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
    assert proc.returncode == -signal.SIGKILL
    time.sleep(0.2)  # anything the dead sweep left running would show up now
    survivors = point_dirs(out)
    # No half-written point under its final name: what looks finished is finished.
    assert all(is_complete(p) for p in survivors)
    assert 2 <= len(survivors) < MULTI_POINTS, "the sweep finished before it was killed"
    assert not (out / "results.parquet").exists()
    stamps = {p.name: (p / "stats.json").stat() for p in survivors}

    resumed = sweep(multi_file, "--jobs", "2", "--out", out, env=env)
    assert resumed.returncode == 0, resumed.stderr
    statuses = {p["hash"]: p["status"] for p in manifest(out)["points"]}
    assert {h for h, s in statuses.items() if s == "done"} == set(stamps)
    assert sum(s == "ok" for s in statuses.values()) == MULTI_POINTS - len(stamps)
    for name, before in stamps.items():  # never run again
        after = (out / "points" / name / "stats.json").stat()
        assert (after.st_ino, after.st_mtime_ns) == (before.st_ino, before.st_mtime_ns)
    # Every point present exactly once, nothing temporary left.
    assert sorted(os.listdir(out / "points")) == sorted(statuses)
    table = results.load(out)
    assert table["point.index"].tolist() == list(range(MULTI_POINTS))
    pandas.testing.assert_frame_equal(comparable(table), comparable(results.load(reference)))


def test_dask_local_cluster_gives_the_local_pools_table(
    reference: Path, multi_file: Path, env: dict[str, str], tmp_path: Path
) -> None:
    out = tmp_path / "dask"
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "blursim",
            "sweep",
            str(multi_file),
            "--dask-local",
            "2",
            "--out",
            str(out),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    _, err = proc.communicate(timeout=180)
    assert proc.returncode == 0, err
    assert "Dask LocalCluster of 2 workers" in err
    workers = {p["worker"].rsplit(":", 1)[1] for p in manifest(out)["points"]}
    assert str(proc.pid) not in workers and 1 <= len(workers) <= 2
    pandas.testing.assert_frame_equal(
        comparable(results.load(out)), comparable(results.load(reference))
    )


def test_an_invalid_override_fails_its_point_and_the_rest_complete(
    tmp_path: Path, env: dict[str, str]
) -> None:
    spec = tmp_path / "bad_value.yaml"
    spec.write_text(f"base: {QUICK}\n{TINY_SET}\naxes:\n  cache.capacity_quads: [16, 0, 64]\n")
    out = tmp_path / "out"
    proc = sweep(spec, "--jobs", "2", "--out", out, env=env)
    assert proc.returncode == 2, proc.stderr  # the failed point's code: a configuration error
    assert "point 1 (cache.capacity_quads=0): exit code 2 (usage or configuration error)" in (
        proc.stderr
    )
    failed = manifest(out)["points"][1]
    assert failed["status"] == "failed" and failed["exit_code"] == 2 and failed["hash"] is None
    assert "cache.capacity_quads" in failed["stderr_tail"]
    table = results.load(out)
    assert table["config.cache.capacity_quads"].tolist() == [16, 64]
    assert len(point_dirs(out)) == 2


def test_a_run_that_fails_is_recorded_and_retried_on_resume(
    tmp_path: Path, env: dict[str, str], real_blursim: Path
) -> None:
    broken = tmp_path / "broken.btrace"
    broken.write_bytes(b"not a trace" * 10)
    spec = tmp_path / "bad_trace.yaml"
    spec.write_text(
        f"base: {QUICK}\n{TINY_SET}\n"
        f"scenes: [{TEST_SCENES / 'static_in_focus.yaml'}, broken.btrace]\n"
        f"seeds: [1, 2]\n"
    )
    out = tmp_path / "out"
    proc = sweep(spec, "--jobs", "2", "--out", out, env=env)
    assert proc.returncode == 3, proc.stderr  # bad input data
    points = manifest(out)["points"]
    assert [p["status"] for p in points] == ["ok", "ok", "failed", "failed"]
    assert points[2]["exit_code"] == 3 and "broken.btrace" in points[2]["stderr_tail"]
    assert points[2]["hash"] and not (out / "points" / points[2]["hash"]).exists()
    assert sorted(os.listdir(out / "points")) == sorted([points[0]["hash"], points[1]["hash"]])
    assert len(results.load(out)) == 2

    subprocess.run(
        [
            str(real_blursim),
            "trace",
            "build",
            str(TEST_SCENES / "static_in_focus.yaml"),
            "--out",
            str(broken),
        ],
        check=True,
        capture_output=True,
    )
    again = sweep(spec, "--jobs", "2", "--out", out, env=env)
    assert again.returncode == 0, again.stderr
    assert [p["status"] for p in manifest(out)["points"]] == ["done", "done", "ok", "ok"]
    table = results.load(out)
    assert table["scene"].tolist() == ["static_in_focus"] * 2 + ["broken"] * 2


def test_dry_run_resolves_and_lists_without_running(tmp_path: Path, env: dict[str, str]) -> None:
    spec = tmp_path / "dry.yaml"
    spec.write_text(f"base: {QUICK}\n{TINY_SET}\naxes: {{cache.capacity_quads: [16, 0]}}\n")
    out = tmp_path / "out"
    proc = sweep(spec, "--dry-run", "--out", out, env=env)
    assert proc.returncode == 2
    lines = proc.stdout.splitlines()
    assert any(line.split()[:3] == ["0", line.split()[1], "to"] for line in lines)
    assert any("invalid (exit 2)" in line for line in lines)
    assert not out.exists()


def test_the_example_sweep_is_valid(env: dict[str, str]) -> None:
    proc = sweep(EXAMPLE, "--dry-run", env=env)
    assert proc.returncode == 0, proc.stderr
    assert "11 points" in proc.stdout
    assert proc.stdout.count("to run") + proc.stdout.count(" done ") == 11
    rows = [line.split() for line in proc.stdout.splitlines() if " courtyard " in line]
    capacities = [row[row.index("courtyard") + 2] for row in rows]
    assert capacities == [str(2**k) for k in range(4, 15)]


def test_usage_and_sweep_file_errors_exit_2(tmp_path: Path, env: dict[str, str]) -> None:
    spec = tmp_path / "typo.yaml"
    spec.write_text(f"base: {QUICK}\naxes:\n  cache.capacty_quads: [16]\n")
    proc = sweep(spec, env=env)
    assert proc.returncode == 2
    assert f"{spec}:3:3: unknown config key `cache.capacty_quads`" in proc.stderr
    assert "did you mean `cache.capacity_quads`?" in proc.stderr
    proc = sweep(spec, "--jobs", "2", "--dask-local", "2", env=env)
    assert proc.returncode == 2 and "--jobs" in proc.stderr
    proc = sweep(spec, "--scheduler", "tcp://127.0.0.1:1", "--dask-local", "2", env=env)
    assert proc.returncode == 2 and "not allowed with" in proc.stderr


def test_a_second_sweep_into_a_busy_folder_is_refused(tmp_path: Path, env: dict[str, str]) -> None:
    spec = tmp_path / "s.yaml"
    spec.write_text(f"base: {QUICK}\n{TINY_SET}\n")
    out = tmp_path / "out"
    out.mkdir()
    with (out / ".sweep.lock").open("a+") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        proc = sweep(spec, "--out", out, env=env)
    assert proc.returncode == 1
    assert "another sweep is writing to" in proc.stderr
    assert not (out / "points").exists()


def test_complete_files_are_what_a_run_and_the_sweep_write(reference: Path) -> None:
    folder = point_dirs(reference)[0]
    assert set(COMPLETE_FILES) <= {p.name for p in folder.iterdir()}
    assert (folder / "image.exr").is_file()
