"""Turning config overrides into ``--set key=value`` arguments.

Sweeps build overrides as Python values (``{"cache.ways": 4, "aas.enabled": True}``) while the
command line takes YAML scalars. Formatting lives here once so ``True`` always becomes ``true``
(YAML's spelling) rather than Python's ``True``, and a malformed ``key=value`` string is caught
before a simulator process is started.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping
from typing import Any

Sets = Mapping[str, Any] | Iterable[str] | None


def yaml_scalar(value: Any) -> str:
    """A Python value as the YAML text ``--set`` expects."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, int | float | str):
        return str(value)
    # Lists and mappings: JSON is valid YAML flow style.
    return json.dumps(value)


def parse_assignment(text: str) -> tuple[str, str]:
    """Split ``key=value``; the key must be a non-empty dotted path."""
    key, sep, value = text.partition("=")
    key = key.strip()
    if not sep or not key:
        raise ValueError(f"override {text!r} is not of the form key=value (e.g. cache.ways=4)")
    return key, value


def set_arguments(sets: Sets) -> list[str]:
    """``--set k=v`` pairs for the blursim command, in the order given."""
    if sets is None:
        return []
    if isinstance(sets, str):
        raise TypeError("sets must be a mapping or a list of 'key=value' strings, not one string")
    pairs: list[tuple[str, str]]
    if isinstance(sets, Mapping):
        pairs = []
        for key, value in sets.items():
            if not isinstance(key, str) or not key:
                raise ValueError(f"override key {key!r} must be a non-empty dotted path")
            pairs.append((key, yaml_scalar(value)))
    else:
        pairs = [parse_assignment(item) for item in sets]
    args: list[str] = []
    for key, value in pairs:
        args += ["--set", f"{key}={value}"]
    return args
