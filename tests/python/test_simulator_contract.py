"""The runner against the real blursim binary: the JSON contracts and exit codes of the
C++ side (`blursim info --json`, `blursim config check FILE --json`)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from blursim import runner
from blursim.dataset import UNBOUNDED_QUADS
from blursim.errors import BlursimError

STAT_KINDS = {"counter", "value", "distribution", "histogram"}
CONFIG_KEY_FIELDS = {"path", "type", "default", "range", "allowed", "unit", "doc"}
STATISTIC_FIELDS = {"name", "kind", "unit", "description"}


def test_info_declares_config_keys_and_statistics(real_env: Path) -> None:
    data = runner.info()
    keys, stats = data["config_keys"], data["statistics"]
    assert keys, "blursim info declares no config keys"
    assert stats, "blursim info declares no statistics"
    for key in keys:
        assert set(key) >= CONFIG_KEY_FIELDS, f"config key entry lacks fields: {key}"
        assert isinstance(key["path"], str) and key["path"]
    for stat in stats:
        assert set(stat) >= STATISTIC_FIELDS, f"statistic entry lacks fields: {stat}"
        assert stat["kind"] in STAT_KINDS, stat
    paths = [k["path"] for k in keys]
    names = [s["name"] for s in stats]
    assert len(set(paths)) == len(paths), "duplicate config key paths"
    assert len(set(names)) == len(names), "duplicate statistic names"


def test_missing_config_file_is_a_config_error(real_env: Path) -> None:
    with pytest.raises(BlursimError) as err:
        runner.check_config("/nonexistent.yaml")
    assert err.value.exit_code == 2
    assert err.value.meaning == "usage or configuration error"
    # The message must say which file, not only that something was wrong.
    assert "/nonexistent.yaml" in err.value.stderr_tail


def test_explicit_binary_path(real_blursim: Path) -> None:
    with pytest.raises(BlursimError) as err:
        runner.check_config("/nonexistent.yaml", binary=real_blursim)
    assert err.value.exit_code == 2


def test_unbounded_cache_is_the_largest_the_simulator_accepts(real_env: Path) -> None:
    # The analysis side keeps a copy of the top of cache.capacity_quads' range (a report is
    # made without running the simulator); this is what keeps the copy from drifting.
    key = next(k for k in runner.info()["config_keys"] if k["path"] == "cache.capacity_quads")
    assert json.loads(key["range"])[-1] == UNBOUNDED_QUADS, key  # range: "[1, 1048576]"
