"""Reading a run's statistics: ``stats.json`` (nested) and ``stats.csv`` (one flat row).

The simulator writes statistics nested by dotted name (MODEL.md §8): counters are JSON
integers, values are floats, distributions and histograms are objects with fixed fields. Here
they are read back into typed objects addressed by the same dotted names the C++ side
registers, and flattened into scalar columns so many runs stack into one table.

pandas is imported only where a DataFrame is made, so the command line starts quickly.
"""

from __future__ import annotations

import csv
import errno
import json
import math
import os
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, fields
from pathlib import Path
from typing import TYPE_CHECKING, Any

from blursim.errors import AnalysisError

if TYPE_CHECKING:
    import pandas

STATS_JSON = "stats.json"
STATS_CSV = "stats.csv"

PathLike = str | os.PathLike[str]
Scalar = int | float


class StatsError(AnalysisError, ValueError):
    """A stats file that is not in the simulator's format; the message names the file."""


@dataclass(frozen=True)
class Distribution:
    """Summary of observed values: count, sum, mean, min, max and standard deviation."""

    count: int
    sum: float
    mean: float
    min: float
    max: float
    stddev: float

    def flat(self) -> dict[str, Scalar]:
        return {f.name: getattr(self, f.name) for f in fields(self)}


@dataclass(frozen=True)
class Histogram:
    """Fixed-width buckets over [lo, hi) plus under/overflow and an exact summary."""

    lo: float
    hi: float
    buckets: tuple[int, ...]
    underflow: int
    overflow: int
    count: int
    mean: float
    min: float
    max: float

    @property
    def edges(self) -> list[float]:
        """Bucket edges, len(buckets) + 1 of them, for plotting."""
        n = len(self.buckets)
        width = (self.hi - self.lo) / n if n else 0.0
        return [self.lo + i * width for i in range(n + 1)]

    def flat(self) -> dict[str, Scalar]:
        """Every field but the buckets, which do not fit in one table cell."""
        return {f.name: getattr(self, f.name) for f in fields(self) if f.name != "buckets"}


Stat = int | float | Distribution | Histogram


@dataclass(frozen=True)
class Provenance:
    """Where a result came from; any field the writer adds later lands in ``extra``."""

    blursim_version: str | None = None
    git_revision: str | None = None
    config_hash: str | None = None
    seed: int | None = None
    host: str | None = None
    isa: str | None = None
    wall_seconds: float | None = None
    peak_rss_bytes: int | None = None
    started_utc: str | None = None
    extra: Mapping[str, Any] | None = None

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> Provenance:
        known = {f.name for f in fields(cls)} - {"extra"}
        extra = {k: v for k, v in data.items() if k not in known}
        return cls(**{k: v for k, v in data.items() if k in known}, extra=extra)

    def as_dict(self) -> dict[str, Any]:
        out = {f.name: getattr(self, f.name) for f in fields(self) if f.name != "extra"}
        out.update(self.extra or {})
        return out


_DISTRIBUTION_KEYS = frozenset(f.name for f in fields(Distribution))
_HISTOGRAM_KEYS = frozenset(f.name for f in fields(Histogram))


def _number(value: Any, *, integer: bool, where: str, source: Path) -> Scalar:
    """A JSON number of the right kind. ``null`` reads as NaN where a float is allowed,
    because JSON has no NaN and the writer may emit null for one (e.g. a ratio of 0/0)."""
    if isinstance(value, bool):
        raise StatsError(f"{source}: {where} is a boolean, expected a number")
    if integer:
        if isinstance(value, int):
            return value
        if isinstance(value, float) and value.is_integer():
            return int(value)
        raise StatsError(f"{source}: {where} is {value!r}, expected an integer")
    if value is None:
        return math.nan
    if isinstance(value, int | float):
        return float(value)
    raise StatsError(f"{source}: {where} is {value!r}, expected a number")


def _distribution(node: Mapping[str, Any], name: str, source: Path) -> Distribution:
    return Distribution(
        count=_number(node["count"], integer=True, where=f"{name}.count", source=source),
        **{
            k: _number(node[k], integer=False, where=f"{name}.{k}", source=source)
            for k in ("sum", "mean", "min", "max", "stddev")
        },
    )


def _histogram(node: Mapping[str, Any], name: str, source: Path) -> Histogram:
    buckets = node["buckets"]
    if not isinstance(buckets, list):
        raise StatsError(f"{source}: {name}.buckets is not a list")
    ints = {"underflow", "overflow", "count"}
    values = {
        k: _number(node[k], integer=k in ints, where=f"{name}.{k}", source=source)
        for k in _HISTOGRAM_KEYS - {"buckets"}
    }
    return Histogram(
        buckets=tuple(
            _number(b, integer=True, where=f"{name}.buckets[{i}]", source=source)
            for i, b in enumerate(buckets)
        ),
        **values,
    )


def _leaf_kind(node: Mapping[str, Any], name: str, source: Path) -> str | None:
    """'distribution' or 'histogram' if this object is one, else None (a group of stats).

    A histogram is recognised by its bucket list, a distribution by having all of its fields
    as scalars. Extra fields are ignored, so the writer may add some; a missing one is an
    error rather than a half-read statistic.
    """
    if isinstance(node.get("buckets"), list):
        missing = _HISTOGRAM_KEYS - frozenset(node)
        if missing:
            raise StatsError(f"{source}: histogram {name!r} lacks {', '.join(sorted(missing))}")
        return "histogram"
    if frozenset(node) >= _DISTRIBUTION_KEYS and not any(
        isinstance(v, dict | list) for v in node.values()
    ):
        return "distribution"
    return None


def _walk(node: Mapping[str, Any], prefix: str, out: dict[str, Stat], source: Path) -> None:
    for key, value in node.items():
        name = f"{prefix}.{key}" if prefix else key
        if isinstance(value, bool):
            raise StatsError(f"{source}: statistic {name!r} is a boolean, expected a number")
        if isinstance(value, int):
            out[name] = value
        elif isinstance(value, float) or value is None:
            out[name] = math.nan if value is None else value
        elif isinstance(value, dict):
            kind = _leaf_kind(value, name, source)
            if kind == "histogram":
                out[name] = _histogram(value, name, source)
            elif kind == "distribution":
                out[name] = _distribution(value, name, source)
            elif value:
                _walk(value, name, out, source)
            else:
                raise StatsError(f"{source}: statistic group {name!r} is empty")
        else:
            raise StatsError(
                f"{source}: statistic {name!r} is {value!r}, which is not a "
                f"counter, value, distribution or histogram"
            )


class Stats(Mapping[str, Stat]):
    """The statistics of one run, by dotted name (``stats["cache.hits"]``).

    Iterating gives the statistic names; a flattened field such as ``"aas.spacing_par.mean"``
    can be looked up too.
    """

    def __init__(
        self, stats: Mapping[str, Stat], provenance: Provenance, source: Path | None = None
    ) -> None:
        self._stats = dict(stats)
        self.provenance = provenance
        self.source = source

    def __getitem__(self, name: str) -> Stat:
        if name in self._stats:
            return self._stats[name]
        flat = self.flat()
        if name in flat:
            return flat[name]
        raise KeyError(self._missing_message(name))

    def __iter__(self) -> Iterator[str]:
        return iter(self._stats)

    def __len__(self) -> int:
        return len(self._stats)

    def __repr__(self) -> str:
        where = f" from {self.source}" if self.source else ""
        return f"<Stats: {len(self)} statistics{where}>"

    def _missing_message(self, name: str) -> str:
        import difflib

        where = f" in {self.source}" if self.source else ""
        close = difflib.get_close_matches(name, list(self.flat()), n=3)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        return f"no statistic {name!r}{where}{hint}"

    def group(self, prefix: str) -> dict[str, Stat]:
        """The statistics under ``prefix`` (e.g. ``"cache"``), keyed by the rest of the name."""
        head = prefix.rstrip(".") + "."
        return {name[len(head) :]: v for name, v in self._stats.items() if name.startswith(head)}

    def flat(self) -> dict[str, Scalar]:
        """Every statistic as scalars: distribution and histogram fields become ``name.field``
        (histogram buckets are left out)."""
        out: dict[str, Scalar] = {}
        for name, value in self._stats.items():
            if isinstance(value, Distribution | Histogram):
                for field, scalar in value.flat().items():
                    out[f"{name}.{field}"] = scalar
            else:
                out[name] = value
        return out

    def to_frame(self, provenance: bool = True) -> pandas.DataFrame:
        """A one-row DataFrame of ``flat()``; with ``provenance``, its fields are added as
        ``provenance.<field>`` columns so rows from many runs stay traceable."""
        import pandas

        row: dict[str, Any] = dict(self.flat())
        if provenance:
            row.update({f"provenance.{k}": v for k, v in self.provenance.as_dict().items()})
        return pandas.DataFrame([row])


def _resolve(path: PathLike, filename: str) -> Path:
    """``path`` itself, or ``path/filename`` if it is a run's output folder."""
    p = Path(path)
    if p.is_dir():
        p = p / filename
        if not p.is_file():
            raise FileNotFoundError(
                errno.ENOENT,
                f"no {filename} in the run folder {p.parent} (did the run finish?)",
                str(p),
            )
    elif not p.is_file():
        raise FileNotFoundError(
            errno.ENOENT,
            f"no such file or run folder: {p} (expected {filename} or a folder holding one)",
            str(p),
        )
    return p


def parse(data: Any, source: Path | None = None) -> Stats:
    """Stats from already-decoded stats.json content (``source`` is only for messages)."""
    src = source if source is not None else Path("<stats>")
    if not isinstance(data, dict):
        raise StatsError(f"{src}: expected a JSON object with 'provenance' and 'stats'")
    for key in ("provenance", "stats"):
        if not isinstance(data.get(key), dict):
            raise StatsError(f"{src}: missing or malformed {key!r} object")
    flat: dict[str, Stat] = {}
    _walk(data["stats"], "", flat, src)
    return Stats(flat, Provenance.from_json(data["provenance"]), source)


def load(path_or_dir: PathLike) -> Stats:
    """Read ``stats.json`` (a file, or a run's output folder that holds one)."""
    path = _resolve(path_or_dir, STATS_JSON)
    try:
        with path.open(encoding="utf-8") as f:
            data = json.load(f)
    except json.JSONDecodeError as exc:
        raise StatsError(f"{path}: not valid JSON ({exc})") from None
    except UnicodeDecodeError as exc:
        raise StatsError(f"{path}: not UTF-8 text ({exc})") from None
    return parse(data, path)


def load_csv(path_or_dir: PathLike) -> pandas.DataFrame:
    """Read ``stats.csv``: one header of dotted names and exactly one row of values."""
    import pandas

    path = _resolve(path_or_dir, STATS_CSV)
    with path.open(encoding="utf-8", newline="") as f:
        rows = [row for row in csv.reader(f) if row]
    if len(rows) != 2:
        raise StatsError(f"{path}: expected a header and one row, found {len(rows)} line(s)")
    header, values = rows
    if len(header) != len(values):
        raise StatsError(f"{path}: header has {len(header)} columns but the row has {len(values)}")
    if len(set(header)) != len(header):
        raise StatsError(f"{path}: duplicate column names in the header")
    try:
        frame = pandas.read_csv(path)
    except (pandas.errors.ParserError, ValueError) as exc:
        raise StatsError(f"{path}: {exc}") from None
    return frame
