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
from blursim.plots.common import Skip, headline_rows, label_order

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
        for label in order:
            hit = sub[sub["point.label"] == label]
            if hit.empty:
                continue
            r = hit.iloc[0]
            rows.append({"scene": scene, "kind": "bar", "label": label, "mode": r[MODE],
                         "value": float(r["shading.rate"]), "point.hash": r["point.hash"]})
        values = {x["label"]: x["value"] for x in rows if x["scene"] == scene}
        for num, den in _pairs(ds, sub):
            if num in values and den in values and values[den]:
                rows.append({"scene": scene, "kind": "ratio", "label": f"{num} / {den}",
                             "mode": "", "value": values[num] / values[den],
                             "point.hash": ""})
    return pandas.DataFrame(rows)


def draw(ds: Dataset, data: pandas.DataFrame) -> Figure:
    scenes = list(dict.fromkeys(data["scene"]))
    bars = data[data["kind"] == "bar"]
    fig, axes = style.figure(1, len(scenes), panel=(max(2.6, 0.62 * bars["label"].nunique()
                                                        + 1.0), 3.4), sharey=True)
    top = float(bars["value"].max())
    for i, scene in enumerate(scenes):
        ax = axes[0][i]
        b = bars[bars["scene"] == scene]
        x = range(len(b))
        ax.bar(x, b["value"], color=[style.mode_color(m) for m in b["mode"]], width=0.7)
        for xi, v in zip(x, b["value"], strict=True):
            ax.text(xi, v, f"{v:.2f}", ha="center", va="bottom", fontsize=7)
        ax.set_xticks(list(x), list(b["label"]), rotation=35, ha="right")
        ax.set_title(f"{scene}")
        ax.grid(axis="x", visible=False)
        ratios = data[(data["scene"] == scene) & (data["kind"] == "ratio")]
        if not ratios.empty:
            text = "\n".join(f"{r['label']}: {r['value']:.2f}×" for _, r in ratios.iterrows())
            ax.text(0.98, 0.97, text, transform=ax.transAxes, ha="right", va="top", fontsize=7,
                    bbox={"boxstyle": "round", "fc": "white", "ec": "#bbbbbb", "alpha": 0.9})
        if i == 0:
            ax.set_ylabel("shading rate (shader invocations / px)")
    axes[0][0].set_ylim(0, top * (1.35 if not math.isnan(top) else 1))
    handles = [style.plt.Rectangle((0, 0), 1, 1, color=style.mode_color(m))
               for m in dict.fromkeys(bars["mode"])]
    fig.legend(handles, [mode_name(m) for m in dict.fromkeys(bars["mode"])], loc="upper right",
               ncol=3, frameon=False)
    fig.suptitle("Shading rate per scene and configuration (ratios of shading rate printed)")
    fig.tight_layout()
    return fig
