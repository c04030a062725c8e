"""Shared fixtures: the real simulator binary, and a scriptable stand-in for it.

The stand-in lets the runner's argument building and error mapping be tested for every exit
code, including ones the real binary only gives on rare failures; the real binary is used
where the contract with the C++ side itself is the thing under test.
"""

from __future__ import annotations

import json
import os
import stat
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pytest

from blursim import dataset, sweep_exec
from blursim.binary import BinaryNotFoundError, find_binary
from blursim.dataset import Dataset

REPO = Path(__file__).resolve().parents[2]

FAKE_SCRIPT = """#!{python}
# A stand-in for blursim, driven by environment variables set by the test.
import json, os, sys, time
log = os.environ.get("FAKE_BLURSIM_LOG")
if log:
    with open(log, "a") as f:
        f.write(json.dumps(sys.argv[1:]) + "\\n")
time.sleep(float(os.environ.get("FAKE_BLURSIM_SLEEP", "0")))
sys.stdout.write(os.environ.get("FAKE_BLURSIM_STDOUT", ""))
sys.stderr.write(os.environ.get("FAKE_BLURSIM_STDERR", ""))
sys.exit(int(os.environ.get("FAKE_BLURSIM_EXIT", "0")))
"""


@dataclass
class FakeBlursim:
    """A fake blursim on disk, with BLURSIM_BIN pointing at it."""

    path: Path
    log: Path
    monkeypatch: pytest.MonkeyPatch

    def respond(
        self, stdout: str = "", stderr: str = "", exit_code: int = 0, sleep: float = 0.0
    ) -> None:
        self.monkeypatch.setenv("FAKE_BLURSIM_STDOUT", stdout)
        self.monkeypatch.setenv("FAKE_BLURSIM_STDERR", stderr)
        self.monkeypatch.setenv("FAKE_BLURSIM_EXIT", str(exit_code))
        self.monkeypatch.setenv("FAKE_BLURSIM_SLEEP", str(sleep))

    def respond_json(self, data: object) -> None:
        self.respond(stdout=json.dumps(data))

    def calls(self) -> list[list[str]]:
        if not self.log.exists():
            return []
        return [json.loads(line) for line in self.log.read_text().splitlines()]


def write_executable(path: Path, text: str) -> Path:
    path.write_text(text)
    path.chmod(path.stat().st_mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)
    return path


@pytest.fixture
def fake_blursim(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> FakeBlursim:
    exe = write_executable(tmp_path / "blursim", FAKE_SCRIPT.format(python=sys.executable))
    log = tmp_path / "calls.jsonl"
    monkeypatch.setenv("BLURSIM_BIN", str(exe))
    monkeypatch.setenv("FAKE_BLURSIM_LOG", str(log))
    fake = FakeBlursim(exe, log, monkeypatch)
    fake.respond()
    return fake


@pytest.fixture(scope="session")
def real_blursim() -> Path:
    """The built simulator (BLURSIM_BIN, or the release build).

    Skips only when no binary exists at all; a BLURSIM_BIN that points nowhere fails instead,
    so a misconfigured test command cannot pass by skipping everything that matters.
    """
    try:
        return find_binary()
    except BinaryNotFoundError as exc:
        if os.environ.get("BLURSIM_BIN"):
            pytest.fail(str(exc), pytrace=False)
        pytest.skip(f"no blursim binary to test against ({exc})")


@pytest.fixture
def real_env(real_blursim: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """Pin BLURSIM_BIN to the real binary for code that looks it up itself."""
    monkeypatch.setenv("BLURSIM_BIN", str(real_blursim))
    return real_blursim


@pytest.fixture
def tiny_sweep(tmp_path: Path, real_env: Path) -> Callable[[str], Dataset]:
    """Runs a sweep (the text of its file after `name:` and `base:`, which are given: the base
    is configs/base.yaml) with the real simulator into a fresh folder and loads its Dataset."""

    def run(body: str) -> Dataset:
        file = tmp_path / "tiny.yaml"
        file.write_text(f"name: tiny\nbase: {REPO / 'configs' / 'base.yaml'}\n{body}")
        sweep_exec.run_sweep(file, out=tmp_path / "tiny", progress=False)
        return dataset.load(tmp_path / "tiny")

    return run


def pytest_report_header(config: pytest.Config) -> str:
    return f"BLURSIM_BIN={os.environ.get('BLURSIM_BIN', '(unset)')}"
