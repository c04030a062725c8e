"""Plain-text tables of what ``blursim info --json`` declares, for people at a terminal.

The simulator's own help text is for people too, but this side must not parse it; rendering
the JSON here keeps one machine-readable source and lets us lay it out as we like.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from typing import Any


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
    """Left-aligned columns separated by two spaces; the last column is not padded."""
    widths = [len(h) for h in headers]
    for row in rows:
        for i, text in enumerate(row):
            widths[i] = max(widths[i], len(text))

    def line(items: Sequence[str]) -> str:
        padded = [text.ljust(widths[i]) for i, text in enumerate(items[:-1])]
        return "  ".join([*padded, items[-1]]).rstrip()

    rule = ["-" * w for w in widths]
    return "\n".join([line(headers), line(rule), *(line(r) for r in rows)])


def info_summary(info: Mapping[str, Any]) -> str:
    """Two tables: the config keys and the statistics the simulator declares."""
    keys = info.get("config_keys", [])
    stats = info.get("statistics", [])
    key_rows = [[cell(k.get("path")), cell(k.get("type")), cell(k.get("default")),
                 value_domain(k), cell(k.get("unit")), cell(k.get("doc"))] for k in keys]
    stat_rows = [[cell(s.get("name")), cell(s.get("kind")), cell(s.get("unit")),
                  cell(s.get("description"))] for s in stats]
    return "\n".join([
        f"Config keys ({len(key_rows)})",
        format_table(["path", "type", "default", "range/allowed", "unit", "doc"], key_rows),
        "",
        f"Statistics ({len(stat_rows)})",
        format_table(["name", "kind", "unit", "description"], stat_rows),
    ])
