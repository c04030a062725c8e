"""The ``python -m blursim`` command line.

Each subcommand is a thin layer over the library (runner, summary) so that what a person runs
at the terminal and what a sweep calls are the same code. Exit codes follow the simulator's:
when blursim fails we exit with its code, so scripts can tell a bad config (2) from bad input
data (3) from a bug (1) through either command.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from blursim import runner
from blursim.binary import BinaryNotFoundError
from blursim.errors import BlursimError
from blursim.overrides import parse_assignment
from blursim.summary import info_summary

# Our own failures (no binary, a broken output contract) are internal errors in the
# simulator's scheme; argparse uses 2 for usage errors, as blursim does.
EXIT_INTERNAL = 1


def _assignment(text: str) -> str:
    """argparse type for --set: reject a malformed override before starting a process."""
    try:
        parse_assignment(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    return text


def _add_sets(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--set", dest="sets", metavar="KEY=VALUE", action="append", default=[],
                        type=_assignment, help="override one config key (repeatable)")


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


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m blursim",
        description="Analysis side of blursim: runs the simulator and reads its output files. "
                    "The simulator is found via BLURSIM_BIN, then build/release/bin/blursim, "
                    "then PATH.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)

    p = sub.add_parser("info", help="list the simulator's config keys and statistics",
                       description="Run `blursim info --json` and print its config keys and "
                                   "statistics as tables.")
    p.set_defaults(func=cmd_info)

    p = sub.add_parser("check", help="validate a config and print it fully resolved",
                       description="Run `blursim config check` and print the resolved YAML.")
    p.add_argument("config", metavar="CONFIG", help="config YAML file")
    _add_sets(p)
    p.set_defaults(func=cmd_check)

    p = sub.add_parser("run", help="run one simulation",
                       description="Run `blursim run CONFIG [--set k=v ...] [--out DIR]`.")
    p.add_argument("config", metavar="CONFIG", help="config YAML file")
    _add_sets(p)
    p.add_argument("--out", metavar="DIR", help="output folder for stats, images and config")
    p.set_defaults(func=cmd_run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except BinaryNotFoundError as exc:
        print(f"blursim: error: {exc}", file=sys.stderr)
        return EXIT_INTERNAL
    except BlursimError as exc:
        print(f"blursim: error: {exc}", file=sys.stderr)
        code = exc.exit_code
        return code if code is not None and code > 0 else EXIT_INTERNAL
