"""Images side by side: the supersampled reference, DS and AAS, with their error maps.

One row per scene: the reference's ``image.exr``, the DS and AAS points' (the study's first
DS/AAS ratio, e.g. DS 1k and AAS 64), each shown as clipped sRGB (exr.srgb), then the per-pixel
RMS error maps ``blursim image compare --error-map`` wrote for DS and AAS, on one colour scale
per scene (0 to the larger 99.5th percentile of the two). Titles carry RMSE, PSNR and FLIP.
"""

from __future__ import annotations

import math

import numpy as np
import pandas
from matplotlib.figure import Figure

from blursim import exr
from blursim.dataset import MODE, Dataset
from blursim.plots import style
from blursim.plots.common import Skip, headline_rows, pair

KIND = "images"
STEM = "images"


def data(ds: Dataset) -> pandas.DataFrame:
    if "error.map" not in ds.frame.columns:
        raise Skip(
            "no image errors (no reference point: a supersampled point of the same scene and size)"
        )
    labels = pair(ds)
    if labels is None:
        raise Skip("needs a DS and an AAS point")
    frame = headline_rows(ds)
    every = ds.unique()
    rows = []
    for scene in ds.scenes:
        picked = [
            frame[(frame["scene"] == scene) & (frame["point.label"] == label)] for label in labels
        ]
        if any(p.empty for p in picked) or any(pandas.isna(p.iloc[0]["error.map"]) for p in picked):
            continue
        ref_hash = picked[0].iloc[0]["error.reference"]
        ref = every[every["point.hash"] == ref_hash]
        if ref.empty:
            continue
        for role, r in [
            ("reference", ref.iloc[0]),
            ("DS", picked[0].iloc[0]),
            ("AAS", picked[1].iloc[0]),
        ]:
            image = ds.point_dir(r) / "image.exr"
            shown = exr.srgb(exr.read_rgb(image))
            error_map = None if role == "reference" else str(ds.root / r["error.map"])
            rows.append(
                {
                    "scene": scene,
                    "role": role,
                    "label": r["point.label"],
                    "mode": r[MODE],
                    "point.hash": r["point.hash"],
                    "image": str(image),
                    "error_map": error_map,
                    "display_mean": float(shown.mean()),
                    "error.rmse": float(r.get("error.rmse", math.nan)),
                    "error.psnr": float(r.get("error.psnr", math.nan)),
                    "error.flip": float(r.get("error.flip", math.nan)),
                }
            )
    if not rows:
        raise Skip(
            f"no scene has a reference and the points {labels[0]} and {labels[1]} with image errors"
        )
    return pandas.DataFrame(rows)


def _error_title(r: pandas.Series) -> str:
    first = f"RMSE {r['error.rmse']:.4f}"
    if not math.isnan(r["error.psnr"]):
        first += f", PSNR {r['error.psnr']:.1f} dB"
    second = f"FLIP {r['error.flip']:.3f}" if not math.isnan(r["error.flip"]) else "FLIP –"
    return f"{first}\n{second}"


def draw(ds: Dataset, data: pandas.DataFrame) -> Figure:
    scenes = list(dict.fromkeys(data["scene"]))
    first = exr.read_rgb(data.iloc[0]["image"])
    aspect = first.shape[0] / first.shape[1]
    fig, axes = style.figure(len(scenes), 5, panel=(3.1, 3.1 * aspect + 0.75))
    cmap = style.plt.get_cmap("magma")
    for i, scene in enumerate(scenes):
        rows = {r["role"]: r for _, r in data[data["scene"] == scene].iterrows()}
        for j, role in enumerate(("reference", "DS", "AAS")):
            r = rows[role]
            ax = axes[i][j]
            ax.imshow(exr.srgb(exr.read_rgb(r["image"])), interpolation="nearest")
            title = (
                f"{scene}: {r['label']}\n(reference)\n"
                if role == "reference"
                else f"{scene}: {r['label']}\n{_error_title(r)}"
            )
            ax.set_title(title, fontsize=8)
        maps = [exr.read_channel(rows[role]["error_map"], "error") for role in ("DS", "AAS")]
        vmax = max(float(np.percentile(m, 99.5)) for m in maps) or 1e-6
        for k, (role, m) in enumerate(zip(("DS", "AAS"), maps, strict=True)):
            ax = axes[i][3 + k]
            shown = ax.imshow(m, cmap=cmap, vmin=0.0, vmax=vmax, interpolation="nearest")
            ax.set_title(
                f"{scene}: {rows[role]['label']} error\n(per-pixel RMS over R, G, B,\nlinear)",
                fontsize=8,
            )
        bar = fig.colorbar(shown, ax=[axes[i][3], axes[i][4]], shrink=0.9, pad=0.02, extend="max")
        bar.set_label("RMS error")
        for ax in axes[i]:
            ax.grid(False)
            ax.set_xticks([])
            ax.set_yticks([])
    fig.suptitle("Supersampled reference, DS and AAS (clipped sRGB), and their error maps")
    return fig
