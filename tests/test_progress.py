"""Progress: bars on a terminal only; in a log, plain lines, none for short loops, one at the end."""

import io

import exurotor.progress as progress
from exurotor.progress import LOG_AFTER_S, LOG_EVERY_S, LogProgress, Progress


class _Clock:
    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t


def test_log_progress_writes_plain_throttled_lines():
    out, clock = io.StringIO(), _Clock()
    bar = LogProgress(range(100), desc="sweep", stream=out, clock=clock)
    for i, _ in enumerate(bar):
        clock.t = (i + 1) * 1.0  # one case per second
    lines = out.getvalue().splitlines()
    assert "\r" not in out.getvalue()
    # one line per LOG_EVERY_S (30 s: at 30, 60, 90 s) and the closing line
    assert LOG_AFTER_S < LOG_EVERY_S == 30.0
    assert lines == ["sweep: 30/100 (30%), 30 s, about 70 s left", "sweep: 60/100 (60%), 60 s, about 40 s left",
                     "sweep: 90/100 (90%), 1.5 min, about 10 s left", "sweep: done, 100 in 1.7 min"]


def test_short_loops_say_nothing_in_a_log():
    out, clock = io.StringIO(), _Clock()
    bar = LogProgress(desc="inner", total=10, stream=out, clock=clock)
    for _ in range(10):
        clock.t += 0.1
        bar.update(1)
    bar.close()
    assert out.getvalue() == ""


def test_no_bar_when_stderr_is_not_a_terminal(monkeypatch):
    monkeypatch.delenv("EXUROTOR_NO_PROGRESS", raising=False)
    monkeypatch.setattr(progress.sys, "stderr", io.StringIO())
    assert isinstance(Progress(range(3), desc="x"), LogProgress)
    monkeypatch.setenv("EXUROTOR_NO_PROGRESS", "1")
    assert list(Progress(range(3), desc="x")) == [0, 1, 2]
