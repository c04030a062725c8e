"""Running one point of a sweep, on whatever machine executes it (a local thread or a Dask worker).

A point's outputs live in ``points/<hash>/``, named by the hash of its resolved config. They are
first written to ``points/.tmp-<hash>-<token>/`` and renamed into place only after ``blursim
run`` succeeded and ``point.json`` was added, so a folder under its final name always holds a
finished run: a killed sweep leaves at most a ``.tmp-*`` folder, which the next run removes.
The token keeps two attempts at one point (an orphan of a killed sweep, a resumed sweep) from
writing into the same folder; whichever renames first wins and the other discards its copy.

Everything a worker needs is in the PointTask, and run_task never raises for a failing run
(it returns the exit code and stderr tail), so the pool that calls it needs no error handling
of its own. A task with variants (points that differ only in their caches) runs them all from
one rasterization (run_group).
"""

from __future__ import annotations

import ctypes
import dataclasses
import errno
import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from blursim.errors import exit_meaning, format_command, stderr_tail
from blursim.strict_yaml import Loader as FastLoader

POINTS_DIR = "points"
TMP_PREFIX = ".tmp-"
POINT_JSON = "point.json"
# What a finished point folder holds whatever its config asks for (images are optional).
COMPLETE_FILES = ("config.resolved.yaml", "stats.csv", "stats.json", POINT_JSON)

OK, DONE, FAILED = "ok", "done", "failed"


@dataclass(frozen=True)
class PointTask:
    """One ``blursim run`` to make: everything is absolute so any worker can run it."""

    index: int
    hash: str
    binary: str
    config: str
    sets: tuple[str, ...]
    cwd: str
    points_dir: str
    meta: dict[str, Any] = field(default_factory=dict)
    timeout: float | None = None  # seconds; a point still running then is killed and failed
    threads: int = 1  # blursim run --threads: the pool's share of the cores per point
    strict: bool = False  # blursim run --strict: a key that has no effect fails the point
    # blursim run --image-compression: a sweep's images are read back by its comparisons at once,
    # and ZIP took 0.1 s a 640x360 frame to save a third of it.
    image_compression: str = "none"
    # Points shaded alongside this one from its rasterization (blursim run --variants): they
    # differ from it only in their caches and shading (sweep_exec.group_variants).
    variants: tuple[PointTask, ...] = ()

    @property
    def final_dir(self) -> Path:
        return Path(self.points_dir) / self.hash


@dataclass(frozen=True)
class Outcome:
    """What became of one point: ``ok`` (run now), ``done`` (finished before) or ``failed``."""

    index: int
    hash: str | None
    status: str
    exit_code: int | None = None
    stderr_tail: str = ""
    seconds: float = 0.0
    command: str = ""
    worker: str = ""  # host:pid of the process that ran the point

    @property
    def meaning(self) -> str:
        return "ok" if self.status != FAILED else exit_meaning(self.exit_code)


# Optional outputs a finished run has when its resolved config asks for them (frame 0's names).
OPTIONAL_OUTPUTS = (
    ("output.image", "image.exr"),
    ("output.heatmap", "shading_heatmap.exr"),
    ("output.sample_count_map", "sample_counts.exr"),
    ("output.cache_trace", "cache_trace.csv"),
)


def _resolved_flag(resolved: Any, key: str) -> bool:
    node = resolved
    for part in key.split("."):
        node = node.get(part) if isinstance(node, dict) else None
    return node is True


def point_problem(folder: Path) -> str | None:
    """Why ``folder`` (``points/<hash>/``) is not a finished point to trust, or None.

    A folder under its final name was complete when it was renamed there, so a problem means it
    was damaged since (a file deleted, cut off or overwritten, a copy gone wrong): the sweep
    re-runs such a point rather than table what it holds."""
    missing = [name for name in COMPLETE_FILES if not (folder / name).is_file()]
    if missing:
        return f"missing {', '.join(missing)}"
    try:
        stats = json.loads((folder / "stats.json").read_text(encoding="utf-8"))
        got = stats["provenance"]["config_hash"]
        if not isinstance(stats.get("stats"), dict):
            raise KeyError("stats")
    except (OSError, ValueError, KeyError, TypeError) as exc:
        return f"stats.json is cut off or not a run's statistics ({type(exc).__name__}: {exc})"
    if got != folder.name:
        return f"stats.json belongs to config {got}, not to this folder's {folder.name}"
    try:
        if not isinstance(json.loads((folder / POINT_JSON).read_text(encoding="utf-8")), dict):
            raise ValueError("not a mapping")
        # libyaml's safe loader where present: this runs for every point a sweep looks at.
        resolved = yaml.load(
            (folder / "config.resolved.yaml").read_text(encoding="utf-8"), Loader=FastLoader
        )
        if not isinstance(resolved, dict):
            raise ValueError("config.resolved.yaml is not a mapping")
    except (OSError, ValueError, yaml.YAMLError) as exc:
        return f"point.json or config.resolved.yaml is cut off ({type(exc).__name__}: {exc})"
    if (folder / "stats.csv").stat().st_size == 0:
        return "stats.csv is empty"
    wanted = [name for key, name in OPTIONAL_OUTPUTS if _resolved_flag(resolved, key)]
    if _resolved_flag(resolved, "timing.timeline") and (
        isinstance(resolved.get("timing"), dict) and resolved["timing"].get("mode") == "cycle"
    ):
        wanted.append("timeline.json")
    lost = [n for n in wanted if not (folder / n).is_file() or (folder / n).stat().st_size == 0]
    if lost:
        return f"missing or empty {', '.join(lost)}, which its config asks for"
    return None


def is_complete(folder: Path) -> bool:
    """Whether ``folder`` holds a finished point to trust (every file a run and the sweep
    write, each whole: see point_problem)."""
    try:
        return point_problem(folder) is None
    except OSError:
        return False


def discard(folder: Path) -> None:
    """Remove an untrusted point folder: renamed to a ``.tmp-*`` name first, so a kill during
    the removal leaves only what the next sweep cleans up."""
    doomed = folder.with_name(f"{TMP_PREFIX}{folder.name}-untrusted-{secrets.token_hex(3)}")
    os.rename(folder, doomed)
    shutil.rmtree(doomed, ignore_errors=True)


def remove_stale_temporaries(points_dir: Path) -> int:
    """Delete ``.tmp-*`` folders left by a killed sweep; only call with the sweep lock held."""
    removed = 0
    if points_dir.is_dir():
        for entry in points_dir.iterdir():
            if entry.name.startswith(TMP_PREFIX) and entry.is_dir():
                shutil.rmtree(entry, ignore_errors=True)
                removed += 1
    return removed


# Running children, so an interrupted local sweep can stop them rather than wait for them.
_running: set[subprocess.Popen[str]] = set()
_running_lock = threading.Lock()


def terminate_running() -> None:
    """Send SIGTERM to every blursim this process started that is still running."""
    with _running_lock:
        for proc in list(_running):
            if proc.poll() is None:
                proc.terminate()


def _die_with_parent() -> Callable[[], None] | None:
    """On Linux, a pre-exec hook that makes the child get SIGKILL when its parent dies, so a
    sweep killed with SIGKILL does not leave simulator processes finishing points behind it."""
    if not sys.platform.startswith("linux"):
        return None
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        prctl = libc.prctl
    except (OSError, AttributeError):
        return None
    parent = os.getpid()
    pr_set_pdeathsig = 1

    def hook() -> None:
        prctl(pr_set_pdeathsig, int(signal.SIGKILL), 0, 0, 0)
        if os.getppid() != parent:  # the parent died before the hook ran
            os._exit(1)

    return hook


def _run(command: list[str], cwd: str, timeout: float | None) -> tuple[int | None, str]:
    """Run one blursim process; the exit code (None on timeout) and its stderr."""
    proc = subprocess.Popen(
        command,
        cwd=cwd,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        errors="replace",
        preexec_fn=_die_with_parent(),
    )
    with _running_lock:
        _running.add(proc)
    try:
        _, err = proc.communicate(timeout=timeout)
        return proc.returncode, err
    except subprocess.TimeoutExpired:
        proc.kill()
        _, err = proc.communicate()
        return None, (err or "") + f"\nsweep: killed after the point's {timeout:g} s timeout"
    finally:
        with _running_lock:
            _running.discard(proc)


def _publish(tmp: Path, final: Path) -> None:
    """Rename ``tmp`` to ``final`` atomically; keep an existing finished ``final``."""
    try:
        os.rename(tmp, final)
        return
    except OSError as exc:
        if exc.errno not in (errno.EEXIST, errno.ENOTEMPTY):
            raise
    if is_complete(final):  # another attempt finished first: its outputs are the same
        shutil.rmtree(tmp, ignore_errors=True)
        return
    stale = final.with_name(f"{TMP_PREFIX}{final.name}-stale-{secrets.token_hex(3)}")
    os.rename(final, stale)
    shutil.rmtree(stale, ignore_errors=True)
    os.rename(tmp, final)


def _check_outputs(tmp: Path, want_hash: str) -> str | None:
    """Why the run's folder is not a finished run of the config we resolved, or None."""
    missing = [n for n in COMPLETE_FILES if n != POINT_JSON and not (tmp / n).is_file()]
    if missing:
        return f"blursim exited 0 but did not write {', '.join(missing)}"
    try:
        got = json.loads((tmp / "stats.json").read_text(encoding="utf-8"))["provenance"][
            "config_hash"
        ]
    except (OSError, ValueError, KeyError, TypeError) as exc:
        return f"stats.json has no provenance.config_hash ({exc})"
    if got != want_hash:
        return (
            f"blursim ran a config with hash {got}, but `config check` resolved this point "
            f"to {want_hash} when the sweep started: the simulator (its config keys or "
            f"defaults) changed during the sweep; run the sweep again into a new --out"
        )
    return None


def _killed_message(signum: int) -> str:
    try:
        name = signal.Signals(signum).name
    except ValueError:
        name = f"signal {signum}"
    return (
        f"sweep: blursim was killed by {name} (signal {signum}) before it finished"
        f"{' (the kernel kills with SIGKILL when memory runs out)' if name == 'SIGKILL' else ''}; "
        f"nothing of the point was kept, and running the sweep again re-runs it"
    )


def os_error_message(exc: OSError, where: Path) -> str:
    """A failure of the machine (a full disk, a lost mount) while making a point, for people."""
    if exc.errno in (errno.ENOSPC, errno.EDQUOT):
        return (
            f"sweep: no space left on the device of {where} ({exc}); nothing of the point was "
            f"kept: free some space (or give --out another disk) and run the sweep again, "
            f"which keeps every finished point"
        )
    return f"sweep: {exc}"


def _worker() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def run_task(task: PointTask) -> list[Outcome]:
    """The outcomes of a task: its point's, then its variants' (run_group)."""
    return run_group(task) if task.variants else [run_point(task)]


def _command(task: PointTask, out: Path) -> list[str]:
    command = [task.binary, "run", task.config]
    for assignment in task.sets:
        command += ["--set", assignment]
    command += ["--image-compression", task.image_compression]
    command += ["--out", str(out), "--quiet", "--threads", str(task.threads)]
    if task.strict:
        command.append("--strict")
    return command


def run_group(task: PointTask) -> list[Outcome]:
    """Run a point and its variants as one ``blursim run --variants``: each point's folder is
    made and published as run_point makes one, so the group is atomic point by point. Points
    finished before are skipped; a failing run fails every point it was making. The group may
    run for the sum of its points' timeouts. Never raises for a failing run."""
    start = time.monotonic()
    worker = _worker()
    members = (task, *task.variants)
    outcomes = [Outcome(m.index, m.hash, DONE) for m in members if is_complete(m.final_dir)]
    todo = [dataclasses.replace(m, variants=()) for m in members if not is_complete(m.final_dir)]
    if len(todo) <= 1:
        return outcomes + [run_point(m) for m in todo]
    points_dir = Path(task.points_dir)
    token = secrets.token_hex(4)
    tmps = [points_dir / f"{TMP_PREFIX}{m.hash}-{token}" for m in todo]
    group_dir = points_dir / f"{TMP_PREFIX}group-{token}"
    command = _command(todo[0], tmps[0]) + ["--variants", str(group_dir / "variants.json")]
    shown = format_command(command)
    timeout = None if task.timeout is None else task.timeout * len(todo)

    def failed_all(code: int | None, message: str) -> list[Outcome]:
        seconds = time.monotonic() - start
        return outcomes + [
            Outcome(m.index, m.hash, FAILED, code, message, seconds, shown, worker) for m in todo
        ]

    try:
        group_dir.mkdir(parents=True, exist_ok=True)
        variants = [
            {"out": str(tmp), "set": list(m.sets)}
            for m, tmp in zip(todo[1:], tmps[1:], strict=True)
        ]
        (group_dir / "variants.json").write_text(json.dumps(variants), encoding="utf-8")
        code, err = _run(command, task.cwd, timeout)
        if code is not None and code < 0:
            err += "\n" + _killed_message(-code)
        if code != 0:
            return failed_all(code, stderr_tail(err))
        seconds = time.monotonic() - start
        for m, tmp in zip(todo, tmps, strict=True):
            problem = _check_outputs(tmp, m.hash)
            if problem is not None:
                failed = Outcome(m.index, m.hash, FAILED, 1, problem, seconds, shown, worker)
                outcomes.append(failed)
                continue
            (tmp / POINT_JSON).write_text(json.dumps(m.meta, indent=2) + "\n", encoding="utf-8")
            _publish(tmp, m.final_dir)
            outcomes.append(Outcome(m.index, m.hash, OK, 0, "", seconds, shown, worker))
        return outcomes
    except OSError as exc:
        done = {o.index for o in outcomes}
        message = os_error_message(exc, points_dir)
        seconds = time.monotonic() - start
        return outcomes + [
            Outcome(m.index, m.hash, FAILED, None, message, seconds, shown, worker)
            for m in todo
            if m.index not in done
        ]
    finally:
        for tmp in (*tmps, group_dir):
            if tmp.exists():
                shutil.rmtree(tmp, ignore_errors=True)


def run_point(task: PointTask) -> Outcome:
    """Run one point unless it is finished already; never raises for a failing run."""
    start = time.monotonic()
    worker = _worker()
    final = task.final_dir
    if is_complete(final):
        return Outcome(task.index, task.hash, DONE)
    tmp = Path(task.points_dir) / f"{TMP_PREFIX}{task.hash}-{secrets.token_hex(4)}"
    command = _command(task, tmp)
    shown = format_command(command)
    try:
        Path(task.points_dir).mkdir(parents=True, exist_ok=True)
        code, err = _run(command, task.cwd, task.timeout)
        seconds = time.monotonic() - start
        if code is not None and code < 0:
            err += "\n" + _killed_message(-code)
        if code != 0:
            return Outcome(
                task.index, task.hash, FAILED, code, stderr_tail(err), seconds, shown, worker
            )
        problem = _check_outputs(tmp, task.hash)
        if problem is not None:
            return Outcome(task.index, task.hash, FAILED, 1, problem, seconds, shown, worker)
        (tmp / POINT_JSON).write_text(json.dumps(task.meta, indent=2) + "\n", encoding="utf-8")
        _publish(tmp, final)
        return Outcome(task.index, task.hash, OK, 0, "", time.monotonic() - start, shown, worker)
    except OSError as exc:
        return Outcome(
            task.index,
            task.hash,
            FAILED,
            None,
            os_error_message(exc, Path(task.points_dir)),
            time.monotonic() - start,
            shown,
            worker,
        )
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
