"""The runner against a scripted stand-in for blursim: arguments, results and error mapping."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from blursim import runner
from blursim.errors import BlursimError, BlursimTimeoutError, ProtocolError
from conftest import FakeBlursim

INFO = {
    "config_keys": [
        {
            "path": "cache.ways",
            "type": "int",
            "default": 4,
            "range": [1, 64],
            "allowed": None,
            "unit": "ways",
            "doc": "associativity",
        }
    ],
    "statistics": [
        {
            "name": "cache.hits",
            "kind": "counter",
            "unit": "lookups",
            "description": "lookups that hit",
        }
    ],
}


def test_run_builds_the_command_line(fake_blursim: FakeBlursim, tmp_path: Path) -> None:
    out = tmp_path / "out"
    result = runner.run("cfg.yaml", {"cache.ways": 8, "aas.enabled": False}, out=out)
    assert fake_blursim.calls() == [
        [
            "run",
            "cfg.yaml",
            "--set",
            "cache.ways=8",
            "--set",
            "aas.enabled=false",
            "--out",
            str(out),
        ]
    ]
    assert result.exit_code == 0
    assert result.out_dir == out
    assert result.command[0] == str(fake_blursim.path)
    assert result.wall_seconds >= 0


def test_run_without_sets_or_out(fake_blursim: FakeBlursim) -> None:
    result = runner.run(Path("configs/x.yaml"))
    assert fake_blursim.calls() == [["run", "configs/x.yaml"]]
    assert result.out_dir is None
    with pytest.raises(ValueError, match="without --out"):
        result.stats()


def test_run_captures_stdout_and_stderr(fake_blursim: FakeBlursim) -> None:
    fake_blursim.respond(stdout="done\n", stderr="warning: slow\n")
    result = runner.run("cfg.yaml")
    assert result.stdout == "done\n"
    assert result.stderr == "warning: slow\n"


def test_run_result_loads_its_stats(fake_blursim: FakeBlursim, tmp_path: Path) -> None:
    out = tmp_path / "out"
    out.mkdir()
    (out / "stats.json").write_text(
        json.dumps({"provenance": {"seed": 7}, "stats": {"cache": {"hits": 3}}})
    )
    stats = runner.run("cfg.yaml", out=out).stats()
    assert stats["cache.hits"] == 3
    assert stats.provenance.seed == 7


@pytest.mark.parametrize(
    ("code", "meaning"),
    [
        (1, "internal error"),
        (2, "usage or configuration error"),
        (3, "bad input data"),
        (7, "unknown exit code"),
    ],
)
def test_non_zero_exit_raises_with_code_and_meaning(
    fake_blursim: FakeBlursim, code: int, meaning: str
) -> None:
    fake_blursim.respond(stderr="blursim: error: something specific\n", exit_code=code)
    with pytest.raises(BlursimError) as err:
        runner.run("cfg.yaml")
    assert err.value.exit_code == code
    assert err.value.meaning == meaning
    assert f"exit code {code} ({meaning})" in str(err.value)
    assert "something specific" in str(err.value)
    assert "blursim run cfg.yaml" in str(err.value)


def test_error_message_carries_only_the_stderr_tail(fake_blursim: FakeBlursim) -> None:
    lines = [f"log line {i}" for i in range(100)] + ["blursim: error: the real cause"]
    fake_blursim.respond(stderr="\n".join(lines) + "\n", exit_code=3)
    with pytest.raises(BlursimError) as err:
        runner.run("cfg.yaml")
    assert "the real cause" in err.value.stderr_tail
    assert "log line 0\n" not in str(err.value)
    assert "log line 0" in err.value.stderr  # all of it is still kept
    assert len(err.value.stderr_tail.splitlines()) == 20


def test_timeout(fake_blursim: FakeBlursim) -> None:
    fake_blursim.respond(sleep=5)
    with pytest.raises(BlursimTimeoutError) as err:
        runner.run("cfg.yaml", timeout=0.3)
    assert err.value.exit_code is None
    assert "timed out after 0.3 s" in str(err.value)
    assert isinstance(err.value, BlursimError)


def test_check_config_returns_the_resolved_tree(fake_blursim: FakeBlursim) -> None:
    fake_blursim.respond_json({"resolved": {"cache": {"ways": 8}}, "yaml": "cache:\n  ways: 8\n"})
    assert runner.check_config("cfg.yaml", ["cache.ways=8"]) == {"cache": {"ways": 8}}
    assert fake_blursim.calls() == [
        ["config", "check", "cfg.yaml", "--set", "cache.ways=8", "--json"]
    ]


def test_resolve_config_keeps_the_yaml_text(fake_blursim: FakeBlursim) -> None:
    fake_blursim.respond_json({"resolved": {"a": 1}, "yaml": "a: 1\n"})
    resolved = runner.resolve_config("cfg.yaml")
    assert resolved.resolved == {"a": 1}
    assert resolved.yaml == "a: 1\n"


def test_check_config_error(fake_blursim: FakeBlursim) -> None:
    fake_blursim.respond(
        stderr="blursim: error: cfg.yaml:3: unknown key 'cache.wayz'\n", exit_code=2
    )
    with pytest.raises(BlursimError) as err:
        runner.check_config("cfg.yaml")
    assert err.value.exit_code == 2
    assert "cache.wayz" in str(err.value)


@pytest.mark.parametrize(
    "stdout", ["not json", "[1, 2]", '{"resolved": {}}', '{"resolved": [], "yaml": ""}']
)
def test_check_config_protocol_errors(fake_blursim: FakeBlursim, stdout: str) -> None:
    fake_blursim.respond(stdout=stdout)
    with pytest.raises(ProtocolError) as err:
        runner.check_config("cfg.yaml")
    assert "blursim config check cfg.yaml" in str(err.value)


def test_info_parses_json(fake_blursim: FakeBlursim) -> None:
    fake_blursim.respond_json(INFO)
    assert runner.info() == INFO
    assert fake_blursim.calls() == [["info", "--json"]]


def test_info_without_statistics_is_a_protocol_error(fake_blursim: FakeBlursim) -> None:
    fake_blursim.respond_json({"config_keys": []})
    with pytest.raises(ProtocolError, match="'statistics'"):
        runner.info()


def test_explicit_binary_overrides_lookup(
    fake_blursim: FakeBlursim, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("BLURSIM_BIN", "/nonexistent/blursim")
    fake_blursim.respond_json(INFO)
    assert runner.info(binary=fake_blursim.path) == INFO
