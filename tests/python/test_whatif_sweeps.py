"""Every example sweep in configs/sweeps/ still validates and expands: its keys are ones the
simulator declares (`blursim info`), every point resolves with `blursim config check` (so every
value is in range and consistent, e.g. a capacity that is a multiple of the ways), no two points
resolve to the same config, and the dry run lists them all. Nothing is run."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from blursim import runner, sweep_exec
from blursim.sweep_spec import load_spec

REPO = Path(__file__).resolve().parents[2]
SWEEPS = sorted((REPO / "configs" / "sweeps").glob("*.yaml"))


def test_there_are_example_sweeps() -> None:
    names = {p.stem for p in SWEEPS}
    assert {"cache_capacity", "miss_curves", "aas_sensitivity"} <= names


def test_the_readme_describes_every_sweep() -> None:
    readme = (REPO / "configs" / "sweeps" / "README.md").read_text(encoding="utf-8")
    for path in SWEEPS:
        assert path.name in readme, f"configs/sweeps/README.md says nothing of {path.name}"


@pytest.mark.parametrize("path", SWEEPS, ids=[p.stem for p in SWEEPS])
def test_sweep_file_validates_and_expands(path: Path, real_blursim: Path) -> None:
    text = path.read_text(encoding="utf-8")
    assert text.startswith("#"), f"{path.name} has no header comment"
    assert f"blursim sweep configs/sweeps/{path.name}" in text, (
        f"{path.name}'s header does not say how to run it"
    )
    spec = load_spec(path, runner.config_key_paths(binary=real_blursim))
    assert spec.name == path.stem  # the default output folder is out/sweeps/<file stem>
    points = spec.expand()
    assert points
    # strict: no point sets a key that has no effect in it (`config check --strict`)
    _, planned = sweep_exec.plan(spec, binary=real_blursim, jobs=2, strict=True)
    rejected = [f"{p.point.label()}: {p.error}" for p in planned if p.error is not None]
    assert not rejected, "\n".join(rejected)
    assert len({p.hash for p in planned}) == len(points)


STUDIES = sorted((REPO / "configs" / "studies").glob("*.yaml"))


@pytest.mark.parametrize("path", STUDIES, ids=[p.stem for p in STUDIES])
def test_study_points_set_no_key_without_effect(path: Path, real_blursim: Path) -> None:
    from blursim import study

    for variant in (None, *load_study_variants(path)):
        for part in study.load(path, variant=variant, binary=real_blursim).parts:
            _, planned = sweep_exec.plan(part.spec, binary=real_blursim, jobs=2, strict=True)
            rejected = [f"{p.point.label()}: {p.error}" for p in planned if p.error is not None]
            assert not rejected, f"{path.name} {variant} {part.name}:\n" + "\n".join(rejected)


def load_study_variants(path: Path) -> list[str]:
    import yaml

    return list((yaml.safe_load(path.read_text(encoding="utf-8")) or {}).get("variants") or {})


@pytest.mark.parametrize("path", SWEEPS, ids=[p.stem for p in SWEEPS])
def test_dry_run(path: Path, real_blursim: Path) -> None:
    proc = subprocess.run(
        [sys.executable, "-m", "blursim", "sweep", str(path), "--dry-run", "--no-progress"],
        capture_output=True,
        text=True,
        timeout=300,
        env={**os.environ, "BLURSIM_BIN": str(real_blursim)},
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    n = len(load_spec(path).expand())
    assert f": {n} points from " in proc.stdout
