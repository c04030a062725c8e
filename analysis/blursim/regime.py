"""The blur regime of every scene of a study or sweep: the report's "Scenes" table.

From the ``frame.blur.*`` statistics of each scene's first point at each size, preferring one
whose blur no what-if scales (they describe the input at the size it is rendered at, the same for
every configuration of that size; MODEL.md §8.1):
per-triangle medians and 90th percentiles of screen motion and CoC radius, the area-weighted
medians (the blur of a typical drawn pixel) and the triangle area quantiles, with the frames of
a sequence. Written as ``scenes.csv`` beside the report.
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas

from blursim.atomic import write_atomically
from blursim.dataset import Dataset

SCENES_CSV = "scenes.csv"
# (column of the results, title in the report, format)
COLUMNS = (
    ("frame.count", "frames", "{:.0f}"),
    ("config.frame.width", "width", "{:.0f}"),
    ("config.frame.height", "height", "{:.0f}"),
    ("frame.blur.triangles", "triangles", "{:,.0f}"),
    ("frame.blur.motion_px.p50", "motion p50 (px)", "{:.1f}"),
    ("frame.blur.motion_px.p90", "motion p90 (px)", "{:.1f}"),
    ("frame.blur.motion_px_area_median", "motion, area median (px)", "{:.1f}"),
    ("frame.blur.coc_px.p50", "CoC p50 (px)", "{:.2f}"),
    ("frame.blur.coc_px.p90", "CoC p90 (px)", "{:.2f}"),
    ("frame.blur.coc_px_area_median", "CoC, area median (px)", "{:.2f}"),
    ("frame.blur.area_px2.p10", "area p10 (px²)", "{:.2f}"),
    ("frame.blur.area_px2.p50", "area p50 (px²)", "{:.2f}"),
    ("frame.blur.area_px2.p90", "area p90 (px²)", "{:.1f}"),
)


def table(ds: Dataset) -> pandas.DataFrame:
    """One row per (scene, rendered size), in the dataset's scene order; empty without
    frame.blur.* columns (results of a simulator before them)."""
    frame = ds.frame
    if "frame.blur.triangles" not in frame.columns:
        return pandas.DataFrame()
    keys = [c for c in ("config.frame.width", "config.frame.height") if c in frame.columns]
    # The scene as it is given: a point whose blur a what-if scales (effects.*_scale) describes
    # another regime, so it is taken only where no unscaled point exists.
    unscaled = pandas.Series(True, index=frame.index)
    for col in ("config.effects.shutter_scale", "config.effects.aperture_scale"):
        if col in frame.columns:
            unscaled &= frame[col].fillna(1.0) == 1.0
    frame = pandas.concat([frame[unscaled], frame[~unscaled]])
    rows = []
    for scene in ds.scenes:
        sub = frame[frame["scene"] == scene].drop_duplicates(keys or None)
        for _, r in sub.iterrows():
            row = {"scene": scene}
            for col, _, _ in COLUMNS:
                row[col] = r[col] if col in r.index else math.nan
            rows.append(row)
    return pandas.DataFrame(rows)


def formatted(data: pandas.DataFrame) -> pandas.DataFrame:
    """The table with titled columns and formatted cells (a width of 0: the scene's own)."""
    out = {"scene": list(data["scene"])}
    for col, title, fmt in COLUMNS:
        cells = []
        for v in data[col]:
            f = float(v)
            cells.append(
                ""
                if math.isnan(f)
                else ("scene's" if col.startswith("config.") and f == 0 else fmt.format(f))
            )
        out[title] = cells
    return pandas.DataFrame(out)


def markdown(data: pandas.DataFrame) -> str:
    t = formatted(data)
    lines = ["| " + " | ".join(t.columns) + " |", "|" + " --- |" * len(t.columns)]
    for _, r in t.iterrows():
        lines.append("| " + " | ".join(str(v) for v in r) + " |")
    return "\n".join(lines)


def write(data: pandas.DataFrame, root: Path) -> Path:
    path = root / SCENES_CSV
    write_atomically(path, lambda tmp: data.to_csv(tmp, index=False))
    return path
