"""FLIP per part: a study part with `flip: false` gets RMSE and PSNR but no FLIP, unless another
part compares the same pair of images; and a comparison cached without FLIP is completed when a
later one asks for it."""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import pandas
import pytest

from blursim import dataset, runner
from blursim.image_error import flip_unavailable, point_error

REPO = Path(__file__).resolve().parents[2]
STILL = REPO / "traces" / "scenes" / "tests" / "motion_only.yaml"
QUICK = REPO / "configs" / "quick.yaml"


@pytest.fixture
def runs(tmp_path: Path, real_env: Path) -> dict[str, Path]:
    """A reference and two other shadings of one small frame, under tmp_path/points."""
    out = {}
    for mode in ("supersample", "ds", "aas"):
        out[mode] = tmp_path / "points" / mode
        runner.run(
            QUICK,
            {"scene": str(STILL), "shading.mode": mode, "frame.width": 48, "frame.height": 27},
            out[mode],
        )
    return out


def _row(part: str, mode: str) -> dict[str, object]:
    return {
        "part": part,
        "point.dir": f"points/{mode}",
        "config.scene": str(STILL),
        "config.shading.mode": mode,
    }


def test_a_part_without_flip_gets_none_unless_another_part_shares_the_pair(
    tmp_path: Path, runs: dict[str, Path]
) -> None:
    # Part `a` compares ds; part `b` compares the same ds point and also aas.
    frame = pandas.DataFrame(
        [
            _row("a", "supersample"),
            _row("a", "ds"),
            _row("b", "supersample"),
            _row("b", "ds"),
            _row("b", "aas"),
        ]
    )
    table = dataset.add_errors(frame, tmp_path, parts_without_flip=["b"])
    keys = list(zip(table["part"], table["config.shading.mode"], strict=True))
    flips = dict(zip(keys, table["error.flip"], strict=True))
    rmse = dict(zip(keys, table["error.rmse"], strict=True))
    assert all(rmse[k] > 0 for k in [("a", "ds"), ("b", "ds"), ("b", "aas")])
    assert math.isnan(flips[("b", "aas")])  # b's own pair: no FLIP
    if flip_unavailable():
        assert math.isnan(flips[("a", "ds")])
    else:
        assert flips[("a", "ds")] > 0
        assert flips[("b", "ds")] == flips[("a", "ds")]  # the pair a asked for
    # Without FLIP anywhere, nothing computes it.
    shutil.rmtree(tmp_path / "errors")
    none = dataset.add_errors(frame, tmp_path, parts_without_flip=["a", "b"])
    assert none["error.flip"].isna().all()
    compared = [1, 3, 4]  # the rows that are not references
    assert none["error.rmse"][compared].tolist() == table["error.rmse"][compared].tolist()
    assert not (tmp_path / "errors" / "flip").exists()


def test_a_comparison_cached_without_flip_is_completed_later(
    tmp_path: Path, runs: dict[str, Path]
) -> None:
    errors = tmp_path / "errors"
    first = point_error(runs["ds"], runs["supersample"], errors, flip=False)
    assert math.isnan(first.flip)
    cached = json.loads((errors / "ds.vs.supersample.json").read_text(encoding="utf-8"))
    assert cached["flip"] is None and cached["flip_mode"] is None
    again = point_error(runs["ds"], runs["supersample"], errors, flip=False)
    assert again == first  # from the cache
    full = point_error(runs["ds"], runs["supersample"], errors)
    assert full.rmse == first.rmse
    assert math.isnan(full.flip) == bool(flip_unavailable())


def test_the_accuracy_figure_marks_a_scene_without_flip() -> None:
    # Two scenes, the second from a part without FLIP: its FLIP panels say so instead of
    # failing on an empty log-scaled axis.
    from blursim.plots import accuracy

    rows = []
    for scene, flip in (("a", 0.05), ("b", math.nan)):
        for k, wall in enumerate((0.5, 1.0, 8.0)):
            rows.append(
                {
                    "scene": scene,
                    "label": f"p{k}",
                    "mode": "ds",
                    accuracy.SIMULATED: False,
                    accuracy.WALL: wall,
                    "error.rmse": 0.1 / (k + 1),
                    "error.flip": flip / (k + 1),
                }
            )
    data = pandas.DataFrame(rows)
    for y in ("error.rmse", "error.flip"):
        data[f"pareto.{accuracy.WALL}.{y}"] = True
    data.attrs["x"], data.attrs["y"] = [accuracy.WALL], ["error.rmse", "error.flip"]
    fig = accuracy.draw(None, data)  # type: ignore[arg-type]
    texts = [t.get_text() for ax in fig.axes for t in ax.texts]
    assert texts.count("no FLIP computed") == 1
