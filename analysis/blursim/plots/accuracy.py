"""What accuracy costs in time: image error against simulated frame time and wall time.

One marker per configuration (each distinct point compared with a reference), coloured by
scene, shaped by mode; per scene, the Pareto front (no other point of the scene is both faster
and more accurate) is drawn as a step line and its points are named. Rows: RMSE (log axis, with
PSNR = −20·log10 RMSE on the right, the same numbers as `blursim image compare` gives), then
FLIP when flip-evaluator is installed. Columns: the simulated frame time (statistic
``frame_time_ms`` of the timing model, ``timing.mode: cycle``; the column may be named
``frame_time_ms`` or ``<group>.frame_time_ms``), then the simulator's wall time
(``sim.wall_seconds``). When no point has a frame time, that column is left out and the figure
says so.
"""

from __future__ import annotations

import math

import numpy as np
import pandas
from matplotlib.figure import Figure
from matplotlib.ticker import FormatStrFormatter, MaxNLocator, NullLocator

from blursim.dataset import CAPACITY, MODE, Dataset, mode_name
from blursim.plots import style
from blursim.plots.common import Skip

KIND = "accuracy"
STEM = "accuracy_cost"
WALL = "sim.wall_seconds"
FRAME_TIME_NOTE = ("simulated frame time: no `frame_time_ms` statistic in these results (it "
                   "comes from the timing model with `timing.mode: cycle`); that panel is left "
                   "out and error is plotted against wall time only")


def frame_time_column(frame: pandas.DataFrame) -> str | None:
    for col in frame.columns:
        if (col == "frame_time_ms" or col.endswith(".frame_time_ms")) and \
                frame[col].notna().any():
            return col
    return None


def pareto(x: list[float], y: list[float]) -> list[bool]:
    """Whether each (x, y) is on the lower-left front: no other point has x' <= x and y' <= y
    with one of them strictly smaller."""
    out = []
    for i, (xi, yi) in enumerate(zip(x, y, strict=True)):
        dominated = any((xj <= xi and yj <= yi and (xj < xi or yj < yi))
                        for j, (xj, yj) in enumerate(zip(x, y, strict=True)) if j != i)
        out.append(not dominated and not (math.isnan(xi) or math.isnan(yi)))
    return out


def data(ds: Dataset) -> pandas.DataFrame:
    if "error.rmse" not in ds.frame.columns:
        raise Skip("no image errors (no reference point of the same scene and size)")
    frame = ds.unique()
    frame = frame[frame["error.rmse"].notna()]
    if frame.empty:
        raise Skip("no point was compared with a reference")
    ft = frame_time_column(frame)
    cols = {"scene": frame["scene"], "label": frame["point.label"], "mode": frame[MODE],
            "capacity_quads": frame[CAPACITY], "part": frame.get("part", ""),
            "point.hash": frame["point.hash"], "error.rmse": frame["error.rmse"],
            "error.psnr": frame["error.psnr"], "error.flip": frame["error.flip"],
            WALL: frame[WALL]}
    if ft is not None:
        cols["frame_time_ms"] = frame[ft]
    out = pandas.DataFrame(cols).reset_index(drop=True)
    xs = ["frame_time_ms", WALL] if ft is not None else [WALL]
    ys = ["error.rmse"] + (["error.flip"] if out["error.flip"].notna().any() else [])
    for xcol in xs:
        for ycol in ys:
            flags = pandas.Series(False, index=out.index)
            for _, g in out.groupby("scene", sort=False):
                flags[g.index] = pareto(list(g[xcol].astype(float)), list(g[ycol].astype(float)))
            out[f"pareto.{xcol}.{ycol}"] = flags
    notes = [] if ft is not None else [FRAME_TIME_NOTE]
    if out["error.flip"].isna().all():
        notes.append("FLIP: not available (flip-evaluator not installed)")
    out.attrs["notes"] = notes
    out.attrs["x"], out.attrs["y"] = xs, ys
    return out


XLABEL = {"frame_time_ms": "simulated frame time (ms, timing model)",
          WALL: "simulator wall time (s)"}
YLABEL = {"error.rmse": "RMSE vs supersampled reference (linear RGB)",
          "error.flip": "FLIP vs supersampled reference (LDR-FLIP)"}


def draw(ds: Dataset, data: pandas.DataFrame) -> Figure:
    xs = data.attrs.get("x") or [c for c in ("frame_time_ms", WALL) if c in data.columns]
    ys = data.attrs.get("y") or ["error.rmse"]
    fig, axes = style.figure(len(ys), len(xs), panel=(4.8 if len(xs) > 1 else 6.4, 3.4))
    scenes = list(dict.fromkeys(data["scene"]))
    for r, ycol in enumerate(ys):
        for c, xcol in enumerate(xs):
            ax = axes[r][c]
            for k, scene in enumerate(scenes):
                g = data[data["scene"] == scene]
                color = style.scene_color(k)
                for mode, gm in g.groupby("mode", sort=False):
                    ax.scatter(gm[xcol], gm[ycol], s=22, color=color, alpha=0.85,
                               marker=style.mode_marker(mode), edgecolors="none",
                               label=f"{scene}, {mode_name(mode)}")
                front = g[g[f"pareto.{xcol}.{ycol}"]].sort_values(xcol)
                if len(front):
                    ax.step(front[xcol], front[ycol], where="post", color=color, lw=1.0,
                            alpha=0.8)
                    for _, p in front.iterrows():
                        ax.annotate(p["label"], (p[xcol], p[ycol]), fontsize=6,
                                    xytext=(3, 3), textcoords="offset points", color=color)
            values = data[ycol].astype(float)
            positive = bool((values > 0).all())
            if positive and values.max() / values.min() > 10:  # log only for a wide range
                ax.set_yscale("log")
            ax.set_xlabel(XLABEL[xcol])
            ax.set_ylabel(YLABEL[ycol])
            ax.set_title(f"{'RMSE' if ycol == 'error.rmse' else 'FLIP'} against "
                         f"{'frame time' if xcol == 'frame_time_ms' else 'wall time'} "
                         f"(lower left is better)")
            if ycol == "error.rmse" and positive:
                sec = ax.secondary_yaxis("right", functions=(
                    lambda v: -20.0 * np.log10(np.clip(v, 1e-12, None)),
                    lambda p: np.power(10.0, -np.asarray(p) / 20.0)))
                sec.set_ylabel("PSNR (dB)")
                sec.yaxis.set_major_locator(MaxNLocator(6))
                sec.yaxis.set_minor_locator(NullLocator())
                sec.yaxis.set_major_formatter(FormatStrFormatter("%.1f"))
            if r == 0 and c == len(xs) - 1:
                ax.legend(loc="upper right", fontsize=6.5, ncol=1)
    fig.suptitle("What accuracy costs in time: one marker per configuration, Pareto front "
                 "per scene (step line, named points)")
    fig.tight_layout()
    if "frame_time_ms" not in xs:
        style.note(fig, "Note: " + FRAME_TIME_NOTE + ".")
    return fig
