"""The text tables (info, dry-run listing, headline Markdown) and the flattened resolved config:
library calls that must keep every cell as the package formatted it."""

from __future__ import annotations

import math
from pathlib import Path

import pandas

from blursim import headline
from blursim.dataset import RESOLVED, resolved_config
from blursim.summary import format_table


def test_format_table_keeps_cells_verbatim_without_trailing_blanks() -> None:
    text = format_table(["#", "hash", "state"], [["0", "1e10", "to run"], ["12", "0.50", ""]])
    lines = text.splitlines()
    assert lines[0].split() == ["#", "hash", "state"]
    assert set(lines[1]) == {"-", " "} and len(lines[1].split()) == 3
    assert [line.split() for line in lines[2:]] == [["0", "1e10", "to", "run"], ["12", "0.50"]]
    assert all(line == line.rstrip() for line in lines)


def _headline() -> headline.Headline:
    row = {"scene": "courtyard", "configuration": "DS 1k", "reference": False}
    values = [1234567, 0.5, 0.25, 1.0, 0, 0.012300, 38.2, math.nan, 1.5]
    row.update({col: v for (col, _, _), v in zip(headline.COLUMNS, values, strict=True)})
    ref = {**row, "configuration": "supersample", "reference": True}
    return headline.Headline(pandas.DataFrame([ref, row]), pandas.DataFrame())


def test_headline_markdown_keeps_the_formatted_cells() -> None:
    lines = headline.rows_markdown(_headline()).splitlines()
    cells = [[c.strip() for c in line.strip("|").split("|")] for line in lines]
    assert cells[0][:3] == ["scene", "configuration", "shaded quads"]
    # names left-aligned, numbers right-aligned
    assert [c.startswith(":") for c in cells[1][:3]] == [True, True, False]
    assert all(c.endswith(":") for c in cells[1][2:])
    assert cells[2][:2] == ["courtyard", "supersample (reference)"]
    assert cells[2][7:10] == ["reference"] * 3
    # 0.01230 stays as formatted (a number parser would print 0.0123); NaN is a dash
    assert cells[3] == [
        "courtyard",
        "DS 1k",
        "1,234,567",
        "0.500",
        "0.2500",
        "1.000",
        "0",
        "0.01230",
        "38.20",
        "–",
        "1.50",
    ]


def test_resolved_config_is_flat_in_the_files_order_with_python_values(tmp_path: Path) -> None:
    # A top-level scalar after a section (seed) keeps its place: the order is the file's.
    (tmp_path / RESOLVED).write_text(
        "scene: a.yaml\nframe:\n  spp: 16\n  width: 0\nseed: 1\ncache:\n  capacity_quads: 64\n"
        "  policy: lru\ntiming:\n  fifo: {latency: 1}\n  timeline: false\noutput: {}\n"
    )
    config = resolved_config(tmp_path)
    assert list(config) == [
        "scene",
        "frame.spp",
        "frame.width",
        "seed",
        "cache.capacity_quads",
        "cache.policy",
        "timing.fifo.latency",
        "timing.timeline",
    ]
    assert [type(v) for v in config.values()] == [str, int, int, int, int, str, int, bool]
