"""Per-frame statistics of scene sequences: shaded quads per pixel and the cache hit rate of each
frame, one line per configuration, one column of panels per sequence scene.

Read from each point's ``frames.csv`` (one row per frame: that frame's counts of every pipeline
counter, README "Outputs"): quads per pixel = shading.quads_shaded / frame.pixels and hit rate =
cache.hits / shading.lookups of the frame. Scenes of one frame are left out; with none of more
than one the figure is skipped.
"""

from __future__ import annotations

import math

import pandas
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from blursim.dataset import MODE, Dataset
from blursim.plots import style
from blursim.plots.common import Skip, first_per_label, headline_rows, label_order

KIND = "frames"
STEM = "frames"
FRAMES_CSV = "frames.csv"


def _ratio(num: float, den: float) -> float:
    return num / den if den else math.nan


def data(ds: Dataset) -> pandas.DataFrame:
    frame = headline_rows(ds)
    if "frame.count" not in frame.columns:
        raise Skip("no point has frame.count")
    frame = frame[frame["frame.count"] > 1]
    if frame.empty:
        raise Skip("no scene is a sequence of more than one frame")
    order = label_order(ds, frame)
    rows = []
    for scene in ds.scenes:
        for label, r in first_per_label(frame[frame["scene"] == scene], order):
            path = ds.point_dir(r) / FRAMES_CSV
            if not path.is_file():
                continue
            per_frame = pandas.read_csv(path)
            for _, f in per_frame.iterrows():
                rows.append(
                    {
                        "scene": scene,
                        "label": label,
                        "mode": r[MODE],
                        "point.hash": r["point.hash"],
                        "frame": int(f["frame"]),
                        "quads_per_pixel": _ratio(
                            float(f["shading.quads_shaded"]), float(f["frame.pixels"])
                        ),
                        "hit_rate": _ratio(float(f["cache.hits"]), float(f["shading.lookups"])),
                        "shading.quads_shaded": int(f["shading.quads_shaded"]),
                    }
                )
    if not rows:
        raise Skip(f"no sequence point has a {FRAMES_CSV}")
    return pandas.DataFrame(rows)


def draw(ds: Dataset, data: pandas.DataFrame) -> Figure:
    scenes = list(dict.fromkeys(data["scene"]))
    fig, axes = style.figure(2, len(scenes), panel=(3.8, 2.6), sharex="col")
    for i, scene in enumerate(scenes):
        sub = data[data["scene"] == scene]
        for label in dict.fromkeys(sub["label"]):
            line = sub[sub["label"] == label]
            mode = line["mode"].iloc[0]
            kw = {
                "color": style.mode_color(mode),
                "marker": style.mode_marker(mode),
                "label": label,
            }
            axes[0][i].plot(line["frame"], line["quads_per_pixel"], **kw)
            if mode != "supersample":
                axes[1][i].plot(line["frame"], line["hit_rate"], **kw)
        axes[0][i].set_title(f"{scene} ({int(sub['frame'].max()) + 1} frames)")
        axes[1][i].set_xlabel("frame")
        axes[1][i].xaxis.set_major_locator(MaxNLocator(integer=True))
        if i == 0:
            axes[0][0].set_ylabel("shaded quads per pixel")
            axes[1][0].set_ylabel("cache hit rate")
        axes[0][i].legend(loc="best")
    fig.suptitle("Per frame of the sequences: shading and cache hit rate")
    fig.tight_layout()
    return fig
