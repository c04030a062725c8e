"""Sweeps under faults: a point's process killed or hung, a Dask worker killed mid-point, a full
disk, two sweeps on one folder, damaged point folders. After each, running the sweep again
finishes it with every finished point kept and no point counted twice.

The points are real runs (BLURSIM_BIN) of a tiny frame; the faults come from a wrapper that
stands in for the binary and, for the point of seed 2 only, misbehaves before it would exec the
real one: it kills itself, hangs, or kills the Dask worker that started it. A marker file makes
it misbehave once, so the rerun after the fault meets a healthy simulator.
"""

from __future__ import annotations

import io
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas
import pytest

from blursim import cli, results
from blursim.sweep_exec import SweepBusyError, SweepOutputError, run_sweep
from blursim.sweep_point import is_complete, point_problem
from conftest import write_executable

REPO = Path(__file__).resolve().parents[2]
QUICK = REPO / "configs" / "quick.yaml"

WRAPPER = """#!{python}
# blursim with one faulty point (the run of seed 2), driven by FAULT and FAULT_MARKER.
import os, signal, sys, time
real, args = {real!r}, sys.argv[1:]
fault, marker = os.environ.get("FAULT", ""), os.environ.get("FAULT_MARKER", "")
if fault and args[:1] == ["run"] and "seed=2" in args and not (marker and os.path.exists(marker)):
    if marker and not os.environ.get("FAULT_ALWAYS"):
        open(marker, "w").close()
    if fault == "sigkill":
        os.kill(os.getpid(), signal.SIGKILL)
    elif fault == "kill_worker":
        os.kill(os.getppid(), signal.SIGKILL)
    time.sleep(600)  # "hang", and what the others do until their signal arrives
os.execv(real, [real, *args])
"""


def spec_file(folder: Path, seeds: int = 3) -> Path:
    path = folder / "sweep.yaml"
    path.write_text(
        f"name: faults\nbase: {QUICK}\n"
        f"set: {{frame.width: 64, frame.height: 36, frame.spp: 1}}\n"
        f"seeds: {seeds}\n"
    )
    return path


@pytest.fixture
def wrapper(tmp_path: Path, real_blursim: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    exe = write_executable(
        tmp_path / "blursim-faulty", WRAPPER.format(python=sys.executable, real=str(real_blursim))
    )
    monkeypatch.setenv("BLURSIM_BIN", str(exe))
    monkeypatch.setenv("FAULT_MARKER", str(tmp_path / "fault-happened"))
    monkeypatch.delenv("FAULT", raising=False)
    monkeypatch.delenv("FAULT_ALWAYS", raising=False)
    return exe


def sweep(spec: Path, out: Path, **kwargs):
    log = io.StringIO()
    result = run_sweep(spec, out=out, stream=log, progress=True, jobs=2, **kwargs)
    return result, log.getvalue()


def manifest(out: Path) -> dict:
    return json.loads((out / "sweep.json").read_text())


def finished(out: Path) -> dict[str, os.stat_result]:
    """The finished point folders by name, with their stats.json's stat (to see reruns)."""
    points = out / "points"
    return {
        p.name: (p / "stats.json").stat()
        for p in points.iterdir()
        if not p.name.startswith(".") and is_complete(p)
    }


def assert_resumed(out: Path, spec: Path, points: int, kept: dict[str, os.stat_result]) -> None:
    """Run the sweep again: it finishes, reruns no kept point, and lists each point once."""
    result, log = sweep(spec, out)
    assert result.exit_code == 0, log
    statuses = {p["hash"]: p["status"] for p in manifest(out)["points"]}
    assert set(kept) <= {h for h, s in statuses.items() if s == "done"}
    for name, before in kept.items():
        after = (out / "points" / name / "stats.json").stat()
        assert (after.st_ino, after.st_mtime_ns) == (before.st_ino, before.st_mtime_ns), name
    assert sorted(os.listdir(out / "points")) == sorted(statuses)  # nothing temporary left
    table = results.load(out)
    assert table["point.index"].tolist() == list(range(points))
    assert table["point.hash"].is_unique and len(table) == points


def test_a_killed_point_fails_clearly_and_the_rerun_runs_only_it(
    wrapper: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    spec, out = spec_file(tmp_path), tmp_path / "out"
    monkeypatch.setenv("FAULT", "sigkill")
    result, log = sweep(spec, out)
    assert result.exit_code == 1
    points = manifest(out)["points"]
    assert [p["status"] for p in points] == ["ok", "failed", "ok"]
    assert points[1]["exit_code"] == -signal.SIGKILL
    assert points[1]["meaning"] == "killed by signal 9 (SIGKILL)"
    assert "killed by SIGKILL" in points[1]["stderr_tail"]
    assert "re-runs it" in points[1]["stderr_tail"]
    assert not (out / "points" / points[1]["hash"]).exists()
    assert len(results.load(out)) == 2
    assert_resumed(out, spec, 3, finished(out))


def test_a_hung_point_is_killed_at_the_point_timeout(
    wrapper: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture
) -> None:
    spec, out = spec_file(tmp_path), tmp_path / "out"
    monkeypatch.setenv("FAULT", "hang")
    start = time.monotonic()
    code = cli.main(["sweep", str(spec), "--out", str(out), "--point-timeout", "1.5"])
    assert time.monotonic() - start < 30
    err = capsys.readouterr().err
    assert code == 1, err
    assert "point 1 (seed=2): exit code None (did not finish)" in err
    points = manifest(out)["points"]
    assert [p["status"] for p in points] == ["ok", "failed", "ok"]
    assert "killed after the point's 1.5 s timeout" in points[1]["stderr_tail"]
    assert_resumed(out, spec, 3, finished(out))
    with pytest.raises(SystemExit) as exit_info:  # argparse: a usage error
        cli.main(["sweep", str(spec), "--point-timeout", "0"])
    assert exit_info.value.code == 2


def test_a_dask_worker_killed_mid_point_is_retried_elsewhere(
    wrapper: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    pytest.importorskip("distributed")
    spec, out = spec_file(tmp_path), tmp_path / "out"
    monkeypatch.setenv("FAULT", "kill_worker")
    log = io.StringIO()
    result = run_sweep(spec, out=out, dask_local=2, stream=log)
    assert Path(os.environ["FAULT_MARKER"]).exists(), "no worker was killed"
    # The scheduler gave the lost worker's point to another worker, which finished it.
    assert result.exit_code == 0, log.getvalue()
    assert [p["status"] for p in manifest(out)["points"]] == ["ok", "ok", "ok"]
    assert len(results.load(out)) == 3
    assert_resumed(out, spec, 3, finished(out))


def test_a_point_whose_every_worker_dies_fails_and_reruns(
    wrapper: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    pytest.importorskip("distributed")
    import dask

    spec, out = spec_file(tmp_path), tmp_path / "out"
    monkeypatch.setenv("FAULT", "kill_worker")
    monkeypatch.setenv("FAULT_ALWAYS", "1")
    log = io.StringIO()
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
        result = run_sweep(spec, out=out, dask_local=2, stream=log)
    assert result.exit_code == 1, log.getvalue()
    points = manifest(out)["points"]
    assert [p["status"] for p in points] == ["ok", "failed", "ok"]
    assert "KilledWorker" in points[1]["stderr_tail"]
    assert "running the sweep again re-runs it" in points[1]["stderr_tail"]
    monkeypatch.delenv("FAULT")
    assert_resumed(out, spec, 3, finished(out))


@pytest.fixture
def small_disk(tmp_path: Path):
    """A 192 KiB tmpfs (root only; skipped where mounting is not allowed)."""
    disk = tmp_path / "disk"
    disk.mkdir()
    mount = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", "size=192k", "tmpfs", str(disk)],
        capture_output=True,
        text=True,
        check=False,
    )
    if mount.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {mount.stderr.strip()}")
    try:
        yield disk
    finally:
        subprocess.run(["umount", "-l", str(disk)], check=False)


def test_a_full_disk_fails_clearly_and_keeps_no_partial_point(
    wrapper: Path, tmp_path: Path, small_disk: Path
) -> None:
    spec, out = spec_file(tmp_path, seeds=8), small_disk / "out"
    try:
        result, log = sweep(spec, out)
        code, message = result.exit_code, log + "".join(o.stderr_tail for o in result.failed)
    except SweepOutputError as exc:  # the table or manifest did not fit either
        code, message = exc.exit_status, str(exc)
    print(message)
    assert code != 0
    assert "No space left on device" in message or "no space left" in message, message
    kept = finished(out)
    assert len(kept) < 8, "the disk was not full"
    # whatever is under a point's name is a whole point; nothing half-written is left
    assert all(point_problem(p) is None for p in (out / "points").iterdir())
    subprocess.run(["mount", "-o", "remount,size=16m", str(small_disk)], check=True)
    assert_resumed(out, spec, 8, kept)


def test_a_second_sweep_on_the_same_folder_is_refused(
    wrapper: Path, tmp_path: Path, real_blursim: Path
) -> None:
    spec, out = spec_file(tmp_path), tmp_path / "out"
    env = {**os.environ, "FAULT": "hang", "FAULT_ALWAYS": "1"}
    first = subprocess.Popen(
        [sys.executable, "-m", "blursim", "sweep", str(spec), "--out", str(out)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        env=env,
    )
    try:
        deadline = time.monotonic() + 60
        # the healthy points are finished while the hung one holds the sweep (and its lock)
        while not (out / "points").is_dir() or len(finished(out)) < 2:
            assert time.monotonic() < deadline and first.poll() is None, "first sweep never ran"
            time.sleep(0.05)
        with pytest.raises(SweepBusyError, match=f"another sweep is writing to {out}"):
            run_sweep(spec, out=out, progress=False)
        second = subprocess.run(
            [sys.executable, "-m", "blursim", "sweep", str(spec), "--out", str(out)],
            capture_output=True,
            text=True,
            env={**os.environ, "BLURSIM_BIN": str(real_blursim)},
            check=False,
        )
        assert second.returncode == 1
        assert "another sweep is writing to" in second.stderr
        assert "give --out another folder" in second.stderr
    finally:
        first.send_signal(signal.SIGKILL)  # its simulators die with it (PR_SET_PDEATHSIG)
        first.wait()
    kept = finished(out)
    assert len(kept) == 2  # the two healthy points of the first sweep
    assert_resumed(out, spec, 3, kept)


def test_damaged_point_folders_are_not_trusted_and_run_again(wrapper: Path, tmp_path: Path) -> None:
    spec, out = spec_file(tmp_path, seeds=5), tmp_path / "out"
    result, _ = sweep(spec, out)
    assert result.exit_code == 0
    reference = results.drop_volatile(results.load(out)).reset_index(drop=True)
    hashes = [p["hash"] for p in manifest(out)["points"]]
    folders = [out / "points" / h for h in hashes]
    stats = folders[0] / "stats.json"
    stats.write_bytes(stats.read_bytes()[: stats.stat().st_size // 2])  # cut off
    (folders[1] / "stats.csv").unlink()  # a file lost
    (folders[2] / "image.exr").unlink()  # an output its config asks for, lost
    (folders[3] / "point.json").write_text("{")  # the sweep's own file cut off
    for folder in folders[:4]:
        assert not is_complete(folder) and point_problem(folder)
    kept = {hashes[4]: (folders[4] / "stats.json").stat()}

    result, log = sweep(spec, out)
    assert result.exit_code == 0, log
    assert log.count("is not trusted") == 4
    assert "stats.json is cut off" in log and "missing stats.csv" in log
    assert "missing or empty image.exr" in log
    assert [p["status"] for p in manifest(out)["points"]] == ["ok"] * 4 + ["done"]
    table = results.drop_volatile(results.load(out)).reset_index(drop=True)
    pandas.testing.assert_frame_equal(table, reference)
    assert_resumed(out, spec, 5, {**kept, **finished(out)})
