"""Cache miss curves: miss rate and shaded quads per pixel against the cache capacity.

For each scene, DS, AAS, CPS and texture space (TSS): ``cache.misses / shading.lookups`` (the
miss rate, = 1 − hit rate) and ``shading.quads_shaded / frame.pixels`` at every capacity the data
has, on a log2 capacity axis; 64 and 1,024 quads (the headline's caches) are marked. Points of
several seeds are averaged; series at different frame sizes or spp are kept apart. A point with
the simulator's largest cache (1,048,576 quads: "unbounded", as the paper study's AAS unbounded)
is not put on the capacity axis but drawn as a dotted horizontal line, the floor its curve falls to
(``kind`` = ``floor`` in the data; the curve points have ``kind`` = ``curve``).
"""

from __future__ import annotations

import pandas
from matplotlib.figure import Figure
from matplotlib.ticker import FixedLocator, NullLocator

from blursim.dataset import (
    CAPACITY,
    MODE,
    UNBOUNDED_QUADS,
    Dataset,
    capacity_label,
    mode_name,
)
from blursim.plots import style
from blursim.plots.common import Skip, size_labels

KIND = "miss-curves"
# The grids with a cache, in the order they are drawn and tabled.
CURVE_MODES = ["ds", "aas", "cps", "texture_space"]
STEM = "miss_curves"
MARKED = (64, 1024)


MIN_CAPACITIES = 3


def data(ds: Dataset) -> pandas.DataFrame:
    frame = ds.unique()
    frame = frame[frame[MODE].isin(CURVE_MODES) & frame[CAPACITY].notna()]
    if frame.empty:
        raise Skip("no DS, AAS, CPS or TSS points with a cache capacity")
    frame = frame.assign(size=size_labels(frame))
    rows = []
    for (scene, mode, size), g in frame.groupby(["scene", MODE, "size"], sort=False):
        for cap, c in g.groupby(CAPACITY, sort=True):
            lookups = c["shading.lookups"].astype(float)
            rows.append(
                {
                    "scene": scene,
                    "mode": mode,
                    "size": size,
                    "kind": "floor" if int(cap) >= UNBOUNDED_QUADS else "curve",
                    "capacity_quads": int(cap),
                    "miss_rate": float((c["cache.misses"] / lookups).mean()),
                    "quads_per_pixel": float(
                        (c["shading.quads_shaded"] / c["frame.pixels"]).mean()
                    ),
                    "hit_rate": float(c["cache.hit_rate"].mean()),
                    "points": len(c),
                }
            )
    out = pandas.DataFrame(rows)
    curves = out[out["kind"] == "curve"]
    counts = curves.groupby(["scene", "mode", "size"])["capacity_quads"].nunique()
    # Two capacities (a headline's DS 64 and DS 1k, say) are a comparison, not a curve.
    out = (
        out.set_index(["scene", "mode", "size"])
        .loc[counts[counts >= MIN_CAPACITIES].index]
        .reset_index()
    )
    if out.empty:
        raise Skip(
            f"no series with {MIN_CAPACITIES} or more cache capacities (run "
            "configs/sweeps/miss_curves.yaml, or a study with a miss_curves part)"
        )
    scenes = [s for s in ds.scenes if s in set(out["scene"])]
    out["scene"] = pandas.Categorical(out["scene"], scenes, ordered=True)
    out["mode"] = pandas.Categorical(out["mode"], CURVE_MODES, ordered=True)
    out = out.sort_values(["scene", "mode", "size", "capacity_quads"]).reset_index(drop=True)
    out["mode"] = out["mode"].astype(str)
    out["scene"] = out["scene"].astype(str)
    if int(out["points"].max()) > 1:
        out.attrs["notes"] = ["points of the same capacity (several seeds) are averaged"]
    return out


def draw(ds: Dataset, data: pandas.DataFrame) -> Figure:
    scenes = list(dict.fromkeys(data["scene"]))
    sizes = list(dict.fromkeys(data["size"]))
    fig, axes = style.figure(2, len(scenes), panel=(3.5, 2.7), sharex=True)
    caps = sorted(set(data[data["kind"] == "curve"]["capacity_quads"]))
    metrics = [
        ("miss_rate", "miss rate (misses / lookups)"),
        ("quads_per_pixel", "shaded quads per pixel (quads/px)"),
    ]
    for col, scene in enumerate(scenes):
        for row, (metric, ylabel) in enumerate(metrics):
            ax = axes[row][col]
            for mark in MARKED:
                ax.axvline(mark, color="#999999", lw=0.8, ls=":", zorder=0)
            for (mode, size), both in data[data["scene"] == scene].groupby(
                ["mode", "size"], sort=False
            ):
                label = mode_name(mode) + (f" ({size})" if len(sizes) > 1 else "")
                ls = "-" if sizes.index(size) == 0 else "--"
                g = both[both["kind"] == "curve"]
                ax.plot(
                    g["capacity_quads"],
                    g[metric],
                    ls=ls,
                    marker=style.mode_marker(mode),
                    ms=3.5,
                    lw=1.4,
                    color=style.mode_color(mode),
                    label=label,
                )
                hit = g[g["capacity_quads"].isin(MARKED)]
                ax.plot(
                    hit["capacity_quads"],
                    hit[metric],
                    ls="none",
                    marker=style.mode_marker(mode),
                    ms=8,
                    mfc="none",
                    mew=1.3,
                    color=style.mode_color(mode),
                )
                for _, floor in both[both["kind"] == "floor"].iterrows():
                    ax.axhline(
                        floor[metric],
                        color=style.mode_color(mode),
                        lw=1.0,
                        ls=":",
                        label=f"{label}, unbounded cache",
                    )
            ax.set_xscale("log", base=2)
            ax.xaxis.set_major_locator(FixedLocator(caps))
            ax.xaxis.set_minor_locator(NullLocator())
            ax.set_xticklabels([capacity_label(c) for c in caps], rotation=45)
            # Headroom above the highest value, so a flat curve is not drawn on the frame.
            top = float(data[data["scene"] == scene][metric].max())
            ax.set_ylim(0, top * 1.15 if top > 0 else 1.0)
            for mark in MARKED:
                ax.text(
                    mark,
                    0.0,
                    f" {capacity_label(mark)}",
                    fontsize=7,
                    color="#666666",
                    va="bottom",
                    ha="left",
                    transform=ax.get_xaxis_transform(),
                )
            if row == 0:
                ax.set_title(f"{scene}: miss rate")
            else:
                ax.set_title(f"{scene}: shaded quads per pixel")
                ax.set_xlabel("cache capacity (quads, log2 axis)")
            if col == 0:
                ax.set_ylabel(ylabel)
            if row == 0 and col == len(scenes) - 1:
                # Outside the panels: inside, it would cover a flat curve.
                ax.legend(
                    title="shading", loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False
                )
    names = [mode_name(m) for m in dict.fromkeys(data["mode"])]
    shown = " and ".join([", ".join(names[:-1]), names[-1]] if len(names) > 2 else names)
    fig.suptitle(f"Cache miss curves, {shown} (circled: the 64- and 1,024-quad caches)")
    fig.tight_layout()
    return fig
