"""Reading the simulator's OpenEXR files and tone-mapping them for display.

The simulator writes linear RGB (``image.exr``, channels R, G, B) and one-channel maps
(``shading_heatmap.exr``: ``invocations``; the error map of ``blursim image compare``:
``error``). They are read with the ``OpenEXR`` package; a linear image is shown by clipping
to [0, 1] and applying the sRGB transfer curve (IEC 61966-2-1), nothing cleverer, so what a
figure shows is the image the simulator computed.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from blursim.errors import AnalysisError

PathLike = str | os.PathLike[str]


class ExrError(AnalysisError, ValueError):
    """An EXR file that cannot be read or lacks the channels asked for."""


def _channels(path: PathLike) -> dict[str, np.ndarray]:
    import OpenEXR

    p = Path(path)
    if not p.is_file():
        raise ExrError(f"{p}: no such EXR file")
    try:
        with OpenEXR.File(str(p)) as f:
            return {name: np.array(ch.pixels) for name, ch in f.channels().items()}
    except (OSError, RuntimeError, ValueError) as exc:
        raise ExrError(f"{p}: cannot be read as OpenEXR ({exc})") from None


def read_rgb(path: PathLike) -> np.ndarray:
    """An RGB image as float32 H×W×3 (linear, as written)."""
    ch = _channels(path)
    if "RGB" in ch:  # OpenEXR 3.x groups R, G, B into one interleaved channel
        rgb = ch["RGB"]
    elif all(c in ch for c in "RGB"):
        rgb = np.stack([ch["R"], ch["G"], ch["B"]], axis=-1)
    else:
        raise ExrError(f"{path}: no R, G, B channels (found {', '.join(sorted(ch))})")
    return np.ascontiguousarray(rgb, dtype=np.float32)


def read_channel(path: PathLike, name: str | None = None) -> np.ndarray:
    """One channel as float32 H×W; ``name`` may be left out for a one-channel file."""
    ch = _channels(path)
    if name is None:
        if len(ch) != 1:
            raise ExrError(f"{path}: has {len(ch)} channels ({', '.join(sorted(ch))}); name one")
        name = next(iter(ch))
    if name not in ch:
        raise ExrError(f"{path}: no channel {name!r} (found {', '.join(sorted(ch))})")
    data = ch[name]
    if data.ndim != 2:
        raise ExrError(f"{path}: channel {name!r} is not a single channel")
    return np.ascontiguousarray(data, dtype=np.float32)


def srgb(linear: np.ndarray) -> np.ndarray:
    """Display values in [0, 1]: clip linear values to [0, 1], then the sRGB curve."""
    x = np.clip(np.nan_to_num(linear, nan=0.0, posinf=1.0, neginf=0.0), 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1.0 / 2.4) - 0.055).astype(
        np.float32
    )
