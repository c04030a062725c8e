"""Running the ``blursim`` command and reading what it prints in machine-readable form.

Every call goes through one place (``_invoke``) so the exit-code mapping, stderr capture and
timeout handling are the same for a single run, a config check and ``info``. Only ``--json``
output is parsed; human-readable text is passed through, never scraped.
"""

from __future__ import annotations

import json
import os
import subprocess
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from blursim.binary import binary_path
from blursim.errors import BlursimError, BlursimTimeoutError, ProtocolError
from blursim.overrides import Sets, set_arguments
from blursim.stats import Stats
from blursim.stats import load as load_stats

PathLike = str | os.PathLike[str]


@dataclass(frozen=True)
class RunResult:
    """The outcome of one successful ``blursim run``."""

    command: list[str]
    exit_code: int
    stdout: str
    stderr: str
    out_dir: Path | None
    wall_seconds: float

    def stats(self) -> Stats:
        """The run's stats.json, from the output folder."""
        if self.out_dir is None:
            raise ValueError("this run was started without --out, so its output folder is unknown")
        return load_stats(self.out_dir)


@dataclass(frozen=True)
class ResolvedConfig:
    """What ``blursim config check --json`` reports: the config with every default filled in."""

    resolved: dict[str, Any]
    yaml: str


def _invoke(
    args: Sequence[str], timeout: float | None, binary: PathLike | None
) -> subprocess.CompletedProcess[str]:
    """Run blursim with ``args``; raise BlursimError unless it exits 0."""
    exe = binary_path(binary)
    command = [str(exe), *args]
    try:
        proc = subprocess.run(
            command,
            capture_output=True,
            text=True,
            timeout=timeout,
            stdin=subprocess.DEVNULL,
            check=False,
        )
    except subprocess.TimeoutExpired as exc:
        stderr = (
            exc.stderr.decode(errors="replace")
            if isinstance(exc.stderr, bytes)
            else (exc.stderr or "")
        )
        raise BlursimTimeoutError(command, timeout or 0.0, stderr) from None
    if proc.returncode != 0:
        raise BlursimError(command, proc.returncode, proc.stderr)
    return proc


def _parse_json(proc: subprocess.CompletedProcess[str]) -> dict[str, Any]:
    """The JSON object a ``--json`` subcommand printed on stdout."""
    try:
        data = json.loads(proc.stdout)
    except json.JSONDecodeError as exc:
        raise ProtocolError(proc.args, f"stdout is not JSON ({exc})", proc.stdout) from None
    if not isinstance(data, dict):
        raise ProtocolError(proc.args, "stdout is JSON but not an object", proc.stdout)
    return data


def _require_key(
    proc: subprocess.CompletedProcess[str], data: dict[str, Any], key: str, kind: type
) -> Any:
    if not isinstance(data.get(key), kind):
        raise ProtocolError(proc.args, f"expected a {kind.__name__} under {key!r}", proc.stdout)
    return data[key]


def run(
    config: PathLike,
    sets: Sets = None,
    out: PathLike | None = None,
    timeout: float | None = None,
    *,
    binary: PathLike | None = None,
) -> RunResult:
    """One simulation: ``blursim run CONFIG [--set k=v ...] [--out DIR]``.

    Raises BlursimError (with the exit code and its meaning) if the simulator fails, and
    BlursimTimeoutError if it runs longer than ``timeout`` seconds.
    """
    args = ["run", os.fspath(config), *set_arguments(sets)]
    if out is not None:
        args += ["--out", os.fspath(out)]
    start = time.monotonic()
    proc = _invoke(args, timeout, binary)
    return RunResult(
        command=list(proc.args),
        exit_code=proc.returncode,
        stdout=proc.stdout,
        stderr=proc.stderr,
        out_dir=Path(out) if out is not None else None,
        wall_seconds=time.monotonic() - start,
    )


def resolve_config(
    path: PathLike,
    sets: Sets = None,
    *,
    timeout: float | None = None,
    binary: PathLike | None = None,
) -> ResolvedConfig:
    """Validate a config with ``blursim config check FILE --json`` and return it resolved."""
    args = ["config", "check", os.fspath(path), *set_arguments(sets), "--json"]
    proc = _invoke(args, timeout, binary)
    data = _parse_json(proc)
    return ResolvedConfig(
        resolved=_require_key(proc, data, "resolved", dict),
        yaml=_require_key(proc, data, "yaml", str),
    )


def check_config(
    path: PathLike,
    sets: Sets = None,
    *,
    timeout: float | None = None,
    binary: PathLike | None = None,
) -> dict[str, Any]:
    """The resolved config (nested dict) of ``path`` with ``sets`` applied; raises if invalid."""
    return resolve_config(path, sets, timeout=timeout, binary=binary).resolved


def info(*, timeout: float | None = None, binary: PathLike | None = None) -> dict[str, Any]:
    """Every config key and statistic the simulator declares (``blursim info --json``).

    Returns ``{"config_keys": [{"path", "type", "default", "range", "allowed", "unit", "doc"}],
    "statistics": [{"name", "kind", "unit", "description"}]}``.
    """
    proc = _invoke(["info", "--json"], timeout, binary)
    data = _parse_json(proc)
    _require_key(proc, data, "config_keys", list)
    _require_key(proc, data, "statistics", list)
    return data


def config_key_paths(*, timeout: float | None = None, binary: PathLike | None = None) -> list[str]:
    """The dotted path of every config key the simulator declares, which a sweep or study file
    may set or vary."""
    return [key["path"] for key in info(timeout=timeout, binary=binary)["config_keys"]]


def compare_images(
    image: PathLike,
    reference: PathLike,
    error_map: PathLike | None = None,
    *,
    timeout: float | None = None,
    binary: PathLike | None = None,
) -> dict[str, Any]:
    """What ``blursim image compare IMAGE REFERENCE --json [--error-map MAP]`` prints:
    ``{"rmse", "psnr", "identical", "image", "reference"}`` (psnr None for identical images)."""
    args = ["image", "compare", os.fspath(image), os.fspath(reference), "--json"]
    if error_map is not None:
        args += ["--error-map", os.fspath(error_map)]
    proc = _invoke(args, timeout, binary)
    data = _parse_json(proc)
    try:
        float(data["rmse"])
    except (KeyError, TypeError, ValueError) as exc:
        raise ProtocolError(
            proc.args, f"expected a number under 'rmse' ({exc})", proc.stdout
        ) from None
    return data
