"""Writing a file so that a reader sees the old file or the whole new one, never half of it.

Tables, manifests and caches are read by other processes (a resumed sweep, a report, a second
study sharing the points) and a sweep may be killed at any moment, so each is written to a
temporary name beside its target and renamed over it: on one filesystem ``os.replace`` is
atomic. The temporary name keeps the target's suffix (the simulator and pandas pick a format by
it) and is unique per call, so threads or processes writing the same target never share one:
whichever renames last wins, and a reader never sees a mixture.
"""

from __future__ import annotations

import os
import secrets
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

PathLike = str | os.PathLike[str]
T = TypeVar("T")

# What every temporary name matches (``.results.tmp-<pid>-<token>.parquet``, and the older
# ``.results.parquet.tmp-<pid>``), so a folder's leftovers from a killed writer can be removed.
TMP_GLOB = ".*.tmp*"


def temporary_name(path: Path) -> Path:
    """A fresh hidden name beside ``path``, with the same suffix."""
    token = f"{os.getpid()}-{secrets.token_hex(4)}"
    return path.with_name(f".{path.stem}.tmp-{token}{path.suffix}")


def write_atomically(path: PathLike, write: Callable[[Path], T]) -> T:
    """Call ``write(tmp)`` to write the file, rename it to ``path``, and return what ``write``
    returned. If ``write`` raises, the temporary file is removed and ``path`` left as it was.
    """
    target = Path(path)
    tmp = temporary_name(target)
    try:
        result = write(tmp)
        os.replace(tmp, target)
    finally:
        tmp.unlink(missing_ok=True)
    return result


def write_text_atomically(path: PathLike, text: str) -> None:
    """``text`` as UTF-8 into ``path``, atomically."""
    write_atomically(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def leftovers(folder: Path) -> list[Path]:
    """The temporary files a killed writer left in ``folder``."""
    return [p for p in folder.glob(TMP_GLOB) if p.is_file()]


def remove_leftovers(folder: Path) -> None:
    """Delete them; only while no other process can be writing there (with the folder's lock
    held), or a file being written would vanish before its rename."""
    for path in leftovers(folder):
        path.unlink(missing_ok=True)
