"""The blur-regime map (plots/regime_map.py) on a tiny real sweep: every cell's ratios are the
AAS and DS points' own numbers, its axes the measured blur, no blur gives 1, and the figure is
drawn; a scene placed on the map lands between the labelled values it falls between."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

from blursim import plots
from blursim.dataset import Dataset
from blursim.plots import regime_map

REPO = Path(__file__).resolve().parents[2]
SCENES = REPO / "traces" / "scenes"


def test_the_map_holds_the_points_own_ratios(
    tiny_sweep: Callable[[str], Dataset], tmp_path: Path
) -> None:
    ds = tiny_sweep(
        "set: {frame.width: 64, frame.height: 36, frame.spp: 2}\n"
        f"scenes: [{SCENES / 'regime' / 'translate_large.yaml'}, "
        f"{SCENES / 'tests' / 'motion_only.yaml'}]\n"
        "axes:\n  effects.shutter_scale: [0, 2]\n  effects.aperture_scale: [0, 2]\n"
        "zip:\n  - {shading.mode: [supersample, ds, aas], cache.capacity_quads: [null, 1024, 64]}\n"
    )
    data = regime_map.data(ds)
    cells = data[data["kind"] == "map"]
    # motion_only varies the scales too: both scenes are maps, none is placed.
    assert set(cells["scene"]) == {"translate_large", "motion_only"}
    f = ds.frame
    for _, c in cells.iterrows():
        at = f[
            (f["scene"] == c["scene"])
            & (f["config.effects.shutter_scale"] == c["shutter_scale"])
            & (f["config.effects.aperture_scale"] == c["aperture_scale"])
        ]
        d = at[at["config.shading.mode"] == "ds"].iloc[0]
        a = at[at["config.shading.mode"] == "aas"].iloc[0]
        assert c["quads_ratio"] == pytest.approx(
            a["shading.quads_shaded"] / d["shading.quads_shaded"]
        )
        assert c["rmse_ratio"] == pytest.approx(a["error.rmse"] / d["error.rmse"])
        assert c["motion_px"] == d["frame.blur.motion_px_area_median"]
    still = cells[(cells["shutter_scale"] == 0) & (cells["aperture_scale"] == 0)]
    assert (still["quads_ratio"] == 1.0).all()  # no blur: AAS is DS
    moving = cells[(cells["scene"] == "translate_large") & (cells["shutter_scale"] == 2)]
    assert (moving["motion_px"] > 0).all()
    result = plots.make("regime-map", ds, tmp_path / "figs")
    assert result.skipped is None and (tmp_path / "figs" / "regime_map.png").is_file()


def test_a_placed_scene_falls_between_the_labelled_values() -> None:
    assert regime_map._position(8.0, [0.0, 16.0, 32.0]) == 0.5
    assert regime_map._position(100.0, [0.0, 16.0, 32.0]) == 2.0
    assert regime_map._position(-1.0, [0.0, 16.0]) == 0.0
