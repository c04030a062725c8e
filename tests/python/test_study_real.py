"""`python -m blursim study`, `plot` and `report` end to end, on a tiny study run once by the real
simulator: the headline table against the points' statistics and `blursim image compare`, every
plot kind's numbers against the table (and the figure's own artists), the report's links.

No expected AAS number is written here: AAS defaults may change, so every check compares two
things the tools produced (the table, stats.json, image compare, the EXR files)."""

from __future__ import annotations

import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas
import pytest

from blursim import dataset, exr, headline, plots, stats
from blursim.plots import accuracy, style, timing
from blursim.plots.common import Skip
from conftest import write_executable

REPO = Path(__file__).resolve().parents[2]
SCENES = REPO / "traces" / "scenes" / "tests"
BASE = REPO / "configs" / "base.yaml"
NAMES = ["supersample", "DS 1k", "DS 64", "AAS 64", "AAS unbounded"]

CURVES = f"""\
name: curves
base: {BASE}
set: {{frame.width: 64, frame.height: 36, frame.spp: 1, output.heatmap: true}}
scenes:
  - {SCENES / "motion_only.yaml"}
  - {{name: defocus, path: {SCENES / "defocus_only.yaml"}}}
axes:
  shading.mode: [ds, aas]
  cache.capacity_quads: [16, 64, 1024]
"""

STUDY = f"""\
name: tiny
description: the study tests' tiny study
base: {BASE}
set: {{frame.width: 96, frame.height: 54, frame.spp: 4, output.heatmap: true}}
scenes:
  - {SCENES / "motion_only.yaml"}
  - {{name: defocus, path: {SCENES / "defocus_only.yaml"}}}
points:
  supersample: {{shading.mode: supersample}}
  DS 1k: {{shading.mode: ds, cache.capacity_quads: 1024}}
  DS 64: {{shading.mode: ds, cache.capacity_quads: 64}}
  AAS 64: {{shading.mode: aas, cache.capacity_quads: 64}}
  AAS unbounded: {{shading.mode: aas, cache.capacity_quads: 1048576}}
ratios:
  - [AAS 64, DS 1k]
  - [AAS 64, AAS unbounded]
  - [DS 64, DS 1k]
parts:
  curves: curves.yaml
variants:
  tiny: {{description: the test size, set: {{frame.width: 64, frame.height: 36}}}}
"""


def cli(
    *args: str | os.PathLike[str], env: dict[str, str], timeout: float = 300
) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "blursim", *map(str, args)],
        capture_output=True,
        text=True,
        env=env,
        timeout=timeout,
        check=False,
    )


@pytest.fixture(scope="module")
def env(real_blursim: Path) -> dict[str, str]:
    return {**os.environ, "BLURSIM_BIN": str(real_blursim)}


@pytest.fixture(scope="module")
def study_dir(tmp_path_factory: pytest.TempPathFactory, env: dict[str, str]) -> Path:
    """The tiny study at 64x36, 1 spp (variant `tiny` and --set): 10 headline points and 12
    curve points, 6 of which are the headline's own."""
    folder = tmp_path_factory.mktemp("study")
    (folder / "curves.yaml").write_text(CURVES)
    (folder / "tiny.yaml").write_text(STUDY)
    out = folder / "out"
    # what writers killed mid-file leave behind: the study removes them, under its lock
    planted = [out / ".table.tmp-1-0a.parquet", out / "figures" / ".images.tmp-1-0b.csv"]
    planted += [out / "errors" / ".a.vs.b.tmp-1-0c.exr", out / "errors" / "flip" / ".f.tmp-1.json"]
    for path in planted:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text("cut off")
    proc = cli(
        "study",
        folder / "tiny.yaml",
        "--variant",
        "tiny",
        "--set",
        "frame.spp=1",
        "--jobs",
        "2",
        "--out",
        out,
        "--no-progress",
        env=env,
    )
    assert proc.returncode == 0, proc.stderr
    assert "report:" in proc.stderr
    assert [p for p in planted if p.exists()] == []
    return out


@pytest.fixture(scope="module")
def ds(study_dir: Path) -> dataset.Dataset:
    return dataset.load(study_dir)


@pytest.fixture(scope="module")
def point_stats(ds: dataset.Dataset) -> dict[str, stats.Stats]:
    return {h: stats.load(ds.root / "points" / h) for h in ds.frame["point.hash"].unique()}


def test_study_folder(study_dir: Path, ds: dataset.Dataset) -> None:
    for name in (
        "table.parquet",
        "table.csv",
        "study.json",
        "study.yaml",
        "headline.csv",
        "headline_ratios.csv",
        "headline.md",
        "report.html",
        "report.md",
    ):
        assert (study_dir / name).is_file(), name
    assert (study_dir / "parts" / "curves" / "points").is_symlink()
    # the variant and --set reached every point of both parts
    for _, row in ds.frame.iterrows():
        assert (row["config.frame.width"], row["config.frame.height"], row["frame.spp"]) == (
            64,
            36,
            1,
        )
    assert set(ds.frame["part"]) == {"headline", "curves"}
    # points the parts share ran once: DS 64, DS 1k and AAS 64 of each scene
    curves = json.loads((study_dir / "parts" / "curves" / "sweep.json").read_text())
    assert curves["counts"] == {"points": 12, "ran": 6, "already_done": 6, "failed": 0}
    on_disk = {p.name for p in (study_dir / "points").iterdir() if not p.name.startswith(".")}
    assert on_disk == set(ds.frame["point.hash"])
    # one reference per scene, and every other point compared with its own scene's
    refs = ds.frame[ds.frame["point.is_reference"]].drop_duplicates("point.hash")
    assert sorted(refs["scene"]) == ["defocus", "motion_only"]
    by_scene = dict(zip(refs["scene"], refs["point.hash"], strict=True))
    others = ds.frame[~ds.frame["point.is_reference"]]
    assert (others["error.reference"] == others["scene"].map(by_scene)).all()
    assert others["error.rmse"].notna().all()


def test_headline_numbers_are_the_points_statistics(
    study_dir: Path, ds: dataset.Dataset, point_stats: dict[str, stats.Stats], real_blursim: Path
) -> None:
    rows = pandas.read_csv(study_dir / "headline.csv")
    assert list(rows["configuration"]) == NAMES * 2
    assert list(rows["scene"]) == ["motion_only"] * 5 + ["defocus"] * 5
    reference = {r["scene"]: r["point.hash"] for _, r in rows.iterrows() if r["reference"]}
    for _, r in rows.iterrows():
        s = point_stats[r["point.hash"]]
        for col in ("shading.quads_shaded", "shading.rate", "cache.evictions", "sim.wall_seconds"):
            assert r[col] == pytest.approx(s[col], rel=1e-12), col
        mode = s_mode(ds, r["point.hash"])
        assert mode == r["shading.mode"]
        if mode == "supersample":
            assert math.isnan(r["cache.hit_rate"])  # no cache: left empty on purpose
            assert math.isnan(r["error.rmse"])
            continue
        assert r["cache.hit_rate"] == pytest.approx(s["cache.hit_rate"], rel=1e-12)
        assert r["shading.reshade_factor"] == pytest.approx(s["shading.reshade_factor"], rel=1e-12)
        # the image error is exactly what `blursim image compare` says
        proc = subprocess.run(
            [
                str(real_blursim),
                "image",
                "compare",
                str(study_dir / "points" / r["point.hash"] / "image.exr"),
                str(study_dir / "points" / reference[r["scene"]] / "image.exr"),
                "--json",
            ],
            capture_output=True,
            text=True,
            check=True,
        )
        compare = json.loads(proc.stdout)
        assert r["error.rmse"] == pytest.approx(compare["rmse"], rel=1e-12)
        if compare["psnr"] is None:
            assert math.isnan(r["error.psnr"])
        else:
            assert r["error.psnr"] == pytest.approx(compare["psnr"], rel=1e-12)


def s_mode(ds: dataset.Dataset, hash_: str) -> str:
    return str(ds.frame[ds.frame["point.hash"] == hash_].iloc[0]["config.shading.mode"])


def test_headline_ratios_notes_and_markdown(study_dir: Path) -> None:
    rows = pandas.read_csv(study_dir / "headline.csv")
    ratios = pandas.read_csv(study_dir / "headline_ratios.csv")
    cell = {(r["scene"], r["configuration"]): r for _, r in rows.iterrows()}
    assert set(ratios["ratio"]) == {"AAS 64 / DS 1k", "AAS 64 / AAS unbounded", "DS 64 / DS 1k"}
    for _, q in ratios[ratios["scene"] != "geometric mean"].iterrows():
        a, b = cell[(q["scene"], q["numerator"])], cell[(q["scene"], q["denominator"])]
        for col in ("shading.quads_shaded", "error.rmse", "sim.wall_seconds"):
            assert q[col] == pytest.approx(a[col] / b[col], rel=1e-12), (q["ratio"], col)
    for name, group in ratios[ratios["scene"] != "geometric mean"].groupby("ratio"):
        mean = ratios[(ratios["scene"] == "geometric mean") & (ratios["ratio"] == name)]
        expect = math.exp(np.log(group["shading.quads_shaded"]).mean())
        assert mean.iloc[0]["shading.quads_shaded"] == pytest.approx(expect, rel=1e-12)
    md = (study_dir / "headline.md").read_text()
    unbounded = rows[rows["configuration"] == "AAS unbounded"]
    if (unbounded["cache.evictions"] == 0).all():
        assert "AAS unbounded: cache.evictions = 0 on every scene" in md
    else:
        assert "WARNING: AAS unbounded is not unbounded" in md
    for _, r in rows.iterrows():  # every number of the CSV is in the Markdown, formatted
        assert f"{int(r['shading.quads_shaded']):,}" in md
        assert f"{r['shading.rate']:.3f}" in md
        if not r["reference"]:
            assert f"{r['error.rmse']:.5f}" in md
    assert "](figures/images.png)" in md


def table_unique(ds: dataset.Dataset) -> pandas.DataFrame:
    return ds.unique().set_index("point.hash")


def figure_files(study_dir: Path, kind: str) -> list[Path]:
    stem = plots.module(kind).STEM
    return [study_dir / "figures" / f"{stem}.{ext}" for ext in ("png", "pdf", "csv")]


def check_files(study_dir: Path, kind: str) -> pandas.DataFrame:
    png, pdf, csv = figure_files(study_dir, kind)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 5000
    assert pdf.read_bytes()[:5] == b"%PDF-" and pdf.stat().st_size > 2000
    data = pandas.read_csv(csv)
    assert len(data) > 0
    return data


def draw(kind: str, ds: dataset.Dataset, data: pandas.DataFrame):
    with style.context():
        return plots.module(kind).draw(ds, data)


def test_miss_curves(study_dir: Path, ds: dataset.Dataset) -> None:
    saved = check_files(study_dir, "miss-curves")
    data = plots.module("miss-curves").data(ds)
    pandas.testing.assert_frame_equal(saved, data, check_dtype=False)
    table = ds.unique()
    for _, r in data.iterrows():
        t = table[
            (table["scene"] == r["scene"])
            & (table["config.shading.mode"] == r["mode"])
            & (table["config.cache.capacity_quads"] == r["capacity_quads"])
        ]
        assert len(t) == 1
        t = t.iloc[0]
        assert r["miss_rate"] == pytest.approx(t["cache.misses"] / t["shading.lookups"])
        assert r["miss_rate"] == pytest.approx(1 - t["cache.hit_rate"])
        assert r["quads_per_pixel"] == pytest.approx(t["shading.quads_shaded"] / t["frame.pixels"])
    curve = data[data["kind"] == "curve"]
    assert sorted(set(curve["capacity_quads"])) == [16, 64, 1024]
    assert set(data[data["kind"] == "floor"]["capacity_quads"]) == {1048576}
    fig = draw("miss-curves", ds, data)
    plotted = {}
    for ax in fig.axes:
        scene, what = ax.get_title().split(": ")
        metric = "miss_rate" if what == "miss rate" else "quads_per_pixel"
        assert ax.get_xscale() == "log"
        for line in ax.get_lines():
            if line.get_label().startswith(("DS", "AAS")) and "unbounded" not in line.get_label():
                plotted[(scene, line.get_label(), metric)] = list(line.get_ydata())
    for (scene, mode), g in curve.groupby(["scene", "mode"]):
        name = dataset.mode_name(mode)
        assert plotted[(scene, name, "miss_rate")] == pytest.approx(list(g["miss_rate"]))
        assert plotted[(scene, name, "quads_per_pixel")] == pytest.approx(
            list(g["quads_per_pixel"])
        )


def test_shading_rate(study_dir: Path, ds: dataset.Dataset) -> None:
    check_files(study_dir, "shading-rate")
    data = plots.module("shading-rate").data(ds)
    table = table_unique(ds)
    bars = data[data["kind"] == "bar"]
    assert list(bars["label"]) == NAMES * 2
    for _, r in bars.iterrows():
        assert r["value"] == table.loc[r["point.hash"], "shading.rate"]
    ratios = data[data["kind"] == "ratio"]
    assert len(ratios) == 6
    value = {(r["scene"], r["label"]): r["value"] for _, r in bars.iterrows()}
    for _, r in ratios.iterrows():
        num, den = r["label"].split(" / ")
        assert r["value"] == pytest.approx(value[(r["scene"], num)] / value[(r["scene"], den)])
    fig = draw("shading-rate", ds, data)
    for ax in fig.axes:
        heights = [p.get_height() for p in ax.patches]
        assert heights == list(bars[bars["scene"] == ax.get_title()]["value"])
        ratio_text = [t.get_text() for t in ax.texts if "×" in t.get_text()]
        assert ratio_text and "AAS 64 / DS 1k: " in ratio_text[0]


def test_heatmaps(study_dir: Path, ds: dataset.Dataset) -> None:
    check_files(study_dir, "heatmaps")
    data = plots.module("heatmaps").data(ds)
    assert list(data["label"]) == ["DS 1k", "DS 64", "AAS 64", "AAS unbounded"] * 2
    table = table_unique(ds)
    for _, r in data.iterrows():
        # every shader invocation is attributed to one pixel of the map
        assert r["sum"] == table.loc[r["point.hash"], "shading.invocations"]
        assert r["mean"] == pytest.approx(
            r["sum"] / table.loc[r["point.hash"], "frame.pixels"], rel=1e-6
        )
    fig = draw("heatmaps", ds, data)
    images = [im for ax in fig.axes for im in ax.get_images()]
    assert len(images) == len(data)
    for im, (_, r) in zip(images, data.iterrows(), strict=True):
        shown = np.ma.filled(im.get_array(), 0.0)
        np.testing.assert_array_equal(shown, exr.read_channel(r["heatmap"], "invocations"))
        assert (im.norm.vmin, im.norm.vmax) == (1.0, 64.0)
        assert type(im.norm).__name__ == "LogNorm"


def test_images(study_dir: Path, ds: dataset.Dataset) -> None:
    check_files(study_dir, "images")
    data = plots.module("images").data(ds)
    assert list(data["role"]) == ["reference", "DS", "AAS"] * 2
    assert list(data["label"]) == ["supersample", "DS 1k", "AAS 64"] * 2
    table = table_unique(ds)
    for _, g in data.groupby("scene"):
        ref = g[g["role"] == "reference"].iloc[0]
        assert bool(table.loc[ref["point.hash"], "point.is_reference"])
        for _, r in g[g["role"] != "reference"].iterrows():
            assert table.loc[r["point.hash"], "error.reference"] == ref["point.hash"]
            assert r["error.rmse"] == table.loc[r["point.hash"], "error.rmse"]
            err = exr.read_channel(r["error_map"], "error")
            # the error map's RMS over pixels is the RMSE image compare reported
            assert math.sqrt(float(np.mean(err.astype(np.float64) ** 2))) == pytest.approx(
                r["error.rmse"], rel=1e-4
            )
    fig = draw("images", ds, data)
    first = fig.axes[0].get_images()[0].get_array()
    np.testing.assert_array_equal(first, exr.srgb(exr.read_rgb(data.iloc[0]["image"])))


def test_srgb_display_curve() -> None:
    x = np.array([-1.0, 0.0, 0.002, 0.0031308, 0.5, 1.0, 4.0, np.nan], dtype=np.float32)
    y = exr.srgb(x)
    assert y[0] == 0.0 and y[1] == 0.0 and y[-1] == 0.0
    assert y[2] == pytest.approx(12.92 * 0.002)
    assert y[4] == pytest.approx(1.055 * 0.5 ** (1 / 2.4) - 0.055)
    assert y[5] == pytest.approx(1.0) and y[6] == pytest.approx(1.0)


def test_spacing(study_dir: Path, ds: dataset.Dataset, point_stats: dict[str, stats.Stats]) -> None:
    check_files(study_dir, "spacing")
    data = plots.module("spacing").data(ds)
    assert set(data["label"]) == {"AAS 64"}
    table = table_unique(ds)
    for (hash_, name), g in data.groupby(["point.hash", "histogram"]):
        t = table.loc[hash_]
        assert (
            g["count"].sum() + t[f"{name}.underflow"] + t[f"{name}.overflow"] == t[f"{name}.count"]
        )
        assert g["mean"].iloc[0] == t[f"{name}.mean"]
        assert g["lo"].iloc[0] == t[f"{name}.lo"] and g["hi"].iloc[-1] == t[f"{name}.hi"]
        assert list(g["count"]) == list(point_stats[hash_][name].buckets)
    fig = draw("spacing", ds, data)
    for ax in fig.axes:
        scene = ax.get_title().split(":")[0]
        stairs = [p for p in ax.patches if type(p).__name__ == "StepPatch"]
        assert len(stairs) == 2
        for patch, name in zip(stairs, ("aas.spacing_par", "aas.spacing_perp"), strict=True):
            want = data[(data["scene"] == scene) & (data["histogram"] == name)]["count"]
            np.testing.assert_array_equal(patch.get_data().values, want.to_numpy())


def test_accuracy(study_dir: Path, ds: dataset.Dataset) -> None:
    check_files(study_dir, "accuracy")
    data = accuracy.data(ds)
    table = ds.unique()
    compared = table[table["error.rmse"].notna()]
    assert sorted(data["point.hash"]) == sorted(compared["point.hash"])
    indexed = compared.set_index("point.hash")
    for _, r in data.iterrows():
        assert r["error.rmse"] == indexed.loc[r["point.hash"], "error.rmse"]
        assert r["sim.wall_seconds"] == indexed.loc[r["point.hash"], "sim.wall_seconds"]
    # the Pareto front, by brute force over each scene's points
    for _, g in data.groupby("scene"):
        for i, r in g.iterrows():
            beaten = (
                (g["sim.wall_seconds"] <= r["sim.wall_seconds"])
                & (g["error.rmse"] <= r["error.rmse"])
                & (
                    (g["sim.wall_seconds"] < r["sim.wall_seconds"])
                    | (g["error.rmse"] < r["error.rmse"])
                )
            ).any()
            assert bool(r["pareto.sim.wall_seconds.error.rmse"]) == (not beaten), i
    # functional runs only: each point sits at its analytic frame time, cycles.estimate at
    # the clock (test_study_accuracy.py covers cycle-mode points)
    assert not data[accuracy.SIMULATED].any()
    for _, r in data.iterrows():
        row = indexed.loc[r["point.hash"]]
        want = row["cycles.estimate"] / (row["config.timing.clock_mhz"] * 1e3)
        assert r["frame_time_ms"] == pytest.approx(want, rel=1e-12)
    fig = draw("accuracy", ds, data)
    titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
    assert any("frame time" in t for t in titles) and any("wall time" in t for t in titles)
    xs = sorted(
        x
        for ax in fig.axes
        if ax.get_title().endswith(": RMSE against frame time")
        for c in ax.collections
        for x, _ in c.get_offsets()
    )
    assert xs == pytest.approx(sorted(data["frame_time_ms"]))
    # without any frame time (results older than the timing model) that column is left out
    old = ds.frame.drop(
        columns=[
            c for c in ds.frame.columns if c == "cycles.estimate" or c.endswith("frame_time_ms")
        ]
    )
    ds2 = dataset.Dataset(old, ds.root, ds.title, ds.kind, ds.names, ds.ratios)
    data2 = accuracy.data(ds2)
    assert accuracy.FRAME_TIME_NOTE in data2.attrs["notes"]
    fig = draw("accuracy", ds2, data2)
    assert all("wall time" in ax.get_title() for ax in fig.axes if ax.get_title())
    assert any("frame time" in t.get_text() for t in fig.texts)


TIMED = f"""\
name: timed
base: {BASE}
set: {{frame.width: 64, frame.height: 36, frame.spp: 1}}
scenes:
  - {SCENES / "motion_only.yaml"}
axes:
  timing.mode: [cycle]
  cache.raster_units: [1, 2]
  timing.shader.cores: [1, 12]
points:
  - {{cache.raster_units: 1, timing.shader.cores: 12, timing.mode: functional}}
"""


@pytest.fixture(scope="module")
def timed_dir(tmp_path_factory: pytest.TempPathFactory, env: dict[str, str]) -> Path:
    """A tiny cycle-mode sweep: 1 and 2 raster units (units rasterizer_0, rasterizer_1, ...),
    1 and 12 shader cores, and one functional point (no timing statistics)."""
    folder = tmp_path_factory.mktemp("timed")
    (folder / "timed.yaml").write_text(TIMED)
    out = folder / "out"
    proc = cli(
        "sweep", folder / "timed.yaml", "--jobs", "2", "--out", out, "--no-progress", env=env
    )
    assert proc.returncode == 0, proc.stderr
    proc = cli("plot", "timing", out, env=env)
    assert proc.returncode == 0, proc.stderr
    return out


def test_timing_skips_without_the_timing_model(study_dir: Path, ds: dataset.Dataset) -> None:
    if timing.columns(ds.frame):
        check_files(study_dir, "timing")
        return
    assert not figure_files(study_dir, "timing")[0].exists()
    with pytest.raises(Skip, match=r"units\.<unit>\.busy"):
        timing.data(ds)


def test_timing_against_the_table(timed_dir: Path) -> None:
    ds = dataset.load(timed_dir)
    saved = check_files(timed_dir, "timing")
    data = timing.data(ds)
    pandas.testing.assert_frame_equal(saved, data, check_dtype=False)
    table = ds.unique().set_index("point.hash")
    timed = table[table["config.timing.mode"] == "cycle"]
    assert sorted(set(data["point.hash"])) == sorted(timed.index)  # the functional point is out
    assert any("timing.mode: functional" in n for n in data.attrs["notes"])
    assert list(dict.fromkeys(data["stage"])) == list(timing.STAGES)
    for _, r in data.iterrows():
        t = table.loc[r["point.hash"]]
        units = int(t["config.cache.raster_units"])
        names = (
            [f"{r['stage']}_{u}" for u in range(units)]
            if r["stage"] in timing.PER_RASTER_UNIT and units > 1
            else [r["stage"]]
        )
        assert r["units"] == len(names)
        util = [t[f"units.{n}.utilization"] for n in names]
        assert r["busy_fraction"] == pytest.approx(sum(util) / len(util))
        assert (r["busy_fraction_min"], r["busy_fraction_max"]) == pytest.approx(
            (min(util), max(util))
        )
        for state in timing.STATES:
            assert r[state] == sum(t[f"units.{n}.{state}"] for n in names)
        share = [t[f"units.{n}.{s}"] / t["cycles.total"] for n in names for s in timing.STATES]
        assert sum(share) / len(names) == pytest.approx(1.0)  # every unit counts every cycle
        assert r["cycles.total"] == t["cycles.total"]
        assert r["bottleneck"] == timing.STAGES[int(t["cycles.bottleneck"])]
        if r["stage"] == "shader_array":
            assert r["core_utilization"] == t["units.shader_array.core_utilization"]
        else:
            assert math.isnan(r["core_utilization"])
        # each row is labelled by the values the sweep varies
        assert f"raster_units={units}" in r["point"]
        assert f"cores={int(t['config.timing.shader.cores'])}" in r["point"]
    # the figure's bars are those fractions, stage by stage, row by row
    fig = draw("timing", ds, data)
    ax = fig.axes[0]
    bars = {c.get_label(): c for c in ax.containers}
    for state in timing.STATES:
        widths = [p.get_width() for p in bars[state]]
        assert widths == pytest.approx(list(data[f"{state}_fraction"] * timing.CELL))
    labels = [t.get_text() for t in ax.get_yticklabels()]
    assert labels == list(dict.fromkeys(data["point"]))
    # one outline per row, around its bottleneck stage
    outlines = [p for p in ax.patches if not p.get_fill()]
    assert len(outlines) == data["point.hash"].nunique()


def test_report_links_every_figure(study_dir: Path) -> None:
    html = (study_dir / "report.html").read_text()
    md = (study_dir / "report.md").read_text()
    links = set(re.findall(r"(?:href|src)='([^']+)'", html))
    md_links = set(re.findall(r"\]\(([^)]+)\)", md))
    for link in links | md_links:
        assert (study_dir / link).is_file(), link
    for kind in plots.KINDS:
        files = figure_files(study_dir, kind)
        if files[0].exists():
            for f in files:
                rel = f.relative_to(study_dir).as_posix()
                assert rel in links and rel in md_links, rel
        else:
            assert f"<h3>{plots.CATALOG[kind].title}</h3>" in html
            assert "Skipped: " in html and "*Skipped: " in md
    for text in (html, md):
        assert "headline.csv" in text and "AAS 64 / DS 1k" in text
        assert "study.yaml" in text and "parts/curves/sweep.yaml" in text
        assert text.count("resolved config: ") >= 10


def test_plot_and_report_commands(
    study_dir: Path, env: dict[str, str], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    curves = study_dir / "parts" / "curves"  # a plain sweep folder: the study's curves part
    # the real command: a kind the data cannot make is skipped with the reason, exit 0
    proc = cli("plot", "accuracy", curves, "--out", tmp_path / "figs", env=env)
    assert proc.returncode == 0, proc.stderr
    assert "accuracy: skipped: no point was compared with a reference" in proc.stderr
    # in-process from here: the same main(), without starting Python again
    from blursim.cli import main

    assert main(["plot", "miss-curves", str(curves), "--out", str(tmp_path / "figs")]) == 0
    assert capsys.readouterr().out.startswith("miss-curves: ")
    assert (tmp_path / "figs" / "miss_curves.png").stat().st_size > 5000
    with pytest.raises(SystemExit) as exit_:
        main(["plot", "nonsense", str(curves)])
    assert exit_.value.code == 2 and "invalid choice" in capsys.readouterr().err
    assert main(["report", str(tmp_path / "nowhere")]) == 2
    assert "not a study folder" in capsys.readouterr().err
    assert main(["plot", "all", str(tmp_path / "nowhere")]) == 2
    assert "not a study folder" in capsys.readouterr().err
    assert main(["plot", "all", str(tmp_path)]) == 2  # a folder, but no sweep's
    assert "no results.parquet or results.csv" in capsys.readouterr().err


def test_dry_run_and_report_of_a_sweep(
    study_dir: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from blursim.cli import main

    study_file = study_dir.parent / "tiny.yaml"
    assert (
        main(
            [
                "study",
                str(study_file),
                "--variant",
                "tiny",
                "--set",
                "frame.spp=1",
                "--out",
                str(study_dir),
                "--dry-run",
            ]
        )
        == 0
    )
    listing = capsys.readouterr().out
    assert "part `headline`" in listing and "part `curves`" in listing
    assert "to run" not in listing and listing.count(" done ") == 22  # all finished already
    assert main(["study", str(study_file), "--variant", "huge"]) == 2
    assert "no variant `huge`" in capsys.readouterr().err
    # a plain sweep folder gets a report too (figures and configs; no headline without names)
    curves = tmp_path / "curves"
    (curves / "points").mkdir(parents=True)
    for name in ("results.parquet", "results.csv", "sweep.json", "sweep.yaml"):
        (curves / name).write_bytes((study_dir / "parts" / "curves" / name).read_bytes())
    for h in pandas.read_parquet(curves / "results.parquet")["point.hash"]:
        (curves / "points" / h).symlink_to(study_dir / "points" / h)
    assert main(["report", str(curves)]) == 0
    html = (curves / "report.html").read_text()
    assert "figures/miss_curves.png" in html and "sweep.yaml" in html


# The real simulator, except that `config check` of a point on the scene `unreadable.yaml` fails
# as bad input data (exit 3): the real one reads a scene only when it runs it.
UNREADABLE_SCENE = """#!/bin/sh
case "$*" in
  "config check "*unreadable.yaml*) echo "blursim: error: unreadable.yaml: bad input" >&2; exit 3;;
esac
exec {real} "$@"
"""


def test_a_dry_run_exits_with_the_rejected_points_code(
    tmp_path: Path,
    real_blursim: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    from blursim.cli import main

    exe = write_executable(tmp_path / "blursim", UNREADABLE_SCENE.format(real=real_blursim))
    monkeypatch.setenv("BLURSIM_BIN", str(exe))
    (tmp_path / "unreadable.yaml").write_bytes((SCENES / "motion_only.yaml").read_bytes())
    sweep_file = tmp_path / "two.yaml"
    sweep_file.write_text(
        f"base: {BASE}\nset: {{frame.width: 64, frame.height: 36, frame.spp: 1}}\n"
        f"scenes: [{SCENES / 'motion_only.yaml'}, unreadable.yaml]\n"
        "points:\n  DS 1k: {shading.mode: ds}\n  supersample: {shading.mode: supersample}\n"
    )
    study_file = tmp_path / "study.yaml"
    study_file.write_text(f"name: rejected\n{sweep_file.read_text()}parts: {{again: two.yaml}}\n")
    out = tmp_path / "out"
    # A sweep and a study give the simulator's code, 3, not the 2 of a bad config.
    assert main(["sweep", str(sweep_file), "--out", str(out / "sweep"), "--dry-run"]) == 3
    assert main(["study", str(study_file), "--out", str(out / "study"), "--dry-run"]) == 3
    listing = capsys.readouterr().out
    assert listing.count("invalid (exit 3)") == 2 + 4  # 2 points of the sweep, 2 in each part
    assert "part `headline`" in listing and "part `again`" in listing
    assert not out.exists()


def test_headline_module_matches_the_file(study_dir: Path, ds: dataset.Dataset) -> None:
    h = headline.build(ds)
    saved = pandas.read_csv(study_dir / "headline.csv")
    pandas.testing.assert_frame_equal(h.rows.reset_index(drop=True), saved, check_dtype=False)
