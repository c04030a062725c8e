"""Every error the package raises shares one root, and `python -m blursim` reports any of them
as one line with its exit status, never as a traceback."""

from __future__ import annotations

import importlib
import inspect
import pkgutil
from pathlib import Path

import pytest

import blursim
from blursim import cli
from blursim.binary import BinaryNotFoundError
from blursim.errors import AnalysisError, BlursimError
from blursim.exr import ExrError
from blursim.results import NoResultsError
from blursim.stats import StatsError
from blursim.strict_yaml import SpecError
from blursim.sweep_exec import SweepBusyError
from conftest import FakeBlursim
from test_runner import INFO


def package_exceptions() -> list[type[BaseException]]:
    found = []
    for info in pkgutil.walk_packages(blursim.__path__, "blursim."):
        if info.name == "blursim.__main__":  # importing it runs the command line
            continue
        module = importlib.import_module(info.name)
        for _, obj in inspect.getmembers(module, inspect.isclass):
            if issubclass(obj, BaseException) and obj.__module__ == info.name:
                found.append(obj)
    return found


def test_every_package_error_derives_from_the_root() -> None:
    errors = package_exceptions()
    assert len(errors) >= 10, errors
    assert [e for e in errors if not issubclass(e, AnalysisError)] == []


@pytest.mark.parametrize(
    ("error", "builtin"),
    [
        (BinaryNotFoundError, FileNotFoundError),
        (StatsError, ValueError),
        (SpecError, ValueError),
        (ExrError, ValueError),
        (BlursimError, RuntimeError),
        (SweepBusyError, RuntimeError),
        (NoResultsError, FileNotFoundError),
    ],
)
def test_the_builtin_base_callers_catch_is_kept(error: type, builtin: type) -> None:
    assert issubclass(error, builtin)


def test_exit_status_follows_the_simulator_and_the_kind_of_error() -> None:
    assert BlursimError(["blursim", "run"], 3, "").exit_status == 3
    assert BlursimError(["blursim", "run"], None, "").exit_status == 1  # never finished
    assert BlursimError(["blursim", "run"], -9, "").exit_status == 1  # killed
    assert SpecError("f.yaml:1:1: bad").exit_status == 2
    assert StatsError("bad stats").exit_status == 1
    assert NoResultsError("nowhere: not a study folder").exit_status == 2


@pytest.mark.parametrize(("error", "status"), [(StatsError("f: bad"), 1), (SpecError("f: bad"), 2)])
def test_main_prints_any_package_error_once(
    error: AnalysisError,
    status: int,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    def fail(args: object) -> int:
        raise error

    monkeypatch.setattr(cli, "cmd_info", fail)
    assert cli.main(["info"]) == status
    assert capsys.readouterr().err == "blursim: error: f: bad\n"


def test_a_bad_sweep_file_exits_2_with_its_place(
    fake_blursim: FakeBlursim, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    fake_blursim.respond_json(INFO)
    base = tmp_path / "base.yaml"
    base.write_text("seed: 1\n")
    spec = tmp_path / "s.yaml"
    spec.write_text(f"base: {base}\naxes:\n  cache.wayz: [1, 2]\n")
    assert cli.main(["sweep", str(spec), "--dry-run"]) == 2
    err = capsys.readouterr().err
    assert f"{spec}:3:3: unknown config key `cache.wayz`" in err
    assert "Traceback" not in err


@pytest.mark.parametrize("command", ["sweep", "study"])
def test_jobs_with_dask_is_a_usage_error_before_anything_runs(
    command: str, fake_blursim: FakeBlursim, capsys: pytest.CaptureFixture[str]
) -> None:
    assert cli.main([command, "any.yaml", "--jobs", "2", "--dask-local", "2"]) == 2
    assert "--jobs sizes the local pool" in capsys.readouterr().err
    assert fake_blursim.calls() == []
