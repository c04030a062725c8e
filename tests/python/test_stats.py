"""Reading stats.json and stats.csv in the simulator writer's format."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import pandas
import pytest

from blursim.stats import Distribution, Histogram, Stats, StatsError, load, load_csv

PROVENANCE = {
    "blursim_version": "0.1.0",
    "git_revision": "80ee5a8",
    "config_hash": "ab12cd34",
    "seed": 42,
    "host": "node-1",
    "isa": "avx2",
    "wall_seconds": 1.5,
    "peak_rss_bytes": 123456789,
    "started_utc": "2024-01-02T03:04:05Z",
}

STATS = {
    "frame": {"pixels": 64, "spp": 16, "samples": 1024},
    "cache": {"hits": 750, "misses": 250, "evictions": 10, "hit_rate": 0.75},
    "raster": {"ste": 0.5, "triangles_culled": {"backface": 3, "offscreen": 1}},
    "shading": {
        "quads_per_tile": {
            "count": 4,
            "sum": 10.0,
            "mean": 2.5,
            "min": 1.0,
            "max": 4.0,
            "stddev": 1.118,
        }
    },
    "aas": {
        "spacing_par": {
            "lo": 0.0,
            "hi": 4.0,
            "buckets": [1, 2, 3, 4],
            "underflow": 0,
            "overflow": 2,
            "count": 12,
            "mean": 2.1,
            "min": 0.25,
            "max": 5.5,
        }
    },
}


def write_stats(folder: Path, stats: Any = None, provenance: Any = None) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "stats.json"
    path.write_text(
        json.dumps(
            {
                "provenance": PROVENANCE if provenance is None else provenance,
                "stats": STATS if stats is None else stats,
            }
        )
    )
    return path


@pytest.fixture
def stats(tmp_path: Path) -> Stats:
    return load(write_stats(tmp_path / "run"))


def test_counters_and_values_by_dotted_name(stats: Stats) -> None:
    assert stats["cache.hits"] == 750
    assert isinstance(stats["cache.hits"], int)
    assert stats["cache.hit_rate"] == 0.75
    assert isinstance(stats["cache.hit_rate"], float)
    assert stats["raster.triangles_culled.backface"] == 3


def test_invariant_from_model_holds_on_loaded_numbers(stats: Stats) -> None:
    lookups = stats["cache.hits"] + stats["cache.misses"]
    assert lookups == 1000
    assert stats["cache.hits"] / lookups == stats["cache.hit_rate"]


def test_distribution(stats: Stats) -> None:
    d = stats["shading.quads_per_tile"]
    assert d == Distribution(count=4, sum=10.0, mean=2.5, min=1.0, max=4.0, stddev=1.118)
    assert isinstance(d.count, int)


def test_histogram(stats: Stats) -> None:
    h = stats["aas.spacing_par"]
    assert isinstance(h, Histogram)
    assert h.buckets == (1, 2, 3, 4)
    assert (h.lo, h.hi, h.underflow, h.overflow, h.count) == (0.0, 4.0, 0, 2, 12)
    assert h.mean == 2.1 and h.min == 0.25 and h.max == 5.5
    assert h.edges == [0.0, 1.0, 2.0, 3.0, 4.0]
    assert sum(h.buckets) + h.underflow + h.overflow == h.count


def test_names_are_the_leaf_statistics(stats: Stats) -> None:
    assert set(stats) == {
        "frame.pixels",
        "frame.spp",
        "frame.samples",
        "cache.hits",
        "cache.misses",
        "cache.evictions",
        "cache.hit_rate",
        "raster.ste",
        "raster.triangles_culled.backface",
        "raster.triangles_culled.offscreen",
        "shading.quads_per_tile",
        "aas.spacing_par",
    }
    assert len(stats) == 12
    assert "cache.hits" in stats and "cache" not in stats


def test_flat_expands_distributions_and_histograms_without_buckets(stats: Stats) -> None:
    flat = stats.flat()
    assert flat["cache.misses"] == 250
    assert flat["shading.quads_per_tile.mean"] == 2.5
    assert flat["shading.quads_per_tile.stddev"] == 1.118
    assert flat["aas.spacing_par.overflow"] == 2
    assert flat["aas.spacing_par.mean"] == 2.1
    assert "aas.spacing_par.buckets" not in flat
    assert "aas.spacing_par" not in flat and "shading.quads_per_tile" not in flat
    assert all(isinstance(v, int | float) for v in flat.values())
    # 10 scalars + 6 distribution fields + 8 histogram fields
    assert len(flat) == 10 + 6 + 8


def test_flattened_field_lookup(stats: Stats) -> None:
    assert stats["aas.spacing_par.mean"] == 2.1


def test_group(stats: Stats) -> None:
    assert stats.group("raster.triangles_culled") == {"backface": 3, "offscreen": 1}
    assert set(stats.group("cache")) == {"hits", "misses", "evictions", "hit_rate"}


def test_unknown_name_suggests_close_ones(stats: Stats) -> None:
    with pytest.raises(KeyError) as err:
        stats["cache.hitz"]
    assert "cache.hits" in str(err.value)
    assert "stats.json" in str(err.value)


def test_provenance(stats: Stats) -> None:
    p = stats.provenance
    assert p.blursim_version == "0.1.0"
    assert p.git_revision == "80ee5a8"
    assert p.config_hash == "ab12cd34"
    assert p.seed == 42
    assert p.host == "node-1"
    assert p.isa == "avx2"
    assert p.wall_seconds == 1.5
    assert p.peak_rss_bytes == 123456789
    assert p.started_utc == "2024-01-02T03:04:05Z"
    assert p.as_dict() == PROVENANCE


def test_unknown_provenance_fields_are_kept(tmp_path: Path) -> None:
    s = load(write_stats(tmp_path, provenance={**PROVENANCE, "compiler": "gcc 12"}))
    assert s.provenance.extra == {"compiler": "gcc 12"}
    assert s.provenance.as_dict()["compiler"] == "gcc 12"


def test_to_frame_is_one_row_with_dotted_columns(stats: Stats) -> None:
    frame = stats.to_frame()
    assert isinstance(frame, pandas.DataFrame)
    assert len(frame) == 1
    assert frame.loc[0, "cache.hits"] == 750
    assert frame.loc[0, "aas.spacing_par.mean"] == 2.1
    assert frame.loc[0, "provenance.seed"] == 42
    assert frame.loc[0, "provenance.git_revision"] == "80ee5a8"
    bare = stats.to_frame(provenance=False)
    assert not any(c.startswith("provenance.") for c in bare.columns)
    assert list(bare.columns) == list(stats.flat())


def test_frames_of_runs_stack(tmp_path: Path) -> None:
    a = load(write_stats(tmp_path / "a"))
    b = load(write_stats(tmp_path / "b", stats={**STATS, "cache": {**STATS["cache"], "hits": 1}}))
    table = pandas.concat([a.to_frame(), b.to_frame()], ignore_index=True)
    assert list(table["cache.hits"]) == [750, 1]


def test_load_accepts_a_file_or_its_folder(tmp_path: Path) -> None:
    path = write_stats(tmp_path / "run")
    assert load(path).flat() == load(tmp_path / "run").flat()
    assert load(str(path)).source == path


def test_null_value_reads_as_nan(tmp_path: Path) -> None:
    # JSON has no NaN; a 0/0 ratio comes out as null.
    s = load(write_stats(tmp_path, stats={"raster": {"ste": None, "sample_tests": 0}}))
    assert math.isnan(s["raster.ste"])


def test_missing_file_names_it(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError) as err:
        load(tmp_path / "no-such-run" / "stats.json")
    assert str(tmp_path / "no-such-run" / "stats.json") in str(err.value)


def test_run_folder_without_stats_names_the_expected_file(tmp_path: Path) -> None:
    (tmp_path / "empty-run").mkdir()
    with pytest.raises(FileNotFoundError) as err:
        load(tmp_path / "empty-run")
    assert str(tmp_path / "empty-run" / "stats.json") in str(err.value)
    assert "did the run finish" in str(err.value)


def test_malformed_json_names_the_file(tmp_path: Path) -> None:
    path = tmp_path / "stats.json"
    path.write_text('{"provenance": {}, "stats": {"cache": ')
    with pytest.raises(StatsError) as err:
        load(path)
    assert str(path) in str(err.value)
    assert "not valid JSON" in str(err.value)


@pytest.mark.parametrize(
    ("document", "complaint"),
    [
        ([1, 2], "JSON object"),
        ({"stats": {}}, "'provenance'"),
        ({"provenance": {}}, "'stats'"),
        ({"provenance": {}, "stats": {"cache": {"hits": "many"}}}, "'cache.hits'"),
        ({"provenance": {}, "stats": {"cache": {"on": True}}}, "'cache.on' is a boolean"),
        ({"provenance": {}, "stats": {"cache": {}}}, "group 'cache' is empty"),
        (
            {"provenance": {}, "stats": {"h": {"lo": 0, "hi": 1, "buckets": [1]}}},
            "histogram 'h' lacks",
        ),
        (
            {
                "provenance": {},
                "stats": {
                    "d": {"count": 1.5, "sum": 1, "mean": 1, "min": 1, "max": 1, "stddev": 0}
                },
            },
            "d.count",
        ),
    ],
)
def test_malformed_content_names_the_file_and_the_statistic(
    tmp_path: Path, document: Any, complaint: str
) -> None:
    path = tmp_path / "stats.json"
    path.write_text(json.dumps(document))
    with pytest.raises(StatsError) as err:
        load(path)
    assert str(path) in str(err.value)
    assert complaint in str(err.value)


def test_load_csv(tmp_path: Path) -> None:
    path = tmp_path / "stats.csv"
    path.write_text("cache.hits,cache.hit_rate,aas.spacing_par.mean\n700,0.75,2.1\n")
    frame = load_csv(tmp_path)
    assert list(frame.columns) == ["cache.hits", "cache.hit_rate", "aas.spacing_par.mean"]
    assert len(frame) == 1
    assert frame.loc[0, "cache.hits"] == 700
    assert frame.loc[0, "cache.hit_rate"] == 0.75


def test_csv_and_json_of_one_run_agree(tmp_path: Path) -> None:
    s = load(write_stats(tmp_path))
    flat = s.flat()
    (tmp_path / "stats.csv").write_text(
        ",".join(flat) + "\n" + ",".join(repr(v) for v in flat.values()) + "\n"
    )
    frame = load_csv(tmp_path)
    assert frame.iloc[0].to_dict() == pytest.approx(flat)


@pytest.mark.parametrize(
    ("text", "complaint"),
    [
        ("a,b\n", "one row"),
        ("a,b\n1,2\n3,4\n", "one row"),
        ("a,b\n1\n", "header has 2 columns"),
        ("a,a\n1,2\n", "duplicate"),
    ],
)
def test_malformed_csv_names_the_file(tmp_path: Path, text: str, complaint: str) -> None:
    path = tmp_path / "stats.csv"
    path.write_text(text)
    with pytest.raises(StatsError) as err:
        load_csv(path)
    assert str(path) in str(err.value)
    assert complaint in str(err.value)


def test_missing_csv_names_it(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match="stats.csv"):
        load_csv(tmp_path)
