"""Running a study: its parts as sweeps, image errors against the references, tables, report.

``python -m blursim study FILE [--variant NAME] [--set KEY=VALUE ...] [--out DIR]``:

1. The study file is validated (study_spec.py) with the variant and --set applied.
2. Each part runs as a sweep (sweep_exec.run_sweep) into ``OUT/parts/<part>/``, whose
   ``points`` folder links to the study's shared ``OUT/points/``: a point two parts share (the
   same resolved config, so the same hash) runs once, and a rerun resumes where it stopped.
3. The study table ``OUT/table.parquet`` / ``table.csv`` (dataset.py) joins the parts' results
   with every point's resolved config, marks the references and adds each other point's image
   error against its reference (``blursim image compare``, maps in ``OUT/errors/``).
4. ``OUT/study.json`` records the study (parts, overrides, names, ratios, times); then
   report.build draws ``OUT/figures/``, writes ``OUT/headline.{csv,md}`` and the report.

A part whose points partly fail still gets its table and the report shows what finished; the
study exits with the sweeps' exit code (0 only if every point of every part finished).
"""

from __future__ import annotations

import json
import os
import shutil
import sys
import time
from collections.abc import Iterable
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any, TextIO

import pandas

from blursim import dataset, results, runner
from blursim.atomic import remove_leftovers, write_atomically, write_text_atomically
from blursim.binary import binary_path
from blursim.image_error import COMPARE_DIR, ERRORS_DIR, FLIP_DIR, flip_unavailable
from blursim.study_spec import Study, load_study
from blursim.sweep_exec import SweepResult, locked, run_sweep
from blursim.sweep_point import POINTS_DIR

PathLike = str | os.PathLike[str]
PARTS_DIR = "parts"
STUDY_COPY = "study.yaml"


@dataclass
class StudyResult:
    study: Study
    out_dir: Path
    sweeps: dict[str, SweepResult] = field(default_factory=dict)
    report: Any = None
    seconds: float = 0.0

    @property
    def exit_code(self) -> int:
        return combined_exit_code(s.exit_code for s in self.sweeps.values())


def combined_exit_code(codes: Iterable[int]) -> int:
    """The study's exit code from its parts': 0 if every part's is, else the one code the
    failing parts share, else 1."""
    failed = {c for c in codes if c != 0}
    if not failed:
        return 0
    return failed.pop() if len(failed) == 1 else 1


def load(
    path: PathLike,
    *,
    variant: str | None = None,
    sets: tuple[str, ...] = (),
    binary: PathLike | None = None,
) -> Study:
    """The study file validated against the simulator's config keys."""
    return load_study(path, runner.config_key_paths(binary=binary), variant=variant, sets=sets)


def _link_points(part_dir: Path) -> None:
    """``part_dir/points`` -> the study's shared ``points/`` folder."""
    part_dir.mkdir(parents=True, exist_ok=True)
    link = part_dir / POINTS_DIR
    target = Path("..") / ".." / POINTS_DIR
    if link.is_symlink() and os.readlink(link) == str(target):
        return
    if link.is_symlink() or link.is_file():
        link.unlink()
    elif link.is_dir():  # a part run as a plain sweep before: keep its points
        for entry in link.iterdir():
            dest = part_dir.parent.parent / POINTS_DIR / entry.name
            if not entry.name.startswith(".") and not dest.exists():
                dest.parent.mkdir(parents=True, exist_ok=True)
                os.replace(entry, dest)
        shutil.rmtree(link)
    link.symlink_to(target, target_is_directory=True)


def build_table(
    study: Study,
    out_dir: Path,
    *,
    jobs: int | None = None,
    binary: PathLike | None = None,
    stream: TextIO | None = None,
) -> pandas.DataFrame:
    """The study table from the parts' results tables (see dataset.py) and the image errors."""
    frames = []
    for part in study.parts:
        part_dir = out_dir / PARTS_DIR / part.name
        try:
            frame = results.load(part_dir)
        except FileNotFoundError:
            continue
        if frame.empty:
            continue
        frames.append(dataset.with_points(frame, part.name, POINTS_DIR, out_dir))
    if not frames:
        raise RuntimeError(f"no part of the study has finished points in {out_dir}")
    table = pandas.concat(frames, ignore_index=True, sort=False)
    say = (lambda m: print(f"{study.name}: {m}", file=stream)) if stream else None
    return dataset.add_errors(
        table,
        out_dir,
        study.reference,
        part_references={p.name: p.reference for p in study.parts if p.reference},
        parts_without_flip=[p.name for p in study.parts if not p.flip],
        jobs=jobs,
        binary=binary,
        progress=say,
    )


def _meta(study: Study, result: StudyResult, table: pandas.DataFrame) -> dict[str, Any]:
    notes = []
    problem = flip_unavailable()
    if problem:
        notes.append(problem)
    # A process that made n points (a shared rasterization) counts once: 1/n of its wall each.
    points = table.drop_duplicates("point.hash")
    seconds = (
        float(
            (
                points["provenance.wall_seconds"]
                / points.get("sim.runs_in_process", pandas.Series(1, index=points.index))
            ).sum()
        )
        if "provenance.wall_seconds" in table.columns
        else 0.0
    )
    return {
        "name": study.name,
        "description": study.description,
        "file": str(study.path),
        "variant": study.variant,
        "sets": study.sets,
        "variants": {
            n: {"description": v.description, "sets": v.sets} for n, v in study.variants.items()
        },
        "reference": study.reference,
        "names": list(study.point_names),
        "ratios": [list(r) for r in study.ratios],
        "parts": [
            {
                "name": p.name,
                "source": str(p.source),
                "overrides": p.overrides,
                "reference": p.reference,
                "flip": p.flip,
                "points": len(p.spec.expand()),
                "exit_code": result.sweeps[p.name].exit_code if p.name in result.sweeps else None,
            }
            for p in study.parts
        ],
        "notes": notes,
        "seconds": round(result.seconds, 3),
        "points_seconds": round(seconds, 3),
        "finished_utc": datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
    }


def _write_meta(out_dir: Path, meta: dict[str, Any]) -> None:
    """study.json, which the report reads (the second write adds the report's time)."""
    write_text_atomically(
        out_dir / dataset.STUDY_JSON, json.dumps(meta, indent=2, default=str) + "\n"
    )


def run_study(
    path: PathLike,
    *,
    out: PathLike | None = None,
    jobs: int | None = None,
    variant: str | None = None,
    sets: tuple[str, ...] = (),
    scheduler: str | None = None,
    dask_local: int | None = None,
    binary: PathLike | None = None,
    stream: TextIO | None = None,
    progress: bool = True,
    report: bool = True,
    timeout: float | None = None,
    strict: bool = False,
    image_compression: str = "none",
) -> StudyResult:
    """Run (or resume) a study; see the module docstring. Raises StudySpecError for an invalid
    study file (or --variant / --set) and SweepBusyError if the folder is in use."""
    from blursim import report as report_mod

    start = time.monotonic()
    stream = stream if stream is not None else sys.stderr
    exe = binary_path(binary).resolve()
    study = load(path, variant=variant, sets=sets, binary=exe)
    out_dir = Path(out if out is not None else study.default_out()).resolve()
    result = StudyResult(study, out_dir)
    with locked(out_dir):
        # what a kill cut off: a table or study.json, an error map or FLIP, a figure
        errors = out_dir / ERRORS_DIR
        for folder in (
            out_dir,
            errors,
            errors / FLIP_DIR,
            errors / COMPARE_DIR,
            out_dir / report_mod.FIGURES_DIR,
        ):
            remove_leftovers(folder)
        write_atomically(out_dir / STUDY_COPY, lambda tmp: shutil.copyfile(study.path, tmp))
        (out_dir / POINTS_DIR).mkdir(exist_ok=True)
        for part in study.parts:
            part_dir = out_dir / PARTS_DIR / part.name
            _link_points(part_dir)
            if progress:
                print(
                    f"{study.name}: part `{part.name}` ({part.source.name}, "
                    f"{len(part.spec.expand())} points)",
                    file=stream,
                )
            sweep = run_sweep(
                part.spec,
                out=part_dir,
                jobs=jobs,
                scheduler=scheduler,
                dask_local=dask_local,
                binary=exe,
                stream=stream,
                progress=progress,
                timeout=timeout,
                strict=strict,
                image_compression=image_compression,
            )
            result.sweeps[part.name] = sweep
            if sweep.interrupted:
                result.seconds = time.monotonic() - start
                return result
        table = build_table(
            study, out_dir, jobs=jobs, binary=exe, stream=stream if progress else None
        )
        dataset.write_table(table, out_dir)
        result.seconds = time.monotonic() - start
        meta = _meta(study, result, table)
        _write_meta(out_dir, meta)
        if report:
            result.report = report_mod.build(out_dir, jobs=jobs)
        result.seconds = time.monotonic() - start
        meta["seconds"] = round(result.seconds, 3)
        _write_meta(out_dir, meta)
    return result


def summary(result: StudyResult) -> str:
    from blursim import report as report_mod
    from blursim.sweep_exec import summary as sweep_summary

    lines = [sweep_summary(s) for s in result.sweeps.values()]
    lines.append(
        f"{result.study.name}: study finished in {result.seconds:.0f} s; output in {result.out_dir}"
    )
    if result.report is not None:
        lines.append(report_mod.summary(result.report))
    return "\n".join(lines)


def dry_run(
    path: PathLike,
    *,
    variant: str | None = None,
    sets: tuple[str, ...] = (),
    out: PathLike | None = None,
    jobs: int | None = None,
    binary: PathLike | None = None,
) -> tuple[str, int]:
    """A listing of every part's points (resolved, none run) and the exit code: each part's
    as ``sweep --dry-run`` gives it, combined as StudyResult.exit_code combines the sweeps'."""
    from blursim import sweep_exec

    exe = binary_path(binary).resolve()
    study = load(path, variant=variant, sets=sets, binary=exe)
    out_dir = Path(out if out is not None else study.default_out()).resolve()
    texts, codes = [], []
    for part in study.parts:
        text, code = sweep_exec.dry_run(
            part.spec, out=out_dir / PARTS_DIR / part.name, jobs=jobs, binary=exe
        )
        texts.append(f"part `{part.name}`:\n{text}")
        codes.append(code)
    return "\n\n".join(texts), combined_exit_code(codes)
