"""Progress display for long runs.

On a terminal (stderr is a TTY) a tqdm bar; in a log (stderr redirected to a file or a CI log)
plain one-line messages instead, because bars written to a file become a garbage of carriage
returns, and nested bars interleave. A log line is written only for a loop that runs longer than
:data:`LOG_AFTER_S` seconds, at most every :data:`LOG_EVERY_S` seconds, and once at the end::

    sweep LogDecTask: 12/64 (19%), 31 s, about 2.2 min left
    sweep LogDecTask: done, 64 in 2.8 min

Silent when disabled (``EXUROTOR_NO_PROGRESS`` set, or ``enabled=False``).
"""

import os
import sys
import time

__all__ = ["Progress", "ProgressEnabled", "LogProgress", "LOG_AFTER_S", "LOG_EVERY_S"]

#: a loop shorter than this (s) writes no log lines at all (inner loops stay quiet)
LOG_AFTER_S = 5.0
#: seconds between two log lines of one loop
LOG_EVERY_S = 30.0


def ProgressEnabled():
    """Progress is shown unless EXUROTOR_NO_PROGRESS is set."""
    return not os.environ.get("EXUROTOR_NO_PROGRESS")


def _IsTerminal(stream):
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):  # closed or replaced streams
        return False


def _Duration(seconds):
    if seconds < 90.0:
        return f"{seconds:.0f} s"
    if seconds < 5400.0:
        return f"{seconds / 60.0:.1f} min"
    return f"{seconds / 3600.0:.1f} h"


class LogProgress:
    """Plain-text progress for logs: the tqdm subset used here (iteration, update, close).

    Args:
        iterable: what to iterate over (or None with ``total`` and :meth:`update`).
        desc: label at the start of each line.
        total: number of items (default ``len(iterable)`` when it has one).
        stream: where the lines go (default stderr).
        clock: time source (s), for tests.
    """

    def __init__(self, iterable=None, desc="", total=None, stream=None, clock=time.monotonic):
        self.iterable = iterable
        self.desc = desc or "progress"
        if total is None and iterable is not None and hasattr(iterable, "__len__"):
            total = len(iterable)
        self.total = total
        self.n = 0
        self.stream = stream if stream is not None else sys.stderr
        self.clock = clock
        self.start = clock()
        self.lastLine = self.start
        self.closed = False

    def __iter__(self):
        try:
            for item in self.iterable:
                yield item
                self.update(1)
        finally:
            self.close()

    def __len__(self):
        return self.total or 0

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _Write(self, text):
        try:
            print(f"{self.desc}: {text}", file=self.stream, flush=True)
        except (OSError, ValueError):  # a closed log is no reason to stop the computation
            pass

    def update(self, n=1):
        """Count ``n`` more items done; write a line if one is due."""
        self.n += n
        now = self.clock()
        if now - self.start < LOG_AFTER_S or now - self.lastLine < LOG_EVERY_S:
            return
        self.lastLine = now
        elapsed = now - self.start
        if self.total:
            frac = self.n / self.total
            left = f", about {_Duration(elapsed * (1.0 - frac) / frac)} left" if 0 < frac < 1 else ""
            self._Write(f"{self.n}/{self.total} ({100.0 * frac:.0f}%), {_Duration(elapsed)}{left}")
        else:
            self._Write(f"{self.n} done, {_Duration(elapsed)}")

    def set_postfix(self, *args, **kw):
        """Accepted for tqdm compatibility; logs do not show postfixes."""

    def close(self):
        """Write the closing line (only for a loop that ran longer than LOG_AFTER_S)."""
        if self.closed:
            return
        self.closed = True
        elapsed = self.clock() - self.start
        if elapsed >= LOG_AFTER_S:
            self._Write(f"done, {self.n} in {_Duration(elapsed)}")


def Progress(iterable=None, desc="", total=None, enabled=None, **kw):
    """Progress over an iterable: a tqdm bar on a terminal, plain log lines otherwise.

    Args:
        iterable: what to iterate over.
        desc: label shown before the bar.
        total: number of items, if ``iterable`` has no len().
        enabled: force on/off; default from :func:`ProgressEnabled`.
        **kw: further ``tqdm`` arguments (terminal only).

    Returns:
        an object to iterate over, or to call ``update(n)`` and ``close()`` on.

    Example:
        >>> [x for x in Progress(range(3), desc="cases", enabled=False)]
        [0, 1, 2]
    """
    if enabled is None:
        enabled = ProgressEnabled()
    if enabled and not _IsTerminal(sys.stderr):
        return LogProgress(iterable, desc=desc, total=total)
    from tqdm.auto import tqdm
    return tqdm(iterable, desc=desc, total=total, disable=not enabled, file=sys.stderr,
                leave=False, dynamic_ncols=True, **kw)
