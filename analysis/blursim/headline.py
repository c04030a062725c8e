"""The headline table of a study: its named points on each scene, and the ratios it asks for.

One row per scene and named point of the study's headline part, in the study file's order:
shaded quads, shading rate, cache hit rate, reshade factor, evictions, image error against the
scene's reference (RMSE and PSNR from ``blursim image compare``, FLIP from flip-evaluator) and
the simulator's wall time. Every number is a cell of the study table (dataset.py), copied, never
recomputed. The ratio table divides the numerator's row by the denominator's, scene by scene,
and gives the geometric mean over the scenes.

Files: ``headline.csv`` (columns named by statistic), ``headline_ratios.csv`` and
``headline.md`` (both tables, formatted, with notes).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas

from blursim.atomic import write_atomically, write_text_atomically
from blursim.dataset import CAPACITY, MODE, UNBOUNDED_QUADS, Dataset
from blursim.study_spec import HEADLINE

HEADLINE_CSV = "headline.csv"
RATIOS_CSV = "headline_ratios.csv"
HEADLINE_MD = "headline.md"

# (column in the study table, heading in Markdown, format)
COLUMNS: list[tuple[str, str, str]] = [
    ("shading.quads_shaded", "shaded quads", "{:,.0f}"),
    ("shading.rate", "shading rate (inv./px)", "{:.3f}"),
    ("cache.hit_rate", "cache hit rate", "{:.4f}"),
    ("shading.reshade_factor", "reshade factor", "{:.3f}"),
    ("cache.evictions", "evictions", "{:,.0f}"),
    ("error.rmse", "RMSE", "{:.5f}"),
    ("error.psnr", "PSNR (dB)", "{:.2f}"),
    ("error.flip", "FLIP", "{:.4f}"),
    ("sim.wall_seconds", "wall time (s)", "{:.2f}"),
]
RATIO_COLUMNS: list[tuple[str, str]] = [
    ("shading.quads_shaded", "shaded quads"),
    ("error.rmse", "RMSE"),
    ("error.flip", "FLIP"),
    ("sim.wall_seconds", "wall time"),
]


@dataclass
class Headline:
    rows: pandas.DataFrame
    ratios: pandas.DataFrame
    notes: list[str] = field(default_factory=list)


def _headline_rows(ds: Dataset) -> pandas.DataFrame:
    frame = ds.frame[ds.frame["part"] == HEADLINE] if "part" in ds.frame else ds.frame
    names = ds.names or list(dict.fromkeys(frame["point.label"]))
    out = []
    for scene in ds.scenes:
        for name in names:
            match = frame[(frame["scene"] == scene) & (frame["point.label"] == name)]
            if match.empty:
                continue
            r = match.iloc[0]
            row: dict[str, Any] = {
                "scene": scene,
                "configuration": name,
                "shading.mode": r[MODE],
                "cache.capacity_quads": r[CAPACITY],
                "reference": bool(r.get("point.is_reference", False)),
            }
            for col, _, _ in COLUMNS:
                row[col] = r[col] if col in r.index else math.nan
            if r[MODE] == "supersample":  # no cache is consulted: its hit rate means nothing
                row["cache.hit_rate"] = math.nan
            row["point.hash"] = r["point.hash"]
            out.append(row)
    return pandas.DataFrame(out)


def _ratio(a: Any, b: Any) -> float:
    try:
        a, b = float(a), float(b)
    except (TypeError, ValueError):
        return math.nan
    if math.isnan(a) or math.isnan(b) or b == 0:
        return math.nan
    return a / b


def _ratio_rows(rows: pandas.DataFrame, pairs: list[tuple[str, str]]) -> pandas.DataFrame:
    out = []
    scenes = list(dict.fromkeys(rows["scene"])) if not rows.empty else []
    for num, den in pairs:
        per_scene = []
        for scene in scenes:
            a = rows[(rows["scene"] == scene) & (rows["configuration"] == num)]
            b = rows[(rows["scene"] == scene) & (rows["configuration"] == den)]
            if a.empty or b.empty:
                continue
            row = {"scene": scene, "ratio": f"{num} / {den}", "numerator": num, "denominator": den}
            for col, _ in RATIO_COLUMNS:
                row[col] = _ratio(a.iloc[0][col], b.iloc[0][col])
            per_scene.append(row)
        out += per_scene
        if len(per_scene) > 1:
            mean = {
                "scene": "geometric mean",
                "ratio": f"{num} / {den}",
                "numerator": num,
                "denominator": den,
            }
            for col, _ in RATIO_COLUMNS:
                vals = [r[col] for r in per_scene if not math.isnan(r[col]) and r[col] > 0]
                mean[col] = (
                    math.exp(sum(map(math.log, vals)) / len(vals))
                    if len(vals) == len(per_scene)
                    else math.nan
                )
            out.append(mean)
    return pandas.DataFrame(
        out, columns=["scene", "ratio", "numerator", "denominator", *(c for c, _ in RATIO_COLUMNS)]
    )


def _notes(rows: pandas.DataFrame, ds: Dataset) -> list[str]:
    notes = []
    unbounded = (
        rows[
            (rows["cache.capacity_quads"] == UNBOUNDED_QUADS)
            & (rows["shading.mode"] != "supersample")
        ]
        if not rows.empty
        else rows
    )
    for name in dict.fromkeys(unbounded["configuration"]) if not unbounded.empty else []:
        sel = unbounded[unbounded["configuration"] == name]
        evicting = sel[sel["cache.evictions"] != 0]
        if evicting.empty:
            notes.append(
                f"{name}: cache.evictions = 0 on every scene "
                f"({', '.join(sel['scene'])}): the {UNBOUNDED_QUADS:,}-quad cache "
                f"held each frame's whole working set, so its shaded quads are the "
                f"floor for its grid (each quad shaded once)."
            )
        else:
            bad = ", ".join(
                f"{r['scene']} ({int(r['cache.evictions']):,} evictions)"
                for _, r in evicting.iterrows()
            )
            notes.append(f"WARNING: {name} is not unbounded: the cache evicted on {bad}.")
    refs = rows[rows["reference"]] if not rows.empty else rows
    if not refs.empty:
        names = ", ".join(dict.fromkeys(refs["configuration"]))
        notes.append(
            f"Image error is measured against the reference point ({names}) "
            f"of the same scene (RMSE over linear RGB and PSNR with peak 1.0, by "
            f"`blursim image compare`; FLIP: LDR-FLIP of the clipped sRGB images). "
            f"Supersampling consults no cache, so its hit rate is left empty."
        )
    notes.append(
        "Wall time is the simulator's (sim.wall_seconds) on a shared machine: compare "
        "it within one study only."
    )
    notes += [n for n in ds.notes if n not in notes]
    return notes


def build(ds: Dataset) -> Headline:
    rows = _headline_rows(ds)
    ratios = _ratio_rows(rows, list(ds.ratios)) if not rows.empty else pandas.DataFrame()
    return Headline(rows, ratios, _notes(rows, ds) if not rows.empty else list(ds.notes))


def _fmt(value: Any, spec: str) -> str:
    try:
        if value is None or (isinstance(value, float) and math.isnan(value)):
            return "–"
        return spec.format(value)
    except (TypeError, ValueError):
        return str(value)


# The first two columns of both tables are names (scene, configuration; ratio, scene), the rest
# numbers: right-aligned in Markdown and in the report's HTML (its CSS does the same).
NAME_COLUMNS = 2


def rows_table(h: Headline) -> pandas.DataFrame:
    """The headline table as people read it: headings in words, numbers formatted as text."""
    body = []
    for _, r in h.rows.iterrows():
        cells = [
            str(r["scene"]),
            str(r["configuration"]) + (" (reference)" if r["reference"] else ""),
        ]
        for col, _, spec in COLUMNS:
            cells.append(
                "reference" if r["reference"] and col.startswith("error.") else _fmt(r[col], spec)
            )
        body.append(cells)
    return pandas.DataFrame(
        body, columns=["scene", "configuration", *(title for _, title, _ in COLUMNS)]
    )


def ratios_table(h: Headline) -> pandas.DataFrame:
    """The ratio table as people read it."""
    body = [
        [str(r["ratio"]), str(r["scene"]), *(_fmt(r[c], "{:.3f}") for c, _ in RATIO_COLUMNS)]
        for _, r in h.ratios.iterrows()
    ]
    return pandas.DataFrame(
        body, columns=["ratio", "scene", *(title for _, title in RATIO_COLUMNS)]
    )


def markdown_table(table: pandas.DataFrame) -> str:
    """A formatted table (rows_table, ratios_table) in Markdown. Its cells are text already:
    tabulate must not parse them as numbers (it would rewrite 0.12300 as 0.123)."""
    align = ["left"] * NAME_COLUMNS + ["right"] * (len(table.columns) - NAME_COLUMNS)
    return table.to_markdown(index=False, disable_numparse=True, colalign=align)


def rows_markdown(h: Headline) -> str:
    return markdown_table(rows_table(h))


def ratios_markdown(h: Headline) -> str:
    return markdown_table(ratios_table(h))


def markdown(h: Headline, title: str, images: str | None = None) -> str:
    parts = [f"# {title}: headline table", "", rows_markdown(h), ""]
    if not h.ratios.empty:
        parts += ["## Ratios", "", ratios_markdown(h), ""]
    if h.notes:
        parts += ["## Notes", "", *(f"- {n}" for n in h.notes), ""]
    if images:
        alt = "reference, DS and AAS side by side, with error maps"
        parts += ["## Images", "", f"![{alt}]({images})", ""]
    return "\n".join(parts)


def write(h: Headline, out_dir: Path, title: str, images: str | None = None) -> list[Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = [out_dir / HEADLINE_CSV, out_dir / RATIOS_CSV, out_dir / HEADLINE_MD]
    write_atomically(paths[0], lambda tmp: h.rows.to_csv(tmp, index=False))
    write_atomically(paths[1], lambda tmp: h.ratios.to_csv(tmp, index=False))
    write_text_atomically(paths[2], markdown(h, title, images))
    return paths
