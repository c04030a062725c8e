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
from matplotlib.ticker import (
    FormatStrFormatter,
    FuncFormatter,
    LogLocator,
    MaxNLocator,
    NullFormatter,
    NullLocator,
)

from blursim.dataset import CAPACITY, MODE, Dataset, derived_label, mode_name
from blursim.plots import style
from blursim.plots.common import Skip

KIND = "accuracy"
STEM = "accuracy_cost"
WALL = "sim.wall_seconds"
FRAME = "frame_time_ms"
SIMULATED = "frame_time.simulated"  # True: the timing model's frame time; False: the estimate
FRAME_TIME_NOTE = (
    "frame time: no point has `frame_time_ms` or `cycles.estimate` (runs older "
    "than the timing model); that panel is left out and error is plotted "
    "against wall time only"
)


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
        dominated = any(
            (xj <= xi and yj <= yi and (xj < xi or yj < yi))
            for j, (xj, yj) in enumerate(zip(x, y, strict=True))
            if j != i
        )
        out.append(not dominated and not (math.isnan(xi) or math.isnan(yi)))
    return out


def _points(ds: Dataset) -> pandas.DataFrame:
    own = [p["name"] for p in ds.meta.get("parts", []) if p.get("reference")]
    if own and "part" in ds.frame.columns and ds.frame["part"].isin(own).any():
        return (
            ds.frame[ds.frame["part"].isin(own)]
            .drop_duplicates("point.hash")
            .reset_index(drop=True)
        )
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
    # A point whose image is its reference's (the ground truth run in cycle mode) has no error
    # to plot; it would also force a linear error axis.
    same = (
        frame["error.identical"].fillna(False).astype(bool)
        if "error.identical" in frame.columns
        else pandas.Series(False, index=frame.index)
    )
    dropped = int(same.sum())
    frame = frame[~same]
    if frame.empty:
        raise Skip("every compared point is identical to its reference")
    frame_ms, simulated = _frame_times(frame)
    spp = _column(frame, "frame.spp")
    # Short names for the front's points: the point's name, or its mode and cache, and its spp
    # (the marker's fill already says the timing mode).
    names = (
        frame["point.name"]
        if "point.name" in frame.columns
        else pandas.Series(None, index=frame.index)
    )
    labels = [
        n if isinstance(n, str) and n else derived_label(m, c)
        for n, m, c in zip(names, frame[MODE], frame[CAPACITY], strict=True)
    ]
    if spp.nunique() > 1:
        labels = [
            f"{lab}, {int(s)} spp" if not math.isnan(s) else lab
            for lab, s in zip(labels, spp, strict=True)
        ]
    cols = {
        "scene": frame["scene"],
        "label": labels,
        "mode": frame[MODE],
        "capacity_quads": frame[CAPACITY],
        "spp": spp,
        "timing.mode": frame.get("config.timing.mode", "functional"),
        "part": frame.get("part", ""),
        "point.hash": frame["point.hash"],
        "error.rmse": frame["error.rmse"],
        "error.psnr": frame["error.psnr"],
        "error.flip": frame["error.flip"],
        WALL: frame[WALL],
        FRAME: frame_ms,
        SIMULATED: simulated,
    }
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
    if dropped:
        notes.append(
            f"identical to its reference, so not shown: {dropped} point"
            f"{'s' if dropped != 1 else ''} (e.g. the reference's own config with "
            f"timing.mode: cycle)"
        )
    if out["error.flip"].isna().all():
        notes.append("FLIP: not available (flip-evaluator not installed)")
    out.attrs["notes"] = notes
    out.attrs["x"], out.attrs["y"] = xs, ys
    return out


XLABEL = {FRAME: "frame time (ms)", WALL: "simulator wall time (s)"}
YLABEL = {
    "error.rmse": "RMSE vs reference (linear RGB)",
    "error.flip": "FLIP vs reference (LDR-FLIP)",
}
NAME = {"error.rmse": "RMSE", "error.flip": "FLIP", FRAME: "frame time", WALL: "wall time"}


def _legend(ax, modes: list[str], filled_and_hollow: bool) -> None:
    handles = [
        Line2D(
            [],
            [],
            ls="",
            marker=style.mode_marker(m),
            color=style.mode_color(m),
            label=mode_name(m),
        )
        for m in modes
    ]
    if filled_and_hollow:
        handles += [
            Line2D(
                [],
                [],
                ls="",
                marker="o",
                color="#555555",
                label="timing.mode cycle\n(frame time: simulated)",
            ),
            Line2D(
                [],
                [],
                ls="",
                marker="o",
                color="#555555",
                mfc="none",
                label="timing.mode functional\n(frame time: cycles.estimate)",
            ),
        ]
    ax.legend(
        handles=handles, loc="upper left", bbox_to_anchor=(1.25, 1.0), fontsize=7.5, frameon=False
    )


def _log_if_wide(values: pandas.Series) -> bool:
    v = values.astype(float)
    return bool((v > 0).all()) and v.max() / v.min() > 10


def _plain_log(axis) -> None:
    """Log ticks as plain numbers (0.5, 1, 2, 5), without crowded minor labels."""
    axis.set_major_locator(LogLocator(base=10.0, subs=(1.0, 2.0, 5.0)))
    axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    axis.set_minor_formatter(NullFormatter())


def draw(ds: Dataset, data: pandas.DataFrame) -> Figure:
    """Rows: each error against each time; columns: scenes. Colour and shape: shading mode."""
    xs = data.attrs.get("x") or [c for c in (FRAME, WALL) if c in data.columns]
    ys = data.attrs.get("y") or ["error.rmse"]
    panels = [(y, x) for y in ys for x in xs]
    scenes = list(dict.fromkeys(data["scene"]))
    modes = list(dict.fromkeys(data["mode"]))
    both = data[SIMULATED].any() and not data[SIMULATED].all()
    fig, axes = style.figure(len(panels), len(scenes), panel=(4.4, 3.2))
    for r, (ycol, xcol) in enumerate(panels):
        for c, scene in enumerate(scenes):
            ax = axes[r][c]
            g = data[data["scene"] == scene]
            ax.set_title(f"{scene}: {NAME[ycol]} against {NAME[xcol]}")
            if g[ycol].isna().all():  # FLIP left out for this scene's part (`flip: false`)
                ax.text(
                    0.5,
                    0.5,
                    f"no {NAME[ycol]} computed",
                    ha="center",
                    va="center",
                    transform=ax.transAxes,
                    color="#666666",
                )
                ax.set_xticks([])
                ax.set_yticks([])
                continue
            for (mode, sim), gm in g.groupby(["mode", SIMULATED], sort=False):
                color = style.mode_color(mode)
                ax.scatter(
                    gm[xcol],
                    gm[ycol],
                    s=26,
                    marker=style.mode_marker(mode),
                    facecolors=color if sim else "none",
                    edgecolors=color,
                    linewidths=0.9,
                    alpha=0.85,
                )
            front = g[g[f"pareto.{xcol}.{ycol}"]].sort_values(xcol)
            if len(front):
                ax.step(
                    front[xcol],
                    front[ycol],
                    where="post",
                    color="#333333",
                    lw=0.9,
                    alpha=0.7,
                    zorder=0,
                )
                for _, p in front.iterrows():
                    ax.annotate(
                        p["label"],
                        (p[xcol], p[ycol]),
                        fontsize=6,
                        xytext=(4, 2),
                        textcoords="offset points",
                        color=style.mode_color(p["mode"]),
                    )
            if _log_if_wide(data[xcol]):
                ax.set_xscale("log")
                _plain_log(ax.xaxis)
            positive = bool((data[ycol].astype(float) > 0).all())
            if _log_if_wide(data[ycol]):
                ax.set_yscale("log")
                _plain_log(ax.yaxis)
            ax.set_xlabel(XLABEL[xcol])
            if c == 0:
                ax.set_ylabel(YLABEL[ycol])
            if ycol == "error.rmse" and positive and c == len(scenes) - 1:
                sec = ax.secondary_yaxis(
                    "right",
                    functions=(
                        lambda v: -20.0 * np.log10(np.clip(v, 1e-12, None)),
                        lambda p: np.power(10.0, -np.asarray(p) / 20.0),
                    ),
                )
                sec.set_ylabel("PSNR (dB)")
                sec.yaxis.set_major_locator(MaxNLocator(6))
                sec.yaxis.set_minor_locator(NullLocator())
                sec.yaxis.set_major_formatter(FormatStrFormatter("%.1f"))
            if r == 0 and c == len(scenes) - 1:
                _legend(ax, modes, both)
    fig.suptitle(
        "What accuracy costs in time: one marker per configuration; the step line is "
        "the Pareto front (lower left is better), its points named"
    )
    fig.tight_layout()
    if FRAME not in xs:
        style.note(fig, "Note: " + FRAME_TIME_NOTE + ".")
    for text in data.attrs.get("notes", []):
        if text.startswith("identical"):
            style.note(fig, "Note: " + text + ".")
    return fig
