"""The common look of the figures: colours per shading mode, fonts, saving as PNG and PDF.

Every plot module draws inside ``context()`` and saves with ``save()``, so the figures of a
study share one style and one set of file names (``<stem>.png``, ``<stem>.pdf``).
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")  # files only: no display, no GUI toolkit

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from blursim.atomic import write_atomically

# Shading modes: DS blue, AAS orange, AAS split (per sub-triangle) red, supersampling grey (the
# reference).
MODE_COLORS = {
    "ds": "#1f6fb4",
    "aas": "#e0671b",
    "aas_split": "#b8282e",
    "cps": "#2e8b57",
    "texture_space": "#7b4fa0",
    "supersample": "#6b6b6b",
}
MODE_MARKERS = {
    "ds": "o",
    "aas": "^",
    "aas_split": "v",
    "cps": "D",
    "texture_space": "P",
    "supersample": "s",
}
DPI = 150

RC: dict[str, Any] = {
    "font.size": 9,
    "axes.titlesize": 9.5,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "figure.titlesize": 11,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.5,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "savefig.bbox": "tight",
    "savefig.pad_inches": 0.08,
}


@contextlib.contextmanager
def context() -> Iterator[None]:
    with plt.rc_context(RC):
        yield


def mode_color(mode: Any) -> str:
    return MODE_COLORS.get(str(mode), "#333333")


def mode_marker(mode: Any) -> str:
    return MODE_MARKERS.get(str(mode), "o")


def figure(
    rows: int, cols: int, panel: tuple[float, float] = (3.6, 2.8), **kw: Any
) -> tuple[Figure, Any]:
    """A figure of rows × cols panels of ``panel`` inches; axes always a 2-D array."""
    fig, axes = plt.subplots(
        rows, cols, figsize=(panel[0] * cols, panel[1] * rows), squeeze=False, **kw
    )
    return fig, axes


def note(fig: Figure, text: str) -> None:
    """A line of small text under the figure (what was left out, and why)."""
    fig.text(0.5, -0.01, text, ha="center", va="top", fontsize=7.5, color="#444444", wrap=True)


def save(fig: Figure, out_dir: Path, stem: str) -> list[Path]:
    """``stem``.png and ``stem``.pdf in ``out_dir``; closes the figure."""
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = [out_dir / f"{stem}.png", out_dir / f"{stem}.pdf"]
    try:
        # each written whole, then renamed (savefig picks the format by the suffix, kept)
        write_atomically(paths[0], lambda tmp: fig.savefig(tmp, dpi=DPI))
        write_atomically(paths[1], lambda tmp: fig.savefig(tmp))
    finally:
        plt.close(fig)
    return paths
