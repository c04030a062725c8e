"""The table plots, the headline table and the report read: a study's or a sweep's points.

``load(path)`` takes a study folder (``python -m blursim study``), a sweep folder (``python -m
blursim sweep``) or a results file and gives a Dataset: one row per finished point, with

- the columns of the sweep's results table (results.py): ``point.index``, ``point.hash``,
  ``point.name`` (named points only), ``scene``, ``seed``, every statistic, ``provenance.*``;
- ``part``: the part of the study the row comes from (a plain sweep: the sweep's name);
- ``point.dir``: the point's folder, relative to the dataset's root;
- ``point.label``: the point's name, or one made from its config (``DS 1k``, ``AAS 64``,
  ``supersample``);
- ``config.<key>`` for every key of the point's resolved config (config.resolved.yaml), not
  only the swept ones;
- ``point.is_reference`` and, for the points compared with a reference (image_error.py),
  ``error.reference`` (its hash), ``error.rmse``, ``error.psnr``, ``error.flip``,
  ``error.identical`` and ``error.map`` (the error map, relative to the root).

A study stores this table as ``table.parquet`` / ``table.csv``; for a sweep folder it is built
when loaded (image errors are cached in the sweep's ``errors/`` folder).
"""

from __future__ import annotations

import functools
import json
import math
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas
import yaml

from blursim import results
from blursim.image_error import (
    ERRORS_DIR,
    ImageErrorMetrics,
    cached_point_error,
    content_key,
    point_error,
)
from blursim.processes import map_in_processes, workers_for
from blursim.strict_yaml import Loader as FastLoader
from blursim.study_spec import DEFAULT_REFERENCE, NON_IMAGE_SECTIONS

PathLike = str | os.PathLike[str]
TABLE_PARQUET = "table.parquet"
TABLE_CSV = "table.csv"
STUDY_JSON = "study.json"
RESOLVED = "config.resolved.yaml"

MODE = "config.shading.mode"
CAPACITY = "config.cache.capacity_quads"
# The simulator's largest cache: the top of the range of its config key cache.capacity_quads
# (`.max` of that key in sim/config/run_config.hpp). A point with it is "unbounded" and must
# evict nothing. A copy, because a report is made from a folder without running the simulator;
# tests/python/test_simulator_contract.py checks it against `blursim info --json`.
UNBOUNDED_QUADS = 1 << 20


def capacity_label(quads: Any) -> str:
    """1024 -> '1k', 16384 -> '16k', 1048576 -> '1M', 64 -> '64'."""
    try:
        q = int(quads)
    except (TypeError, ValueError):
        return str(quads)
    if q >= 1 << 20 and q % (1 << 20) == 0:
        return f"{q >> 20}M"
    if q >= 1024 and q % 1024 == 0:
        return f"{q >> 10}k"
    return str(q)


def mode_name(mode: Any) -> str:
    names = {
        "ds": "DS",
        "aas": "AAS",
        "aas_split": "AAS split",
        "cps": "CPS",
        "texture_space": "TSS",
        "supersample": "supersample",
    }
    return names.get(str(mode), str(mode))


def derived_label(mode: Any, capacity: Any) -> str:
    """A point's label from its config: 'supersample', 'DS 1k', 'AAS 64'."""
    if str(mode) == "supersample":
        return "supersample"
    return f"{mode_name(mode)} {capacity_label(capacity)}"


def flatten(node: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """A nested mapping as dotted keys, in the mapping's order (an empty section gives none)."""
    out: dict[str, Any] = {}
    for key, value in node.items():
        name = f"{prefix}.{key}" if prefix else str(key)
        if isinstance(value, Mapping):
            out.update(flatten(value, name))
        else:
            out[name] = value
    return out


def resolved_config(point_dir: Path) -> dict[str, Any]:
    """The point's resolved config, flattened (``{"shading.mode": "ds", ...}``)."""
    with (point_dir / RESOLVED).open(encoding="utf-8") as f:
        return flatten(yaml.load(f, Loader=FastLoader) or {})  # libyaml's safe loader where present


def image_key(config: Mapping[str, Any], pinned: Sequence[str] = ()) -> str:
    """What a point renders (its config outside the shading, cache and output sections): a point
    and its reference must agree on it. Keys the reference selector pins (``pinned``, e.g.
    ``frame.spp`` for a ground truth at 64 spp) are left out: the selector fixes them."""
    kept = {
        k: v for k, v in config.items() if not k.startswith(NON_IMAGE_SECTIONS) and k not in pinned
    }
    return json.dumps(kept, sort_keys=True, default=str)


@dataclass
class Dataset:
    """The points of a study or a sweep, and what the study says about them."""

    frame: pandas.DataFrame
    root: Path
    title: str
    kind: str  # "study", "sweep" or "table"
    names: list[str] = field(default_factory=list)  # the headline's named points, in order
    ratios: list[tuple[str, str]] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    meta: dict[str, Any] = field(default_factory=dict)

    def point_dir(self, row: Mapping[str, Any]) -> Path:
        return self.root / str(row["point.dir"])

    def unique(self) -> pandas.DataFrame:
        """One row per distinct point (a point two parts share appears once, in the first)."""
        return self.frame.drop_duplicates("point.hash", keep="first").reset_index(drop=True)

    @property
    def scenes(self) -> list[str]:
        return list(dict.fromkeys(self.frame["scene"]))

    def has(self, column: str) -> bool:
        return column in self.frame.columns and bool(self.frame[column].notna().any())


# Config keys that never tell two configurations of a sweep apart in a label: the scene and the
# seed have their own columns, and the mode and capacity are the label's own words.
_LABEL_IGNORED = ("config.scene", "config.seed", MODE, CAPACITY)


def short_names(keys: Sequence[str]) -> dict[str, str]:
    """``config.aas.epsilon`` -> ``epsilon``, unless another key ends the same way (or it is a
    bare ``mode``): then the key without ``config.``."""
    last = [k.rsplit(".", 1)[-1] for k in keys]
    return {
        k: (s if s != "mode" and last.count(s) == 1 else k.removeprefix("config."))
        for k, s in zip(keys, last, strict=True)
    }


def value_text(value: Any) -> str:
    """A config value as a label shows it: 4.0 -> '4', 0.05 -> '0.05', 'lru' -> 'lru'."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        return str(value)
    if math.isnan(value):
        return str(value)
    return str(int(value)) if value == int(value) else f"{value:g}"


def distinct_labels(frame: pandas.DataFrame, labels: Sequence[str]) -> list[str]:
    """``labels`` with, where several configurations share one (a sweep's 24 "AAS 64" points),
    the config keys that differ among them appended: "AAS 64, epsilon=0.05, max_spacing=4"."""
    out = list(labels)
    cfg = [c for c in frame.columns if c.startswith("config.") and c not in _LABEL_IGNORED]
    for label in dict.fromkeys(labels):
        rows = [i for i, lab in enumerate(labels) if lab == label]
        sub = frame.iloc[rows]
        varying = [c for c in cfg if sub[c].astype(str).nunique() > 1]
        short = short_names(varying)
        for i in rows if varying else ():
            r = frame.iloc[i]
            out[i] = label + ", " + ", ".join(f"{short[c]}={value_text(r[c])}" for c in varying)
    return out


def with_points(
    frame: pandas.DataFrame, part: str, points_rel: str, root: Path
) -> pandas.DataFrame:
    """A results table with ``part``, ``point.dir``, every resolved config key and a label."""
    frame = frame.copy()
    frame.insert(0, "part", part)
    frame["point.dir"] = [f"{points_rel}/{h}" for h in frame["point.hash"]]
    configs = [resolved_config(root / d) for d in frame["point.dir"]]
    keys = list(dict.fromkeys(k for c in configs for k in c))
    extra = {
        f"config.{k}": [results.table_cell(c.get(k)) for c in configs]
        for k in keys
        if f"config.{k}" not in frame.columns
    }
    frame = pandas.concat([frame, pandas.DataFrame(extra, index=frame.index)], axis=1)
    labels = distinct_labels(
        frame, [derived_label(m, c) for m, c in zip(frame[MODE], frame[CAPACITY], strict=True)]
    )
    if "point.name" in frame.columns:
        labels = [
            n if isinstance(n, str) and n else lab
            for n, lab in zip(frame["point.name"], labels, strict=True)
        ]
    frame["point.label"] = labels
    return frame


def _matches(row: Mapping[str, Any], selector: Mapping[str, Any]) -> bool:
    for key, want in selector.items():
        got = row.get(f"config.{key}")
        if got != want and str(got) != str(want):
            return False
    return True


def add_errors(
    frame: pandas.DataFrame,
    root: Path,
    reference: Mapping[str, Any] | None = None,
    *,
    part_references: Mapping[str, Mapping[str, Any]] | None = None,
    parts_without_flip: Iterable[str] = (),
    jobs: int | None = None,
    binary: PathLike | None = None,
    progress: Callable[[str], None] | None = None,
) -> pandas.DataFrame:
    """Mark the references and compare every other point with its own (see the module doc).

    A row's reference selector is its part's entry in ``part_references``, else ``reference``.
    Its reference is the first row of any part that the selector matches and that renders the
    same image key (image_key, with the selector's own keys left out). The rows of the parts in
    ``parts_without_flip`` get no FLIP (error.flip NaN) unless a row of another part has the
    same pair of images."""
    default = dict(reference or DEFAULT_REFERENCE)
    per_part = {name: dict(sel) for name, sel in (part_references or {}).items()}
    frame = frame.copy()
    rows = frame.to_dict("records")
    configs = [
        {k[len("config.") :]: v for k, v in r.items() if k.startswith("config.")} for r in rows
    ]
    selectors = [per_part.get(str(r.get("part")), default) for r in rows]
    is_ref = [_matches(r, sel) for r, sel in zip(rows, selectors, strict=True)]
    tags = [json.dumps(sel, sort_keys=True, default=str) for sel in selectors]
    refs: dict[tuple[str, str], int] = {}  # (selector, image key) -> first matching row
    for tag, sel in dict(zip(tags, selectors, strict=True)).items():
        for j, r in enumerate(rows):
            if _matches(r, sel):
                refs.setdefault((tag, image_key(configs[j], list(sel))), j)
    frame["point.is_reference"] = is_ref
    pairs = {}
    for i, r in enumerate(rows):
        j = refs.get((tags[i], image_key(configs[i], list(selectors[i]))))
        if not is_ref[i] and j is not None:
            pairs[i] = (root / r["point.dir"], root / rows[j]["point.dir"])
    errors_dir = root / ERRORS_DIR
    unique = {(a, b) for a, b in pairs.values()}
    no_flip = set(parts_without_flip)
    flip_pairs = {ab for i, ab in pairs.items() if str(rows[i].get("part")) not in no_flip}
    if progress and unique:
        progress(
            f"comparing {len(unique)} image(s) with their references (blursim image "
            f"compare) into {errors_dir}"
        )
    # What the cache holds is read here. Of the rest, one pair per distinct content (the same
    # frames, and FLIP or not) is compared on worker processes, whose FLIP would otherwise hold
    # the GIL one pair at a time (processes.py); the others then find their comparisons in the
    # caches by content, here.
    done = {ab: cached_point_error(*ab, errors_dir, flip=ab in flip_pairs) for ab in sorted(unique)}
    first: dict[tuple[Any, ...], tuple[Path, Path]] = {}
    later = []
    for ab, e in done.items():
        if e is None:
            try:
                key = (content_key(*ab), ab in flip_pairs)
            except OSError:  # an image missing: point_error says so
                key = (ab, ab in flip_pairs)
            if first.setdefault(key, ab) != ab:
                later.append(ab)
    compare = functools.partial(_compare_pair, errors_dir=errors_dir, binary=binary)
    todo = list(first.values())
    compared = map_in_processes(
        compare, [(a, b, (a, b) in flip_pairs) for a, b in todo], workers=workers_for(jobs)
    )
    done.update(zip(todo, compared, strict=True))
    done.update({(a, b): compare((a, b, (a, b) in flip_pairs)) for a, b in later})
    cols: dict[str, list[Any]] = {
        c: []
        for c in (
            "error.reference",
            "error.rmse",
            "error.psnr",
            "error.flip",
            "error.identical",
            "error.map",
        )
    }
    for i in range(len(rows)):
        e = done.get(pairs[i]) if i in pairs else None
        cols["error.reference"].append(e.reference if e else None)
        cols["error.rmse"].append(e.rmse if e else math.nan)
        cols["error.psnr"].append(e.psnr if e else math.nan)
        cols["error.flip"].append(e.flip if e else math.nan)
        cols["error.identical"].append(e.identical if e else None)
        cols["error.map"].append(str(e.error_map.relative_to(root)) if e else None)
    for name, values in cols.items():
        frame[name] = values
    return frame


def _compare_pair(
    pair: tuple[Path, Path, bool], *, errors_dir: Path, binary: PathLike | None
) -> ImageErrorMetrics:
    """point_error of (point, reference, with FLIP) on a worker process of add_errors."""
    point, reference, flip = pair
    return point_error(point, reference, errors_dir, binary=binary, flip=flip)


def write_table(frame: pandas.DataFrame, root: Path) -> None:
    """``table.parquet`` and ``table.csv`` in ``root`` (each written whole, then renamed)."""
    results.write_pair(
        results.build_table(frame.to_dict("records")), root / TABLE_PARQUET, root / TABLE_CSV
    )


def _from_sweep(folder: Path, **kw: Any) -> Dataset:
    manifest = folder / "sweep.json"
    name = folder.name
    if manifest.is_file():
        name = json.loads(manifest.read_text(encoding="utf-8")).get("sweep", name)
    frame = with_points(results.load(folder), name, "points", folder)
    frame = add_errors(frame, folder, **kw)
    return Dataset(frame, folder, name, "sweep")


def load(path: PathLike, **kw: Any) -> Dataset:
    """A Dataset from a study folder, a sweep folder, or a table / results file (whose folder
    must hold the points). ``kw`` go to add_errors when a sweep's errors are computed."""
    p = Path(path).resolve()
    if p.is_dir() and (p / STUDY_JSON).is_file() and (p / TABLE_PARQUET).is_file():
        meta = json.loads((p / STUDY_JSON).read_text(encoding="utf-8"))
        frame = pandas.read_parquet(p / TABLE_PARQUET, engine="pyarrow")
        return Dataset(
            frame,
            p,
            meta.get("name", p.name),
            "study",
            names=list(meta.get("names", [])),
            ratios=[tuple(r) for r in meta.get("ratios", [])],
            notes=list(meta.get("notes", [])),
            meta=meta,
        )
    if p.is_dir():
        return _from_sweep(p, **kw)
    if p.name in (TABLE_PARQUET, TABLE_CSV) and (p.parent / STUDY_JSON).is_file():
        return load(p.parent)
    if p.name in (results.RESULTS_PARQUET, results.RESULTS_CSV):
        return _from_sweep(p.parent, **kw)
    raise results.NoResultsError(
        f"{p}: not a study folder (table.parquet and study.json), a sweep "
        f"folder (results.parquet) or a results file"
    )


def ordered(values: Sequence[Any], order: Sequence[Any]) -> list[Any]:
    """``values`` (distinct) with those in ``order`` first, in that order."""
    first = [v for v in order if v in values]
    return first + [v for v in values if v not in first]
