"""Image error of a run against a reference run: RMSE and PSNR from the simulator, FLIP here.

RMSE and PSNR are computed by ``blursim image compare IMAGE REFERENCE --json --error-map MAP``
and only read here (for a sequence, combined over its frames as below), so every table and
figure quotes the simulator's numbers.
FLIP (Andersson et al. 2020) comes from the ``flip-evaluator`` package: LDR-FLIP on the images
as they are displayed (linear RGB clipped to [0, 1], then the sRGB curve; exr.srgb), at its
default 67 pixels per degree. If the package is missing, FLIP is left empty (NaN) and
``flip_unavailable()`` says why.

A run of a sequence writes an image per frame (``image.exr``, ``image_1.exr``, ...): each frame
is compared with the reference's same frame, and the point's error is that of all frames'
pixels together: RMSE = sqrt(mean over frames of RMSE_k^2) (every frame has the same size),
PSNR = 10·log10(1/MSE) from that MSE, FLIP the mean over frames; the error map is frame 0's.

Results are cached beside the error maps, one JSON file per (point, reference) pair, so a
resumed study compares only what is new:

    errors/<hash>.vs.<reference hash>.json   {"rmse", "psnr", "identical", "flip", ...}
    errors/<hash>.vs.<reference hash>.exr    per-pixel RMS error over R, G, B (channel 'error')
    errors/flip/<image sha256>.vs.<reference sha256>.json   FLIP of two image files' contents
    errors/compare/<image sha256>.vs.<reference sha256>.json   the simulator's comparison of them
    errors/compare/<image sha256>.vs.<reference sha256>.exr    its error map (a pair's map is a
                                                               hard link to it, or a copy)

Many points render the same image (a cache's capacity seldom changes it, the timing mode
never): the quick paper study compares 837 frames with their references, 302 distinct pairs of
contents. So FLIP (the slow part) and the simulator's comparison are each computed once per
distinct pair of image contents.
"""

from __future__ import annotations

import functools
import hashlib
import json
import math
import os
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from blursim import exr, runner
from blursim.atomic import write_atomically, write_text_atomically

PathLike = str | os.PathLike[str]
ERRORS_DIR = "errors"
FLIP_DIR = "flip"  # under ERRORS_DIR
COMPARE_DIR = "compare"  # under ERRORS_DIR
FLIP_PACKAGE = "flip-evaluator"
# Bump when what is cached changes, so old cache files are recomputed rather than misread.
CACHE_VERSION = 2


@dataclass(frozen=True)
class ImageErrorMetrics:
    """A point's image against its reference."""

    hash: str
    reference: str
    rmse: float
    psnr: float  # NaN for identical images (the simulator reports null)
    identical: bool
    flip: float  # NaN when flip-evaluator is not installed
    error_map: Path


_flip_problem: str | None = None


def flip_unavailable() -> str | None:
    """Why FLIP cannot be computed here, or None if it can."""
    global _flip_problem
    if _flip_problem is None:
        try:
            import flip_evaluator  # noqa: F401
        except ImportError as exc:
            _flip_problem = (
                f"FLIP not computed: the `{FLIP_PACKAGE}` package is not installed "
                f"({exc}); `.venv/bin/pip install {FLIP_PACKAGE}` adds it"
            )
        else:
            _flip_problem = ""
    return _flip_problem or None


def flip(image: PathLike, reference: PathLike) -> float:
    """Mean LDR-FLIP of two linear EXR images as displayed (clip, sRGB); NaN without FLIP."""
    if flip_unavailable():
        return math.nan
    import flip_evaluator

    ref = exr.srgb(exr.read_rgb(reference))
    test = exr.srgb(exr.read_rgb(image))
    _, mean, _ = flip_evaluator.evaluate(ref, test, "LDR", inputsRGB=True, applyMagma=False)
    return float(mean)


def _digest(path: Path) -> str:
    """The first 32 hex digits of the file's SHA-256: what names its cache entries by content."""
    st = path.stat()
    return _digest_of(str(path), st.st_size, st.st_mtime_ns)


@functools.lru_cache(maxsize=4096)
def _digest_of(path: str, _size: int, _mtime_ns: int) -> str:
    """_digest, found once per version of a file (its size and time stand for its version)."""
    with open(path, "rb") as f:
        return hashlib.file_digest(f, "sha256").hexdigest()[:32]


def content_key(point_dir: Path, reference_dir: Path) -> tuple[str, ...]:
    """What a comparison of two runs depends on: the contents of their frames' images."""
    return tuple(_digest(p) for p in [*frame_images(point_dir), *frame_images(reference_dir)])


def cached_compare(
    image: Path,
    reference: Path,
    error_map: Path | None,
    errors_dir: Path,
    *,
    binary: PathLike | None = None,
) -> dict[str, Any]:
    """runner.compare_images of the two files (with the error map written to ``error_map``
    unless None), cached under errors/compare/ by the files' contents."""
    entry = errors_dir / COMPARE_DIR / f"{_digest(image)}.vs.{_digest(reference)}.json"
    kept_map = entry.with_suffix(".exr")
    data: dict[str, Any] | None
    try:
        data = json.loads(entry.read_text(encoding="utf-8"))
        float(data["rmse"])
    except (OSError, ValueError, KeyError, TypeError):
        data = None
    if data is None or (error_map is not None and not kept_map.is_file()):
        entry.parent.mkdir(parents=True, exist_ok=True)
        # The simulator writes the map; renamed into place only once it has exited 0.
        data = (
            runner.compare_images(image, reference, None, binary=binary)
            if error_map is None
            else write_atomically(
                kept_map,
                lambda tmp: runner.compare_images(image, reference, tmp, binary=binary),
            )
        )
        # Workers comparing the same contents for other points may write it too: the same
        # numbers, each from its own temporary file.
        kept = {k: data.get(k) for k in ("rmse", "psnr", "identical")}
        write_text_atomically(entry, json.dumps(kept) + "\n")
    if error_map is not None:
        write_atomically(error_map, lambda tmp: _link_or_copy(kept_map, tmp))
    return {**data, "image": str(image), "reference": str(reference)}


def _link_or_copy(source: Path, target: Path) -> None:
    """``target`` as another name of ``source`` (a copy where the filesystem has no links)."""
    try:
        os.link(source, target)
    except OSError:
        shutil.copyfile(source, target)


def cached_flip(image: Path, reference: Path, errors_dir: Path) -> float:
    """flip() of the two files, cached under errors/flip/ by the files' contents."""
    if flip_unavailable():
        return math.nan
    cache = errors_dir / FLIP_DIR / f"{_digest(image)}.vs.{_digest(reference)}.json"
    try:
        return float(json.loads(cache.read_text(encoding="utf-8"))["flip"])
    except (OSError, ValueError, KeyError, TypeError):
        pass
    value = flip(image, reference)
    cache.parent.mkdir(parents=True, exist_ok=True)
    # Threads comparing other points with the same image contents may write it too: the same
    # value, each from its own temporary file.
    write_text_atomically(
        cache, json.dumps({"flip": value, "image": str(image), "reference": str(reference)}) + "\n"
    )
    return value


def _number(value: Any) -> float:
    return math.nan if value is None else float(value)


def frame_images(run_dir: Path) -> list[Path]:
    """A run's images in frame order: image.exr, then image_1.exr, image_2.exr, ... while they
    exist."""
    images = [run_dir / "image.exr"]
    while (nxt := run_dir / f"image_{len(images)}.exr").is_file():
        images.append(nxt)
    return images


def _pair_files(point_dir: Path, reference_dir: Path, errors_dir: Path) -> tuple[Path, Path]:
    """A (point, reference) pair's cached record and error map."""
    stem = f"{point_dir.name}.vs.{reference_dir.name}"
    return errors_dir / f"{stem}.json", errors_dir / f"{stem}.exr"


def cached_point_error(
    point_dir: Path, reference_dir: Path, errors_dir: Path, *, flip: bool = True
) -> ImageErrorMetrics | None:
    """point_error's result if its cache holds it (with FLIP, if ``flip`` asks and FLIP is
    installed), else None."""
    hash_, ref_hash = point_dir.name, reference_dir.name
    cache, error_map = _pair_files(point_dir, reference_dir, errors_dir)
    if not (cache.is_file() and error_map.is_file()):
        return None
    want_flip = flip and flip_unavailable() is None
    try:
        data = json.loads(cache.read_text(encoding="utf-8"))
    except ValueError:
        return None
    if data.get("version") != CACHE_VERSION or (want_flip and data.get("flip") is None):
        return None
    return _from_cache(data, hash_, ref_hash, error_map)


def point_error(
    point_dir: Path,
    reference_dir: Path,
    errors_dir: Path,
    *,
    binary: PathLike | None = None,
    flip: bool = True,
) -> ImageErrorMetrics:
    """The error of ``point_dir/image.exr`` against ``reference_dir/image.exr`` (cached);
    without ``flip``, FLIP is left out (NaN) unless the cache has it."""
    kept = cached_point_error(point_dir, reference_dir, errors_dir, flip=flip)
    if kept is not None:
        return kept
    hash_, ref_hash = point_dir.name, reference_dir.name
    cache, error_map = _pair_files(point_dir, reference_dir, errors_dir)
    want_flip = flip and flip_unavailable() is None
    errors_dir.mkdir(parents=True, exist_ok=True)
    references = frame_images(reference_dir)
    images = frame_images(point_dir)
    if len(images) != len(references):
        raise ValueError(
            f"{point_dir} has {len(images)} frame image(s) and its reference {reference_dir} "
            f"{len(references)}: a point is compared with a reference of the same frames"
        )
    # Frame 0's comparison gives the error map.
    frames = [
        cached_compare(image, reference, error_map if k == 0 else None, errors_dir, binary=binary)
        for k, (image, reference) in enumerate(zip(images, references, strict=True))
    ]
    mse = sum(float(f["rmse"]) ** 2 for f in frames) / len(frames)
    flips = [
        cached_flip(i, r, errors_dir) if want_flip else math.nan
        for i, r in zip(images, references, strict=True)
    ]
    value = sum(flips) / len(flips)
    data = frames[0] if len(frames) == 1 else {"frames": frames}
    record = {
        "version": CACHE_VERSION,
        "hash": hash_,
        "reference": ref_hash,
        "frames": len(frames),
        "rmse": math.sqrt(mse),
        "psnr": frames[0].get("psnr") if len(frames) == 1 else _psnr(mse),
        "identical": all(bool(f.get("identical", False)) for f in frames),
        "flip": None if math.isnan(value) else value,
        "flip_mode": "LDR-FLIP, clipped sRGB, 67 ppd" if want_flip else None,
        "compare": data,
    }
    write_text_atomically(cache, json.dumps(record, indent=2) + "\n")
    return _from_cache(record, hash_, ref_hash, error_map)


def _psnr(mse: float) -> float | None:
    """10·log10(1/MSE), peak 1.0 (MODEL.md §8, image.psnr); None for identical images."""
    return None if mse == 0 else 10.0 * math.log10(1.0 / mse)


def _from_cache(
    data: dict[str, Any], hash_: str, ref_hash: str, error_map: Path
) -> ImageErrorMetrics:
    return ImageErrorMetrics(
        hash=hash_,
        reference=ref_hash,
        rmse=_number(data["rmse"]),
        psnr=_number(data.get("psnr")),
        identical=bool(data.get("identical")),
        flip=_number(data.get("flip")),
        error_map=error_map,
    )
