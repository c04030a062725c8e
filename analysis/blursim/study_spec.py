"""Study files: a sweep (the headline part) plus what a study adds, validated strictly.

A study file (``configs/studies/*.yaml``) is a sweep file (sweep_spec.py, README "Sweeps")
with four more keys; it is checked the same way (unknown keys and config keys are errors with
``file:line:column`` and the closest known spelling) before anything runs::

    name: paper                     # as in a sweep file: name, description, base, set, axes,
    base: ../base.yaml              # zip, points, scenes, seeds. These make the study's own
    set: {frame.spp: 16}            # sweep, its `headline` part.
    scenes: [../../traces/scenes/courtyard.yaml]
    points:                         # named points (a mapping name -> overrides) label the rows
      supersample: {shading.mode: supersample}            # of the headline table
      DS 1k: {shading.mode: ds, cache.capacity_quads: 1024}
      AAS 64: {shading.mode: aas, cache.capacity_quads: 64}
    reference: {shading.mode: supersample}   # which points are references (this is the
                                    # default; a part may give its own, below); every other
                                    # point of the study, of any part, is
                                    # compared with the reference of the same scene whose
                                    # resolved config agrees outside shading.*, aas.*, cache.*,
                                    # output.* and timing.*
    ratios:                         # rows of the headline's ratio table: [numerator, denominator]
      - [AAS 64, DS 1k]             # names of headline points
    parts:                          # more sweeps run as part of the study, by name
      miss_curves: ../sweeps/miss_curves.yaml            # a sweep file as it is, or
      big_curves: {sweep: ../sweeps/miss_curves.yaml,    # with `set` overriding its fixed keys
                   set: {frame.width: 1280, frame.height: 720}}
      cost: {sweep: ../sweeps/accuracy_cost.yaml,         # with its own reference selector: its
             reference: {shading.mode: supersample,       # points are compared with a 64-spp
                         frame.spp: 64}}                  # ground truth (keys the selector
                                                          # names need not agree)
      regime: {sweep: ../sweeps/blur_regime.yaml,         # `flip: false`: RMSE and PSNR only,
               flip: false}                               # no FLIP (the slow part of image
                                                          # errors), for a part whose figures
                                                          # do not show it
    variants:                       # named sets of overrides for every point of every part,
      quick:                        # chosen with `study FILE --variant quick`
        description: half size, for a quick look
        set: {frame.width: 640, frame.height: 360}

Overrides apply in this order, later winning: a part's own file, the part's `set` in the study,
the chosen variant, then ``--set`` on the command line. None of them may set a key that the part
varies (an axis, a zip group or a point), nor ``scene`` or ``seed``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import yaml

from blursim.overrides import parse_assignment
from blursim.strict_yaml import Node, SpecError, check_keys, did_you_mean, load
from blursim.sweep_spec import (
    STUDY_ONLY_KEYS,
    TOP_LEVEL_KEYS,
    Scalar,
    SweepSpec,
    SweepSpecError,
    _bool,
    _file,
    _Keys,
    _parse,
    _scalar,
    _string,
)
from blursim.sweep_spec import load_spec as load_sweep_spec

STUDY_KEYS = TOP_LEVEL_KEYS + STUDY_ONLY_KEYS
PART_KEYS = ("sweep", "set", "reference", "flip")
VARIANT_KEYS = ("description", "set")
HEADLINE = "headline"
DEFAULT_REFERENCE: dict[str, Scalar] = {"shading.mode": "supersample"}
# Config sections that say how a point shades and what it writes, not what it renders: a point
# is compared with the reference that agrees with it on every other key.
NON_IMAGE_SECTIONS = ("shading.", "aas.", "cache.", "output.", "timing.")


class StudySpecError(SweepSpecError):
    """A study file (or a --set / --variant given with it) that is not valid."""


@dataclass(frozen=True)
class Part:
    """One sweep of the study, with every override of the study applied."""

    name: str
    spec: SweepSpec
    source: Path  # the file its sweep comes from (the study file for the headline part)
    overrides: dict[str, Scalar]  # what the study, the variant and --set put on top of it
    reference: dict[str, Scalar] | None = None  # the part's own reference selector, if any
    flip: bool = True  # whether its points' image errors include FLIP


@dataclass(frozen=True)
class Variant:
    name: str
    description: str
    sets: dict[str, Scalar]


@dataclass(frozen=True)
class Study:
    """A validated study file, for one variant (or none) and the command line's --set."""

    path: Path
    name: str
    description: str
    parts: tuple[Part, ...]  # the headline part first
    reference: dict[str, Scalar]
    ratios: tuple[tuple[str, str], ...]
    variants: dict[str, Variant]
    variant: str | None
    sets: dict[str, Scalar]  # the variant's overrides, then --set's, for every part

    @property
    def headline(self) -> Part:
        return self.parts[0]

    @property
    def point_names(self) -> tuple[str, ...]:
        return self.headline.spec.point_names

    def part(self, name: str) -> Part:
        for p in self.parts:
            if p.name == name:
                return p
        raise KeyError(name)

    def default_out(self) -> Path:
        """out/studies/<name>, or out/studies/<name>-<variant> for a variant."""
        stem = self.name if self.variant is None else f"{self.name}-{self.variant}"
        return Path("out") / "studies" / stem


def parse_sets(assignments: Sequence[str], keys: _Keys | None = None) -> dict[str, Scalar]:
    """``--set key=value`` strings as typed values (YAML scalars, as the simulator reads them)."""
    out: dict[str, Scalar] = {}
    for text in assignments:
        key, raw = parse_assignment(text)
        if keys is not None:
            if key in ("scene", "seed"):
                raise StudySpecError(
                    f"--set {text}: `{key}` is given by each part's `{key}s:`, not by --set"
                )
            if keys.known is not None and key not in keys.known:
                raise StudySpecError(
                    f"--set {text}: unknown config key `{key}`"
                    f"{did_you_mean(key, keys.known)} (`blursim info` lists "
                    f"every key)"
                )
        try:
            value = yaml.safe_load(raw) if raw.strip() else ""
        except yaml.YAMLError:
            value = raw
        if isinstance(value, list | dict):
            raise StudySpecError(f"--set {text}: a study's --set takes a single value")
        out[key] = value
    return out


def _set_section(value: Node, keys: _Keys, section: str) -> dict[str, Scalar]:
    out: dict[str, Scalar] = {}
    for name, key, v in value.items():
        keys.check(name, key, section, claim=False)
        out[name] = _scalar(v, name)
    return out


def _apply(spec: SweepSpec, overrides: Mapping[str, Scalar], what: str, part: str) -> SweepSpec:
    """``spec`` with ``overrides`` replacing its fixed keys; a swept key cannot be overridden."""
    swept = set(spec.swept_keys)
    for key in overrides:
        if key in swept:
            raise StudySpecError(
                f"{what} sets `{key}`, which part `{part}` ({spec.path}) "
                f"varies; a key is either fixed or varied"
            )
    return dataclasses.replace(spec, fixed={**spec.fixed, **overrides})


def _parts(
    value: Node, folder: Path, config_keys: list[str] | None
) -> list[tuple[str, Path, dict[str, Scalar], dict[str, Scalar] | None, bool, Node]]:
    out = []
    for name, key, entry in value.items():
        if name == HEADLINE:
            raise key.error(
                f"`{HEADLINE}` is the study's own sweep (its base, points, ...); "
                f"give this part another name"
            )
        if "/" in name or name.startswith(".") or not name.strip():
            raise key.error(
                f"a part's name {name!r} must be non-empty, without '/', and not start with '.'"
            )
        sets: dict[str, Scalar] = {}
        reference: dict[str, Scalar] | None = None
        flip = True
        if entry.is_mapping():
            fields = check_keys(entry, PART_KEYS, f"part `{name}`")
            if "sweep" not in fields:
                raise entry.error(f"part `{name}` needs `sweep:`, the sweep file it runs")
            path = _file(fields["sweep"][1], folder, f"part `{name}`'s sweep file")
            if "set" in fields:
                sets = _set_section(fields["set"][1], _Keys(config_keys), f"parts.{name}.set")
            if "reference" in fields:
                reference = _set_section(
                    fields["reference"][1], _Keys(config_keys), f"parts.{name}.reference"
                )
                if not reference:
                    raise fields["reference"][1].error(
                        f"part `{name}`'s `reference` must give at least one config key"
                    )
            if "flip" in fields:
                flip = _bool(fields["flip"][1], f"part `{name}`'s `flip`")
        else:
            path = _file(entry, folder, f"part `{name}`'s sweep file")
        out.append((name, path, sets, reference, flip, entry))
    return out


def _variants(value: Node, config_keys: list[str] | None) -> dict[str, Variant]:
    out: dict[str, Variant] = {}
    for name, key, entry in value.items():
        if not name.strip() or "/" in name or name.startswith("."):
            raise key.error(
                f"a variant's name {name!r} must be non-empty, without '/', and not start with '.'"
            )
        fields = check_keys(entry, VARIANT_KEYS, f"variant `{name}`")
        description = (
            _string(fields["description"][1], "a variant's description")
            if "description" in fields
            else ""
        )
        sets = (
            _set_section(fields["set"][1], _Keys(config_keys), f"variants.{name}.set")
            if "set" in fields
            else {}
        )
        out[name] = Variant(name, description, sets)
    return out


def _ratios(value: Node, names: Sequence[str]) -> list[tuple[str, str]]:
    out: list[tuple[str, str]] = []
    for element in value.elements():
        pair = element.elements() if element.is_list() else None
        if pair is None or len(pair) != 2:
            raise element.error(
                "a ratio is a pair [numerator, denominator] of named points, "
                "e.g. `- [AAS 64, DS 1k]`"
            )
        labels = []
        for item in pair:
            label = item.value()
            if not isinstance(label, str) or label not in names:
                known = (
                    ", ".join(names) if names else "none: name the points (`points:` as a mapping)"
                )
                hint = did_you_mean(str(label), names)
                raise item.error(
                    f"`{label}` is not a named point of the study{hint} (named points: {known})"
                )
            labels.append(label)
        if labels[0] == labels[1]:
            raise element.error("a ratio of a point to itself")
        out.append((labels[0], labels[1]))
    return out


def load_study(
    path: str | Path,
    config_keys: Iterable[str] | None = None,
    *,
    variant: str | None = None,
    sets: Sequence[str] = (),
) -> Study:
    """Read and validate a study file, with ``variant`` and ``--set`` strings applied to every
    part. ``config_keys`` as for sweep_spec.load_spec. Raises StudySpecError."""
    source = Path(path)
    keys = None if config_keys is None else list(config_keys)
    try:
        root = load(source)
        return _study(root, source, keys, variant, sets)
    except StudySpecError:
        raise
    except SpecError as exc:
        raise StudySpecError(str(exc)) from None


def _study(
    root: Node, source: Path, keys: list[str] | None, variant: str | None, sets: Sequence[str]
) -> Study:
    headline = _parse(root, source, keys, allowed=STUDY_KEYS, what="the study file")
    entries = check_keys(root, STUDY_KEYS, "the study file")
    folder = source.resolve().parent
    reference = dict(DEFAULT_REFERENCE)
    if "reference" in entries:
        reference = _set_section(entries["reference"][1], _Keys(keys), "reference")
        if not reference:
            raise entries["reference"][1].error("`reference` must give at least one config key")
    ratios = _ratios(entries["ratios"][1], headline.point_names) if "ratios" in entries else []
    variants = _variants(entries["variants"][1], keys) if "variants" in entries else {}
    if variant is not None and variant not in variants:
        known = ", ".join(variants) if variants else "none"
        raise StudySpecError(
            f"{source}: no variant `{variant}`{did_you_mean(variant, variants)}"
            f" (the file's variants: {known})"
        )
    common: dict[str, Scalar] = dict(variants[variant].sets) if variant is not None else {}
    common.update(parse_sets(sets, _Keys(keys)))

    parts = [
        Part(
            HEADLINE, _apply(headline, common, _what(variant, sets), HEADLINE), source, dict(common)
        )
    ]
    if "parts" in entries:
        for name, path, part_sets, part_ref, flip, node in _parts(
            entries["parts"][1], folder, keys
        ):
            try:
                spec = load_sweep_spec(path, keys)
            except SweepSpecError as exc:
                raise node.error(f"part `{name}`: {exc}") from None
            try:
                spec = _apply(spec, part_sets, f"parts.{name}.set", name)
            except StudySpecError as exc:
                raise node.error(str(exc)) from None
            spec = _apply(spec, common, _what(variant, sets), name)
            parts.append(Part(name, spec, path, {**part_sets, **common}, part_ref, flip))
    name = headline.name
    return Study(
        path=source.resolve(),
        name=name,
        description=headline.description,
        parts=tuple(parts),
        reference=reference,
        ratios=tuple(ratios),
        variants=variants,
        variant=variant,
        sets=common,
    )


def _what(variant: str | None, sets: Sequence[str]) -> str:
    bits = [f"variant `{variant}`"] if variant is not None else []
    bits += ["--set"] if sets else []
    return " or ".join(bits) or "the study"
