"""Comparisons by content: points whose images are the same files' contents (a cache's capacity
seldom changes an image) are compared with the simulator once, and each still gets its own
error map and its own cached record."""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

import pandas
import pytest

from blursim import dataset, exr, runner
from blursim.image_error import COMPARE_DIR

REPO = Path(__file__).resolve().parents[2]
STILL = REPO / "traces" / "scenes" / "tests" / "motion_only.yaml"
QUICK = REPO / "configs" / "quick.yaml"


@pytest.fixture
def points(tmp_path: Path, real_env: Path) -> Path:
    """A reference, a DS run, a copy of that run under another name, and an AAS run."""
    for mode in ("supersample", "ds", "aas"):
        runner.run(
            QUICK,
            {"scene": str(STILL), "shading.mode": mode, "frame.width": 48, "frame.height": 27},
            tmp_path / "points" / mode,
        )
    shutil.copytree(tmp_path / "points" / "ds", tmp_path / "points" / "ds_again")
    return tmp_path


def _row(name: str, mode: str) -> dict[str, object]:
    return {
        "part": "a",
        "point.dir": f"points/{name}",
        "config.scene": str(STILL),
        "config.shading.mode": mode,
    }


def test_the_same_contents_are_compared_once(points: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    calls: list[tuple[str, str]] = []
    compare = runner.compare_images

    def counted(image: Any, reference: Any, *args: Any, **kw: Any) -> dict[str, Any]:
        calls.append((Path(image).parent.name, Path(reference).parent.name))
        return compare(image, reference, *args, **kw)

    monkeypatch.setattr(runner, "compare_images", counted)
    frame = pandas.DataFrame(
        [
            _row("supersample", "supersample"),
            _row("ds", "ds"),
            _row("ds_again", "ds"),
            _row("aas", "aas"),
        ]
    )
    # One job: every comparison in this process, where the counter sees it.
    table = dataset.add_errors(frame, points, jobs=1, parts_without_flip=["a"])
    # ds and ds_again have the same image: one simulator comparison for both, one for aas.
    assert sorted(c[0] for c in calls) in (["aas", "ds"], ["aas", "ds_again"])
    rmse = dict(zip(table["point.dir"], table["error.rmse"], strict=True))
    assert rmse["points/ds"] == rmse["points/ds_again"] > 0
    assert rmse["points/aas"] > 0 and rmse["points/aas"] != rmse["points/ds"]
    # Each point has its own error map, equal to the one kept by content.
    kept = sorted((points / "errors" / COMPARE_DIR).glob("*.exr"))
    assert len(kept) == 2
    maps = dict(zip(table["point.dir"], table["error.map"], strict=True))
    ds_map, again_map = points / maps["points/ds"], points / maps["points/ds_again"]
    assert ds_map != again_map
    assert (exr.read_channel(ds_map) == exr.read_channel(again_map)).all()
    # A second pass reads every record from the cache: no comparison at all.
    calls.clear()
    again = dataset.add_errors(frame, points, jobs=1, parts_without_flip=["a"])
    assert calls == []
    assert again["error.rmse"].equals(table["error.rmse"])  # NaN (the reference's) included


def test_a_lost_kept_map_is_made_again(points: Path) -> None:
    frame = pandas.DataFrame([_row("supersample", "supersample"), _row("ds", "ds")])
    first = dataset.add_errors(frame, points, jobs=1, parts_without_flip=["a"])
    for kept in (points / "errors" / COMPARE_DIR).glob("*.exr"):
        kept.unlink()
    shutil.copytree(points / "points" / "ds", points / "points" / "ds_late")
    later = pandas.DataFrame([_row("supersample", "supersample"), _row("ds_late", "ds")])
    table = dataset.add_errors(later, points, jobs=1, parts_without_flip=["a"])
    assert table["error.rmse"][1] == first["error.rmse"][1]
    assert (points / table["error.map"][1]).is_file()
    assert len(list((points / "errors" / COMPARE_DIR).glob("*.exr"))) == 1
