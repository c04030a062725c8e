"""The runner against the real blursim binary: the JSON contracts and exit codes of the
C++ side (`blursim info --json`, `blursim config check FILE --json`)."""

from __future__ import annotations

from pathlib import Path

import pytest

from blursim import runner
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
        assert CONFIG_KEY_FIELDS <= set(key), f"config key entry lacks fields: {key}"
        assert isinstance(key["path"], str) and key["path"]
    for stat in stats:
        assert STATISTIC_FIELDS <= set(stat), f"statistic entry lacks fields: {stat}"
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
