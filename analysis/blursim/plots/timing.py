"""Timing breakdown per unit (busy, starved, blocked) for a what-if sweep.

Reads the timing model's per-unit statistics (``timing.mode: cycle``), flattened as
``units.<unit>.busy``, ``units.<unit>.starved`` and ``units.<unit>.blocked`` (cycles), possibly
under a group (e.g. ``timing.units.<unit>.busy``). Unit names are the pipeline's stages
(input_assembler, setup, rasterizer, depth, mapper, shader_array, rop); with several raster
units (``cache.raster_units``) the rasterizer, depth unit and mapper of unit ``u`` are
``rasterizer_u``, ``depth_u`` and ``mapper_u``, and the figure shows each such stage as the mean
over its units, with the range of their busy fractions as a whisker.

One panel per scene, one row per configuration (labelled by the values the sweep varies), one
cell per stage: a bar of the fractions of the stage's cycles spent busy, starved (waiting for
input) and blocked (waiting for output space). The stage of ``cycles.bottleneck`` is outlined,
``cycles.total`` is printed at the end of the row, and the shader array's cell carries a mark at
the cores' mean occupancy (``units.shader_array.core_utilization``: its ``busy`` counts only the
cycles with every core occupied). Points without such columns (a functional run) are left out;
without any, the plot is skipped with a message.
"""

from __future__ import annotations

import math
import re
from typing import Any

import pandas
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, Rectangle

from blursim.dataset import CAPACITY, MODE, Dataset, derived_label, short_names, value_text
from blursim.plots import style
from blursim.plots.common import Skip, number

KIND = "timing"
STEM = "timing_units"
STATES = ("busy", "starved", "blocked")
COLORS = {"busy": "#2b8a3e", "starved": "#f2b134", "blocked": "#c92a2a"}
PATTERN = re.compile(
    r"^(?:(?P<group>.+)\.)?units\.(?P<unit>[^.]+)\.(?P<state>busy|starved|blocked)$"
)
# The stages in pipeline order, numbered as cycles.bottleneck encodes them.
STAGES = ("input_assembler", "setup", "rasterizer", "depth", "mapper", "shader_array", "rop")
PER_RASTER_UNIT = ("rasterizer", "depth", "mapper")
UNIT = re.compile(r"^(?P<stage>.+?)_(?P<index>\d+)$")
CORES = "units.shader_array.core_utilization"
MAX_ROWS = 60  # configurations per panel
CELL = 0.86  # width of a stage's bar within its column (1.0)
# Config keys that never label a row: the scene and seed have their own columns, outputs change
# nothing the timing model sees.
UNLABELLED = ("config.scene", "config.seed", "config.output.")


def columns(frame: pandas.DataFrame) -> dict[tuple[str, str], str]:
    """(unit, state) -> column, for the columns the timing model writes."""
    out: dict[tuple[str, str], str] = {}
    for col in frame.columns:
        m = PATTERN.match(col)
        if m and frame[col].notna().any():
            out.setdefault((m["unit"], m["state"]), col)
    return out


def stage_of(unit: str) -> str:
    """rasterizer_3 -> rasterizer; shader_array -> shader_array."""
    m = UNIT.match(unit)
    return m["stage"] if m and m["stage"] in PER_RASTER_UNIT else unit


def _group_column(frame: pandas.DataFrame, name: str) -> str | None:
    """``name`` or ``<group>.name``, whichever has values."""
    for col in frame.columns:
        if (col == name or col.endswith("." + name)) and frame[col].notna().any():
            return col
    return None


def row_labels(frame: pandas.DataFrame) -> list[str]:
    """Each point's configuration, by the values the sweep varies: 'DS 1k, cores=4,
    simd_lanes=32' (a named point: its name), with the seed when seeds vary."""
    varying = [
        c
        for c in frame.columns
        if c.startswith("config.")
        and not c.startswith(UNLABELLED)
        and frame[c].astype(str).nunique(dropna=False) > 1
    ]
    derived = any(c in varying for c in (MODE, CAPACITY))
    others = [c for c in varying if c not in (MODE, CAPACITY)]
    short = short_names(others)
    seeds = "seed" in frame.columns and frame["seed"].astype(str).nunique() > 1
    labels = []
    for _, r in frame.iterrows():
        name = r.get("point.name")
        if isinstance(name, str) and name:
            parts = [name]
        else:
            # The mode and cache in words; the varying keys follow (point.label may already
            # carry them, for a sweep's shared labels).
            parts = [derived_label(r[MODE], r[CAPACITY])] if derived or not others else []
            parts += [f"{short[c]}={value_text(r[c])}" for c in others]
        if seeds:
            parts.append(f"seed {value_text(r['seed'])}")
        labels.append(", ".join(parts))
    return labels


def _stage_name(code: Any) -> str:
    v = number(code)
    if math.isnan(v) or not 0 <= int(v) < len(STAGES):
        return ""
    return STAGES[int(v)]


def data(ds: Dataset) -> pandas.DataFrame:
    frame = ds.unique()
    cols = columns(frame)
    if not cols:
        raise Skip(
            "no per-unit timing statistics (expected columns named "
            "units.<unit>.busy / .starved / .blocked, from a run with timing.mode: "
            "cycle); nothing to plot"
        )
    timed = frame[
        [any(not math.isnan(number(r[c])) for c in cols.values()) for _, r in frame.iterrows()]
    ].reset_index(drop=True)
    units = list(dict.fromkeys(u for u, _ in cols))
    stages = [s for s in STAGES if any(stage_of(u) == s for u in units)]
    stages += [s for s in dict.fromkeys(stage_of(u) for u in units) if s not in stages]
    total_col = _group_column(timed, "cycles.total")
    neck_col = _group_column(timed, "cycles.bottleneck")
    share_col = _group_column(timed, "cycles.bottleneck_share")
    cores_col = _group_column(timed, CORES)
    labels = row_labels(timed)
    rows = []
    notes = []
    for (_, r), label in zip(timed.iterrows(), labels, strict=True):
        for stage in stages:
            per_unit = []
            for unit in (u for u in units if stage_of(u) == stage):
                values = {
                    s: number(r[cols[(unit, s)]]) if (unit, s) in cols else 0.0 for s in STATES
                }
                if any(math.isnan(v) for v in values.values()):
                    continue  # this point has fewer raster units
                per_unit.append(values)
            if not per_unit:
                continue
            totals = [sum(v.values()) for v in per_unit]
            fractions = {
                s: [v[s] / t if t else 0.0 for v, t in zip(per_unit, totals, strict=True)]
                for s in STATES
            }
            rows.append(
                {
                    "scene": r["scene"],
                    "point.hash": r["point.hash"],
                    "point": label,
                    "stage": stage,
                    "units": len(per_unit),
                    **{s: sum(v[s] for v in per_unit) for s in STATES},
                    **{f"{s}_fraction": sum(fractions[s]) / len(per_unit) for s in STATES},
                    "busy_fraction_min": min(fractions["busy"]),
                    "busy_fraction_max": max(fractions["busy"]),
                    "core_utilization": (
                        number(r[cores_col]) if cores_col and stage == "shader_array" else math.nan
                    ),
                    "cycles.total": number(r[total_col]) if total_col else math.nan,
                    "bottleneck": _stage_name(r[neck_col]) if neck_col else "",
                    "bottleneck_share": number(r[share_col]) if share_col else math.nan,
                }
            )
    out = pandas.DataFrame(rows)
    if len(timed) < len(frame):
        notes.append(
            f"{len(frame) - len(timed)} of {len(frame)} points have no timing "
            f"statistics (timing.mode: functional) and are left out"
        )
    kept = []
    for scene in dict.fromkeys(out["scene"]):
        points = list(dict.fromkeys(out[out["scene"] == scene]["point.hash"]))
        if len(points) > MAX_ROWS:
            notes.append(f"{scene}: the first {MAX_ROWS} of {len(points)} configurations shown")
        kept += points[:MAX_ROWS]
    out = out[out["point.hash"].isin(kept)].reset_index(drop=True)
    if notes:
        out.attrs["notes"] = notes
    return out


def _cycles_text(cycles: float) -> str:
    if math.isnan(cycles):
        return ""
    if cycles >= 1e6:
        return f"{cycles / 1e6:.2f}M"
    if cycles >= 1e4:
        return f"{cycles / 1e3:.0f}k"
    return f"{cycles:.0f}"


def draw(ds: Dataset, data: pandas.DataFrame) -> Figure:
    scenes = list(dict.fromkeys(data["scene"]))
    labels = list(dict.fromkeys(data["point"]))
    stages = list(dict.fromkeys(data["stage"]))
    stages = [s for s in STAGES if s in stages] + [s for s in stages if s not in STAGES]
    n = len(stages)
    height = 0.24 * len(labels) + 1.3
    fig, axes = style.figure(1, len(scenes), panel=(0.72 * n + 1.0, height), sharey=True)
    several = bool((data["units"] > 1).any())
    for i, scene in enumerate(scenes):
        ax = axes[0][i]
        sub = data[data["scene"] == scene]
        ax.barh(
            [labels.index(p) for p in dict.fromkeys(sub["point"]) for _ in range(n)],
            [CELL] * (n * sub["point"].nunique()),
            left=[j for _ in dict.fromkeys(sub["point"]) for j in range(n)],
            height=0.72,
            color="#eeeeee",
            label="_background",
        )
        for state in STATES:
            left = sub["stage"].map(stages.index).astype(float)
            for before in STATES[: STATES.index(state)]:
                left = left + sub[f"{before}_fraction"] * CELL
            ax.barh(
                sub["point"].map(labels.index),
                sub[f"{state}_fraction"] * CELL,
                left=left,
                height=0.72,
                color=COLORS[state],
                label=state,
            )
        for _, r in sub.iterrows():
            y = labels.index(r["point"])
            x0 = stages.index(r["stage"])
            if r["units"] > 1:
                ax.hlines(
                    y,
                    x0 + r["busy_fraction_min"] * CELL,
                    x0 + r["busy_fraction_max"] * CELL,
                    color="black",
                    lw=1.0,
                )
            if not math.isnan(r["core_utilization"]):
                ax.plot(
                    [x0 + r["core_utilization"] * CELL],
                    [y],
                    marker="D",
                    ms=2.8,
                    color="black",
                    ls="none",
                )
            if r["stage"] == r["bottleneck"]:
                ax.add_patch(
                    Rectangle(
                        (x0 - 0.03, y - 0.45), CELL + 0.06, 0.9, fill=False, ec="black", lw=1.2
                    )
                )
        for _, r in sub.drop_duplicates("point.hash").iterrows():
            ax.text(
                n + 0.05,
                labels.index(r["point"]),
                _cycles_text(r["cycles.total"]),
                va="center",
                ha="left",
                fontsize=7,
            )
        ax.set_xlim(-0.1, n + 0.95)
        ax.set_xticks(
            [j + CELL / 2 for j in range(n)] + [n + 0.45],
            [s.replace("_", " ") for s in stages] + ["cycles.total"],
            rotation=40,
            ha="left",
            fontsize=7.5,
        )
        ax.xaxis.tick_top()
        ax.tick_params(axis="x", length=0, pad=2)
        ax.set_ylim(len(labels) - 0.5, -0.5)
        ax.set_yticks(range(len(labels)), labels, fontsize=7.5)
        ax.tick_params(axis="y", length=0)
        ax.grid(False)
        for side in ("left", "bottom"):
            ax.spines[side].set_visible(False)
        ax.set_title(scene, fontsize=10, fontweight="bold")
    handles: list[Any] = [Patch(color=COLORS[s]) for s in STATES]
    names = ["busy", "starved (waiting for input)", "blocked (waiting for output space)"]
    handles.append(Rectangle((0, 0), 1, 1, fill=False, ec="black", lw=1.2))
    names.append("the bottleneck (cycles.bottleneck)")
    if data["core_utilization"].notna().any():
        handles.append(Line2D([], [], marker="D", ms=3, color="black", ls="none"))
        names.append("shader cores' mean occupancy")
    if several:
        handles.append(Line2D([], [], color="black", lw=1.0))
        names.append("range over the raster units (bar: their mean)")
    fig.suptitle(
        "Fraction of each unit's cycles busy, starved and blocked, per configuration "
        "(timing.mode: cycle)"
    )
    fig.tight_layout()
    legend = fig.legend(
        handles,
        names,
        loc="upper center",
        ncol=min(len(names), 3),
        frameon=False,
        fontsize=7.5,
        bbox_to_anchor=(0.5, 0.0),
    )
    notes = data.attrs.get("notes", [])
    if notes:  # under the legend
        box = legend.get_window_extent(fig.canvas.get_renderer())
        bottom = fig.transFigure.inverted().transform((0, box.y0))[1]
        fig.text(
            0.5,
            bottom - 0.01,
            "; ".join(notes),
            ha="center",
            va="top",
            fontsize=7.5,
            color="#444444",
            wrap=True,
        )
    return fig
