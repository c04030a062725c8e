"""The sweep's progress display: counts, the time-left estimate, and both output styles."""

from __future__ import annotations

import io

from blursim.sweep_point import DONE, FAILED, OK, Outcome
from blursim.sweep_progress import Progress, format_duration


class Clock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def test_durations_read_naturally() -> None:
    assert format_duration(4.2) == "4 s"
    assert format_duration(185) == "3m05s"
    assert format_duration(7620) == "2h07m"
    assert format_duration(-1) == "0 s"


def test_counts_and_eta_from_points_run_in_this_invocation() -> None:
    clock, out = Clock(), io.StringIO()
    bar = Progress(10, name="s", already_done=3, failed=1, stream=out, tty=False, clock=clock)
    assert bar.remaining == 6 and bar.eta_seconds() is None
    assert bar.status() == "3/10 done, 1 failed, 6 remaining, ETA --"
    clock.now += 4.0
    bar.finished(Outcome(0, "h0", OK, 0, seconds=2.0))
    clock.now += 4.0
    bar.finished(Outcome(1, "h1", OK, 0, seconds=2.0))
    # 8 s for 2 points run now, 4 points left: 16 s; the 3 finished before a resume cost nothing.
    assert bar.remaining == 4
    assert bar.eta_seconds() == 16.0
    lines = out.getvalue().splitlines()
    assert lines == [
        "s: 4/10 done, 1 failed, 5 remaining, ETA 20 s  (point 0 ok, 2.00 s)",
        "s: 5/10 done, 1 failed, 4 remaining, ETA 16 s  (point 1 ok, 2.00 s)",
    ]


def test_a_failure_is_shown_with_its_last_stderr_line() -> None:
    out = io.StringIO()
    bar = Progress(2, name="s", stream=out, tty=False, clock=Clock())
    bar.finished(
        Outcome(1, "h", FAILED, 3, "some context\nblursim: error: bad magic"), "scene=broken"
    )
    text = out.getvalue()
    assert "point 1 failed (bad input data): scene=broken\n    blursim: error: bad magic\n" in text
    assert "0/2 done, 1 failed, 1 remaining" in text


def test_points_found_done_are_counted_but_not_printed_in_logs() -> None:
    out = io.StringIO()
    bar = Progress(2, stream=out, tty=False, clock=Clock())
    bar.finished(Outcome(0, "h", DONE))
    assert bar.done == 1 and bar.ran == 0 and out.getvalue() == ""


def test_on_a_terminal_the_bar_is_redrawn_in_place() -> None:
    clock, out = Clock(), io.StringIO()
    bar = Progress(4, name="s", stream=out, tty=True, clock=clock)
    clock.now += 1
    bar.finished(Outcome(0, "h", OK, 0, seconds=1.0))
    assert out.getvalue().startswith("\r\x1b[2Ks [######------------------] 1/4 done")
    assert "\n" not in out.getvalue()
    bar.close()
    assert out.getvalue().endswith("\n")


def test_disabled_progress_prints_nothing() -> None:
    out = io.StringIO()
    bar = Progress(1, stream=out, tty=True, enabled=False)
    bar.finished(Outcome(0, "h", FAILED, 2, "x"))
    bar.close()
    assert out.getvalue() == "" and bar.failed == 1
