"""Parameter studies through any ``concurrent.futures.Executor`` (serial, process pool, Dask).

A *task* is a top-level (picklable) function ``task(params) -> dict`` that takes plain parameters
(numbers, strings, lists, dicts) and builds its own model inside: an Exudyn ``mbs`` with Python
user functions cannot be pickled, so nothing but plain data crosses a process boundary. It returns
a dict of scalars and arrays. :func:`RunSweep` runs one task over a list of cases and collects a
tidy :class:`SweepResult` (one array per parameter and per output). Built-in tasks are in
:mod:`exurotor.sweeps.tasks`.

* **Executors.** ``executor=None`` runs in-process, one case after the other. Any executor with
  ``submit`` returning ``concurrent.futures.Future`` objects works: ``ProcessPoolExecutor`` on one
  machine, ``distributed.Client(...).get_executor()`` on a Dask cluster.
* **Failures.** A case whose task raises is recorded with its error text (``status == 'failed'``);
  the other cases go on. Failed cases are not cached, so a re-run retries them.
* **Cache and resume.** With ``cacheDir``, every completed case is written (atomically) to one
  small JSON file named by a stable hash of the task name and the case parameters (plus the
  task's optional ``CacheToken(params)``, e.g. a hash of the model file). A study that was
  interrupted resumes where it stopped: cached cases are read back, not recomputed.
* **Checks first.** Cases must be plain data; if the task has a ``Check(params)`` attribute it is
  called for every case before any task starts, so bad input raises
  :class:`~exurotor.errors.InputError` up front.

The parts live in small modules of :mod:`exurotor.sweeps`: case generators in ``cases``, the
cache in ``cache``, :class:`SweepResult` in ``result``, the BLAS thread limit for workers in
``blasthreads``. TOML spec files and the ``exurotor sweep`` command are ``spec``; the user guide is
docs/sweeps.md.

No exudyn import here (tasks that need Exudyn import it inside the worker).
"""

import concurrent.futures as cf
import pickle
import traceback
from pathlib import Path

import numpy as np

from .blasthreads import BlasThreadLimit, LimitBlasThreads
from ..errors import InputError
from .cache import CaseKey, ReadCachedCase, TaskName, WriteCachedCase
from .cases import DISTRIBUTIONS, GridCases, MonteCarloCases, PlainData
from .result import SweepResult

# the engine's public names with those of its parts that a RunSweep caller uses
__all__ = ["RunSweep", "SweepResult", "GridCases", "MonteCarloCases", "CaseKey", "TaskName",
           "LimitBlasThreads", "BlasThreadLimit", "DISTRIBUTIONS"]


_POLL_S = 0.25  # s between two looks at the futures (keeps the sweep responsive to signals)


def _RunCase(task, params):
    """Run one case; never raises for an ordinary exception (returns ('failed', text))."""
    try:
        out = task(dict(params))
        if not isinstance(out, dict):
            raise TypeError(f"task returned {type(out).__name__}: must return a dict of outputs")
        for k in out:
            if not isinstance(k, str):
                raise TypeError(f"task returned output name {k!r}: names must be strings")
        return "ok", out
    except Exception as e:  # noqa: BLE001 - recorded, the sweep goes on
        tb = traceback.extract_tb(e.__traceback__)
        where = f" (at {Path(tb[-1].filename).name}:{tb[-1].lineno})" if tb else ""
        return "failed", f"{type(e).__name__}: {e}{where}"


def _CheckCases(task, cases):
    if not callable(task):
        raise InputError(f"task = {task!r}: must be a callable task(params) -> dict")
    if isinstance(cases, dict) or isinstance(cases, (str, bytes)):
        raise InputError("cases: must be a list of parameter dicts (e.g. from GridCases or MonteCarloCases)")
    try:
        cases = list(cases)
    except TypeError:
        raise InputError(f"cases = {cases!r}: must be a list of parameter dicts") from None
    if not cases:
        raise InputError("cases: is empty: a sweep needs at least one case")
    out = []
    for i, c in enumerate(cases):
        if not isinstance(c, dict):
            raise InputError(f"cases[{i}] = {c!r}: must be a dict of parameters")
        out.append(PlainData(c, f"cases[{i}]"))
    check = getattr(task, "Check", None)
    if callable(check):
        for c in out:
            check(c)  # raises InputError naming the parameter
    return out


def _CheckExecutor(executor, task):
    if not callable(getattr(executor, "submit", None)):
        raise InputError(f"executor = {executor!r}: must be a concurrent.futures.Executor "
                         "(with submit) or None for serial runs")
    try:
        pickle.dumps(task)
    except Exception as e:  # noqa: BLE001 - any pickling failure means the same to the user
        raise InputError(f"task = {TaskName(task)}: cannot be pickled ({type(e).__name__}: {e}); "
                         "use a top-level function of an importable module") from None


def _CacheFolder(cacheDir):
    """The cache folder as a Path (created), or None without a cache."""
    if cacheDir is None:
        return None
    cache = Path(cacheDir)
    if cache.exists() and not cache.is_dir():
        raise InputError(f"cacheDir = {str(cacheDir)!r}: exists and is not a folder")
    cache.mkdir(parents=True, exist_ok=True)
    return cache


def RunSweep(task, cases, executor=None, cacheDir=None, progress=True):
    """Run ``task`` on every case, through ``executor``; collect a :class:`SweepResult`.

    Args:
        task: top-level function ``task(params: dict) -> dict`` of scalars/arrays; it builds its own
            model from the plain parameters. Optional attributes: ``Check(params)`` (raise
            InputError for bad parameters; called for all cases before any task runs) and
            ``CacheToken(params) -> str`` (mixed into the cache key, e.g. a model-file hash).
        cases: list of parameter dicts (plain data), e.g. from :func:`GridCases`.
        executor: a ``concurrent.futures.Executor`` (ProcessPoolExecutor, Dask
            ``client.get_executor()``, ...) or None for serial in-process runs. It is used, not
            shut down.
        cacheDir: folder for one JSON file per completed case (created if missing), or None.
        progress: show a progress bar (exurotor.progress) as cases complete.

    Returns:
        SweepResult, cases in the given order.

    Raises:
        InputError: bad task, cases or parameters, before any task starts.
        KeyboardInterrupt: passed on after pending cases are cancelled; completed cases are in
            the cache, so running the same sweep again resumes.

    Example:
        >>> from exurotor.sweeps.tasks import SquareTask
        >>> r = RunSweep(SquareTask, GridCases({"x": [1.0, 2.0, 3.0]}), progress=False)
        >>> r.outputs["y"].tolist()
        [1.0, 4.0, 9.0]
    """
    cases = _CheckCases(task, cases)
    if executor is not None:
        _CheckExecutor(executor, task)
    cache = _CacheFolder(cacheDir)
    name = TaskName(task)
    tokenFn = getattr(task, "CacheToken", None)
    n = len(cases)
    results = [None] * n
    status = ["pending"] * n
    errors = [""] * n
    cached = np.zeros(n, dtype=bool)
    paths = [None] * n
    keys = [None] * n
    todo = []
    for i, c in enumerate(cases):
        if cache is not None:
            keys[i] = CaseKey(task, c, tokenFn(c) if callable(tokenFn) else "")
            paths[i] = cache / f"{keys[i]}.json"
            r = ReadCachedCase(paths[i], keys[i])
            if r is not None:
                results[i], status[i], cached[i] = r, "ok", True
                continue
        todo.append(i)

    from ..progress import Progress
    bar = Progress(total=n, desc=f"sweep {getattr(task, '__name__', name)}", enabled=None if progress else False)
    bar.update(n - len(todo))

    def Record(i, outcome):
        st, payload = outcome
        status[i] = st
        if st == "ok":
            results[i] = payload
            if cache is not None:
                try:
                    WriteCachedCase(paths[i], keys[i], name, cases[i], payload)
                except TypeError as e:  # an output that JSON cannot hold: record as failed
                    status[i] = "failed"
                    results[i] = None
                    errors[i] = f"TypeError: {e}"
        else:
            errors[i] = payload
        bar.update(1)

    outcomes = _Outcomes(task, cases, todo, executor)
    try:
        for i, outcome in outcomes:
            Record(i, outcome)
    finally:
        outcomes.close()  # an interruption here cancels the pending cases
        bar.close()
    return SweepResult(name, cases, results, status, errors, cached)


def _Outcomes(task, cases, todo, executor):
    """Yield (case index, outcome) as the ``todo`` cases complete (in order when serial).

    Pending cases are cancelled when this is interrupted (KeyboardInterrupt) or closed early.
    """
    if executor is None:
        for i in todo:
            yield i, _RunCase(task, cases[i])
        return
    futures = {executor.submit(_RunCase, task, cases[i]): i for i in todo}
    try:
        pending = set(futures)
        while pending:
            # short waits, not one long one: a signal may reach another thread, and the main
            # thread only runs its handler (Ctrl-C, SIGTERM) when it wakes up
            done, pending = cf.wait(pending, timeout=_POLL_S, return_when=cf.FIRST_COMPLETED)
            for f in sorted(done, key=futures.get):
                try:
                    outcome = f.result()
                except BaseException as e:  # worker died, pool broken, cancelled ...
                    if isinstance(e, KeyboardInterrupt):
                        raise
                    outcome = ("failed", f"executor: {type(e).__name__}: {e}")
                yield futures[f], outcome
    except BaseException:  # KeyboardInterrupt, or GeneratorExit from close()
        for f in futures:
            f.cancel()
        raise
