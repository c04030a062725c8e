"""Sweep files: expansion into points (product, zip, explicit points, scenes, seeds) and strict
validation, whose errors must name file:line:column, the key and the closest valid spelling."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

from blursim.sweep_spec import SweepSpecError, load_spec

KNOWN = [
    "scene",
    "seed",
    "frame.width",
    "frame.height",
    "frame.spp",
    "cache.capacity_quads",
    "cache.ways",
    "cache.policy",
    "shading.mode",
    "raster.traversal",
]


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    (tmp_path / "base.yaml").write_text("scene: a.yaml\n")
    for name in ("a.yaml", "b.yaml"):
        (tmp_path / "scenes").mkdir(exist_ok=True)
        (tmp_path / "scenes" / name).write_text("instances: []\n")
    return tmp_path


def write(folder: Path, text: str, name: str = "sweep.yaml") -> Path:
    path = folder / name
    path.write_text(textwrap.dedent(text).lstrip("\n"))
    return path


def spec_of(folder: Path, text: str):
    return load_spec(write(folder, text), KNOWN)


def test_product_varies_the_last_axis_fastest(folder: Path) -> None:
    spec = spec_of(
        folder,
        """
        base: base.yaml
        axes:
          cache.capacity_quads: [16, 64, 256]
          shading.mode: [ds, supersample]
        """,
    )
    points = spec.expand()
    assert [p.values for p in points] == [
        {"cache.capacity_quads": c, "shading.mode": m}
        for c in (16, 64, 256)
        for m in ("ds", "supersample")
    ]
    assert [p.index for p in points] == list(range(6))
    assert spec.swept_keys == ["cache.capacity_quads", "shading.mode"]
    assert spec.name == "sweep"


def test_zip_varies_keys_together_as_one_axis(folder: Path) -> None:
    spec = spec_of(
        folder,
        """
        base: base.yaml
        axes: {cache.capacity_quads: [16, 64]}
        zip:
          - {frame.width: [64, 128, 256], frame.height: [36, 72, 144]}
        """,
    )
    got = [
        (p.values["cache.capacity_quads"], p.values["frame.width"], p.values["frame.height"])
        for p in spec.expand()
    ]
    assert got == [
        (16, 64, 36),
        (16, 128, 72),
        (16, 256, 144),
        (64, 64, 36),
        (64, 128, 72),
        (64, 256, 144),
    ]


def test_a_single_zip_group_may_be_given_as_a_mapping(folder: Path) -> None:
    spec = spec_of(
        folder,
        """
        base: base.yaml
        zip: {frame.width: [64, 128], frame.height: [36, 72]}
        """,
    )
    assert [p.values for p in spec.expand()] == [
        {"frame.width": 64, "frame.height": 36},
        {"frame.width": 128, "frame.height": 72},
    ]


def test_a_zipped_key_may_repeat_a_value_when_the_combinations_differ(folder: Path) -> None:
    spec = spec_of(
        folder,
        """
        base: base.yaml
        zip:
          - {shading.mode: [supersample, ds, ds, aas], cache.capacity_quads: [1024, 1024, 64, 64]}
        """,
    )
    assert [
        (p.values["shading.mode"], p.values["cache.capacity_quads"]) for p in spec.expand()
    ] == [("supersample", 1024), ("ds", 1024), ("ds", 64), ("aas", 64)]
    with pytest.raises(SweepSpecError, match="same combination twice"):
        spec_of(
            folder,
            """
            base: base.yaml
            zip:
              - {shading.mode: [ds, ds], cache.capacity_quads: [64, 64]}
            """,
        )


def test_explicit_points_follow_the_product(folder: Path) -> None:
    spec = spec_of(
        folder,
        """
        base: base.yaml
        axes: {cache.capacity_quads: [16, 64]}
        points:
          - {shading.mode: supersample}
          - {cache.capacity_quads: 1, cache.policy: fifo}
        """,
    )
    assert [p.values for p in spec.expand()] == [
        {"cache.capacity_quads": 16},
        {"cache.capacity_quads": 64},
        {"shading.mode": "supersample"},
        {"cache.capacity_quads": 1, "cache.policy": "fifo"},
    ]
    assert spec.swept_keys == ["cache.capacity_quads", "shading.mode", "cache.policy"]


def test_points_alone_and_no_axes_at_all(folder: Path) -> None:
    only_points = spec_of(
        folder,
        """
        base: base.yaml
        points: [{cache.ways: 4}, {}]
        """,
    )
    assert [p.values for p in only_points.expand()] == [{"cache.ways": 4}, {}]
    base_only = spec_of(folder, "base: base.yaml\n")
    (point,) = base_only.expand()
    assert point.values == {} and point.scene is None and point.seed is None
    assert point.overrides() == {}


def test_scenes_and_seeds_multiply_every_combination(folder: Path) -> None:
    spec = spec_of(
        folder,
        """
        base: base.yaml
        set: {frame.spp: 1}
        axes: {cache.capacity_quads: [16, 64]}
        scenes:
          - scenes/a.yaml
          - {name: second, path: scenes/b.yaml}
        seeds: 2
        """,
    )
    points = spec.expand()
    assert len(points) == 2 * 2 * 2
    assert [(p.scene.name, p.values["cache.capacity_quads"], p.seed) for p in points] == [
        (s, c, seed) for s in ("a", "second") for c in (16, 64) for seed in (1, 2)
    ]
    assert points[0].overrides() == {
        "frame.spp": 1,
        "cache.capacity_quads": 16,
        "scene": str((folder / "scenes" / "a.yaml").resolve()),
        "seed": 1,
    }
    assert "seed" not in spec.swept_keys and "scene" not in spec.swept_keys


def test_seeds_as_a_list(folder: Path) -> None:
    spec = spec_of(folder, "base: base.yaml\nseeds: [7, 0, 42]\n")
    assert [p.seed for p in spec.expand()] == [7, 0, 42]


def test_paths_are_relative_to_the_sweep_file(folder: Path) -> None:
    nested = folder / "sweeps"
    nested.mkdir()
    spec = load_spec(
        write(nested, "name: n\nbase: ../base.yaml\nscenes: [../scenes/a.yaml]\n"), KNOWN
    )
    assert spec.base == (folder / "base.yaml").resolve()
    assert spec.scenes[0].path == (folder / "scenes" / "a.yaml").resolve()
    assert spec.folder == nested.resolve() and spec.name == "n"


def test_without_known_keys_any_key_path_is_accepted(folder: Path) -> None:
    spec = load_spec(write(folder, "base: base.yaml\naxes: {future.key: [1, 2]}\n"))
    assert len(spec.expand()) == 2


# (sweep text, the line the error must point at, words the message must contain)
INVALID = [
    (
        "base: base.yaml\naxis:\n  cache.ways: [1]\n",
        2,
        ["unknown key `axis`", "did you mean `axes`?"],
    ),
    (
        "base: base.yaml\naxes:\n  cache.capacty_quads: [16]\n",
        3,
        ["unknown config key `cache.capacty_quads`", "did you mean `cache.capacity_quads`?"],
    ),
    (
        "base: base.yaml\npoints:\n  - {shading.mod: ds}\n",
        3,
        ["unknown config key `shading.mod`", "did you mean `shading.mode`?"],
    ),
    ("base: base.yaml\nset: {frame.widht: 64}\n", 2, ["did you mean `frame.width`?"]),
    (
        "base: base.yaml\naxes:\n  cache.ways: [1]\n  cache.ways: [2]\n",
        4,
        ["duplicate key `cache.ways`", ":3:"],
    ),
    (
        "base: base.yaml\nzip:\n  - frame.width: [64, 128]\n    frame.height: [36]\n",
        4,
        ["equal length", "`frame.height` has 1"],
    ),
    ("base: base.yaml\naxes:\n  cache.ways: []\n", 3, ["non-empty list", "empty list"]),
    ("base: base.yaml\naxes:\n  cache.ways: 4\n", 3, ["non-empty list", "integer"]),
    ("base: base.yaml\naxes:\n  cache.ways: [1, {a: 2}]\n", 3, ["single value", "mapping"]),
    ("base: base.yaml\naxes:\n  cache.ways: [1, 2, 1]\n", 3, ["lists 1 twice"]),
    ("base: base.yaml\naxes:\n  seed: [1, 2]\n", 3, ["`seeds:`"]),
    ("base: base.yaml\nset: {scene: x.yaml}\n", 2, ["`scenes:`"]),
    (
        "base: base.yaml\nset: {cache.ways: 2}\naxes: {cache.ways: [1, 2]}\n",
        3,
        ["already fixed in `set`"],
    ),
    (
        "base: base.yaml\naxes: {cache.ways: [1, 2]}\nzip: {cache.ways: [1, 2]}\n",
        3,
        ["already varied in `axes`"],
    ),
    ("base: base.yaml\npoints: [{cache.ways: 1}, {cache.ways: 1}]\n", 2, ["repeats"]),
    ("base: base.yaml\npoints:\n  - cache.ways\n", 3, ["must be a mapping"]),
    ("axes: {cache.ways: [1]}\n", 1, ["needs `base:`"]),
    ("base: missing.yaml\n", 1, ["base config 'missing.yaml' does not exist"]),
    (
        "base: base.yaml\nscenes: [scenes/a.yaml, scenes/nope.yaml]\n",
        2,
        ["scene 'scenes/nope.yaml' does not exist"],
    ),
    (
        "base: base.yaml\nscenes:\n  - {name: x, paht: scenes/a.yaml}\n",
        3,
        ["unknown key `paht` in a scene", "did you mean `path`?"],
    ),
    ("base: base.yaml\nscenes: [scenes/a.yaml, scenes/a.yaml]\n", 2, ["two scenes are named `a`"]),
    ("base: base.yaml\nscenes: []\n", 2, ["at least one scene"]),
    ("base: base.yaml\nseeds: 0\n", 2, ["at least 1"]),
    ("base: base.yaml\nseeds: [1, 1]\n", 2, ["seed 1 is listed twice"]),
    ("base: base.yaml\nseeds: [-3]\n", 2, ["integer >= 0"]),
    ("base: base.yaml\nseeds: many\n", 2, ["a count", "string"]),
    ("- base.yaml\n", 1, ["a sweep file is a mapping"]),
    ("base: base.yaml\naxes: {cache.ways: [1, 2]\n", 3, ["YAML syntax error"]),
    ("", 1, ["empty"]),
    # libyaml counts a bad character's place in bytes: the column is still in characters.
    ("name: é\nbase: b\x01.yaml\n", 2, [":2:8: character #x0001 is not allowed"]),
]


@pytest.mark.parametrize(
    ("text", "line", "words"),
    INVALID,
    ids=[f"{i}-{case[2][0][:30]}" for i, case in enumerate(INVALID)],
)
def test_invalid_sweep_files_name_file_line_and_problem(
    folder: Path, text: str, line: int, words: list[str]
) -> None:
    path = write(folder, text)
    with pytest.raises(SweepSpecError) as err:
        load_spec(path, KNOWN)
    message = str(err.value)
    assert message.startswith(f"{path}:{line}:"), message
    for word in words:
        assert word in message, message


def test_a_missing_sweep_file_is_an_error(tmp_path: Path) -> None:
    with pytest.raises(SweepSpecError, match="no such file"):
        load_spec(tmp_path / "nope.yaml", KNOWN)


def test_unknown_top_level_key_lists_the_known_ones(folder: Path) -> None:
    with pytest.raises(SweepSpecError) as err:
        load_spec(write(folder, "base: base.yaml\ncolour: red\n"), KNOWN)
    assert "known keys: name, description, base, set, axes, zip, points, scenes, seeds" in str(
        err.value
    )
