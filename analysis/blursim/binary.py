"""Finding the ``blursim`` executable.

Order: the BLURSIM_BIN environment variable (so tests and CI pin an exact build), then the
release build in this checkout (what scripts/setup.sh produces), then PATH (an installed copy).
A BLURSIM_BIN that points nowhere is an error rather than a reason to fall back: silently
running a different build than the one asked for would make results lie about their origin.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Mapping
from pathlib import Path

from blursim.errors import AnalysisError

ENV_VAR = "BLURSIM_BIN"
BUILD_RELATIVE = Path("build") / "release" / "bin" / "blursim"


class BinaryNotFoundError(AnalysisError, FileNotFoundError):
    """No usable blursim executable; the message says where we looked and how to build one."""


def default_repo_root() -> Path:
    """The checkout this package lives in (analysis/blursim/binary.py -> the repo root)."""
    return Path(__file__).resolve().parents[2]


def _is_executable(path: Path) -> bool:
    return path.is_file() and os.access(path, os.X_OK)


def find_binary(environ: Mapping[str, str] | None = None, repo_root: Path | None = None) -> Path:
    """The path of the blursim executable to run.

    ``environ`` and ``repo_root`` default to the process environment and this checkout; they
    are parameters so callers and tests can say exactly where to look.
    """
    env = os.environ if environ is None else environ
    root = default_repo_root() if repo_root is None else repo_root

    pinned = env.get(ENV_VAR)
    if pinned:
        path = Path(pinned).expanduser()
        if _is_executable(path):
            return path
        state = "is not executable" if path.exists() else "does not exist"
        raise BinaryNotFoundError(
            f"{ENV_VAR}={pinned} {state}; point {ENV_VAR} at a built blursim, or unset it and "
            f"run scripts/setup.sh to build {root / BUILD_RELATIVE}"
        )

    built = root / BUILD_RELATIVE
    if _is_executable(built):
        return built

    on_path = shutil.which("blursim", path=env.get("PATH", ""))
    if on_path:
        return Path(on_path)

    raise BinaryNotFoundError(
        f"the blursim executable was not found: {ENV_VAR} is not set, {built} does not exist and "
        f"no blursim is on PATH; run scripts/setup.sh to build it (or set {ENV_VAR})"
    )


def binary_path(binary: str | os.PathLike[str] | None = None) -> Path:
    """``binary`` when a caller names one (a test, a sweep passing its own on), else
    find_binary()."""
    return Path(binary) if binary is not None else find_binary()
