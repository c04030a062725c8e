"""Noise and bias apart (MODEL.md §11.1): each configuration's variance over seeds, separately
from its bias against the ground truth, so that "less noise" can be told from "less error".

For a configuration run with K ≥ 2 seeds (images I_1..I_K of the same scene, every frame of a
sequence included) and its reference images G_1..G_J (the points the study compares it with, one
per seed when the reference is seeded too), per pixel and channel of linear RGB:

- noise² = mean over pixels of the sample variance over seeds, (1/(K−1))·Σ_s (I_s − Ī)²: the
  expected squared difference of one seed's image from the configuration's own mean;
- bias² = mean over pixels of (Ī − Ḡ)², less the part of it that is the two means' own noise,
  noise²/K + noise_ref²/J (noise_ref² likewise over the J reference images, 0 for J = 1),
  clamped at 0: an unbiased estimate of the squared bias;
- mse = mean over seeds of each image's MSE against Ḡ, which is exactly mean (Ī − Ḡ)² +
  noise²·(K−1)/K: before the clamp, bias² + noise² + noise_ref²/J.

RMS values (square roots) are reported, in the units of ``image.rmse``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas

from blursim import exr
from blursim.dataset import Dataset
from blursim.image_error import frame_images

NOISE_CSV = "noise_bias.csv"


@dataclass(frozen=True)
class NoiseBias:
    seeds: int
    references: int
    noise: float  # RMS over pixels of the per-pixel standard deviation over seeds
    bias: float  # RMS of the mean image's bias, corrected for the means' own noise
    rmse: float  # RMS over seeds and pixels of the images' error against the mean reference
    reference_noise: float


def _variance(stack: np.ndarray) -> float:
    return float(stack.var(axis=0, ddof=1).mean()) if len(stack) > 1 else 0.0


def estimate(images: list[np.ndarray], references: list[np.ndarray]) -> NoiseBias:
    """The decomposition above, from K ≥ 2 images and J ≥ 1 reference images of one shape."""
    if len(images) < 2 or not references:
        raise ValueError("noise and bias need two or more seeds and a reference")
    stack = np.stack([np.asarray(i, dtype=np.float64) for i in images])
    refs = np.stack([np.asarray(r, dtype=np.float64) for r in references])
    if stack.shape[1:] != refs.shape[1:]:
        raise ValueError(f"images of shape {stack.shape[1:]} against a reference {refs.shape[1:]}")
    k, j = len(stack), len(refs)
    noise2, ref_noise2 = _variance(stack), _variance(refs)
    truth = refs.mean(axis=0)
    raw = float(((stack.mean(axis=0) - truth) ** 2).mean())
    bias2 = max(0.0, raw - noise2 / k - ref_noise2 / j)
    mse = float(((stack - truth) ** 2).mean())
    return NoiseBias(
        k, j, math.sqrt(noise2), math.sqrt(bias2), math.sqrt(mse), math.sqrt(ref_noise2)
    )


def _images(folder: Path) -> np.ndarray:
    """Every frame of a run, stacked along the rows."""
    return np.concatenate([exr.read_rgb(p) for p in frame_images(folder)], axis=0)


def table(ds: Dataset) -> pandas.DataFrame:
    """One row per (part, scene, configuration) with points of two or more seeds that were
    compared with a reference: seeds, references, noise, bias, rmse, reference noise."""
    f = ds.frame
    if "seed" not in f.columns or "error.reference" not in f.columns:
        return pandas.DataFrame()
    points = f[~f["point.is_reference"].astype(bool) & f["error.reference"].notna()]
    by_hash = f.drop_duplicates("point.hash").set_index("point.hash")
    rows = []
    loaded: dict[Path, np.ndarray] = {}  # the references are shared by the configurations

    def images(folder: Path) -> np.ndarray:
        if folder not in loaded:
            loaded[folder] = _images(folder)
        return loaded[folder]

    part_col = "part" if "part" in f.columns else None
    keys = [c for c in (part_col, "scene", "point.label") if c]
    for key, group in points.groupby(keys, sort=False):
        group = group.drop_duplicates("point.hash")
        if group["seed"].nunique() < 2:
            continue
        refs = [by_hash.loc[h] for h in dict.fromkeys(group["error.reference"])]
        result = estimate(
            [_images(ds.point_dir(r)) for _, r in group.iterrows()],
            [images(ds.point_dir(r)) for r in refs],
        )
        names = dict(zip(keys, key if isinstance(key, tuple) else (key,), strict=True))
        rows.append(
            {
                "part": names.get("part", ""),
                "scene": names["scene"],
                "label": names["point.label"],
                "seeds": result.seeds,
                "references": result.references,
                "noise.rms": result.noise,
                "bias.rms": result.bias,
                "error.rmse": result.rmse,
                "reference.noise.rms": result.reference_noise,
            }
        )
    return pandas.DataFrame(rows)


def formatted(data: pandas.DataFrame) -> pandas.DataFrame:
    return pandas.DataFrame(
        {
            "part": data["part"],
            "scene": data["scene"],
            "configuration": data["label"],
            "seeds": data["seeds"].map(str),
            "noise (RMS)": data["noise.rms"].map("{:.5f}".format),
            "bias (RMS)": data["bias.rms"].map("{:.5f}".format),
            "error (RMSE)": data["error.rmse"].map("{:.5f}".format),
            "reference noise (RMS)": data["reference.noise.rms"].map("{:.5f}".format),
        }
    )


def markdown(data: pandas.DataFrame) -> str:
    t = formatted(data)
    lines = ["| " + " | ".join(t.columns) + " |", "|" + " --- |" * len(t.columns)]
    lines += ["| " + " | ".join(str(v) for v in r) + " |" for _, r in t.iterrows()]
    return "\n".join(lines)
