"""A study part with its own reference (a ground truth at more samples per pixel) and the
accuracy-cost figure drawn from it, end to end on a tiny study run by the real simulator:
every point of the part is compared with the pinned reference (checked against `blursim image
compare`), cycle-mode points sit at the timing model's frame time and functional ones at
cycles.estimate, the two timing modes give the same image, and the Pareto fronts are checked by
brute force."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from blursim import dataset, plots
from blursim.plots import accuracy, style

REPO = Path(__file__).resolve().parents[2]
SCENES = REPO / "traces" / "scenes" / "tests"
BASE = REPO / "configs" / "base.yaml"

COST = f"""\
name: cost
base: {BASE}
set: {{frame.width: 48, frame.height: 27}}
scenes:
  - {SCENES / "motion_only.yaml"}
  - {{name: defocus, path: {SCENES / "defocus_only.yaml"}}}
axes:
  frame.spp: [1, 4]
  timing.mode: [functional, cycle]
zip:
  - {{shading.mode: [supersample, ds, aas], cache.capacity_quads: [1024, 1024, 64]}}
"""

STUDY = f"""\
name: pinned
base: {BASE}
set: {{frame.width: 48, frame.height: 27, frame.spp: 1}}
scenes:
  - {SCENES / "motion_only.yaml"}
  - {{name: defocus, path: {SCENES / "defocus_only.yaml"}}}
points:
  supersample: {{shading.mode: supersample, cache.capacity_quads: 1024}}
  DS 1k: {{shading.mode: ds, cache.capacity_quads: 1024}}
parts:
  cost:
    sweep: cost.yaml
    reference: {{shading.mode: supersample, frame.spp: 4, timing.mode: functional}}
"""


@pytest.fixture(scope="module")
def study_dir(tmp_path_factory: pytest.TempPathFactory, real_blursim: Path) -> Path:
    folder = tmp_path_factory.mktemp("pinned")
    (folder / "cost.yaml").write_text(COST)
    (folder / "pinned.yaml").write_text(STUDY)
    out = folder / "out"
    env = {**os.environ, "BLURSIM_BIN": str(real_blursim)}
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "blursim",
            "study",
            str(folder / "pinned.yaml"),
            "--jobs",
            "2",
            "--out",
            str(out),
            "--no-progress",
        ],
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    return out


@pytest.fixture(scope="module")
def ds(study_dir: Path) -> dataset.Dataset:
    return dataset.load(study_dir)


def ground_truth(ds: dataset.Dataset) -> dict[str, str]:
    f = ds.frame
    truth = f[
        (f["part"] == "cost")
        & (f["config.shading.mode"] == "supersample")
        & (f["frame.spp"] == 4)
        & (f["config.timing.mode"] == "functional")
    ]
    return dict(zip(truth["scene"], truth["point.hash"], strict=True))


def test_the_part_is_compared_with_its_own_reference(
    ds: dataset.Dataset, real_blursim: Path
) -> None:
    truth = ground_truth(ds)
    assert sorted(truth) == ["defocus", "motion_only"]
    cost = ds.frame[ds.frame["part"] == "cost"]
    assert len(cost) == 2 * 2 * 2 * 3
    others = cost[~cost["point.is_reference"]]
    assert len(others) == len(cost) - 2
    assert (others["error.reference"] == others["scene"].map(truth)).all()
    # the headline keeps the study's reference: the supersampled point at its own 1 spp, which
    # is also a point of the cost part (shared, run once) compared there with the ground truth
    head = ds.frame[ds.frame["part"] == "headline"]
    ref1 = head[head["point.is_reference"]]
    assert sorted(ref1["scene"]) == ["defocus", "motion_only"] and (ref1["frame.spp"] == 1).all()
    ds1k = head[~head["point.is_reference"]]
    assert (
        ds1k["error.reference"]
        == ds1k["scene"].map(dict(zip(ref1["scene"], ref1["point.hash"], strict=True)))
    ).all()
    shared = cost[cost["point.hash"].isin(ref1["point.hash"])]
    assert len(shared) == 2 and (shared["error.reference"] == shared["scene"].map(truth)).all()
    # one error recomputed by the simulator itself
    row = others.iloc[0]
    out = subprocess.run(
        [
            str(real_blursim),
            "image",
            "compare",
            str(ds.root / row["point.dir"] / "image.exr"),
            str(ds.root / "points" / truth[row["scene"]] / "image.exr"),
            "--json",
        ],
        capture_output=True,
        text=True,
        check=True,
    )
    assert json.loads(out.stdout)["rmse"] == pytest.approx(row["error.rmse"], rel=1e-9)


def test_timing_modes_render_the_same_image(ds: dataset.Dataset) -> None:
    cost = ds.frame[(ds.frame["part"] == "cost") & ~ds.frame["point.is_reference"]]
    keys = ["scene", "frame.spp", "config.shading.mode"]
    pairs = 0
    for _, g in cost.groupby(keys):
        if len(g) == 2:
            assert g["error.rmse"].nunique() == 1
            pairs += 1
    assert pairs >= 10


def test_accuracy_data_and_figure(study_dir: Path, ds: dataset.Dataset) -> None:
    data = accuracy.data(ds)
    cost = ds.frame[(ds.frame["part"] == "cost") & ds.frame["error.rmse"].notna()]
    # the ground truth's own config in cycle mode renders the same image: not plotted
    twins = cost[cost["error.identical"].fillna(False).astype(bool)]
    assert sorted(twins["scene"]) == ["defocus", "motion_only"]
    assert (twins["config.shading.mode"] == "supersample").all()
    assert any("identical to its reference" in n for n in data.attrs["notes"])
    cost = cost[~cost["point.hash"].isin(twins["point.hash"])]
    assert sorted(data["point.hash"]) == sorted(cost["point.hash"])
    indexed = cost.set_index("point.hash")
    for _, r in data.iterrows():
        row = indexed.loc[r["point.hash"]]
        assert r["error.rmse"] == row["error.rmse"]
        assert r["label"].endswith(f", {int(row['frame.spp'])} spp")
        cycle = row["config.timing.mode"] == "cycle"
        assert bool(r[accuracy.SIMULATED]) == cycle
        want = (
            row["frame_time_ms"]
            if cycle
            else row["cycles.estimate"] / (row["config.timing.clock_mhz"] * 1e3)
        )
        assert r["frame_time_ms"] == pytest.approx(want, rel=1e-12)
        if cycle:  # the analytic bound ignores stalls: never above the simulated time
            assert row["cycles.estimate"] <= row["cycles.total"]
    # the fronts by brute force: frame time over the simulated points, wall time over all
    for xcol, only_simulated in (("frame_time_ms", True), ("sim.wall_seconds", False)):
        flag = f"pareto.{xcol}.error.rmse"
        for _, g in data.groupby("scene"):
            pool = g[g[accuracy.SIMULATED]] if only_simulated else g
            for i, r in g.iterrows():
                if i not in pool.index:
                    assert not r[flag]
                    continue
                beaten = (
                    (pool[xcol] <= r[xcol])
                    & (pool["error.rmse"] <= r["error.rmse"])
                    & ((pool[xcol] < r[xcol]) | (pool["error.rmse"] < r["error.rmse"]))
                )
                assert bool(r[flag]) == (not beaten.any()), (xcol, i)
    with style.context():
        fig = plots.module("accuracy").draw(ds, data)
    panels = [ax for ax in fig.axes if ax.get_title().endswith(": RMSE against frame time")]
    assert sorted(ax.get_title().split(":")[0] for ax in panels) == ["defocus", "motion_only"]
    xs = sorted(x for ax in panels for c in ax.collections for x, _ in c.get_offsets())
    assert xs == pytest.approx(sorted(data["frame_time_ms"]))
    hollow = sum(
        len(c.get_offsets())
        for ax in panels
        for c in ax.collections
        if len(c.get_facecolors()) == 0 or c.get_facecolors()[0][3] == 0
    )
    assert hollow == int((~data[accuracy.SIMULATED]).sum())
    assert (study_dir / "figures" / "accuracy_cost.png").stat().st_size > 5000
