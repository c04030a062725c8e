"""The package's errors: their common root, and those raised when the ``blursim`` command fails
or breaks its output contract.

Every error the package raises derives from AnalysisError, so ``python -m blursim`` (and any
caller) can catch them all in one place; each keeps the builtin base its callers already catch
(a bad file is a ValueError, a missing binary a FileNotFoundError) as a second base.

The simulator reports what went wrong through its exit code (models/common/errors.hpp) and a message
on stderr. We keep both on the exception so callers (sweeps, the CLI) can decide by code whether
a failure is the user's config, bad input data, or a simulator bug, without parsing the text.
"""

from __future__ import annotations

import signal
from collections.abc import Sequence

# The exit codes of the blursim command, as documented by `blursim --help`.
EXIT_MEANINGS: dict[int, str] = {
    0: "ok",
    1: "internal error",
    2: "usage or configuration error",
    3: "bad input data",
}

# How much of stderr an error message carries: enough for the simulator's own error line and a
# little context, not a whole log.
STDERR_TAIL_LINES = 20

# What `python -m blursim` exits with, in the simulator's scheme: 1 for the package's own
# failures (no binary, a broken output contract, a busy folder), 2 for a usage error (argparse,
# a bad sweep or study file, a folder that holds no results), as blursim does.
EXIT_INTERNAL = 1
EXIT_USAGE = 2


class AnalysisError(Exception):
    """The root of every error this package raises.

    ``exit_status`` is what ``python -m blursim`` exits with when the error reaches it: 1 (an
    internal error) unless a subclass says otherwise.
    """

    exit_status = EXIT_INTERNAL


def exit_meaning(code: int | None) -> str:
    """The meaning of a blursim exit code, including codes the contract does not define."""
    if code is None:
        return "did not finish"
    if code < 0:
        try:
            return f"killed by signal {-code} ({signal.Signals(-code).name})"
        except ValueError:
            return f"killed by signal {-code}"
    return EXIT_MEANINGS.get(code, "unknown exit code")


def stderr_tail(stderr: str, lines: int = STDERR_TAIL_LINES) -> str:
    """The last few non-empty lines of stderr, where the simulator writes its error."""
    kept = [line for line in stderr.splitlines() if line.strip()]
    return "\n".join(kept[-lines:])


def format_command(args: Sequence[str]) -> str:
    """A command line for messages, with the binary shortened to its name."""
    if not args:
        return ""
    return " ".join(["blursim", *args[1:]])


class BlursimError(AnalysisError, RuntimeError):
    """The blursim command exited with a non-zero code.

    Attributes: ``exit_code`` (None if it never finished), ``meaning`` (from EXIT_MEANINGS),
    ``stderr`` (all of it), ``stderr_tail`` (what the message shows) and ``command``. The
    command line passes the simulator's exit code on, so scripts see the same code either way.
    """

    @property
    def exit_status(self) -> int:
        code = self.exit_code
        return code if code is not None and code > 0 else EXIT_INTERNAL

    def __init__(
        self, command: Sequence[str], exit_code: int | None, stderr: str, detail: str | None = None
    ) -> None:
        self.command = list(command)
        self.exit_code = exit_code
        self.meaning = exit_meaning(exit_code)
        self.stderr = stderr
        self.stderr_tail = stderr_tail(stderr)
        head = detail or f"exit code {exit_code} ({self.meaning})"
        message = f"`{format_command(self.command)}` failed: {head}"
        if self.stderr_tail:
            message += "\n" + self.stderr_tail
        super().__init__(message)


class BlursimTimeoutError(BlursimError):
    """The blursim command ran longer than the caller allowed and was killed."""

    def __init__(self, command: Sequence[str], timeout: float, stderr: str) -> None:
        self.timeout = timeout
        super().__init__(command, None, stderr, detail=f"timed out after {timeout:g} s")


class ProtocolError(BlursimError):
    """blursim exited 0 but its machine-readable output is not what the contract says.

    This is a bug on one side of the interface, never the user's config, so it names the
    command and shows the start of what came back.
    """

    def __init__(self, command: Sequence[str], problem: str, output: str) -> None:
        shown = output if len(output) <= 400 else output[:400] + "..."
        super().__init__(command, 0, "", detail=f"{problem}; output was: {shown!r}")
