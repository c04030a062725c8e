"""Figures of a study or a sweep: one module per kind, ``python -m blursim plot KIND RESULTS``.

CATALOG names every kind (its module, title and what it shows) without importing matplotlib,
so the command line starts quickly. Each module has ``KIND``, ``STEM`` (the file names),
``data(ds)`` (a DataFrame of exactly the numbers the figure shows, or raises Skip with the
reason) and ``draw(ds, data)`` (the Figure); ``make`` saves ``STEM.png``, ``STEM.pdf`` and
``STEM.csv`` (the data) into the output folder. plots/style.py holds the common look.
"""

from __future__ import annotations

import functools
import importlib
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING

from blursim.atomic import write_atomically

if TYPE_CHECKING:
    import pandas

    from blursim.dataset import Dataset


@dataclass(frozen=True)
class Kind:
    module: str
    title: str
    description: str


CATALOG: dict[str, Kind] = {
    "miss-curves": Kind(
        "miss_curves",
        "Cache miss curves",
        "Miss rate (cache.misses / shading.lookups) and shaded quads per pixel "
        "(shading.quads_shaded / frame.pixels) against the cache capacity in quads (log2 "
        "axis), DS and AAS per scene; 64 and 1,024 quads marked.",
    ),
    "shading-rate": Kind(
        "shading_rate",
        "Shading rate per scene and mode",
        "Shader invocations per pixel (shading.rate) per scene and configuration, with the "
        "AAS/DS ratios printed.",
    ),
    "heatmaps": Kind(
        "heatmaps",
        "Per-pixel shading heat maps",
        "Shader invocations per pixel (shading_heatmap.exr) for DS and AAS side by side, log "
        "colour scale 1–64.",
    ),
    "images": Kind(
        "images",
        "Images side by side",
        "Supersampled reference, DS and AAS images (clipped sRGB), with the per-pixel RMS "
        "error maps of DS and AAS against the reference.",
    ),
    "spacing": Kind(
        "spacing",
        "AAS grid spacing histograms",
        "Histograms of the AAS cell spacing along (aas.spacing_par) and across "
        "(aas.spacing_perp) the motion, per triangle, one AAS point per scene.",
    ),
    "accuracy": Kind(
        "accuracy",
        "What accuracy costs in time",
        "Image error (RMSE/PSNR, FLIP) against simulated frame time (frame_time_ms, timing "
        "model) and simulator wall time, one point per configuration, Pareto front per scene.",
    ),
    "frames": Kind(
        "frames",
        "Per frame of the sequences",
        "Shaded quads per pixel and the cache hit rate of every frame of each scene sequence "
        "(frames.csv), one line per configuration.",
    ),
    "regime-map": Kind(
        "regime_map",
        "Blur-regime map",
        "AAS 64 / DS 1k shaded quads and RMSE as heat maps over the measured screen motion and "
        "CoC radius of a scene whose blur is scaled (configs/sweeps/blur_regime.yaml), per "
        "scene; the other scenes placed by their own blur regime.",
    ),
    "timing": Kind(
        "timing",
        "Timing breakdown per unit",
        "Fraction of cycles each unit spends busy, starved and blocked "
        "(units.<unit>.{busy,starved,blocked}), per point of a what-if sweep.",
    ),
}
KINDS = tuple(CATALOG)


def module(kind: str) -> ModuleType:
    return importlib.import_module(f"blursim.plots.{CATALOG[kind].module}")


@dataclass
class PlotResult:
    kind: str
    title: str
    description: str
    files: list[Path] = field(default_factory=list)
    data: pandas.DataFrame | None = None
    skipped: str | None = None
    notes: list[str] = field(default_factory=list)

    @property
    def figure(self) -> Path | None:
        return next((f for f in self.files if f.suffix == ".png"), None)


def make(kind: str, ds: Dataset, out_dir: Path) -> PlotResult:
    """Draw one kind of figure from ``ds`` into ``out_dir``; a PlotResult with ``skipped`` set
    (and no files) if the data cannot make it."""
    from blursim.plots import style
    from blursim.plots.common import Skip

    mod = module(kind)
    result = PlotResult(kind, CATALOG[kind].title, CATALOG[kind].description)
    try:
        data = mod.data(ds)
    except Skip as exc:
        result.skipped = str(exc)
        for suffix in (".png", ".pdf", ".csv"):  # a figure from an earlier run would mislead
            (out_dir / f"{mod.STEM}{suffix}").unlink(missing_ok=True)
        return result
    result.data = data
    result.notes = list(data.attrs.get("notes", []))
    with style.context():
        fig = mod.draw(ds, data)
        out_dir.mkdir(parents=True, exist_ok=True)
        csv = out_dir / f"{mod.STEM}.csv"
        write_atomically(csv, lambda tmp: data.to_csv(tmp, index=False))
        result.files = [*style.save(fig, out_dir, mod.STEM), csv]
    return result


def make_all(ds: Dataset, out_dir: Path, *, jobs: int | None = None) -> list[PlotResult]:
    """Every kind of figure, in KINDS order, drawn on up to ``jobs`` processes (None: one per
    core; processes.py says why not threads)."""
    from blursim.processes import map_in_processes, workers_for

    return map_in_processes(
        functools.partial(make, ds=ds, out_dir=out_dir), KINDS, workers=workers_for(jobs)
    )


__all__ = ["CATALOG", "KINDS", "PlotResult", "make", "make_all", "module"]
