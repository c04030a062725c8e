"""Sweep files: their schema, strict validation, and expansion into points.

A sweep file names a base config and what to vary; every point is that base plus ``--set``
overrides, one scene and one seed. The file format (README, "Sweeps")::

    name: cache_capacity            # optional: the file's stem
    description: free text          # optional
    base: ../ds_1k.yaml             # the run config every point starts from (required)
    set: {frame.width: 320}         # overrides fixed for every point
    axes:                           # cartesian product, first key slowest
      cache.capacity_quads: [16, 64, 256]
      shading.mode: [ds]
    zip:                            # groups of keys varied together (lists of equal length);
      - {frame.width: [64, 128], frame.height: [36, 72]}   # each group is one axis of the product
    points:                         # explicit points, added after the product's
      - {shading.mode: supersample, cache.capacity_quads: null}   # null: the base's value
    # or named: a mapping of name -> point; the names become the table's `point.name` column
    # points: {reference: {shading.mode: supersample}, DS 1k: {cache.capacity_quads: 1024}}
    scenes:                         # scene YAMLs or traces; rows carry the stem or `name`
      - ../../traces/scenes/courtyard.yaml
      - {name: arena, path: ../../traces/scenes/arena.yaml}
    seeds: 3                        # seeds 1, 2, 3; or a list such as [1, 7, 42]
    share_rasterization: true       # optional: points that differ only in their caches
                                    # (cache.capacity_quads, cache.ways, cache.policy,
                                    # cache.across_frames) and shading (shading.mode,
                                    # shading.ds_spacing, aas.*) share one rasterization

Paths are relative to the sweep file. Points are ordered scene, then combination, then seed.
Unknown keys (of the file, or config keys that ``blursim info`` does not declare) are errors
naming ``file:line:column`` and the closest known spelling; values are checked by the
simulator itself, point by point, so one bad value fails that point and not the sweep.
"""

from __future__ import annotations

import itertools
import json
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

from blursim.strict_yaml import Node, SpecError, check_keys, did_you_mean, load

TOP_LEVEL_KEYS = (
    "name",
    "description",
    "base",
    "set",
    "axes",
    "zip",
    "points",
    "scenes",
    "seeds",
    "share_rasterization",
)
# Keys only a study file (study_spec.py) has; a sweep file naming one is pointed at `study`.
STUDY_ONLY_KEYS = ("reference", "ratios", "parts", "variants")
SCENE_KEYS = ("name", "path")
RENAMED_GROUPING = "group_cache_variants"  # the key share_rasterization was
# Config keys a sweep sets through its own sections rather than as overrides.
RESERVED = {"scene": "list scenes under `scenes:`", "seed": "list seeds under `seeds:`"}

Scalar = str | int | float | bool | None


class SweepSpecError(SpecError):
    """A sweep file that is not valid; the message names file:line:column and the problem."""


@dataclass(frozen=True)
class Scene:
    """A scene of the sweep: the name its table rows carry, and the file (absolute)."""

    name: str
    path: Path


@dataclass(frozen=True)
class Axis:
    """One axis of the product: one key (from ``axes``) or several varied together (``zip``)."""

    keys: tuple[str, ...]
    values: tuple[tuple[Scalar, ...], ...]


@dataclass(frozen=True)
class Point:
    """One run of the sweep, before the simulator has resolved it."""

    index: int
    values: dict[str, Scalar]
    scene: Scene | None
    seed: int | None
    fixed: dict[str, Scalar] = field(default_factory=dict, repr=False)
    name: str | None = None  # the name of a named explicit point, else None

    def overrides(self) -> dict[str, Scalar]:
        """Every ``--set`` of this point, in order: fixed, swept, scene, seed. A value of null
        sets nothing: the key keeps the base config's value (for a key that means nothing in
        this point, e.g. the cache of a supersample point, which would warn if it were set)."""
        out: dict[str, Scalar] = {
            k: v for k, v in {**self.fixed, **self.values}.items() if v is not None
        }
        if self.scene is not None:
            out["scene"] = str(self.scene.path)
        if self.seed is not None:
            out["seed"] = self.seed
        return out

    def label(self) -> str:
        """``key=value, ...`` for messages."""
        parts = [f"{k}={v}" for k, v in self.values.items()]
        if self.name is not None:
            parts.insert(0, repr(self.name))
        if self.scene is not None:
            parts.append(f"scene={self.scene.name}")
        if self.seed is not None:
            parts.append(f"seed={self.seed}")
        return ", ".join(parts) if parts else "(the base config)"


@dataclass(frozen=True)
class SweepSpec:
    """A validated sweep file."""

    path: Path
    name: str
    description: str
    base: Path
    fixed: dict[str, Scalar]
    axes: tuple[Axis, ...]
    points: tuple[dict[str, Scalar], ...]
    scenes: tuple[Scene, ...] | None
    seeds: tuple[int, ...] | None
    point_names: tuple[str, ...] = ()  # names of the explicit points, when they are named
    # Points that differ only in their caches and shading run as one `blursim run --variants`
    # (sweep_exec).
    share_rasterization: bool = False

    @property
    def folder(self) -> Path:
        """Where relative paths in the file (and in its override values) are resolved."""
        return self.path.parent

    @property
    def swept_keys(self) -> list[str]:
        """Every key that varies between points, in the order the file gives them."""
        keys: list[str] = []
        for axis in self.axes:
            keys += [k for k in axis.keys if k not in keys]
        for point in self.points:
            keys += [k for k in point if k not in keys]
        return keys

    def combinations(self) -> list[dict[str, Scalar]]:
        """The overrides of the product of the axes, then the explicit points."""
        combos: list[dict[str, Scalar]] = []
        if self.axes:
            for choice in itertools.product(*(axis.values for axis in self.axes)):
                combo: dict[str, Scalar] = {}
                for axis, values in zip(self.axes, choice, strict=True):
                    combo.update(zip(axis.keys, values, strict=True))
                combos.append(combo)
        combos += [dict(p) for p in self.points]
        return combos or [{}]

    def combination_names(self) -> list[str | None]:
        """The name of each of ``combinations()``: the explicit points' names, else None."""
        combos = self.combinations()
        names: list[str | None] = [None] * len(combos)
        if self.point_names:
            names[len(combos) - len(self.point_names) :] = self.point_names
        return names

    def expand(self) -> list[Point]:
        """Every point: for each scene, each combination, each seed."""
        scenes: tuple[Scene | None, ...] = self.scenes or (None,)
        seeds: tuple[int | None, ...] = self.seeds or (None,)
        points: list[Point] = []
        combos = list(zip(self.combinations(), self.combination_names(), strict=True))
        for scene in scenes:
            for combo, name in combos:
                for seed in seeds:
                    points.append(Point(len(points), combo, scene, seed, dict(self.fixed), name))
        return points


def _string(value: Node, what: str) -> str:
    text = value.value()
    if not isinstance(text, str) or not text:
        raise value.error(f"{what} must be a non-empty string, found a {value.kind}")
    return text


def _file(value: Node, folder: Path, what: str) -> Path:
    path = (folder / _string(value, what)).resolve()
    if not path.is_file():
        raise value.error(
            f"{what} {value.value()!r} does not exist (looked for {path}; paths "
            f"are relative to the sweep file)"
        )
    return path


def _bool(value: Node, what: str) -> bool:
    flag = value.value()
    if not isinstance(flag, bool):
        raise value.error(f"{what} must be true or false, found {flag!r}")
    return flag


def _scalar(value: Node, key: str) -> Scalar:
    if value.is_mapping() or value.is_list():
        raise value.error(f"the value of `{key}` must be a single value, found a {value.kind}")
    return value.value()


class _Keys:
    """Checks config key paths: known to the simulator, not reserved, swept in one place."""

    def __init__(self, known: Iterable[str] | None) -> None:
        self.known = None if known is None else list(known)
        self.owner: dict[str, str] = {}

    def check(self, name: str, key: Node, section: str, *, claim: bool = True) -> None:
        if name in RESERVED:
            raise key.error(f"`{name}` cannot be set in `{section}`: {RESERVED[name]}")
        if self.known is not None and name not in self.known:
            raise key.error(
                f"unknown config key `{name}` in `{section}`"
                f"{did_you_mean(name, self.known)} (`blursim info` lists every key)"
            )
        if not claim:
            return
        if name in self.owner:
            raise key.error(
                f"`{name}` is already {self.owner[name]}; a key is either fixed "
                f"in `set` or varied by one axis"
            )
        self.owner[name] = "fixed in `set`" if section == "set" else f"varied in `{section}`"


def _values(value: Node, key: str, section: str, *, distinct: bool = True) -> tuple[Scalar, ...]:
    """The list of values of one key; an axis's must be distinct (a zipped key's need not be:
    its group's combinations must)."""
    elements = value.elements() if value.is_list() else None
    if not elements:
        raise value.error(
            f"`{key}` in `{section}` must be a non-empty list of values, found "
            f"{'an empty list' if elements == [] else 'a ' + value.kind}"
        )
    out: list[Scalar] = []
    for element in elements:
        v = _scalar(element, key)
        if distinct and any(type(v) is type(o) and v == o for o in out):
            raise element.error(f"`{key}` lists {v!r} twice")
        out.append(v)
    return tuple(out)


def _axes(value: Node, keys: _Keys) -> list[Axis]:
    axes = []
    for name, key, values in value.items():
        keys.check(name, key, "axes")
        axes.append(Axis((name,), tuple((v,) for v in _values(values, name, "axes"))))
    return axes


def _zip(value: Node, keys: _Keys) -> list[Axis]:
    groups = [value] if value.is_mapping() else value.elements() if value.is_list() else None
    if groups is None:
        raise value.error(
            f"`zip` must be a list of groups such as "
            f"`- {{frame.width: [64, 128], frame.height: [36, 72]}}`, found a "
            f"{value.kind}"
        )
    axes = []
    for group in groups:
        columns: list[tuple[str, Node, tuple[Scalar, ...]]] = []
        for name, key, values in group.items():
            keys.check(name, key, "zip")
            columns.append((name, key, _values(values, name, "zip", distinct=False)))
        if not columns:
            raise group.error("a `zip` group must vary at least one key")
        length = len(columns[0][2])
        for name, key, vals in columns[1:]:
            if len(vals) != length:
                raise key.error(
                    f"zipped lists must be of equal length: `{name}` has "
                    f"{len(vals)} value{'s' if len(vals) != 1 else ''}, "
                    f"`{columns[0][0]}` has {length}"
                )
        rows = tuple(zip(*(vals for _, _, vals in columns), strict=True))
        if len(set(map(repr, rows))) != len(rows):
            raise group.error("a `zip` group lists the same combination twice")
        axes.append(Axis(tuple(name for name, _, _ in columns), rows))
    return axes


def _named_points(value: Node, keys: _Keys) -> tuple[list[dict[str, Scalar]], list[str]]:
    """``points`` as a list (names empty) or as a mapping of name -> point."""
    if not value.is_mapping():
        return _points(value.elements(), keys), []
    names: list[str] = []
    elements: list[Node] = []
    for name, key, element in value.items():
        if not name.strip():
            raise key.error("a point's name must not be empty")
        names.append(name)
        elements.append(element)
    return _points(elements, keys), names


def _points(elements: list[Node], keys: _Keys) -> list[dict[str, Scalar]]:
    points: list[dict[str, Scalar]] = []
    seen: dict[str, Node] = {}
    for element in elements:
        if not element.is_mapping():
            raise element.error(
                f"each entry of `points` must be a mapping of config keys to "
                f"values, found a {element.kind}"
            )
        point: dict[str, Scalar] = {}
        for name, key, v in element.items():
            keys.check(name, key, "points", claim=False)
            if keys.owner.get(name) == "fixed in `set`":
                raise key.error(
                    f"`{name}` is already fixed in `set`; a key is either fixed in `set` or varied"
                )
            point[name] = _scalar(v, name)
        ident = json.dumps(point, sort_keys=True, default=str)
        if ident in seen:
            raise element.error(f"this point repeats the one at {seen[ident].where}")
        seen[ident] = element
        points.append(point)
    return points


def _scenes(value: Node, folder: Path) -> tuple[Scene, ...]:
    elements = value.elements()
    if not elements:
        raise value.error(
            "`scenes` must list at least one scene (or be left out to use the base config's scene)"
        )
    scenes: list[Scene] = []
    for element in elements:
        if element.is_mapping():
            entry = check_keys(element, SCENE_KEYS, "a scene")
            if "path" not in entry:
                raise element.error("a scene entry needs `path` (and may give `name`)")
            path = _file(entry["path"][1], folder, "scene")
            name = _string(entry["name"][1], "a scene's name") if "name" in entry else path.stem
        else:
            path = _file(element, folder, "scene")
            name = path.stem
        clash = next((s for s in scenes if s.name == name), None)
        if clash is not None:
            raise element.error(
                f"two scenes are named `{name}`; give one a `name:` "
                f"(`- {{name: other, path: ...}}`)"
            )
        scenes.append(Scene(name, path))
    return tuple(scenes)


def _seeds(value: Node) -> tuple[int, ...]:
    raw = value.value()
    if isinstance(raw, int) and not isinstance(raw, bool):
        if raw < 1:
            raise value.error(f"`seeds` as a count must be at least 1, found {raw}")
        return tuple(range(1, raw + 1))
    if not value.is_list() or not raw:
        raise value.error(
            f"`seeds` must be a count (3 gives seeds 1, 2, 3) or a non-empty list "
            f"of seeds, found {'an empty list' if raw == [] else 'a ' + value.kind}"
        )
    seeds: list[int] = []
    for element in value.elements():
        seed = element.value()
        if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
            raise element.error(f"a seed must be an integer >= 0, found {seed!r}")
        if seed in seeds:
            raise element.error(f"seed {seed} is listed twice")
        seeds.append(seed)
    return tuple(seeds)


def load_spec(path: str | Path, config_keys: Iterable[str] | None = None) -> SweepSpec:
    """Read and validate a sweep file.

    ``config_keys`` are the config key paths the simulator declares (``blursim info``); when
    given, every key the file sets or varies must be one of them. Raises SweepSpecError.
    """
    source = Path(path)
    try:
        root = load(source)
    except SpecError as exc:
        raise SweepSpecError(str(exc)) from None
    try:
        return _parse(root, source, config_keys)
    except SpecError as exc:
        raise SweepSpecError(str(exc)) from None


def _parse(
    root: Node,
    source: Path,
    config_keys: Iterable[str] | None,
    allowed: tuple[str, ...] = TOP_LEVEL_KEYS,
    what: str = "the sweep file",
) -> SweepSpec:
    """The sweep of ``root``; ``allowed`` adds keys a caller (a study file) reads itself."""
    if not root.is_mapping():
        noun = what.removeprefix("the ")
        raise root.error(
            f"a {noun} is a mapping with the keys {', '.join(allowed)}; found a {root.kind}"
        )
    if allowed == TOP_LEVEL_KEYS:
        for name, key, _ in root.items():
            if name in STUDY_ONLY_KEYS:
                raise key.error(
                    f"`{name}` is a key of study files, not sweep files: run it "
                    f"with `python -m blursim study {source}`"
                )
    for name, key, _ in root.items():
        if name == RENAMED_GROUPING:
            raise key.error(
                f"`{RENAMED_GROUPING}` is now `share_rasterization` (points that differ in "
                "their shading share a rasterization too): rename the key"
            )
    entries = check_keys(root, allowed, what)
    folder = source.resolve().parent
    if "base" not in entries:
        raise root.error(f"{what} needs `base:`, the run config every point starts from")
    keys = _Keys(config_keys)

    fixed: dict[str, Scalar] = {}
    if "set" in entries:
        for name, key, value in entries["set"][1].items():
            keys.check(name, key, "set")
            fixed[name] = _scalar(value, name)
    axes = _axes(entries["axes"][1], keys) if "axes" in entries else []
    axes += _zip(entries["zip"][1], keys) if "zip" in entries else []
    points, point_names = (
        _named_points(entries["points"][1], keys) if "points" in entries else ([], [])
    )
    name = _string(entries["name"][1], "`name`") if "name" in entries else source.stem
    if "/" in name or name.startswith("."):
        where = entries["name"][1] if "name" in entries else root
        raise where.error(f"the sweep's name {name!r} must not contain '/' or start with '.'")
    description = ""
    if "description" in entries:
        description = _string(entries["description"][1], "`description`")
    return SweepSpec(
        path=source.resolve(),
        name=name,
        description=description,
        base=_file(entries["base"][1], folder, "base config"),
        fixed=fixed,
        axes=tuple(axes),
        points=tuple(points),
        scenes=_scenes(entries["scenes"][1], folder) if "scenes" in entries else None,
        seeds=_seeds(entries["seeds"][1]) if "seeds" in entries else None,
        point_names=tuple(point_names),
        share_rasterization=(
            _bool(entries["share_rasterization"][1], "`share_rasterization`")
            if "share_rasterization" in entries
            else False
        ),
    )
