"""Worker processes of a sweep: they never outlive the sweep, and Ctrl-C reaches only the sweep.

* :func:`WorkerStart` is the initializer of every process-pool worker: BLAS limited to one thread,
  SIGTERM ending it, SIGINT ignored (the parent handles Ctrl-C and stops the workers; a worker printing its own
  KeyboardInterrupt traceback would only garble the terminal), and a parent-death check — on
  Linux the kernel sends SIGKILL to the worker when the parent dies (``PR_SET_PDEATHSIG``), and
  on every system a watchdog thread ends the worker once the parent process is gone. So a sweep
  killed with SIGKILL leaves no worker running.
* :func:`StopWorkers` ends the workers of a pool at once (used on an interruption, where waiting
  for the running cases to finish would keep the interrupted sweep alive).
* :func:`IgnoringSigint` starts processes (e.g. a Dask LocalCluster) with SIGINT ignored, which
  they inherit.
"""

import os
import signal
import sys
import threading
from contextlib import contextmanager

from .blasthreads import LimitBlasThreads

__all__ = ["WorkerStart", "StopWorkers", "IgnoringSigint", "WATCH_INTERVAL_S"]

#: seconds between two looks of a worker's watchdog at its parent
WATCH_INTERVAL_S = 1.0
_PR_SET_PDEATHSIG = 1  # linux/prctl.h


def _ParentAlive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # exists, owned by someone else (pid reused): not our parent
        return False
    return True


def _Watch(parentPid, parentOfWorker):
    import time
    while True:
        time.sleep(WATCH_INTERVAL_S)
        # re-parented (the parent died) or the sweep's process gone: nothing will collect results
        if os.getppid() != parentOfWorker or not _ParentAlive(parentPid):
            os._exit(1)


def _DieWithParent():
    """Ask the Linux kernel to SIGKILL this process when its parent dies (no-op elsewhere)."""
    if not sys.platform.startswith("linux"):
        return
    try:
        import ctypes
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)
    except (OSError, AttributeError):
        pass  # the watchdog thread still ends the worker


def WorkerStart(parentPid):
    """Initializer of a sweep's pool worker (see the module docstring).

    Args:
        parentPid: process id of the sweep (the process that made the pool).
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # a forked worker inherits the parent's handlers; SIGTERM must end it, not raise in a case
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    LimitBlasThreads(1)
    _DieWithParent()
    if not _ParentAlive(parentPid):  # the parent died before the kernel watch was set
        os._exit(1)
    threading.Thread(target=_Watch, args=(parentPid, os.getppid()), daemon=True,
                     name="exurotor-parent-watch").start()


def StopWorkers(executor):
    """Cancel the pending cases of a ProcessPoolExecutor and end its workers now."""
    # ProcessPoolExecutor keeps its processes here (shutdown clears it); no public way to end
    # running tasks
    procs = list((getattr(executor, "_processes", None) or {}).values())
    executor.shutdown(wait=False, cancel_futures=True)
    for p in procs:
        try:
            p.terminate()
        except (OSError, ValueError, AttributeError):
            pass
    for p in procs:
        try:
            p.join(timeout=5.0)
            if p.is_alive():
                p.kill()
                p.join(timeout=5.0)
        except (OSError, ValueError, AttributeError, AssertionError):
            pass


@contextmanager
def IgnoringSigint():
    """SIGINT ignored inside (main thread only): processes started here inherit it."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)
