"""A sweep's results table: one row per finished point, as CSV and Parquet.

Columns, in order: ``point.index`` and ``point.hash`` (the point's folder under ``points/``),
``scene`` (the scene's name), ``seed``, ``config.<key>`` for every swept key (the value the
simulator resolved), every statistic by its flattened name (as ``Stats.flat()``: distribution
and histogram fields become ``name.field``), and ``provenance.<field>``. Parquet keeps the
column types; the CSV is for tools without it. Both are written to a temporary name and
renamed, so a reader never sees half a table.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from blursim import stats
from blursim.atomic import write_atomically
from blursim.errors import EXIT_USAGE, AnalysisError

if TYPE_CHECKING:
    import pandas

RESULTS_CSV = "results.csv"
RESULTS_PARQUET = "results.parquet"

# Columns that differ between two runs of the same config (time, place, memory): kept in the
# table, left out when comparing two tables for equality.
VOLATILE_COLUMNS = (
    "provenance.host",
    "provenance.isa",
    "provenance.started_utc",
    "provenance.wall_seconds",
    "provenance.peak_rss_bytes",
    "sim.wall_seconds",
    "sim.peak_rss_bytes",
    "sim.samples_per_second",
    "sim.cycles_per_second",
    "sim.threads",
)

PathLike = str | os.PathLike[str]


class NoResultsError(AnalysisError, FileNotFoundError):
    """A path that is not a study folder, a sweep folder or a results file, or a sweep folder
    without its table yet: the command line's argument was wrong, a usage error."""

    exit_status = EXIT_USAGE


def point_row(meta: Mapping[str, Any], run_dir: PathLike) -> dict[str, Any]:
    """``meta`` (point, scene, seed and config columns) followed by the run's statistics and
    provenance, read from ``run_dir``."""
    s = stats.load(run_dir)
    row: dict[str, Any] = dict(meta)
    row.update(s.flat())
    row.update({f"provenance.{k}": v for k, v in s.provenance.as_dict().items()})
    return row


def table_cell(value: Any) -> Any:
    """Lists and mappings (not expected, but possible config values) as text."""
    if isinstance(value, list | tuple | dict):
        return json.dumps(value)
    return value


def build_table(rows: Iterable[Mapping[str, Any]]) -> pandas.DataFrame:
    """A DataFrame of ``rows``, columns in first-seen order; a column whose values mix kinds
    (e.g. numbers and strings) becomes text so that it can be stored in Parquet."""
    import pandas

    rows = [{k: table_cell(v) for k, v in row.items()} for row in rows]
    columns: dict[str, None] = {}
    for row in rows:
        columns.update(dict.fromkeys(row))
    for name in columns:
        kinds = {
            type(row[name]) for row in rows if row.get(name) is not None and not _is_nan(row[name])
        }
        if len(kinds) > 1 and not kinds <= {int, float}:
            for row in rows:
                if row.get(name) is not None and not _is_nan(row[name]):
                    row[name] = str(row[name])
    return pandas.DataFrame(rows, columns=list(columns))


def _is_nan(value: Any) -> bool:
    return isinstance(value, float) and value != value


def write_pair(frame: pandas.DataFrame, parquet_path: Path, csv_path: Path) -> None:
    """``frame`` as Parquet and as CSV, each written whole and then renamed into place."""
    write_atomically(parquet_path, lambda p: frame.to_parquet(p, engine="pyarrow", index=False))
    write_atomically(csv_path, lambda p: frame.to_csv(p, index=False))


def write(frame: pandas.DataFrame, out_dir: PathLike) -> tuple[Path, Path]:
    """Write ``results.csv`` and ``results.parquet`` into ``out_dir``; their paths."""
    out = Path(out_dir)
    csv_path, parquet_path = out / RESULTS_CSV, out / RESULTS_PARQUET
    write_pair(frame, parquet_path, csv_path)
    return csv_path, parquet_path


def load(path: PathLike) -> pandas.DataFrame:
    """A sweep's results table: a sweep output folder (its results.parquet, or results.csv if
    there is no Parquet file) or either file itself."""
    import pandas

    p = Path(path)
    if p.is_dir():
        for name in (RESULTS_PARQUET, RESULTS_CSV):
            if (p / name).is_file():
                p = p / name
                break
        else:
            raise NoResultsError(
                f"no {RESULTS_PARQUET} or {RESULTS_CSV} in {p} (has the "
                f"sweep finished? `python -m blursim sweep FILE --out {p}` "
                f"resumes it)"
            )
    elif not p.is_file():
        raise NoResultsError(f"{p}: no such sweep folder or results table")
    if p.suffix not in (".parquet", ".csv"):
        raise NoResultsError(f"{p}: not a results table (expected .parquet or .csv)")
    if p.suffix == ".parquet":
        return pandas.read_parquet(p, engine="pyarrow")
    return pandas.read_csv(p)


def drop_volatile(frame: pandas.DataFrame) -> pandas.DataFrame:
    """``frame`` without the columns that differ between runs of the same config."""
    return frame.drop(columns=[c for c in VOLATILE_COLUMNS if c in frame.columns])
