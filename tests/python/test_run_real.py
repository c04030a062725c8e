"""`blursim run` through the Python runner, against the real simulator on a small bundled config."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import OpenEXR
import pytest

from blursim import runner, stats
from blursim.errors import BlursimError

REPO = Path(__file__).resolve().parents[2]
QUICK = REPO / "configs" / "quick.yaml"


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory: pytest.TempPathFactory, real_blursim: Path) -> Path:
    out = tmp_path_factory.mktemp("quick")
    runner.run(QUICK, sets={"output.heatmap": True}, out=out, binary=real_blursim)
    return out


def test_run_writes_every_output(quick_run: Path) -> None:
    for name in (
        "config.resolved.yaml",
        "stats.json",
        "stats.csv",
        "image.exr",
        "shading_heatmap.exr",
    ):
        assert (quick_run / name).is_file(), name


def test_statistics_hold_the_model_invariants(quick_run: Path) -> None:
    s = stats.load(quick_run)
    assert s["frame.pixels"] == 160 * 90
    assert s["frame.samples"] == 160 * 90 * 4
    lookups = s["shading.lookups"]
    assert lookups == s["depth.passed"] > 0
    assert s["cache.hits"] + s["cache.misses"] == lookups
    assert s["shading.quads_shaded"] == s["cache.misses"]
    assert s["shading.invocations"] == 4 * s["shading.quads_shaded"]
    assert s["shading.rate"] == pytest.approx(s["shading.invocations"] / s["frame.pixels"])
    # The static scene calls for no blur: neither time nor lens is simulated.
    assert s["frame.effects.motion"] == 0 and s["frame.effects.defocus"] == 0
    assert s["raster.tests_by_path.2d"] == s["raster.sample_tests"]


def test_heatmap_sums_to_the_invocations(quick_run: Path) -> None:
    heat = np.asarray(
        OpenEXR.File(str(quick_run / "shading_heatmap.exr")).channels()["invocations"].pixels
    )
    assert heat.shape == (90, 160)
    assert heat.sum() == stats.load(quick_run)["shading.invocations"]


def test_image_is_finite_and_not_blank(quick_run: Path) -> None:
    rgb = np.asarray(OpenEXR.File(str(quick_run / "image.exr")).channels()["RGB"].pixels)
    assert rgb.shape == (90, 160, 3)
    assert np.isfinite(rgb).all()
    assert rgb.std() > 0.01


def test_smaller_cache_shades_at_least_as_much(tmp_path: Path, real_blursim: Path) -> None:
    shaded = []
    for capacity in (16, 1024):
        out = tmp_path / str(capacity)
        runner.run(QUICK, sets={"cache.capacity_quads": capacity}, out=out, binary=real_blursim)
        shaded.append(stats.load(out)["shading.quads_shaded"])
    assert shaded[0] >= shaded[1]


def test_bad_override_is_a_configuration_error(tmp_path: Path, real_blursim: Path) -> None:
    with pytest.raises(BlursimError) as err:
        runner.run(QUICK, sets={"cache.capacity_quads": 0}, out=tmp_path, binary=real_blursim)
    assert err.value.exit_code == 2
    assert "cache.capacity_quads" in err.value.stderr
