"""Timing breakdown per unit (busy, starved, blocked) for a what-if sweep.

Expects the timing model's per-unit statistics, flattened as ``units.<unit>.busy``,
``units.<unit>.starved`` and ``units.<unit>.blocked`` (cycles), possibly under a group (e.g.
``timing.units.<unit>.busy``). For each point, one horizontal stacked bar per unit shows the
fractions of its cycles spent busy, starved (waiting for input) and blocked (waiting for
output space). Without such columns (the timing model not run, ``timing.mode: cycle``) the
plot is skipped with a message.
"""

from __future__ import annotations

import re

import pandas
from matplotlib.figure import Figure

from blursim.dataset import Dataset
from blursim.plots import style
from blursim.plots.common import Skip

KIND = "timing"
STEM = "timing_units"
STATES = ("busy", "starved", "blocked")
COLORS = {"busy": "#2b8a3e", "starved": "#f2b134", "blocked": "#c92a2a"}
PATTERN = re.compile(r"^(?:(?P<group>.+)\.)?units\.(?P<unit>[^.]+)\.(?P<state>busy|starved|blocked)$")
MAX_POINTS = 8


def columns(frame: pandas.DataFrame) -> dict[tuple[str, str], str]:
    """(unit, state) -> column, for the columns the timing model would write."""
    out: dict[tuple[str, str], str] = {}
    for col in frame.columns:
        m = PATTERN.match(col)
        if m and frame[col].notna().any():
            out.setdefault((m["unit"], m["state"]), col)
    return out


def data(ds: Dataset) -> pandas.DataFrame:
    frame = ds.unique()
    cols = columns(frame)
    if not cols:
        raise Skip("no per-unit timing statistics (expected columns named "
                   "units.<unit>.busy / .starved / .blocked, from a run with timing.mode: "
                   "cycle); nothing to plot")
    units = list(dict.fromkeys(u for u, _ in cols))
    rows = []
    for _, r in frame.head(MAX_POINTS).iterrows():
        for unit in units:
            values = {s: float(r[cols[(unit, s)]]) if (unit, s) in cols else 0.0 for s in STATES}
            total = sum(values.values())
            rows.append({"point": f"{r['scene']}: {r['point.label']}",
                         "point.hash": r["point.hash"], "unit": unit, **values,
                         **{f"{s}_fraction": (values[s] / total if total else 0.0)
                            for s in STATES}})
    out = pandas.DataFrame(rows)
    if len(frame) > MAX_POINTS:
        out.attrs["notes"] = [f"first {MAX_POINTS} of {len(frame)} points shown"]
    return out


def draw(ds: Dataset, data: pandas.DataFrame) -> Figure:
    points = list(dict.fromkeys(data["point"]))
    units = list(dict.fromkeys(data["unit"]))
    fig, axes = style.figure(1, len(points), panel=(3.0, 0.35 * len(units) + 1.2),
                             sharey=True)
    for i, point in enumerate(points):
        ax = axes[0][i]
        sub = data[data["point"] == point].set_index("unit").loc[units]
        left = [0.0] * len(units)
        for state in STATES:
            vals = list(sub[f"{state}_fraction"])
            ax.barh(units, vals, left=left, color=COLORS[state], label=state)
            left = [a + b for a, b in zip(left, vals, strict=True)]
        ax.set_xlim(0, 1)
        ax.set_xlabel("fraction of cycles")
        ax.set_title(point)
        ax.invert_yaxis()
    axes[0][0].legend(loc="lower right", fontsize=7)
    fig.suptitle("Timing breakdown per unit: busy, starved, blocked")
    fig.tight_layout()
    return fig
