"""The blur-regime map: AAS 64 / DS 1k shaded quads and image error over screen motion x CoC.

From the points of a study or sweep that scale the blur of a scene over a grid of
``effects.shutter_scale`` x ``effects.aperture_scale`` (configs/sweeps/blur_regime.yaml), in DS
and in AAS mode: per scene, one heat map of the ratio AAS / DS of ``shading.quads_shaded`` and
one of the ratio of ``error.rmse`` (each against its supersampled reference), over the measured
blur of each grid point (the area-weighted medians ``frame.blur.motion_px_area_median`` and
``frame.blur.coc_px_area_median``, averaged over the row or column; the cells are equally
spaced, labelled in px). The dataset's other scenes (the benchmark scenes of a study) are placed
on every map at their own blur regime, interpolated between the labelled values and clamped to
the map's range. The DS and AAS points are those at 1,024 (DS) and 64 (AAS) quads, or a mode's
only capacity.
"""

from __future__ import annotations

import math

import numpy as np
import pandas
from matplotlib.colors import LogNorm
from matplotlib.figure import Figure

from blursim.dataset import CAPACITY, MODE, Dataset
from blursim.plots import style
from blursim.plots.common import Skip, number

KIND = "regime-map"
STEM = "regime_map"
SHUTTER, APERTURE = "config.effects.shutter_scale", "config.effects.aperture_scale"
MOTION, COC = "frame.blur.motion_px_area_median", "frame.blur.coc_px_area_median"


def _capacity(frame: pandas.DataFrame, mode: str, want: int) -> pandas.DataFrame:
    sub = frame[frame[MODE] == mode]
    caps = sorted({int(c) for c in sub[CAPACITY] if not math.isnan(number(c))})
    if want in caps:
        return sub[sub[CAPACITY] == want]
    return sub if len(caps) == 1 else sub.iloc[0:0]


def data(ds: Dataset) -> pandas.DataFrame:
    f = ds.frame
    if not {SHUTTER, APERTURE, MOTION, COC} <= set(f.columns):
        raise Skip(
            "no points vary effects.shutter_scale and effects.aperture_scale with frame.blur.*"
        )
    rows = []
    for scene in ds.scenes:
        sub = f[f["scene"] == scene].drop_duplicates("point.hash")
        if sub[SHUTTER].nunique() < 2 or sub[APERTURE].nunique() < 2:
            continue
        ds_pts, aas_pts = _capacity(sub, "ds", 1024), _capacity(sub, "aas", 64)
        for (shutter, aperture), d in ds_pts.groupby([SHUTTER, APERTURE]):
            a = aas_pts[(aas_pts[SHUTTER] == shutter) & (aas_pts[APERTURE] == aperture)]
            if a.empty:
                continue
            d0, a0 = d.iloc[0], a.iloc[0]
            quads = number(a0["shading.quads_shaded"]) / number(d0["shading.quads_shaded"])
            err_d, err_a = number(d0.get("error.rmse")), number(a0.get("error.rmse"))
            rows.append(
                {
                    "scene": scene,
                    "kind": "map",
                    "shutter_scale": float(shutter),
                    "aperture_scale": float(aperture),
                    "motion_px": number(d0[MOTION]),
                    "coc_px": number(d0[COC]),
                    "quads_ratio": quads,
                    "rmse_ratio": err_a / err_d if err_d > 0 else math.nan,
                    "ds.rmse": err_d,
                    "aas.rmse": err_a,
                }
            )
    if not rows:
        raise Skip(
            "no scene varies both effects.shutter_scale and effects.aperture_scale in DS and AAS"
        )
    mapped = {r["scene"] for r in rows}
    for scene in ds.scenes:  # the other scenes, placed by their regime
        if scene in mapped:
            continue
        sub = f[(f["scene"] == scene) & f[MOTION].notna()]
        if sub.empty:
            continue
        r = sub.iloc[0]
        rows.append(
            {
                "scene": scene,
                "kind": "placed",
                "motion_px": number(r[MOTION]),
                "coc_px": number(r[COC]),
            }
        )
    return pandas.DataFrame(rows)


def _position(value: float, ticks: list[float]) -> float:
    """Where ``value`` px falls on an axis whose cell i is labelled ticks[i] (interpolated,
    clamped to the first and last cell)."""
    if value <= ticks[0]:
        return 0.0
    for i in range(1, len(ticks)):
        if value <= ticks[i]:
            span = ticks[i] - ticks[i - 1]
            return i - 1 + ((value - ticks[i - 1]) / span if span > 0 else 0.0)
    return float(len(ticks) - 1)


def draw(ds: Dataset, data: pandas.DataFrame) -> Figure:
    maps = data[data["kind"] == "map"]
    placed = data[data["kind"] == "placed"]
    scenes = list(dict.fromkeys(maps["scene"]))
    fig, axes = style.figure(2, len(scenes), panel=(3.4, 3.1), layout="constrained")
    # Ratios on a log scale centred on 1: 0.5 and 2 are equally far from "the same".
    norm = LogNorm(vmin=0.1, vmax=10.0)
    panels = (("quads_ratio", "shaded quads AAS 64 / DS 1k"), ("rmse_ratio", "RMSE AAS 64 / DS 1k"))
    for col, scene in enumerate(scenes):
        sub = maps[maps["scene"] == scene]
        shutters = sorted(set(sub["shutter_scale"]))
        apertures = sorted(set(sub["aperture_scale"]))
        xs = [float(sub[sub["shutter_scale"] == s]["motion_px"].mean()) for s in shutters]
        ys = [float(sub[sub["aperture_scale"] == a]["coc_px"].mean()) for a in apertures]
        for row, (value, title) in enumerate(panels):
            grid = np.full((len(apertures), len(shutters)), np.nan)
            for _, r in sub.iterrows():
                grid[apertures.index(r["aperture_scale"]), shutters.index(r["shutter_scale"])] = r[
                    value
                ]
            ax = axes[row][col]
            im = ax.imshow(grid, origin="lower", cmap="RdBu_r", norm=norm, aspect="auto")
            for (i, j), v in np.ndenumerate(grid):
                if not math.isnan(v):
                    ax.text(j, i, f"{v:.2f}", ha="center", va="center", fontsize=7)
            ax.set_xticks(range(len(xs)), [f"{x:.0f}" for x in xs])
            ax.set_yticks(range(len(ys)), [f"{y:.1f}" for y in ys])
            ax.set_xlabel("motion, area median (px)")
            if col == 0:
                ax.set_ylabel("CoC radius, area median (px)")
            ax.set_title(f"{scene}: {title}", fontsize=8)
            for _, p in placed.iterrows():
                px, py = _position(p["motion_px"], xs), _position(p["coc_px"], ys)
                ax.plot(px, py, marker="o", mfc="none", mec="black", ms=5)
                ax.annotate(
                    p["scene"], (px, py), xytext=(3, 3), textcoords="offset points", fontsize=6
                )
        if col == len(scenes) - 1:
            fig.colorbar(
                im, ax=axes[:, col].tolist(), shrink=0.8, label="ratio (log; 1 = the same)"
            )
    fig.suptitle("Blur-regime map: AAS 64 against DS 1k over motion and defocus")
    return fig
