"""Wall-time helpers shared by the benchmark scripts.

The scripts run from the checkout (``python benchmarks/bench_x.py``); Python puts the script's folder
on ``sys.path``, so they import this module as ``from timing import BestOf``. It imports only the
standard library, so importing it does not load numpy before a script has set its BLAS thread variables.

Example:
    >>> seconds, value = BestOf(lambda: sum(range(1000)), repeat=3)
    >>> value, seconds > 0
    (499500, True)
"""

import os
import time

__all__ = ["QuietEnvironment", "Timings", "BestOf", "NumpyReference"]


def QuietEnvironment(oneBlasThread=True):
    """Set (unless already set) the environment of a benchmark run: no Exudyn window or user settings,
    no progress bars and, by default, one BLAS/OpenMP thread. Call it before numpy or exudyn is imported.
    """
    names = ["EXUDYN_SUPPRESS_UI_WINDOW_OPEN", "EXUDYN_NO_USER_SETTINGS", "EXUROTOR_NO_PROGRESS"]
    if oneBlasThread:
        names += ["OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"]
    for name in names:
        os.environ.setdefault(name, "1")


def Timings(function, repeat):
    """Wall times (s) of ``repeat`` calls of ``function()`` and the last call's result.

    Args:
        function: callable without arguments.
        repeat: number of calls, >= 1.

    Returns:
        (list of seconds per call, result of the last call).
    """
    if isinstance(repeat, bool) or not isinstance(repeat, int) or repeat < 1:
        raise ValueError(f"Timings: repeat = {repeat!r}: must be an integer >= 1")
    times, result = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - t)
    return times, result


def BestOf(function, repeat):
    """Best (minimum) wall time (s) of ``repeat`` calls of ``function()`` and the last call's result.

    The minimum is the run least disturbed by the other load on the machine.
    """
    times, result = Timings(function, repeat)
    return min(times), result


def NumpyReference():
    """CPU ms of a fixed numpy workload (100 solves of one 200 x 200 system), best of 5: a machine
    speed reference printed next to a benchmark's figures (set the BLAS thread count first)."""
    import numpy as np
    rng = np.random.default_rng(1)
    A = rng.standard_normal((200, 200)) + 200 * np.eye(200)
    b = rng.standard_normal(200)
    best = float("inf")
    for _ in range(5):
        c = time.process_time()
        for _ in range(100):
            np.linalg.solve(A, b)
        best = min(best, time.process_time() - c)
    return 1e3 * best
