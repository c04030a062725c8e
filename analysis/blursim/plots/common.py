"""What the plot modules share: skipping, picking the points a figure shows, reading columns."""

from __future__ import annotations

import math
from typing import Any

import pandas

from blursim.dataset import CAPACITY, MODE, Dataset
from blursim.errors import AnalysisError
from blursim.study_spec import HEADLINE


class Skip(AnalysisError):
    """The data cannot make this figure (a statistic or an image is missing); says why.

    plots.make turns it into a skipped figure; it is an AnalysisError only so that one raised
    elsewhere still reaches the user as its reason rather than as a traceback."""


def number(value: Any) -> float:
    try:
        return float(value)
    except (TypeError, ValueError):
        return math.nan


def headline_rows(ds: Dataset) -> pandas.DataFrame:
    """The study's named points (its headline part), or every distinct point of a sweep."""
    if ds.names and "part" in ds.frame.columns:
        frame = ds.frame[(ds.frame["part"] == HEADLINE) & ds.frame["point.label"].isin(ds.names)]
        if not frame.empty:
            return frame.reset_index(drop=True)
    return ds.unique()


def label_order(ds: Dataset, frame: pandas.DataFrame) -> list[str]:
    """Labels in the study's order, else supersample, then DS, then AAS by capacity."""
    labels = list(dict.fromkeys(frame["point.label"]))
    if ds.names:
        return [n for n in ds.names if n in labels] + [x for x in labels if x not in ds.names]
    rank = {"supersample": 0, "ds": 1, "aas": 2, "aas_split": 3, "cps": 4, "texture_space": 5}
    first = frame.drop_duplicates("point.label")
    key = {
        r["point.label"]: (rank.get(str(r[MODE]), 4), number(r[CAPACITY]))
        for _, r in first.iterrows()
    }
    return sorted(labels, key=lambda x: key[x])


def first_per_label(sub: pandas.DataFrame, order: list[str]) -> list[tuple[str, pandas.Series]]:
    """(label, its first row) of ``sub`` (one scene's rows) for each label of ``order`` it has."""
    out = []
    for label in order:
        hit = sub[sub["point.label"] == label]
        if not hit.empty:
            out.append((label, hit.iloc[0]))
    return out


def shown_points(ds: Dataset, modes: tuple[str, ...] = ("ds", "aas"), limit: int = 4) -> list[str]:
    """The labels of the DS and AAS points a per-point figure shows, in order.

    A study: its named points of these modes. A sweep: per mode, the points at 1,024 and 64
    quads if it has them, else its smallest and largest capacity.
    """
    frame = headline_rows(ds)
    frame = frame[frame[MODE].isin(modes)]
    if ds.names:
        return label_order(ds, frame)[:limit]
    chosen: list[str] = []
    for mode in modes:
        sub = frame[frame[MODE] == mode]
        if sub.empty:
            continue
        caps = sorted({int(c) for c in sub[CAPACITY] if not math.isnan(number(c))})
        want = [c for c in (1024, 64) if c in caps] or sorted({caps[-1], caps[0]}, reverse=True)
        for cap in want:
            chosen += list(dict.fromkeys(sub[sub[CAPACITY] == cap]["point.label"]))
    return list(dict.fromkeys(chosen))[:limit]


def pair(ds: Dataset) -> tuple[str, str] | None:
    """The (DS, AAS) labels a side-by-side figure compares: the study's first ratio whose
    points are a DS and an AAS point (AAS 64 / DS 1k), else the first DS and AAS shown."""
    frame = headline_rows(ds)
    modes = dict(zip(frame["point.label"], frame[MODE], strict=False))
    for num, den in ds.ratios:
        if {modes.get(num), modes.get(den)} == {"ds", "aas"}:
            return (num, den) if modes[num] == "ds" else (den, num)
    shown = shown_points(ds)
    ds_label = next((x for x in shown if modes.get(x) == "ds"), None)
    aas_label = next((x for x in shown if modes.get(x) == "aas"), None)
    if ds_label is None or aas_label is None:
        return None
    return ds_label, aas_label


def size_labels(frame: pandas.DataFrame) -> list[str]:
    """'640x360, 16 spp' per row (frame size from the config, spp from the statistics; a size
    of 0 is the scene's own)."""
    out = []
    for w, h, s in zip(
        frame["config.frame.width"], frame["config.frame.height"], frame["frame.spp"], strict=True
    ):
        size = "scene size" if not number(w) or not number(h) else f"{int(w)}x{int(h)}"
        out.append(f"{size}, {int(s)} spp")
    return out
