"""The sweep's progress display: points done, failed and remaining, and the time left.

On a terminal it is one bar redrawn in place; elsewhere (a log file, CI, a batch job) it is one
line per finished point, so a log shows what happened in order. The time left is measured from
the points run in this invocation (points finished before a resume cost nothing), as elapsed
time per point times the points remaining, which accounts for however many run at once.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from typing import TextIO

from blursim.sweep_point import DONE, FAILED, Outcome

BAR_WIDTH = 24
MIN_REDRAW_SECONDS = 0.1


def format_duration(seconds: float) -> str:
    """``45 s``, ``3m05s``, ``2h07m``."""
    seconds = max(0.0, seconds)
    if seconds < 60:
        return f"{seconds:.0f} s"
    minutes, secs = divmod(round(seconds), 60)
    if minutes < 60:
        return f"{minutes}m{secs:02d}s"
    hours, minutes = divmod(minutes, 60)
    return f"{hours}h{minutes:02d}m"


class Progress:
    """Counts finished points and shows them on ``stream``."""

    def __init__(
        self,
        total: int,
        *,
        name: str = "sweep",
        already_done: int = 0,
        failed: int = 0,
        stream: TextIO | None = None,
        tty: bool | None = None,
        clock: Callable[[], float] = time.monotonic,
        enabled: bool = True,
    ) -> None:
        self.total = total
        self.name = name
        self.done = already_done
        self.failed = failed
        self.ran = 0
        self.stream = stream if stream is not None else sys.stderr
        self.tty = self.stream.isatty() if tty is None else tty
        self.clock = clock
        self.enabled = enabled
        self.start = clock()
        self._last_draw = float("-inf")
        self._drawn = False

    @property
    def remaining(self) -> int:
        return self.total - self.done - self.failed

    def eta_seconds(self) -> float | None:
        """Estimated seconds until the last point finishes; None before any point ran."""
        if self.ran == 0:
            return None
        return (self.clock() - self.start) / self.ran * self.remaining

    def status(self) -> str:
        eta = self.eta_seconds()
        left = "--" if eta is None else format_duration(eta)
        return (
            f"{self.done}/{self.total} done, {self.failed} failed, "
            f"{self.remaining} remaining, ETA {left}"
        )

    def bar(self) -> str:
        filled = int(BAR_WIDTH * (self.done + self.failed) / self.total) if self.total else 0
        return "[" + "#" * filled + "-" * (BAR_WIDTH - filled) + "]"

    def finished(self, outcome: Outcome, label: str = "") -> None:
        """Count one point's outcome and show it."""
        if outcome.status == FAILED:
            self.failed += 1
        else:
            self.done += 1
        if outcome.status != DONE:
            self.ran += 1
        if not self.enabled:
            return
        if outcome.status == FAILED:
            last = outcome.stderr_tail.splitlines()[-1:] or [""]
            self._print(
                f"{self.name}: point {outcome.index} failed ({outcome.meaning}): "
                f"{label}\n    {last[0]}"
            )
        if self.tty:
            self.draw()
        elif outcome.status != DONE:
            self._print(
                f"{self.name}: {self.status()}  (point {outcome.index} "
                f"{outcome.status}, {outcome.seconds:.2f} s)"
            )

    def draw(self, force: bool = False) -> None:
        """Redraw the bar in place (terminals only), at most every MIN_REDRAW_SECONDS."""
        if not (self.enabled and self.tty):
            return
        now = self.clock()
        if not force and now - self._last_draw < MIN_REDRAW_SECONDS and self.remaining:
            return
        self._last_draw = now
        self.stream.write(f"\r\x1b[2K{self.name} {self.bar()} {self.status()}")
        self.stream.flush()
        self._drawn = True

    def _print(self, line: str) -> None:
        if self.tty and self._drawn:
            self.stream.write("\r\x1b[2K")
            self._drawn = False
        self.stream.write(line + "\n")
        self.stream.flush()

    def close(self) -> None:
        """End the bar's line so later output starts on a fresh one."""
        if self.enabled and self.tty:
            self.draw(force=True)
            self.stream.write("\n")
            self.stream.flush()
            self._drawn = False
