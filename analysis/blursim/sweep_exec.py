"""Running a sweep: resolve every point, skip the finished ones, run the rest, write the table.

1. The sweep file is validated against the config keys ``blursim info`` declares and expanded.
2. Every point is resolved with ``blursim config check --json`` (in parallel); its hash names
   its folder ``points/<hash>/``. A point the simulator rejects (a bad value) is a failed point,
   reported with its exit code and stderr tail; the others go on. Two points that resolve to the
   same config are an error of the sweep file.
3. With the output folder locked against a second sweep, points whose folders are complete are
   counted as done and never run again; a folder under a point's name that is damaged (a file
   missing or cut off, sweep_point.point_problem) is removed and its point run again; the rest
   run on the pool (local or Dask), one ``blursim run`` each (sweep_point.py says how a point is
   made atomic), each killed after ``timeout`` seconds when one is given.
4. ``results.parquet`` and ``results.csv`` get one row per finished point (results.py), and
   ``sweep.json`` every point's status, exit code and stderr tail. The sweep's exit code is 0 if
   every point finished, else the failed points' exit code if they share one, else 1.

Override values and scenes are given relative to the sweep file: the simulator runs with the
sweep file's folder as its working directory.
"""

from __future__ import annotations

import contextlib
import dataclasses
import fcntl
import json
import os
import shutil
import subprocess
import sys
import time
from collections.abc import Iterator, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any, TextIO

from blursim import results, runner
from blursim.atomic import remove_leftovers, write_atomically, write_text_atomically
from blursim.binary import binary_path
from blursim.errors import AnalysisError, BlursimError, ProtocolError, format_command, stderr_tail
from blursim.overrides import set_arguments
from blursim.summary import format_table
from blursim.sweep_point import (
    DONE,
    FAILED,
    OK,
    POINTS_DIR,
    Outcome,
    PointTask,
    discard,
    is_complete,
    point_problem,
    remove_stale_temporaries,
)
from blursim.sweep_pool import DaskPool, LocalPool
from blursim.sweep_progress import Progress, format_duration
from blursim.sweep_spec import Point, SweepSpec, SweepSpecError, load_spec

LOCK_NAME = ".sweep.lock"
MANIFEST = "sweep.json"
SWEEP_COPY = "sweep.yaml"
EXIT_INTERRUPTED = 130

PathLike = str | os.PathLike[str]


class SweepBusyError(AnalysisError, RuntimeError):
    """Another sweep holds the output folder's lock."""


class SweepOutputError(AnalysisError, OSError):
    """The sweep could not write its own files (the table, the manifest): a full disk, a lost
    mount. The finished points are kept; running the sweep again after the fix completes it."""


@dataclass
class PlannedPoint:
    """A point with what the simulator resolved it to, or why it could not."""

    point: Point
    hash: str | None = None
    resolved: dict[str, Any] | None = None
    error: BlursimError | None = None

    def dir(self, out_dir: Path) -> Path | None:
        return None if self.hash is None else out_dir / POINTS_DIR / self.hash

    def rejected(self) -> Outcome:
        """The failed outcome of a point that did not resolve."""
        assert self.error is not None
        return Outcome(
            self.point.index,
            None,
            FAILED,
            self.error.exit_code,
            self.error.stderr_tail,
            0.0,
            format_command(self.error.command),
        )


def _lookup(resolved: dict[str, Any], key: str) -> Any:
    node: Any = resolved
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def table_meta(spec: SweepSpec, planned: PlannedPoint) -> dict[str, Any]:
    """The point columns of a results row: index, hash, scene, seed and each swept key."""
    assert planned.resolved is not None
    point = planned.point
    scene = point.scene.name if point.scene else Path(str(planned.resolved["scene"])).stem
    meta: dict[str, Any] = {"point.index": point.index, "point.hash": planned.hash}
    if spec.point_names:  # named points (README, "Sweeps"): their names, None for the others
        meta["point.name"] = point.name
    meta.update({"scene": scene, "seed": planned.resolved.get("seed")})
    for key in spec.swept_keys:
        meta[f"config.{key}"] = _lookup(planned.resolved, key)
    return meta


def _point_json(spec: SweepSpec, planned: PlannedPoint) -> dict[str, Any]:
    point = planned.point
    return {
        "sweep": spec.name,
        "sweep_file": str(spec.path),
        "index": point.index,
        "hash": planned.hash,
        "name": point.name,
        "values": point.values,
        "scene": point.scene.name if point.scene else None,
        "scene_path": str(point.scene.path) if point.scene else None,
        "seed": point.seed,
        "base": str(spec.base),
        "overrides": point.overrides(),
    }


def _config_check(
    binary: Path, spec: SweepSpec, point: Point, strict: bool = False
) -> PlannedPoint:
    command = [
        str(binary),
        "config",
        "check",
        str(spec.base),
        *set_arguments(point.overrides()),
        "--json",
        *(["--strict"] if strict else []),
    ]
    proc = subprocess.run(
        command,
        cwd=spec.folder,
        capture_output=True,
        text=True,
        stdin=subprocess.DEVNULL,
        check=False,
    )
    if proc.returncode != 0:
        return PlannedPoint(point, error=BlursimError(command, proc.returncode, proc.stderr))
    try:
        data = json.loads(proc.stdout)
        resolved, digest = data["resolved"], data["hash"]
    except (ValueError, KeyError, TypeError) as exc:
        raise ProtocolError(
            command,
            f"`config check --json` printed no resolved config and hash ({exc})",
            proc.stdout,
        ) from None
    if not isinstance(resolved, dict) or not isinstance(digest, str) or not digest:
        raise ProtocolError(
            command, "`config check --json` gave a malformed resolved config or hash", proc.stdout
        )
    return PlannedPoint(point, digest, resolved)


def plan(
    spec_path: PathLike | SweepSpec,
    *,
    binary: PathLike | None = None,
    jobs: int | None = None,
    strict: bool = False,
) -> tuple[SweepSpec, list[PlannedPoint]]:
    """Validate and expand a sweep file and resolve every point (no point is run). A SweepSpec
    (already validated, e.g. a part of a study) is taken as it is. With ``strict``, a point
    that sets a key with no effect is rejected (``config check --strict``)."""
    exe = binary_path(binary)
    if isinstance(spec_path, SweepSpec):
        spec = spec_path
    else:
        spec = load_spec(spec_path, runner.config_key_paths(binary=exe))
    points = spec.expand()
    with ThreadPoolExecutor(max_workers=jobs or os.cpu_count() or 1) as pool:
        planned = list(pool.map(lambda p: _config_check(exe, spec, p, strict), points))
    by_hash: dict[str, PlannedPoint] = {}
    for p in planned:
        if p.hash is None:
            continue
        if p.hash in by_hash:
            first = by_hash[p.hash].point
            raise SweepSpecError(
                f"{spec.path}: points {first.index} ({first.label()}) and {p.point.index} "
                f"({p.point.label()}) resolve to the same config (hash {p.hash}); each point "
                f"must differ from the others"
            )
        by_hash[p.hash] = p
    return spec, planned


def default_out(spec: SweepSpec, out: PathLike | None) -> Path:
    """``out`` as an absolute path, or out/sweeps/<name> under the current folder."""
    return Path(out if out is not None else Path("out") / "sweeps" / spec.name).resolve()


@contextlib.contextmanager
def locked(out_dir: Path) -> Iterator[None]:
    """Hold an exclusive lock on the output folder (released by the kernel if we are killed)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    with (out_dir / LOCK_NAME).open("a+") as handle:
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise SweepBusyError(
                f"another sweep is writing to {out_dir}; wait for it, or give --out another folder"
            ) from None
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


@dataclass
class SweepResult:
    """What a sweep did; ``exit_code`` is what the command exits with."""

    spec: SweepSpec
    out_dir: Path
    planned: list[PlannedPoint]
    outcomes: dict[int, Outcome] = field(default_factory=dict)
    interrupted: bool = False
    table_rows: int = 0
    seconds: float = 0.0

    def count(self, status: str) -> int:
        return sum(1 for o in self.outcomes.values() if o.status == status)

    @property
    def failed(self) -> list[Outcome]:
        return sorted(
            (o for o in self.outcomes.values() if o.status == FAILED), key=lambda o: o.index
        )

    @property
    def exit_code(self) -> int:
        if self.interrupted:
            return EXIT_INTERRUPTED
        codes = {o.exit_code for o in self.failed}
        if not codes:
            return 0
        code = codes.pop() if len(codes) == 1 else None
        return code if code is not None and code > 0 else 1


def _manifest(result: SweepResult) -> dict[str, Any]:
    points = []
    for p in result.planned:
        o = result.outcomes.get(p.point.index)
        entry: dict[str, Any] = {
            "index": p.point.index,
            "hash": p.hash,
            "status": o.status if o else "not run",
            "values": p.point.values,
            "scene": p.point.scene.name if p.point.scene else None,
            "seed": p.point.seed,
            "dir": f"{POINTS_DIR}/{p.hash}" if p.hash else None,
        }
        if o is not None and o.status != DONE:
            entry.update(seconds=round(o.seconds, 3), worker=o.worker)
        if o is not None and o.status == FAILED:
            entry.update(
                exit_code=o.exit_code,
                meaning=o.meaning,
                stderr_tail=o.stderr_tail,
                command=o.command,
            )
        points.append(entry)
    return {
        "sweep": result.spec.name,
        "file": str(result.spec.path),
        "base": str(result.spec.base),
        "finished_utc": datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "seconds": round(result.seconds, 3),
        "counts": {
            "points": len(result.planned),
            "ran": result.count(OK),
            "already_done": result.count(DONE),
            "failed": result.count(FAILED),
        },
        "exit_code": result.exit_code,
        "points": points,
    }


def write_outputs(result: SweepResult) -> None:
    """The results table (finished points) and sweep.json (every point)."""
    rows = [
        results.point_row(table_meta(result.spec, p), p.dir(result.out_dir))
        for p in result.planned
        if p.hash and is_complete(p.dir(result.out_dir))
    ]
    results.write(results.build_table(rows), result.out_dir)
    result.table_rows = len(rows)
    write_text_atomically(result.out_dir / MANIFEST, json.dumps(_manifest(result), indent=2) + "\n")


@contextlib.contextmanager
def _sweep_files(out_dir: Path) -> Iterator[None]:
    """Turn a failure to write the sweep's own files into a SweepOutputError that says what
    was kept and how to finish."""
    try:
        yield
    except OSError as exc:
        if isinstance(exc, AnalysisError):
            raise
        raise SweepOutputError(
            f"cannot write the sweep's files in {out_dir}: {exc}; every finished point is kept "
            f"in {POINTS_DIR}/: free some space (or fix the folder) and run the sweep again"
        ) from exc


def remove_untrusted(result: SweepResult, stream: TextIO | None) -> int:
    """Remove every damaged folder under a planned point's name (only with the lock held), so
    that its point runs again; the number removed."""
    removed = 0
    for p in result.planned:
        folder = p.dir(result.out_dir)
        if folder is None or not folder.exists():
            continue
        problem = point_problem(folder)
        if problem is None:
            continue
        if stream is not None:
            print(
                f"{result.spec.name}: point {p.point.index} ({p.point.label()}): its folder "
                f"{POINTS_DIR}/{p.hash} is not trusted ({problem}); it is removed and the point "
                f"runs again",
                file=stream,
            )
        discard(folder)
        removed += 1
    return removed


def _tasks(
    result: SweepResult,
    exe: Path,
    timeout: float | None,
    strict: bool = False,
    image_compression: str = "none",
) -> list[PointTask]:
    """Record rejected and finished points in ``result``; a task for each of the others."""
    spec, points_dir = result.spec, result.out_dir / POINTS_DIR
    tasks: list[PointTask] = []
    for p in result.planned:
        if p.hash is None:
            result.outcomes[p.point.index] = p.rejected()
        elif is_complete(points_dir / p.hash):
            result.outcomes[p.point.index] = Outcome(p.point.index, p.hash, DONE)
        else:
            tasks.append(
                PointTask(
                    index=p.point.index,
                    hash=p.hash,
                    binary=str(exe),
                    config=str(spec.base),
                    sets=tuple(set_arguments(p.point.overrides())[1::2]),
                    cwd=str(spec.folder),
                    points_dir=str(points_dir),
                    meta=_point_json(spec, p),
                    timeout=timeout,
                    strict=strict,
                    image_compression=image_compression,
                )
            )
    return tasks


# The keys in which runs that share a rasterization may differ (sim/config/shared_raster.hpp).
CACHE_VARIANT_KEYS = ("capacity_quads", "ways", "policy", "across_frames")
SHADING_VARIANT_KEYS = {"shading": ("mode", "ds_spacing"), "aas": None}  # None: the whole group


def _without(resolved: dict[str, Any], groups: dict[str, tuple[str, ...] | None]) -> str:
    """The resolved config without the keys of ``groups`` (None: the whole group), as a key."""
    rest = {k: v for k, v in resolved.items() if k not in groups}
    for group, keys in groups.items():
        values = resolved.get(group)
        if keys is not None and isinstance(values, dict):
            rest[group] = {k: v for k, v in values.items() if k not in keys}
    return json.dumps(rest, sort_keys=True, default=str)


def _cache_group(resolved: dict[str, Any]) -> str | None:
    """What points must share to run as cache variants of one another: their resolved config
    without the cache keys; None for a point that cannot be one (supersample, cycle mode)."""
    if _lookup(resolved, "timing.mode") == "cycle":
        return None
    if _lookup(resolved, "shading.mode") == "supersample":
        return None
    return _without(resolved, {"cache": CACHE_VARIANT_KEYS})


def _raster_group(resolved: dict[str, Any]) -> str | None:
    """What points must share to share a rasterization at all: their resolved config without
    the cache and shading keys; None in cycle mode."""
    if _lookup(resolved, "timing.mode") == "cycle":
        return None
    return _without(resolved, {"cache": CACHE_VARIANT_KEYS, **SHADING_VARIANT_KEYS})


def group_variants(
    tasks: list[PointTask], planned: Sequence[PlannedPoint], jobs: int
) -> list[PointTask]:
    """The tasks gathered into one task each (PointTask.variants) where they can share a
    rasterization, in point order:

    - points that differ only in their caches (a miss curve's capacities), as one group;
    - then the points left alone that differ only in their shading and caches (a blur-regime
      point's DS, AAS and supersampling), at most one supersampled point in each (two would be
      one run). Groups of cache variants are not merged across shadings: each already fills a
      process, and a scene's miss curves in one would leave one core with most of the sweep
      (citadel's four curves took about 30 s each);
    - a group is split in halves while there are fewer tasks than ``jobs``, so that grouping
      never leaves a core idle that the points would use."""
    by_cache: dict[str, list[PointTask]] = {}
    lists: list[list[PointTask]] = []
    for t in tasks:
        resolved = planned[t.index].resolved
        key = _cache_group(resolved) if resolved is not None else None
        if key is None:
            lists.append([t])
        else:
            by_cache.setdefault(key, []).append(t)
    alone = [g for g in lists + list(by_cache.values()) if len(g) == 1]
    lists = [g for g in lists + list(by_cache.values()) if len(g) > 1]
    by_raster: dict[str, list[PointTask]] = {}
    supersampled: set[str] = set()
    for [t] in alone:
        resolved = planned[t.index].resolved
        key = _raster_group(resolved) if resolved is not None else None
        if key is not None and _lookup(resolved, "shading.mode") == "supersample":
            if key in supersampled:
                key = None
            else:
                supersampled.add(key)
        if key is None:
            lists.append([t])
        else:
            by_raster.setdefault(key, []).append(t)
    lists += [sorted(g, key=lambda t: t.index) for g in by_raster.values()]
    while len(lists) < jobs and any(len(g) > 1 for g in lists):
        largest = max(range(len(lists)), key=lambda i: len(lists[i]))
        g = lists.pop(largest)
        lists += [g[: len(g) // 2], g[len(g) // 2 :]]
    lists.sort(key=lambda g: g[0].index)
    return [dataclasses.replace(g[0], variants=tuple(g[1:])) for g in lists]


def _announce(result: SweepResult, to_run: int, where: str, removed: int, stream: TextIO) -> None:
    """The sweep's first lines: what is done, what was rejected, what will run where."""
    name = result.spec.name
    note = f", {removed} interrupted point(s) cleaned up" if removed else ""
    print(
        f"{name}: {_n_points(len(result.planned))}, {result.count(DONE)} already done, "
        f"{result.count(FAILED)} rejected by the simulator, {to_run} to run on a {where}"
        f"{note}; output in {result.out_dir}",
        file=stream,
    )
    for o in result.failed:
        print(
            f"{name}: point {o.index} failed ({o.meaning}): "
            f"{result.planned[o.index].point.label()}\n    "
            f"{(o.stderr_tail.splitlines() or [''])[-1]}",
            file=stream,
        )


def run_sweep(
    spec_path: PathLike | SweepSpec,
    *,
    out: PathLike | None = None,
    jobs: int | None = None,
    scheduler: str | None = None,
    dask_local: int | None = None,
    binary: PathLike | None = None,
    stream: TextIO | None = None,
    progress: bool = True,
    timeout: float | None = None,
    strict: bool = False,
    image_compression: str = "none",
) -> SweepResult:
    """Run (or resume) a sweep; see the module docstring. ``timeout``: seconds a point may run
    before it is killed and reported failed; ``strict``: a key with no effect fails its point
    (``blursim config check/run --strict``); ``image_compression``: how the points store their
    images (``blursim run --image-compression``). Raises SweepSpecError for an invalid sweep
    file, SweepBusyError if another sweep is writing to the same folder, and SweepOutputError if
    the sweep's own files cannot be written (a full disk)."""
    stream = stream if stream is not None else sys.stderr
    start = time.monotonic()
    exe = binary_path(binary).resolve()
    spec, planned = plan(spec_path, binary=exe, jobs=jobs, strict=strict)
    out_dir = default_out(spec, out)
    result = SweepResult(spec, out_dir, planned)
    pool: LocalPool | DaskPool
    if scheduler is not None or dask_local is not None:
        pool = DaskPool(scheduler=scheduler, local_workers=dask_local)
    else:
        pool = LocalPool(jobs)

    with locked(out_dir), _sweep_files(out_dir):
        removed = remove_stale_temporaries(out_dir / POINTS_DIR)
        remove_leftovers(out_dir)  # a table or manifest cut off by a kill
        removed += remove_untrusted(result, stream if progress else None)
        write_atomically(out_dir / SWEEP_COPY, lambda tmp: shutil.copyfile(spec.path, tmp))
        tasks = _tasks(result, exe, timeout, strict, image_compression)
        to_run = len(tasks)
        if spec.share_rasterization:
            tasks = group_variants(tasks, planned, pool.parallelism())
        threads = pool.threads_per_point(len(tasks))
        tasks = [dataclasses.replace(t, threads=threads) for t in tasks]
        bar = Progress(
            len(planned),
            name=spec.name,
            already_done=result.count(DONE),
            failed=result.count(FAILED),
            stream=stream,
            enabled=progress,
        )
        if progress:
            _announce(result, to_run, pool.describe(), removed, stream)
        labels = {p.point.index: p.point.label() for p in planned}
        try:
            if tasks:
                with pool:
                    for outcome in pool.run(tasks):
                        result.outcomes[outcome.index] = outcome
                        bar.finished(outcome, labels[outcome.index])
        except KeyboardInterrupt:
            result.interrupted = True
        finally:
            bar.close()
            result.seconds = time.monotonic() - start
        if not result.interrupted:
            write_outputs(result)
    return result


def _n_points(n: int) -> str:
    return f"{n} point{'s' if n != 1 else ''}"


def summary(result: SweepResult) -> str:
    """What a person reads when the sweep ends."""
    lines = []
    if result.interrupted:
        lines.append(
            f"{result.spec.name}: interrupted after {format_duration(result.seconds)}; "
            f"run the same command again to resume"
        )
        return "\n".join(lines)
    lines.append(
        f"{result.spec.name}: {_n_points(len(result.planned))}: "
        f"{result.count(OK)} run, {result.count(DONE)} already done, "
        f"{result.count(FAILED)} failed "
        f"({format_duration(result.seconds)})"
    )
    for o in result.failed:
        lines.append(
            f"  point {o.index} ({result.planned[o.index].point.label()}): exit code "
            f"{o.exit_code} ({o.meaning})"
        )
        lines += [f"    {line}" for line in o.stderr_tail.splitlines()[-3:]]
    lines.append(
        f"results: {result.out_dir / results.RESULTS_PARQUET} and "
        f"{results.RESULTS_CSV} ({result.table_rows} rows), {MANIFEST}"
    )
    return "\n".join(lines)


def dry_run_listing(spec: SweepSpec, planned: Sequence[PlannedPoint], out_dir: Path) -> str:
    """A table of the points and whether each is done, to run, or rejected."""
    head = [f"{spec.name} ({spec.path}): {_n_points(len(planned))} from {spec.base}"]
    if spec.description:
        head.append(spec.description.strip())
    rows = []
    for p in planned:
        d = p.dir(out_dir)
        if p.error is not None:
            state = f"invalid (exit {p.error.exit_code})"
        else:
            state = "done" if d is not None and is_complete(d) else "to run"
        if p.resolved is not None:
            meta = table_meta(spec, p)
            shown = [meta["scene"], meta["seed"], *(meta[f"config.{k}"] for k in spec.swept_keys)]
        else:
            shown = [
                p.point.scene.name if p.point.scene else "-",
                p.point.seed,
                *(p.point.values.get(k) for k in spec.swept_keys),
            ]
        rows.append(
            [
                str(p.point.index),
                p.hash or "-",
                state,
                *("-" if v is None else str(v) for v in shown),
            ]
        )
    table = format_table(["#", "hash", "state", "scene", "seed", *spec.swept_keys], rows)
    notes = [
        f"point {p.point.index}: {stderr_tail(p.error.stderr, 1)}"
        for p in planned
        if p.error is not None
    ]
    return "\n".join([*head, table, *notes, f"output folder: {out_dir}"])


def dry_run(
    spec_path: PathLike | SweepSpec,
    *,
    out: PathLike | None = None,
    jobs: int | None = None,
    binary: PathLike | None = None,
    strict: bool = False,
) -> tuple[str, int]:
    """What ``sweep --dry-run`` prints, and its exit code: the sweep's, were the points the
    simulator rejects its only failures. A SweepSpec is taken as it is (as plan does)."""
    spec, planned = plan(spec_path, binary=binary, jobs=jobs, strict=strict)
    out_dir = default_out(spec, out)
    rejected = {p.point.index: p.rejected() for p in planned if p.error}
    return (
        dry_run_listing(spec, planned, out_dir),
        SweepResult(spec, out_dir, planned, rejected).exit_code,
    )
