"""Atomic writes: a reader sees the old file or the whole new one, and nothing is left behind."""

from __future__ import annotations

from pathlib import Path

import pytest

from blursim.atomic import (
    leftovers,
    remove_leftovers,
    temporary_name,
    write_atomically,
    write_text_atomically,
)


def test_text_replaces_the_file_and_leaves_no_temporary(tmp_path: Path) -> None:
    target = tmp_path / "sweep.json"
    target.write_text("old\n")
    write_text_atomically(target, "new\n")
    assert target.read_text() == "new\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sweep.json"]


def test_a_failed_write_keeps_the_old_file(tmp_path: Path) -> None:
    target = tmp_path / "results.csv"
    target.write_text("old\n")

    def half_then_fail(tmp: Path) -> None:
        tmp.write_text("half")
        raise OSError("disk full")

    with pytest.raises(OSError, match="disk full"):
        write_atomically(target, half_then_fail)
    assert target.read_text() == "old\n"
    assert list(leftovers(tmp_path)) == []


def test_the_temporary_keeps_the_suffix_and_returns_what_the_writer_returned(
    tmp_path: Path,
) -> None:
    # The simulator and pandas choose a format by the suffix (an error map must end in .exr).
    seen: list[Path] = []

    def write(tmp: Path) -> str:
        seen.append(tmp)
        tmp.write_bytes(b"x")
        return "compared"

    assert write_atomically(tmp_path / "a.vs.b.exr", write) == "compared"
    assert seen[0].suffix == ".exr" and seen[0].name.startswith(".a.vs.b.tmp-")
    assert seen[0].parent == tmp_path


def test_temporary_names_are_unique_and_leftovers_are_removed(tmp_path: Path) -> None:
    target = tmp_path / "table.parquet"
    names = {temporary_name(target) for _ in range(50)}
    assert len(names) == 50
    stale = next(iter(names))
    stale.write_text("cut off by a kill")
    (tmp_path / ".sweep.yaml.tmp").write_text("the name an older version used")
    (tmp_path / "table.parquet").write_text("finished")
    assert sorted(p.name for p in leftovers(tmp_path)) == sorted([stale.name, ".sweep.yaml.tmp"])
    remove_leftovers(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["table.parquet"]
