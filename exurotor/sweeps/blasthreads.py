"""Limit the BLAS/LAPACK thread pools of this process (OpenBLAS, MKL).

A parameter study runs one case per core; BLAS threads on top of that oversubscribe the cores and
can make small eigen-problems many times slower on a busy machine. :func:`LimitBlasThreads` is a
worker initializer, :func:`BlasThreadLimit` a context manager for the parent process.
"""

import os
from contextlib import contextmanager

from ..checks import CheckInteger

__all__ = ["LimitBlasThreads", "BlasThreadLimit"]

_BLAS_SETTERS = ("openblas_set_num_threads", "scipy_openblas_set_num_threads64_",
                 "scipy_openblas_set_num_threads", "openblas_set_num_threads64_", "MKL_Set_Num_Threads")
_BLAS_ENV = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


def _BlasLibraries():
    """(setter, getter) ctypes functions of the OpenBLAS/MKL libraries loaded in this process."""
    import ctypes
    import numpy  # noqa: F401  - make sure the libraries are loaded before looking
    import scipy.linalg  # noqa: F401
    try:
        with open("/proc/self/maps", encoding="utf-8", errors="replace") as f:
            names = {ln.split()[-1] for ln in f if ".so" in ln}
    except OSError:  # not Linux: nothing found, nothing limited
        return []
    out = []
    for path in sorted(p for p in names if any(t in p.lower() for t in ("openblas", "mkl_rt"))):
        try:
            lib = ctypes.CDLL(path)
        except OSError:
            continue
        for sym in _BLAS_SETTERS:
            setter = getattr(lib, sym, None)
            if setter is not None:
                getter = getattr(lib, sym.replace("_set_", "_get_").replace("_Set_", "_Get_"), None)
                out.append((setter, getter))
                break
    return out


def LimitBlasThreads(n=1):
    """Limit the BLAS/LAPACK thread pools of this process to ``n`` threads (worker initializer).

    Use it as ``ProcessPoolExecutor(workers, initializer=LimitBlasThreads)``
    (:func:`exurotor.sweeps.spec.MakeExecutor` does; Dask workers already start with
    ``OPENBLAS_NUM_THREADS=1``). Acts on the OpenBLAS/MKL libraries that numpy and scipy loaded
    (found in /proc/self/maps, Linux; elsewhere it does nothing) and sets the usual environment
    variables for child processes.

    Args:
        n: number of threads, integer >= 1.

    Returns:
        dict with the previous state, for :func:`BlasThreadLimit` to restore.

    Example:
        >>> from concurrent.futures import ProcessPoolExecutor
        >>> with ProcessPoolExecutor(2, initializer=LimitBlasThreads) as ex:
        ...     ex.submit(sum, [1, 2]).result()
        3
    """
    n = CheckInteger("n", n, low=1, where="LimitBlasThreads")
    old = {"env": {v: os.environ.get(v) for v in _BLAS_ENV}, "libs": []}
    for v in _BLAS_ENV:
        os.environ[v] = str(n)
    import ctypes
    for setter, getter in _BlasLibraries():
        old["libs"].append((setter, getter() if getter is not None else None))
        setter(ctypes.c_int(n))
    return old


@contextmanager
def BlasThreadLimit(n=1):
    """Context manager: BLAS/LAPACK limited to ``n`` threads inside, restored on exit.

    Results of LAPACK routines may differ in the last bits between thread counts; a serial
    reference run inside ``BlasThreadLimit(1)`` matches single-threaded workers bit for bit.

    Args:
        n: number of threads, integer >= 1.

    Example:
        >>> with BlasThreadLimit(1):
        ...     pass
    """
    import ctypes
    old = LimitBlasThreads(n)
    try:
        yield
    finally:
        for setter, count in old["libs"]:
            if count is not None:
                setter(ctypes.c_int(int(count)))
        for v, val in old["env"].items():
            if val is None:
                os.environ.pop(v, None)
            else:
                os.environ[v] = val
