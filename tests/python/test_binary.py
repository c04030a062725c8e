"""Where the blursim executable is found, and what happens when it is not."""

from __future__ import annotations

from pathlib import Path

import pytest

from blursim.binary import BUILD_RELATIVE, BinaryNotFoundError, default_repo_root, find_binary
from conftest import write_executable

STUB = "#!/bin/sh\nexit 0\n"


def test_env_var_wins_over_build_and_path(tmp_path: Path) -> None:
    pinned = write_executable(tmp_path / "pinned-blursim", STUB)
    repo = tmp_path / "repo"
    (repo / BUILD_RELATIVE).parent.mkdir(parents=True)
    write_executable(repo / BUILD_RELATIVE, STUB)
    path_dir = tmp_path / "bin"
    path_dir.mkdir()
    write_executable(path_dir / "blursim", STUB)

    found = find_binary({"BLURSIM_BIN": str(pinned), "PATH": str(path_dir)}, repo_root=repo)
    assert found == pinned


def test_build_tree_before_path(tmp_path: Path) -> None:
    repo = tmp_path / "repo"
    (repo / BUILD_RELATIVE).parent.mkdir(parents=True)
    built = write_executable(repo / BUILD_RELATIVE, STUB)
    path_dir = tmp_path / "bin"
    path_dir.mkdir()
    write_executable(path_dir / "blursim", STUB)

    assert find_binary({"PATH": str(path_dir)}, repo_root=repo) == built


def test_path_is_the_last_resort(tmp_path: Path) -> None:
    path_dir = tmp_path / "bin"
    path_dir.mkdir()
    on_path = write_executable(path_dir / "blursim", STUB)
    found = find_binary({"PATH": str(path_dir)}, repo_root=tmp_path / "empty-repo")
    assert found == on_path


def test_missing_everywhere_says_to_run_setup(tmp_path: Path) -> None:
    with pytest.raises(BinaryNotFoundError) as err:
        find_binary({"PATH": str(tmp_path)}, repo_root=tmp_path)
    message = str(err.value)
    assert "scripts/setup.sh" in message
    assert "BLURSIM_BIN" in message
    assert str(tmp_path / BUILD_RELATIVE) in message


def test_env_var_to_a_missing_file_is_an_error_not_a_fallback(tmp_path: Path) -> None:
    repo = tmp_path / "repo"
    (repo / BUILD_RELATIVE).parent.mkdir(parents=True)
    write_executable(repo / BUILD_RELATIVE, STUB)
    missing = tmp_path / "nope" / "blursim"

    with pytest.raises(BinaryNotFoundError) as err:
        find_binary({"BLURSIM_BIN": str(missing)}, repo_root=repo)
    assert str(missing) in str(err.value)
    assert "does not exist" in str(err.value)
    assert "scripts/setup.sh" in str(err.value)


def test_env_var_to_a_non_executable_file(tmp_path: Path) -> None:
    plain = tmp_path / "blursim"
    plain.write_text(STUB)
    plain.chmod(0o644)
    with pytest.raises(BinaryNotFoundError, match="is not executable"):
        find_binary({"BLURSIM_BIN": str(plain)}, repo_root=tmp_path)


def test_not_found_is_a_file_not_found_error(tmp_path: Path) -> None:
    # Callers that already handle FileNotFoundError need no new except clause.
    with pytest.raises(FileNotFoundError):
        find_binary({"PATH": ""}, repo_root=tmp_path)


def test_default_repo_root_is_this_checkout() -> None:
    root = default_repo_root()
    assert (root / "analysis" / "pyproject.toml").is_file()
    assert (root / "scripts" / "setup.sh").is_file()
