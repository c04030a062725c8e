"""The ``python -m blursim`` command line.

Each subcommand is a thin layer over the library (runner, summary) so that what a person runs
at the terminal and what a sweep calls are the same code. Exit codes follow the simulator's:
when blursim fails we exit with its code, so scripts can tell a bad config (2) from bad input
data (3) from a bug (1) through either command. Every error of the package (errors.AnalysisError)
is caught once, in main(), and printed as one message with its ``exit_status``; argparse uses 2
for usage errors, as blursim does.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from blursim import runner
from blursim.errors import EXIT_INTERNAL, EXIT_USAGE, AnalysisError
from blursim.overrides import parse_assignment
from blursim.summary import info_summary


def _assignment(text: str) -> str:
    """argparse type for --set: reject a malformed override before starting a process."""
    try:
        parse_assignment(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    return text


def _add_execution(p: argparse.ArgumentParser, *, out: str, dry_run: str) -> None:
    """What a sweep and a study both take: where the points run (--jobs, or --scheduler /
    --dask-local), --out, --dry-run and --no-progress (``out`` and ``dry_run``: their help)."""
    p.add_argument(
        "--jobs",
        "-j",
        type=_positive,
        metavar="N",
        help="points run at once by the local pool (default: the number of cores)",
    )
    where = p.add_mutually_exclusive_group()
    where.add_argument(
        "--scheduler",
        metavar="ADDR",
        help="run the points on a Dask cluster, e.g. tcp://host:8786 (workers "
        "must see the same paths, e.g. through a shared filesystem)",
    )
    where.add_argument(
        "--dask-local",
        type=_positive,
        metavar="N",
        help="start a Dask LocalCluster of N workers on this machine and run the points there",
    )
    p.add_argument("--out", metavar="DIR", help=out)
    p.add_argument("--dry-run", action="store_true", help=dry_run)
    p.add_argument("--no-progress", action="store_true", help="print only failures and the summary")
    p.add_argument(
        "--point-timeout",
        type=_seconds,
        metavar="SECONDS",
        help="kill a point still running after SECONDS and report it failed (default: none); "
        "running again re-runs it",
    )
    p.add_argument(
        "--strict",
        action="store_true",
        help="pass --strict to blursim: a point that sets a key with no effect fails (exit 2)",
    )
    p.add_argument(
        "--image-compression",
        choices=("none", "zip"),
        default="none",
        help="how the points store their rendered images (blursim run --image-compression; "
        "default: none, several times faster to write and to compare than zip, which makes them "
        "about a third smaller)",
    )


def _add_sets(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--set",
        dest="sets",
        metavar="KEY=VALUE",
        action="append",
        default=[],
        type=_assignment,
        help="override one config key (repeatable)",
    )


def cmd_info(args: argparse.Namespace) -> int:
    print(info_summary(runner.info()))
    return 0


def cmd_check(args: argparse.Namespace) -> int:
    resolved = runner.resolve_config(args.config, args.sets)
    sys.stdout.write(resolved.yaml if resolved.yaml.endswith("\n") else resolved.yaml + "\n")
    return 0


def cmd_run(args: argparse.Namespace) -> int:
    result = runner.run(args.config, args.sets, out=args.out)
    # The simulator's own messages (warnings, progress) are for the person running it.
    sys.stderr.write(result.stderr)
    sys.stdout.write(result.stdout)
    where = f" -> {result.out_dir}" if result.out_dir is not None else ""
    print(f"run finished in {result.wall_seconds:.2f} s{where}", file=sys.stderr)
    return 0


def _seconds(text: str) -> float:
    """argparse type for --point-timeout."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, found {text!r}") from None
    if not value > 0:
        raise argparse.ArgumentTypeError(f"must be more than 0 seconds, found {text}")
    return value


def _positive(text: str) -> int:
    """argparse type for counts of jobs and workers."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, found {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, found {value}")
    return value


def _execute(
    args: argparse.Namespace,
    dry_run: Callable[[], tuple[str, int]],
    run: Callable[[], Any],
    summary: Callable[[Any], str],
) -> int:
    """What a sweep and a study share: check where the points run, then list them
    (``--dry-run``) or run them and print the summary; exit with the run's code.

    The package's own errors (a bad sweep file: 2; the simulator's exit code; a busy folder: 1)
    go on to main(); a failure of the machine or of Dask is reported here as an internal one.
    """
    if args.jobs is not None and (args.scheduler or args.dask_local):
        print(
            "blursim: error: --jobs sizes the local pool; with Dask the cluster's workers decide",
            file=sys.stderr,
        )
        return EXIT_USAGE
    try:
        if args.dry_run:
            text, code = dry_run()
            print(text)
            return code
        result = run()
    except AnalysisError:
        raise  # main() reports it, with its exit status
    except (RuntimeError, OSError) as exc:
        print(f"blursim: error: {exc}", file=sys.stderr)
        return EXIT_INTERNAL
    print(summary(result), file=sys.stderr)
    return result.exit_code


def cmd_sweep(args: argparse.Namespace) -> int:
    # Imported here so that the other subcommands start without pandas and Dask.
    from blursim import sweep_exec

    return _execute(
        args,
        dry_run=lambda: sweep_exec.dry_run(
            args.file, out=args.out, jobs=args.jobs, strict=args.strict
        ),
        run=lambda: sweep_exec.run_sweep(
            args.file,
            out=args.out,
            jobs=args.jobs,
            scheduler=args.scheduler,
            dask_local=args.dask_local,
            progress=not args.no_progress,
            timeout=args.point_timeout,
            strict=args.strict,
            image_compression=args.image_compression,
        ),
        summary=sweep_exec.summary,
    )


def cmd_study(args: argparse.Namespace) -> int:
    from blursim import study

    return _execute(
        args,
        dry_run=lambda: study.dry_run(
            args.file, variant=args.variant, sets=tuple(args.sets), out=args.out, jobs=args.jobs
        ),
        run=lambda: study.run_study(
            args.file,
            out=args.out,
            jobs=args.jobs,
            variant=args.variant,
            sets=tuple(args.sets),
            scheduler=args.scheduler,
            dask_local=args.dask_local,
            progress=not args.no_progress,
            report=not args.no_report,
            timeout=args.point_timeout,
            strict=args.strict,
            image_compression=args.image_compression,
        ),
        summary=study.summary,
    )


def cmd_plot(args: argparse.Namespace) -> int:
    from blursim import dataset, plots

    ds = dataset.load(args.results)
    out = Path(args.out) if args.out else ds.root / "figures"
    results = plots.make_all(ds, out) if args.kind == "all" else [plots.make(args.kind, ds, out)]
    for result in results:
        kind = result.kind
        if result.skipped:
            print(f"{kind}: skipped: {result.skipped}", file=sys.stderr)
            continue
        for note in result.notes:
            print(f"{kind}: note: {note}", file=sys.stderr)
        print(f"{kind}: {', '.join(str(f) for f in result.files)}")
    return 0


def cmd_report(args: argparse.Namespace) -> int:
    from blursim import report

    rep = report.build(args.folder)
    print(report.summary(rep))
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m blursim",
        description="Analysis side of blursim: runs the simulator and reads its output files. "
        "The simulator is found via BLURSIM_BIN, then build/release/bin/blursim, "
        "then PATH.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)

    p = sub.add_parser(
        "info",
        help="list the simulator's config keys and statistics",
        description="Run `blursim info --json` and print its config keys and statistics as tables.",
    )
    p.set_defaults(func=cmd_info)

    p = sub.add_parser(
        "check",
        help="validate a config and print it fully resolved",
        description="Run `blursim config check` and print the resolved YAML.",
    )
    p.add_argument("config", metavar="CONFIG", help="config YAML file")
    _add_sets(p)
    p.set_defaults(func=cmd_check)

    p = sub.add_parser(
        "run",
        help="run one simulation",
        description="Run `blursim run CONFIG [--set k=v ...] [--out DIR]`.",
    )
    p.add_argument("config", metavar="CONFIG", help="config YAML file")
    _add_sets(p)
    p.add_argument("--out", metavar="DIR", help="output folder for stats, images and config")
    p.set_defaults(func=cmd_run)

    p = sub.add_parser(
        "sweep",
        help="run every point of a sweep file and tabulate the results",
        description="Expand a sweep file (configs/sweeps/*.yaml) into points and run one "
        "`blursim run` per point into OUT/points/<hash of the resolved config>/, "
        "skipping points already finished there (so running it again resumes), "
        "then write OUT/results.parquet and OUT/results.csv (one row per point) "
        "and OUT/sweep.json (every point's status). Exits 0 if every point "
        "finished, else the failed points' exit code (1 if they differ).",
    )
    p.add_argument("file", metavar="FILE", help="sweep YAML file")
    _add_execution(
        p,
        out="output folder (default: out/sweeps/<sweep name>)",
        dry_run="validate and resolve every point and list them, running nothing",
    )
    p.set_defaults(func=cmd_sweep)

    p = sub.add_parser(
        "study",
        help="run a study: its sweeps, image errors, headline table, figures, report",
        description="Run every part of a study file (configs/studies/*.yaml: a sweep file "
        "plus `reference`, `ratios`, `parts` and `variants`; README, "
        '"Studies") as a sweep into OUT/parts/<part>/ with the points shared in '
        "OUT/points/ (running it again resumes), compare every image with its "
        "scene's reference (`blursim image compare`, maps in OUT/errors/), and "
        "write OUT/table.parquet, OUT/headline.csv and .md, OUT/figures/ and "
        "OUT/report.html and .md.",
    )
    p.add_argument("file", metavar="FILE", help="study YAML file")
    p.add_argument(
        "--variant",
        metavar="NAME",
        help="apply one of the file's `variants` (e.g. quick) to every point",
    )
    _add_sets(p)
    _add_execution(
        p,
        out="output folder (default: out/studies/<name>[-<variant>])",
        dry_run="validate and resolve every point of every part, running nothing",
    )
    p.add_argument(
        "--no-report",
        action="store_true",
        help="stop after the study table (no figures, headline or report)",
    )
    p.set_defaults(func=cmd_study)

    from blursim.plots import CATALOG

    p = sub.add_parser(
        "plot",
        help="draw one kind of figure from a study or sweep folder",
        description="Draw a figure (PNG and PDF, plus the plotted numbers as CSV) from a "
        "study folder, a sweep folder or a results file. Kinds: "
        + "; ".join(f"{k}: {m.description}" for k, m in CATALOG.items())
        + " A kind the data cannot make is skipped with the reason (exit 0).",
    )
    p.add_argument(
        "kind",
        metavar="KIND",
        choices=[*CATALOG, "all"],
        help=f"one of {', '.join(CATALOG)}, or all",
    )
    p.add_argument(
        "results",
        metavar="RESULTS",
        help="study folder, sweep folder, or results.parquet / results.csv",
    )
    p.add_argument("--out", metavar="DIR", help="output folder (default: RESULTS/figures)")
    p.set_defaults(func=cmd_plot)

    p = sub.add_parser(
        "report",
        help="write report.html and report.md of a study (or sweep) folder",
        description="Draw every figure into FOLDER/figures/, write the headline table "
        "(headline.csv, headline_ratios.csv, headline.md) and FOLDER/report.html "
        "and report.md: the tables, every figure (linked) and the configs used.",
    )
    p.add_argument("folder", metavar="STUDY_DIR", help="a study (or sweep) output folder")
    p.set_defaults(func=cmd_report)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except AnalysisError as exc:  # every error of the package: its message, not a traceback
        print(f"blursim: error: {exc}", file=sys.stderr)
        return exc.exit_status
