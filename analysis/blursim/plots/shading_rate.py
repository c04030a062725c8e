"""Shading rate per scene and configuration, as bars, with the AAS/DS ratios printed.

Bars: ``shading.rate`` (shader invocations per pixel) of the study's named points (a sweep:
each distinct configuration), one group per scene. Printed in each panel: the study's ratios
(AAS 64 / DS 1k, ...) of the shading rate; for a sweep without ratios, AAS / DS at each cache
capacity both have.
"""

from __future__ import annotations

import math

import pandas
from matplotlib.figure import Figure

from blursim.dataset import CAPACITY, MODE, Dataset, mode_name
from blursim.plots import style
from blursim.plots.common import Skip, first_per_label, headline_rows, label_order

KIND = "shading-rate"
STEM = "shading_rate"


def _pairs(ds: Dataset, frame: pandas.DataFrame) -> list[tuple[str, str]]:
    labels = set(frame["point.label"])
    if ds.ratios:
        return [(a, b) for a, b in ds.ratios if a in labels and b in labels]
    pairs = []
    by = frame.drop_duplicates("point.label")
    for _, a in by[by[MODE] == "aas"].iterrows():
        for _, d in by[(by[MODE] == "ds") & (by[CAPACITY] == a[CAPACITY])].iterrows():
            pairs.append((a["point.label"], d["point.label"]))
    return pairs


def data(ds: Dataset) -> pandas.DataFrame:
    frame = headline_rows(ds)
    frame = frame[frame["shading.rate"].notna()]
    if frame.empty:
        raise Skip("no point has a shading.rate")
    order = label_order(ds, frame)
    rows = []
    for scene in ds.scenes:
        sub = frame[frame["scene"] == scene]
        for label, r in first_per_label(sub, order):
            rows.append(
                {
                    "scene": scene,
                    "kind": "bar",
                    "label": label,
                    "mode": r[MODE],
                    "value": float(r["shading.rate"]),
                    "point.hash": r["point.hash"],
                }
            )
        values = {x["label"]: x["value"] for x in rows if x["scene"] == scene}
        for num, den in _pairs(ds, sub):
            if num in values and den in values and values[den]:
                rows.append(
                    {
                        "scene": scene,
                        "kind": "ratio",
                        "label": f"{num} / {den}",
                        "mode": "",
                        "value": values[num] / values[den],
                        "point.hash": "",
                    }
                )
    return pandas.DataFrame(rows)


MAX_COLUMN_BARS = 8  # more bars per scene: horizontal bars, one row of panels per scene
MAX_RATIO_LINES = 6  # more ratios: they stay in the CSV, the panel says so


def _ratio_text(ratios: pandas.DataFrame) -> str:
    if len(ratios) > MAX_RATIO_LINES:
        return f"{len(ratios)} ratios: see shading_rate.csv"
    return "\n".join(f"{r['label']}: {r['value']:.2f}×" for _, r in ratios.iterrows())


def draw(ds: Dataset, data: pandas.DataFrame) -> Figure:
    scenes = list(dict.fromkeys(data["scene"]))
    bars = data[data["kind"] == "bar"]
    most = int(bars.groupby("scene")["label"].nunique().max())
    horizontal = most > MAX_COLUMN_BARS
    if horizontal:
        longest = int(bars["label"].str.len().max())
        fig, axes = style.figure(len(scenes), 1, panel=(4.0 + 0.055 * longest, 0.2 * most + 1.2))
    else:
        fig, axes = style.figure(1, len(scenes), panel=(max(2.6, 0.62 * most + 1.0), 3.4))
    for i, scene in enumerate(scenes):
        ax = axes[i][0] if horizontal else axes[0][i]
        b = bars[bars["scene"] == scene]
        x = list(range(len(b)))
        colors = [style.mode_color(m) for m in b["mode"]]
        top = float(b["value"].max())
        if horizontal:
            ax.barh(x, b["value"], color=colors, height=0.7)
            for xi, v in zip(x, b["value"], strict=True):
                ax.text(v, xi, f" {v:.2f}", ha="left", va="center", fontsize=6.5)
            ax.set_yticks(x, list(b["label"]), fontsize=7)
            ax.invert_yaxis()
            ax.grid(axis="y", visible=False)
            ax.set_xlim(0, top * 1.12 if top > 0 and not math.isnan(top) else 1)
            ax.set_xlabel("shading rate (shader invocations / px)")
        else:
            ax.bar(x, b["value"], color=colors, width=0.7)
            for xi, v in zip(x, b["value"], strict=True):
                ax.text(xi, v, f"{v:.2f}", ha="center", va="bottom", fontsize=7)
            ax.set_xticks(x, list(b["label"]), rotation=35, ha="right")
            ax.grid(axis="x", visible=False)
            # Each panel its own scale (the numbers are printed), with room for the ratios.
            ax.set_ylim(0, top * 1.4 if top > 0 and not math.isnan(top) else 1)
            if i == 0:
                ax.set_ylabel("shading rate (shader invocations / px)")
        ax.set_title(f"{scene}")
        ratios = data[(data["scene"] == scene) & (data["kind"] == "ratio")]
        if not ratios.empty:
            ax.text(
                0.98,
                0.97 if not horizontal else 0.03,
                _ratio_text(ratios),
                transform=ax.transAxes,
                ha="right",
                va="top" if not horizontal else "bottom",
                fontsize=7,
                bbox={"boxstyle": "round", "fc": "white", "ec": "#bbbbbb", "alpha": 0.9},
            )
    handles = [
        style.plt.Rectangle((0, 0), 1, 1, color=style.mode_color(m))
        for m in dict.fromkeys(bars["mode"])
    ]
    has_ratios = bool((data["kind"] == "ratio").any())
    fig.suptitle(
        "Shading rate per scene and configuration"
        + (" (ratios of shading rate printed)" if has_ratios else "")
    )
    names = [mode_name(m) for m in dict.fromkeys(bars["mode"])]
    if horizontal:  # a tall figure: the title needs room of its own above the first panel
        fig.tight_layout(rect=(0, 0, 1, 1 - 0.45 / fig.get_figheight()))
        fig.legend(
            handles, names, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=3, frameon=False
        )
    else:
        fig.legend(handles, names, loc="upper right", ncol=3, frameon=False)
        fig.tight_layout()
    return fig
