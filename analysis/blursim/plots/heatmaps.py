"""Per-pixel shading heat maps: shader invocations per pixel, DS and AAS side by side.

``shading_heatmap.exr`` (``output.heatmap: true``; channel ``invocations``: shader invocations
attributed to the pixel whose sample missed, MODEL.md) of the DS and AAS points a study names
(a sweep: DS and AAS at 1,024 and 64 quads), one row per scene, on a log colour scale from 1 to
64 invocations per pixel; pixels with none are white, values above 64 take the top colour.
"""

from __future__ import annotations

import numpy as np
import pandas
from matplotlib.colors import LogNorm
from matplotlib.figure import Figure

from blursim import exr
from blursim.dataset import MODE, Dataset
from blursim.plots import style
from blursim.plots.common import Skip, headline_rows, shown_points

KIND = "heatmaps"
STEM = "heatmaps"
HEATMAP = "shading_heatmap.exr"
VMIN, VMAX = 1.0, 64.0


def data(ds: Dataset) -> pandas.DataFrame:
    labels = shown_points(ds)
    if not labels:
        raise Skip("no DS or AAS points")
    frame = headline_rows(ds)
    rows, missing = [], []
    for scene in ds.scenes:
        for label in labels:
            hit = frame[(frame["scene"] == scene) & (frame["point.label"] == label)]
            if hit.empty:
                continue
            r = hit.iloc[0]
            path = ds.point_dir(r) / HEATMAP
            if not path.is_file():
                missing.append(f"{scene} {label}")
                continue
            m = exr.read_channel(path, "invocations")
            rows.append(
                {
                    "scene": scene,
                    "label": label,
                    "mode": r[MODE],
                    "point.hash": r["point.hash"],
                    "heatmap": str(path),
                    "sum": float(m.sum(dtype=np.float64)),
                    "mean": float(m.mean()),
                    "max": float(m.max()),
                    "zero_fraction": float((m == 0).mean()),
                    "above_64_fraction": float((m > VMAX).mean()),
                    "shading.invocations": int(r["shading.invocations"]),
                    "frame.pixels": int(r["frame.pixels"]),
                }
            )
    if not rows:
        raise Skip(f"no {HEATMAP} in the points (set output.heatmap: true)")
    out = pandas.DataFrame(rows)
    if missing:
        out.attrs["notes"] = [f"no {HEATMAP} for {', '.join(missing)} (output.heatmap off)"]
    return out


def draw(ds: Dataset, data: pandas.DataFrame) -> Figure:
    scenes = list(dict.fromkeys(data["scene"]))
    labels = list(dict.fromkeys(data["label"]))
    first = exr.read_channel(data.iloc[0]["heatmap"], "invocations")
    aspect = first.shape[0] / first.shape[1]
    fig, axes = style.figure(len(scenes), len(labels), panel=(3.3, 3.3 * aspect + 0.45))
    cmap = style.plt.get_cmap("inferno").with_extremes(bad="white")
    norm = LogNorm(VMIN, VMAX, clip=True)
    image = None
    for i, scene in enumerate(scenes):
        for j, label in enumerate(labels):
            ax = axes[i][j]
            ax.grid(False)
            ax.set_xticks([])
            ax.set_yticks([])
            hit = data[(data["scene"] == scene) & (data["label"] == label)]
            if hit.empty:
                ax.set_axis_off()
                continue
            r = hit.iloc[0]
            m = exr.read_channel(r["heatmap"], "invocations")
            image = ax.imshow(
                np.ma.masked_less(m, VMIN), cmap=cmap, norm=norm, interpolation="nearest"
            )
            ax.set_title(f"{scene}: {label}\nmean {r['mean']:.2f} invocations/px")
    if image is not None:
        bar = fig.colorbar(image, ax=axes.ravel().tolist(), shrink=0.85, extend="max", pad=0.015)
        bar.set_label("shader invocations per pixel (log scale; white: none)")
        ticks = [1, 2, 4, 8, 16, 32, 64]
        bar.set_ticks(ticks, labels=[str(t) for t in ticks])
    fig.suptitle("Per-pixel shading, DS and AAS side by side")
    return fig
