"""Plain-text tables of what ``blursim info --json`` declares, for people at a terminal.

The simulator's own help text is for people too, but this side must not parse it; rendering
the JSON here keeps one machine-readable source and lets us lay it out as we like.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from typing import Any

from tabulate import tabulate


def cell(value: Any) -> str:
    """A JSON value as a short table cell: strings bare, absent values as '-'."""
    if value is None or value == "" or value == []:
        return "-"
    if isinstance(value, str):
        return value
    if isinstance(value, bool):
        return "true" if value else "false"
    return json.dumps(value)


def value_domain(key: Mapping[str, Any]) -> str:
    """The 'range' (e.g. [1, 64]) or 'allowed' choices (e.g. lru|fifo) of a config key."""
    allowed = key.get("allowed")
    if allowed:
        return "|".join(cell(a) for a in allowed)
    rng = key.get("range")
    if isinstance(rng, list | tuple) and len(rng) == 2:
        return f"[{cell(rng[0])}, {cell(rng[1])}]"
    return cell(rng)


def format_table(headers: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """Left-aligned columns separated by two spaces under a rule of dashes.

    The cells are text already: numeric parsing is off, so a hash or a version stays as given.
    Trailing blanks are cut, as a terminal shows none and a diff of two listings should not
    either."""
    text = tabulate(rows, headers=list(headers), tablefmt="simple", disable_numparse=True)
    return "\n".join(line.rstrip() for line in text.splitlines())


def info_summary(info: Mapping[str, Any]) -> str:
    """Two tables: the config keys and the statistics the simulator declares."""
    keys = info.get("config_keys", [])
    stats = info.get("statistics", [])
    key_rows = [
        [
            cell(k.get("path")),
            cell(k.get("type")),
            cell(k.get("default")),
            value_domain(k),
            cell(k.get("unit")),
            cell(k.get("doc")),
        ]
        for k in keys
    ]
    stat_rows = [
        [cell(s.get("name")), cell(s.get("kind")), cell(s.get("unit")), cell(s.get("description"))]
        for s in stats
    ]
    return "\n".join(
        [
            f"Config keys ({len(key_rows)})",
            format_table(["path", "type", "default", "range/allowed", "unit", "doc"], key_rows),
            "",
            f"Statistics ({len(stat_rows)})",
            format_table(["name", "kind", "unit", "description"], stat_rows),
        ]
    )
