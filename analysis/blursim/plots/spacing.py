"""AAS grid spacing histograms, along and across the motion.

The histograms ``aas.spacing_par`` (cell spacing d∥ along the motion, per triangle) and
``aas.spacing_perp`` (d⊥ across it) of one AAS point per scene (the grid does not depend on the
cache, so the study's first named AAS point, e.g. AAS 64), read from the point's stats.json
(the results table keeps only their summary fields: lo, hi, underflow, overflow, count, mean,
min, max). Counts on a log axis; the x range stops past the largest spacing observed.
"""

from __future__ import annotations

import pandas
from matplotlib.figure import Figure

from blursim import stats
from blursim.dataset import MODE, Dataset
from blursim.plots import style
from blursim.plots.common import Skip, headline_rows, label_order

KIND = "spacing"
STEM = "aas_spacing"
AXES = (("aas.spacing_par", "along the motion (d∥)"), ("aas.spacing_perp", "across it (d⊥)"))


def data(ds: Dataset) -> pandas.DataFrame:
    frame = headline_rows(ds)
    frame = frame[frame[MODE] == "aas"]
    if frame.empty or "aas.spacing_par.count" not in frame.columns:
        raise Skip("no AAS points (shading.mode: aas) with aas.spacing_* histograms")
    order = label_order(ds, frame)
    rows = []
    for scene in ds.scenes:
        sub = frame[frame["scene"] == scene]
        if sub.empty:
            continue
        r = sub[sub["point.label"] == next(x for x in order if x in set(sub["point.label"]))].iloc[
            0
        ]
        s = stats.load(ds.point_dir(r))
        for name, _ in AXES:
            h = s[name]
            assert isinstance(h, stats.Histogram)
            edges = h.edges
            for k, count in enumerate(h.buckets):
                rows.append(
                    {
                        "scene": scene,
                        "label": r["point.label"],
                        "point.hash": r["point.hash"],
                        "histogram": name,
                        "lo": edges[k],
                        "hi": edges[k + 1],
                        "count": int(count),
                        "underflow": h.underflow,
                        "overflow": h.overflow,
                        "total": h.count,
                        "mean": h.mean,
                        "max": h.max,
                    }
                )
    if not rows:
        raise Skip("no AAS point has spacing histograms")
    return pandas.DataFrame(rows)


def draw(ds: Dataset, data: pandas.DataFrame) -> Figure:
    scenes = list(dict.fromkeys(data["scene"]))
    fig, axes = style.figure(1, len(scenes), panel=(3.6, 2.9), sharey=True)
    colors = ("#e0671b", "#7a3d9a")
    for i, scene in enumerate(scenes):
        ax = axes[0][i]
        sub = data[data["scene"] == scene]
        top = float(sub["max"].max())
        for (name, title), color in zip(AXES, colors, strict=True):
            h = sub[sub["histogram"] == name]
            edges = [*h["lo"], float(h["hi"].iloc[-1])]
            ax.stairs(
                h["count"],
                edges,
                color=color,
                lw=1.5,
                label=f"{title}: mean {h['mean'].iloc[0]:.2f} px",
            )
        ax.set_yscale("log")
        lo = float(sub["lo"].min())
        ax.set_xlim(lo, max(lo + 2.0, top + 1.0))
        ax.set_xlabel("cell spacing (px)")
        ax.set_title(f"{scene}: {sub['label'].iloc[0]} ({int(sub['total'].iloc[0]):,} triangles)")
        ax.legend(loc="upper right")
        if i == 0:
            ax.set_ylabel("triangles (log scale)")
    # Room above the tallest bar (shared y axis, log scale) so the legends cover no bar.
    peak = float(data["count"].max())
    if peak > 0:
        axes[0][0].set_ylim(top=peak * 60)
    fig.suptitle("AAS grid spacing per triangle, along and across the motion")
    fig.tight_layout()
    return fig
