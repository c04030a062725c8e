"""``python -m blursim``: help, subcommands and exit codes, as a person or script sees them."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from blursim.cli import main
from conftest import FakeBlursim
from test_runner import INFO


def python_m_blursim(
    *args: str, env: dict[str, str] | None = None
) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "blursim", *args],
        capture_output=True,
        text=True,
        env=env,
        timeout=60,
        check=False,
    )


def test_help_exits_zero_and_lists_the_subcommands() -> None:
    proc = python_m_blursim("--help")
    assert proc.returncode == 0, proc.stderr
    for name in ("info", "check", "run", "sweep"):
        assert name in proc.stdout


@pytest.mark.parametrize("sub", ["info", "check", "run", "sweep"])
def test_subcommand_help(sub: str) -> None:
    proc = python_m_blursim(sub, "--help")
    assert proc.returncode == 0, proc.stderr
    assert "usage:" in proc.stdout


def test_no_subcommand_is_a_usage_error() -> None:
    proc = python_m_blursim()
    assert proc.returncode == 2
    assert "COMMAND" in proc.stderr


def test_info_prints_both_tables(
    fake_blursim: FakeBlursim, capsys: pytest.CaptureFixture[str]
) -> None:
    fake_blursim.respond_json(INFO)
    assert main(["info"]) == 0
    out = capsys.readouterr().out
    assert "Config keys (1)" in out and "Statistics (1)" in out
    row = next(line for line in out.splitlines() if line.startswith("cache.ways"))
    assert row.split() == ["cache.ways", "int", "4", "[1,", "64]", "ways", "associativity"]
    assert any(
        line.split()[:3] == ["cache.hits", "counter", "lookups"] for line in out.splitlines()
    )


def test_check_prints_resolved_yaml(
    fake_blursim: FakeBlursim, capsys: pytest.CaptureFixture[str]
) -> None:
    fake_blursim.respond_json({"resolved": {"cache": {"ways": 2}}, "yaml": "cache:\n  ways: 2"})
    assert main(["check", "cfg.yaml", "--set", "cache.ways=2"]) == 0
    assert capsys.readouterr().out == "cache:\n  ways: 2\n"
    assert fake_blursim.calls() == [
        ["config", "check", "cfg.yaml", "--set", "cache.ways=2", "--json"]
    ]


def test_run_passes_sets_and_out(
    fake_blursim: FakeBlursim, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["run", "cfg.yaml", "--set", "a=1", "--set", "b=x", "--out", str(tmp_path)]) == 0
    assert fake_blursim.calls() == [
        ["run", "cfg.yaml", "--set", "a=1", "--set", "b=x", "--out", str(tmp_path)]
    ]
    assert str(tmp_path) in capsys.readouterr().err


@pytest.mark.parametrize("code", [1, 2, 3])
def test_simulator_exit_code_is_passed_on(
    fake_blursim: FakeBlursim, code: int, capsys: pytest.CaptureFixture[str]
) -> None:
    fake_blursim.respond(stderr="blursim: error: the cause\n", exit_code=code)
    assert main(["run", "cfg.yaml"]) == code
    assert "the cause" in capsys.readouterr().err


def test_malformed_set_is_a_usage_error_before_running(
    fake_blursim: FakeBlursim, capsys: pytest.CaptureFixture[str]
) -> None:
    with pytest.raises(SystemExit) as exc:
        main(["run", "cfg.yaml", "--set", "novalue"])
    assert exc.value.code == 2
    assert "key=value" in capsys.readouterr().err
    assert fake_blursim.calls() == []


def test_missing_binary_says_how_to_build_it(tmp_path: Path) -> None:
    env = {**os.environ, "BLURSIM_BIN": str(tmp_path / "no-such-blursim")}
    proc = python_m_blursim("info", env=env)
    assert proc.returncode == 1
    assert "scripts/setup.sh" in proc.stderr
    assert "Traceback" not in proc.stderr


def test_protocol_error_exits_1(
    fake_blursim: FakeBlursim, capsys: pytest.CaptureFixture[str]
) -> None:
    fake_blursim.respond(stdout="this is not json")
    assert main(["info"]) == 1
    assert "not JSON" in capsys.readouterr().err


def test_real_binary_missing_config_exits_2(real_blursim: Path) -> None:
    env = {**os.environ, "BLURSIM_BIN": str(real_blursim)}
    proc = python_m_blursim("check", "/nonexistent.yaml", env=env)
    assert proc.returncode == 2, proc.stderr
    assert "usage or configuration error" in proc.stderr
