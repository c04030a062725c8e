"""What accuracy costs in time: image error against simulated frame time and wall time.

One marker per configuration (a distinct point compared with a reference): colour = scene,
shape = shading mode, filled = a ``timing.mode: cycle`` run (its frame time is the timing
model's ``frame_time_ms``), hollow = a functional run (placed at its analytic frame time,
``cycles.estimate`` at ``timing.clock_mhz``: a bound that ignores stalls, so it sits left of the
same configuration's simulated time). Per scene, the Pareto front (no other point of the scene is
both faster and more accurate) is drawn as a step line and its points are named; on the
frame-time axis it is taken over the simulated (filled) points when there are any. Rows: RMSE
(with PSNR = −20·log10 RMSE on the right, the numbers `blursim image compare` gives), then FLIP
when flip-evaluator is installed. Columns: the frame time, then the simulator's wall time
(``sim.wall_seconds``): the price of each configuration's accuracy and of its fidelity.

Which points: a study whose parts name their own reference (``parts.<name>.reference``, e.g.
the paper study's ``accuracy`` part against a 64-spp ground truth) plots those parts' points;
otherwise every distinct point compared with a reference.
"""

from __future__ import annotations

import math

import numpy as np
import pandas
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import FormatStrFormatter, MaxNLocator, NullLocator

from blursim.dataset import CAPACITY, MODE, Dataset, mode_name
from blursim.plots import style
from blursim.plots.common import Skip

KIND = "accuracy"
STEM = "accuracy_cost"
WALL = "sim.wall_seconds"
FRAME = "frame_time_ms"
SIMULATED = "frame_time.simulated"  # True: the timing model's frame time; False: the estimate
FRAME_TIME_NOTE = ("frame time: no point has `frame_time_ms` or `cycles.estimate` (runs older "
                   "than the timing model); that panel is left out and error is plotted "
                   "against wall time only")


def frame_time_column(frame: pandas.DataFrame) -> str | None:
    for col in frame.columns:
        if (col == FRAME or col.endswith("." + FRAME)) and frame[col].notna().any():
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


def _points(ds: Dataset) -> pandas.DataFrame:
    own = [p["name"] for p in ds.meta.get("parts", []) if p.get("reference")]
    if own and "part" in ds.frame.columns and ds.frame["part"].isin(own).any():
        return ds.frame[ds.frame["part"].isin(own)].drop_duplicates("point.hash") \
            .reset_index(drop=True)
    return ds.unique()


def _column(frame: pandas.DataFrame, name: str) -> pandas.Series:
    if name in frame.columns:
        return pandas.to_numeric(frame[name], errors="coerce")
    return pandas.Series(math.nan, index=frame.index)


def _frame_times(frame: pandas.DataFrame) -> tuple[pandas.Series, pandas.Series]:
    """Per row the frame time (ms) and whether the timing model simulated it."""
    col = frame_time_column(frame)
    simulated = _column(frame, col) if col else pandas.Series(math.nan, index=frame.index)
    clock = _column(frame, "config.timing.clock_mhz")
    estimate = _column(frame, "cycles.estimate") / (clock * 1e3)
    is_sim = simulated.notna()
    return simulated.where(is_sim, estimate), is_sim


def data(ds: Dataset) -> pandas.DataFrame:
    if "error.rmse" not in ds.frame.columns:
        raise Skip("no image errors (no reference point of the same scene and size)")
    frame = _points(ds)
    frame = frame[frame["error.rmse"].notna()]
    if frame.empty:
        raise Skip("no point was compared with a reference")
    frame_ms, simulated = _frame_times(frame)
    spp = _column(frame, "frame.spp")
    labels = list(frame["point.label"])
    if spp.nunique() > 1:
        labels = [f"{lab}, {int(s)} spp" if not math.isnan(s) else lab
                  for lab, s in zip(labels, spp, strict=True)]
    cols = {"scene": frame["scene"], "label": labels, "mode": frame[MODE],
            "capacity_quads": frame[CAPACITY], "spp": spp,
            "timing.mode": frame.get("config.timing.mode", "functional"),
            "part": frame.get("part", ""), "point.hash": frame["point.hash"],
            "error.rmse": frame["error.rmse"], "error.psnr": frame["error.psnr"],
            "error.flip": frame["error.flip"], WALL: frame[WALL],
            FRAME: frame_ms, SIMULATED: simulated}
    out = pandas.DataFrame(cols).reset_index(drop=True)
    has_frame = bool(out[FRAME].notna().any())
    xs = [FRAME, WALL] if has_frame else [WALL]
    ys = ["error.rmse"] + (["error.flip"] if out["error.flip"].notna().any() else [])
    for xcol in xs:
        for ycol in ys:
            flags = pandas.Series(False, index=out.index)
            for _, g in out.groupby("scene", sort=False):
                if xcol == FRAME and g[SIMULATED].any():
                    g = g[g[SIMULATED]]  # the front of what the timing model measured
                flags[g.index] = pareto(list(g[xcol].astype(float)), list(g[ycol].astype(float)))
            out[f"pareto.{xcol}.{ycol}"] = flags
    notes = [] if has_frame else [FRAME_TIME_NOTE]
    if out["error.flip"].isna().all():
        notes.append("FLIP: not available (flip-evaluator not installed)")
    out.attrs["notes"] = notes
    out.attrs["x"], out.attrs["y"] = xs, ys
    return out


XLABEL = {FRAME: "frame time (ms): simulated (filled), cycles.estimate (hollow)",
          WALL: "simulator wall time (s)"}
YLABEL = {"error.rmse": "RMSE vs reference (linear RGB)",
          "error.flip": "FLIP vs reference (LDR-FLIP)"}


def _legend(ax, scenes: list[str], modes: list[str], filled_and_hollow: bool) -> None:
    handles = [Line2D([], [], ls="", marker="o", color=style.scene_color(k), label=s)
               for k, s in enumerate(scenes)]
    handles += [Line2D([], [], ls="", marker=style.mode_marker(m), color="#555555",
                       label=mode_name(m)) for m in modes]
    if filled_and_hollow:
        handles += [Line2D([], [], ls="", marker="o", color="#555555", label="timing.mode cycle"),
                    Line2D([], [], ls="", marker="o", color="#555555", mfc="none",
                           label="timing.mode functional")]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.12, 1.0), fontsize=7,
              frameon=False)


def draw(ds: Dataset, data: pandas.DataFrame) -> Figure:
    xs = data.attrs.get("x") or [c for c in (FRAME, WALL) if c in data.columns]
    ys = data.attrs.get("y") or ["error.rmse"]
    fig, axes = style.figure(len(ys), len(xs), panel=(5.2 if len(xs) > 1 else 6.4, 3.8))
    scenes = list(dict.fromkeys(data["scene"]))
    modes = list(dict.fromkeys(data["mode"]))
    both = data[SIMULATED].any() and not data[SIMULATED].all()
    for r, ycol in enumerate(ys):
        for c, xcol in enumerate(xs):
            ax = axes[r][c]
            for k, scene in enumerate(scenes):
                g = data[data["scene"] == scene]
                color = style.scene_color(k)
                for (mode, sim), gm in g.groupby(["mode", SIMULATED], sort=False):
                    ax.scatter(gm[xcol], gm[ycol], s=24, marker=style.mode_marker(mode),
                               facecolors=color if sim else "none", edgecolors=color,
                               linewidths=0.9, alpha=0.85)
                front = g[g[f"pareto.{xcol}.{ycol}"]].sort_values(xcol)
                if len(front):
                    ax.step(front[xcol], front[ycol], where="post", color=color, lw=1.0,
                            alpha=0.8)
                    for _, p in front.iterrows():
                        ax.annotate(p["label"], (p[xcol], p[ycol]), fontsize=6,
                                    xytext=(3, 3), textcoords="offset points", color=color)
            x = data[xcol].astype(float)
            if bool((x > 0).all()) and x.max() / x.min() > 10:
                ax.set_xscale("log")
            values = data[ycol].astype(float)
            positive = bool((values > 0).all())
            if positive and values.max() / values.min() > 10:  # log only for a wide range
                ax.set_yscale("log")
            ax.set_xlabel(XLABEL[xcol])
            ax.set_ylabel(YLABEL[ycol])
            ax.set_title(f"{'RMSE' if ycol == 'error.rmse' else 'FLIP'} against "
                         f"{'frame time' if xcol == FRAME else 'wall time'} "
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
                _legend(ax, scenes, modes, both)
    fig.suptitle("What accuracy costs in time: one marker per configuration, Pareto front "
                 "per scene (step line, named points)")
    fig.tight_layout()
    if FRAME not in xs:
        style.note(fig, "Note: " + FRAME_TIME_NOTE + ".")
    return fig
