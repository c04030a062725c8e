"""Study files: what they add to sweep files, checked strictly (no simulator needed)."""

from __future__ import annotations

from pathlib import Path

import pytest

from blursim.study_spec import HEADLINE, StudySpecError, load_study
from blursim.sweep_spec import SweepSpecError, load_spec

REPO = Path(__file__).resolve().parents[2]
KEYS = [
    "scene",
    "seed",
    "frame.width",
    "frame.height",
    "frame.spp",
    "shading.mode",
    "cache.capacity_quads",
    "cache.policy",
    "output.heatmap",
    "aas.epsilon",
]

PART = """\
base: {base}
set: {{frame.width: 64, frame.height: 36}}
axes:
  shading.mode: [ds, aas]
  cache.capacity_quads: [16, 64]
"""

STUDY = """\
name: mini
base: {base}
set: {{frame.spp: 2}}
scenes: [{scene}]
points:
  reference: {{shading.mode: supersample}}
  DS 1k: {{shading.mode: ds, cache.capacity_quads: 1024}}
  AAS 64: {{shading.mode: aas, cache.capacity_quads: 64}}
ratios:
  - [AAS 64, DS 1k]
parts:
  curves: part.yaml
  big: {{sweep: part.yaml, set: {{frame.width: 128, frame.height: 72}}}}
variants:
  small: {{description: tiny frames, set: {{frame.width: 32, frame.height: 18}}}}
"""


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    (tmp_path / "part.yaml").write_text(PART.format(base=REPO / "configs" / "base.yaml"))
    return tmp_path


def filled(template: str) -> str:
    return template.format(
        base=REPO / "configs" / "base.yaml",
        scene=REPO / "traces" / "scenes" / "tests" / "motion_only.yaml",
    )


def write(folder: Path, text: str, name: str = "study.yaml") -> Path:
    path = folder / name
    path.write_text(text)
    return path


def test_parts_names_ratios_and_overrides(folder: Path) -> None:
    study = load_study(write(folder, filled(STUDY)), KEYS)
    assert [p.name for p in study.parts] == [HEADLINE, "curves", "big"]
    assert study.point_names == ("reference", "DS 1k", "AAS 64")
    assert [p.name for p in study.headline.spec.expand()] == ["reference", "DS 1k", "AAS 64"]
    assert study.ratios == (("AAS 64", "DS 1k"),)
    assert study.reference == {"shading.mode": "supersample"}
    assert study.part("curves").spec.fixed["frame.width"] == 64
    assert study.part("big").spec.fixed["frame.width"] == 128  # the part's `set` wins
    assert study.default_out() == Path("out/studies/mini")


def test_variant_and_set_apply_to_every_part(folder: Path) -> None:
    study = load_study(write(folder, filled(STUDY)), KEYS, variant="small", sets=["frame.spp=1"])
    for part in study.parts:
        assert part.spec.fixed["frame.width"] == 32
        assert part.spec.fixed["frame.spp"] == 1  # typed as YAML reads it
    assert study.sets == {"frame.width": 32, "frame.height": 18, "frame.spp": 1}
    assert study.default_out() == Path("out/studies/mini-small")


@pytest.mark.parametrize(
    ("edit", "where", "message"),
    [
        (
            ("ratios:\n  - [AAS 64, DS 1k]", "ratios:\n  - [AAS 46, DS 1k]"),
            ":10:6",
            "`AAS 46` is not a named point of the study; did you mean `AAS 64`?",
        ),
        (("parts:\n  curves:", "parts:\n  headline:"), ":12:3", "`headline` is the study's own"),
        (
            ("variants:", "variant:"),
            ":14:1",
            ("unknown key `variant` in the study file; did you mean `variants`?"),
        ),
        (
            ("set: {frame.spp: 2}", "set: {frame.spq: 2}"),
            ":3:7",
            "unknown config key `frame.spq` in `set`; did you mean `frame.spp`?",
        ),
        (("  curves: part.yaml", "  curves: nowhere.yaml"), ":12:11", "does not exist"),
        (
            ("set: {frame.width: 128, frame.height: 72}", "set: {shading.mode: ds}"),
            ":13:8",
            "parts.big.set sets `shading.mode`, which part `big`",
        ),
    ],
)
def test_errors_name_file_line_and_fix(
    folder: Path, edit: tuple[str, str], where: str, message: str
) -> None:
    text = filled(STUDY).replace(*edit)
    assert text != filled(STUDY)
    with pytest.raises(StudySpecError) as err:
        load_study(write(folder, text), KEYS)
    assert where in str(err.value)
    assert message in str(err.value)


def test_a_part_may_name_its_own_reference(folder: Path) -> None:
    text = filled(STUDY).replace(
        "  curves: part.yaml",
        "  curves: {sweep: part.yaml, reference: {shading.mode: ds, frame.spp: 2}}",
    )
    study = load_study(write(folder, text), KEYS)
    assert study.part("curves").reference == {"shading.mode": "ds", "frame.spp": 2}
    assert study.part("big").reference is None
    assert study.reference == {"shading.mode": "supersample"}
    for bad, message in (
        (
            "reference: {shading.mode: ds, frame.spq: 2}",
            "unknown config key `frame.spq` in `parts.curves.reference`; did you mean `frame.spp`?",
        ),
        ("reference: {}", "part `curves`'s `reference` must give at least one"),
        ("referense: {shading.mode: ds}", "did you mean `reference`?"),
    ):
        wrong = text.replace("reference: {shading.mode: ds, frame.spp: 2}", bad)
        with pytest.raises(StudySpecError, match=r":12:") as err:
            load_study(write(folder, wrong), KEYS)
        assert message in str(err.value)


def test_a_part_may_go_without_flip(folder: Path) -> None:
    text = filled(STUDY).replace("  curves: part.yaml", "  curves: {sweep: part.yaml, flip: false}")
    study = load_study(write(folder, text), KEYS)
    assert not study.part("curves").flip
    assert study.part("big").flip and study.headline.flip
    wrong = text.replace("flip: false", "flip: 0")
    with pytest.raises(StudySpecError, match=r":12:.*part `curves`'s `flip` must be true or false"):
        load_study(write(folder, wrong), KEYS)


def test_set_and_variant_errors(folder: Path) -> None:
    path = write(folder, filled(STUDY))
    with pytest.raises(StudySpecError, match="no variant `smal`; did you mean `small`"):
        load_study(path, KEYS, variant="smal")
    with pytest.raises(StudySpecError, match="sets `shading.mode`, which part `headline`"):
        load_study(path, KEYS, sets=["shading.mode=ds"])
    with pytest.raises(StudySpecError, match="unknown config key `frame.widht`"):
        load_study(path, KEYS, sets=["frame.widht=3"])
    with pytest.raises(StudySpecError, match="`scene` is given by each part's `scenes:`"):
        load_study(path, KEYS, sets=["scene=x.yaml"])


def test_a_sweep_file_with_study_keys_points_at_study(folder: Path) -> None:
    with pytest.raises(
        SweepSpecError,
        match=r":9:1: `ratios` is a key of study files.*"
        r"python -m blursim study",
    ):
        load_spec(write(folder, filled(STUDY)), KEYS)


def test_named_points_in_a_plain_sweep(folder: Path) -> None:
    text = filled(PART).replace(
        "axes:\n  shading.mode: [ds, aas]\n  cache.capacity_quads: [16, 64]\n",
        "points:\n  small: {cache.capacity_quads: 16}\n  large: {cache.capacity_quads: 4096}\n",
    )
    spec = load_spec(write(folder, text, "named.yaml"), KEYS)
    assert spec.point_names == ("small", "large")
    assert [(p.name, p.values) for p in spec.expand()] == [
        ("small", {"cache.capacity_quads": 16}),
        ("large", {"cache.capacity_quads": 4096}),
    ]
    with pytest.raises(SweepSpecError, match="repeats the one at"):
        load_spec(write(folder, text.replace("4096", "16"), "dup.yaml"), KEYS)


def test_the_bundled_study_and_sweep_are_valid() -> None:
    study = load_study(REPO / "configs" / "studies" / "paper.yaml", variant="quick")
    assert [p.name for p in study.parts] == [HEADLINE, "miss_curves", "accuracy", "noise", "regime"]
    assert study.part("accuracy").reference == {
        "shading.mode": "supersample",
        "frame.spp": 64,
        "timing.mode": "functional",
    }
    assert study.part("miss_curves").reference is None
    assert len(study.part("accuracy").spec.expand()) == 96
    assert study.point_names == (
        "supersample",
        "DS 1k",
        "DS 64",
        "AAS 64",
        "AAS unbounded",
        "AAS split 64",
        "CPS 64",
        "TSS 64",
    )
    assert len(study.headline.spec.expand()) == 48  # 8 configurations x 6 scenes
    curves = study.part("miss_curves").spec
    assert len(curves.expand()) == 264
    for part in study.parts[:2]:  # the same size, so the curves share the headline's points
        assert {k: part.spec.fixed[k] for k in ("frame.width", "frame.height", "frame.spp")} == {
            "frame.width": 640,
            "frame.height": 360,
            "frame.spp": 16,
        }
    assert {k: study.part("accuracy").spec.fixed[k] for k in ("frame.width", "frame.height")} == {
        "frame.width": 640,
        "frame.height": 360,
    }
    small = load_spec(REPO / "configs" / "sweeps" / "miss_curves.yaml")
    assert small.fixed["frame.width"] == 320
