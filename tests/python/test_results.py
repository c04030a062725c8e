"""The results table: building, atomic writing as CSV and Parquet, loading, comparing."""

from __future__ import annotations

import math
from pathlib import Path

import pandas
import pytest

from blursim import results

ROWS = [
    {
        "point.index": 0,
        "point.hash": "aa",
        "scene": "s",
        "seed": 1,
        "config.cache.ways": 4,
        "shading.rate": 1.5,
        "image.rmse": math.nan,
        "provenance.host": "a",
        "sim.wall_seconds": 0.1,
    },
    {
        "point.index": 1,
        "point.hash": "bb",
        "scene": "s",
        "seed": 2,
        "config.cache.ways": 8,
        "shading.rate": 2.5,
        "image.rmse": math.nan,
        "provenance.host": "b",
        "sim.wall_seconds": 0.3,
        "extra.stat": 7,
    },
]


def test_columns_keep_first_seen_order_and_missing_cells_are_empty() -> None:
    frame = results.build_table(ROWS)
    assert list(frame.columns) == [*ROWS[0], "extra.stat"]
    assert frame["point.index"].dtype == "int64"
    assert math.isnan(frame.loc[0, "extra.stat"])


def test_a_column_mixing_numbers_and_text_becomes_text() -> None:
    frame = results.build_table([{"config.x": 16}, {"config.x": "auto"}, {"config.x": None}])
    assert list(frame["config.x"][:2]) == ["16", "auto"]


def test_write_then_load_round_trips_with_types(tmp_path: Path) -> None:
    frame = results.build_table(ROWS)
    csv_path, parquet_path = results.write(frame, tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["results.csv", "results.parquet"]
    loaded = results.load(tmp_path)
    pandas.testing.assert_frame_equal(loaded, frame)
    from_csv = results.load(csv_path)
    assert list(from_csv.columns) == list(frame.columns)
    assert from_csv["shading.rate"].tolist() == [1.5, 2.5]
    parquet_path.unlink()
    assert len(results.load(tmp_path)) == 2  # falls back to the CSV


def test_loading_a_folder_without_a_table_says_so(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match=r"no results\.parquet or results\.csv"):
        results.load(tmp_path)


def test_drop_volatile_leaves_what_must_match_between_runs() -> None:
    frame = results.drop_volatile(results.build_table(ROWS))
    assert "provenance.host" not in frame and "sim.wall_seconds" not in frame
    assert "shading.rate" in frame and "point.hash" in frame
