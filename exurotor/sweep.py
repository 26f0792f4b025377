"""Parameter studies through any ``concurrent.futures.Executor`` (serial, process pool, Dask).

A *task* is a top-level (picklable) function ``task(params) -> dict`` that takes plain parameters
(numbers, strings, lists, dicts) and builds its own model inside: an Exudyn ``mbs`` with Python
user functions cannot be pickled, so nothing but plain data crosses a process boundary. It returns
a dict of scalars and arrays. :func:`RunSweep` runs one task over a list of cases and collects a
tidy :class:`SweepResult` (one array per parameter and per output). Built-in tasks are in
:mod:`exurotor.sweeptasks`.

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

Spec files (TOML) describe a whole study for the command line (``exurotor sweep SPEC.toml``)::

    [sweep]
    task = "logdec"                      # campbell | unbalance | logdec | "package.module:Function"
    model = "../models/rotor.toml"       # relative to the spec file; becomes parameters.model
    output = "sweep.csv"                 # relative to the spec file
    cache = "sweep_cache"                # optional cache folder
    [executor]
    kind = "processes"                   # serial | processes | dask
    workers = 2                          # processes: pool size; dask "local": number of workers
    address = "local"                    # dask only: "local" (LocalCluster) or "tcp://host:8786"
    [parameters]                         # fixed parameters of every case
    rpm = [0.0, 20000.0, 41]
    [grid]                               # full factorial, each entry a list (first key slowest)
    "bearing.kxx" = [1e7, 2e7]
    [montecarlo]                         # n samples per grid point, reproducible with seed
    n = 100
    seed = 1
    [montecarlo.distributions]
    "bearing.cxxFactor" = { kind = "lognormal", median = 1.0, sigma = 0.2 }

No exudyn import here (tasks that need Exudyn import it inside the worker).
"""

import csv
import concurrent.futures as cf
import hashlib
import importlib
import io
import itertools
import os
import json
import math
import pickle
import tomllib
import traceback
import zlib
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .checks import CheckChoice, CheckFinite, CheckInteger, CheckNonNegative, CheckPositive
from .errors import InputError, ModelFileError
from .io import WriteTextAtomic

__all__ = ["RunSweep", "SweepResult", "GridCases", "MonteCarloCases", "CaseKey", "TaskName",
           "SweepSpec", "LoadSweepSpec", "MakeExecutor", "SweepMain", "LimitBlasThreads", "BlasThreadLimit",
           "DISTRIBUTIONS",
           "EXECUTOR_KINDS"]

#: distribution kinds of :func:`MonteCarloCases` and their required keys
DISTRIBUTIONS = {"normal": ("mean", "std"), "uniform": ("low", "high"), "lognormal": ("median", "sigma")}

#: executor kinds of a spec file
EXECUTOR_KINDS = ("serial", "processes", "dask")

_CACHE_VERSION = 1


# --------------------------------------------------------------------------- plain data
def _Plain(value, where):
    """Canonical plain-data copy of a parameter value (numpy -> Python); InputError otherwise."""
    if isinstance(value, (bool, str)) or value is None:
        return value
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        v = float(value)
        if not math.isfinite(v):
            raise InputError(f"{where} = {value!r}: must be finite")
        return v
    if isinstance(value, np.ndarray):
        return [_Plain(v, f"{where}[{i}]") for i, v in enumerate(value.tolist())]
    if isinstance(value, (list, tuple)):
        return [_Plain(v, f"{where}[{i}]") for i, v in enumerate(value)]
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            if not isinstance(k, str):
                raise InputError(f"{where}: key {k!r}: parameter names must be strings")
            out[k] = _Plain(v, f"{where}[{k!r}]")
        return out
    raise InputError(f"{where} = {value!r}: must be plain data (number, string, bool, list, dict); "
                     "build models inside the task from plain parameters")


def TaskName(task):
    """Stable name ``module.qualname`` of a task function (used in cache keys and results)."""
    mod = getattr(task, "__module__", None) or "?"
    qual = getattr(task, "__qualname__", None) or getattr(task, "__name__", None) or repr(task)
    return f"{mod}.{qual}"


def CaseKey(task, params, token=""):
    """Stable hex hash (sha256, 24 digits) of task name, plain parameters and an optional token.

    Example:
        >>> CaseKey(len, {"a": 1.0}) == CaseKey(len, {"a": 1.0})
        True
    """
    blob = json.dumps({"task": TaskName(task), "params": _Plain(params, "params"), "token": str(token),
                       "version": _CACHE_VERSION}, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(blob.encode("utf-8")).hexdigest()[:24]


def _Encode(v):
    """Result value -> JSON with exact round trip (floats by repr; arrays tagged with dtype)."""
    if isinstance(v, np.ndarray):
        if v.dtype.kind == "c":
            return {"__ndarray__": v.real.tolist(), "imag": v.imag.tolist(), "dtype": str(v.dtype)}
        if v.dtype.kind in "biufU":
            return {"__ndarray__": v.tolist(), "dtype": str(v.dtype)}
        return {"__ndarray__": [_Encode(x) for x in v.tolist()], "dtype": "object"}
    if isinstance(v, np.generic):
        return _Encode(v.item())
    if isinstance(v, complex):
        return {"__complex__": [v.real, v.imag]}
    if isinstance(v, dict):
        return {"__dict__": {str(k): _Encode(x) for k, x in v.items()}}
    if isinstance(v, (list, tuple)):
        return [_Encode(x) for x in v]
    if v is None or isinstance(v, (bool, int, float, str)):
        return v
    raise TypeError(f"result value {v!r} of type {type(v).__name__} cannot be stored "
                    "(use numbers, strings, bools, lists or numpy arrays)")


def _Decode(v):
    if isinstance(v, dict):
        if "__ndarray__" in v:
            if v["dtype"] == "object":
                return np.array([_Decode(x) for x in v["__ndarray__"]], dtype=object)
            a = np.array(v["__ndarray__"], dtype=np.dtype(v["dtype"]).type(0).real.dtype
                         if "imag" in v else v["dtype"])
            if "imag" in v:
                a = a + 1j * np.array(v["imag"], dtype=a.dtype)
                a = a.astype(v["dtype"])
            return a
        if "__complex__" in v:
            return complex(*v["__complex__"])
        if "__dict__" in v:
            return {k: _Decode(x) for k, x in v["__dict__"].items()}
    if isinstance(v, list):
        return [_Decode(x) for x in v]
    return v


def _ReadCache(path, key):
    try:
        with open(path, "r", encoding="utf-8") as f:
            d = json.load(f)
        if d.get("key") != key or d.get("version") != _CACHE_VERSION:
            return None
        return {k: _Decode(v) for k, v in d["result"].items()}
    except (OSError, ValueError, KeyError, TypeError):
        return None  # missing or damaged file: recompute that case


def _WriteCache(path, key, taskName, params, result):
    d = {"version": _CACHE_VERSION, "key": key, "task": taskName, "params": params,
         "result": {k: _Encode(v) for k, v in result.items()}}
    WriteTextAtomic(path, json.dumps(d, allow_nan=True) + "\n")


# --------------------------------------------------------------------------- running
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

    A sweep runs one case per core; BLAS threads on top of that oversubscribe the cores and can make
    small eigen-problems many times slower on a busy machine. Use it as
    ``ProcessPoolExecutor(workers, initializer=LimitBlasThreads)`` (:func:`MakeExecutor` does;
    Dask workers already start with ``OPENBLAS_NUM_THREADS=1``). Acts on the OpenBLAS/MKL libraries
    that numpy and scipy loaded (found in /proc/self/maps, Linux; elsewhere it does nothing) and
    sets the usual environment variables for child processes.

    Returns:
        dict with the previous state, for :func:`BlasThreadLimit` to restore.
    """
    n = int(n)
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
        out.append(_Plain(c, f"cases[{i}]"))
    check = getattr(task, "Check", None)
    if callable(check):
        for c in out:
            check(c)  # raises InputError naming the parameter
    return out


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
        >>> from exurotor.sweeptasks import SquareTask
        >>> r = RunSweep(SquareTask, GridCases({"x": [1.0, 2.0, 3.0]}), progress=False)
        >>> r.outputs["y"].tolist()
        [1.0, 4.0, 9.0]
    """
    cases = _CheckCases(task, cases)
    if executor is not None:
        if not callable(getattr(executor, "submit", None)):
            raise InputError(f"executor = {executor!r}: must be a concurrent.futures.Executor "
                             "(with submit) or None for serial runs")
        try:
            pickle.dumps(task)
        except Exception as e:  # noqa: BLE001
            raise InputError(f"task = {TaskName(task)}: cannot be pickled ({type(e).__name__}: {e}); "
                             "use a top-level function of an importable module") from None
    cache = None
    if cacheDir is not None:
        cache = Path(cacheDir)
        if cache.exists() and not cache.is_dir():
            raise InputError(f"cacheDir = {str(cacheDir)!r}: exists and is not a folder")
        cache.mkdir(parents=True, exist_ok=True)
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
            r = _ReadCache(paths[i], keys[i])
            if r is not None:
                results[i], status[i], cached[i] = r, "ok", True
                continue
        todo.append(i)

    from .progress import Progress
    bar = Progress(total=n, desc=f"sweep {getattr(task, '__name__', name)}", enabled=None if progress else False)
    bar.update(n - len(todo))

    def Record(i, outcome):
        st, payload = outcome
        status[i] = st
        if st == "ok":
            results[i] = payload
            if cache is not None:
                try:
                    _WriteCache(paths[i], keys[i], name, cases[i], payload)
                except TypeError as e:  # an output that JSON cannot hold: record as failed
                    status[i] = "failed"
                    results[i] = None
                    errors[i] = f"TypeError: {e}"
        else:
            errors[i] = payload
        bar.update(1)

    try:
        if executor is None:
            for i in todo:
                Record(i, _RunCase(task, cases[i]))
        else:
            futures = {executor.submit(_RunCase, task, cases[i]): i for i in todo}
            try:
                for f in cf.as_completed(futures):
                    i = futures[f]
                    try:
                        outcome = f.result()
                    except BaseException as e:  # worker died, pool broken, cancelled ...
                        if isinstance(e, KeyboardInterrupt):
                            raise
                        outcome = ("failed", f"executor: {type(e).__name__}: {e}")
                    Record(i, outcome)
            except BaseException:
                for f in futures:
                    f.cancel()
                raise
    finally:
        bar.close()
    return SweepResult(name, cases, results, status, errors, cached)


# --------------------------------------------------------------------------- results
class SweepResult:
    """Results of :func:`RunSweep`, cases in order.

    Attributes:
        taskName: ``module.qualname`` of the task.
        cases: list of the parameter dicts.
        results: list of output dicts (None for failed cases).
        status: (nCases,) str array, 'ok' or 'failed'.
        errors: list of error texts ('' for ok cases).
        cached: (nCases,) bool array, True where the result was read from the cache.
        parameters: dict name -> (nCases,) array of every parameter whose value is a scalar in
            all cases (object array with None where a case lacks it).
        outputs: dict name -> array (nCases, *shape) of every output; numeric outputs of equal
            shape are stacked as float (or complex) arrays with NaN for failed cases, others as
            object arrays with None.
    """

    def __init__(self, taskName, cases, results, status, errors, cached):
        self.taskName = taskName
        self.cases = list(cases)
        self.results = list(results)
        self.status = np.array(status, dtype=object).astype(str)
        self.errors = list(errors)
        self.cached = np.asarray(cached, dtype=bool)
        self.parameters = self._Parameters()
        self.outputs = self._Outputs()

    def __len__(self):
        return len(self.cases)

    @property
    def ok(self):
        """(nCases,) bool array: case completed."""
        return self.status == "ok"

    @property
    def failed(self):
        """Indices of failed cases (list of int)."""
        return [i for i, s in enumerate(self.status) if s != "ok"]

    @property
    def nComputed(self):
        """Number of cases computed in this run (not read from the cache)."""
        return int(np.sum(~self.cached))

    def _Parameters(self):
        names = []
        for c in self.cases:
            for k in c:
                if k not in names:
                    names.append(k)
        out = {}
        for k in names:
            vals = [c.get(k) for c in self.cases]
            if any(isinstance(v, (list, dict)) for v in vals):
                continue  # structured fixed data (model tables, speed lists): not a column
            if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals):
                out[k] = np.array(vals, dtype=float) if any(isinstance(v, float) for v in vals) \
                    else np.array(vals, dtype=int)
            else:
                out[k] = np.array(vals, dtype=object)
        return out

    def _Outputs(self):
        names = []
        for r in self.results:
            if r is not None:
                for k in r:
                    if k not in names:
                        names.append(k)
        out = {}
        n = len(self.results)
        for k in names:
            vals = [None if r is None else r.get(k) for r in self.results]
            present = [v for v in vals if v is not None]
            arrs = [np.asarray(v) for v in present]
            shapes = {a.shape for a in arrs}
            kinds = {a.dtype.kind for a in arrs}
            if len(shapes) == 1 and kinds <= set("biufc"):
                shape = shapes.pop()
                if len(present) == n and len(kinds) == 1 and kinds <= set("biu"):
                    out[k] = np.array(arrs)
                    continue
                dtype = complex if "c" in kinds else float
                a = np.full((n,) + shape, np.nan, dtype=dtype)
                for i, v in enumerate(vals):
                    if v is not None:
                        a[i] = np.asarray(v, dtype=dtype)
                out[k] = a
            else:
                a = np.empty(n, dtype=object)
                for i, v in enumerate(vals):
                    a[i] = v
                out[k] = a
        return out

    def Summary(self):
        """One line: cases, completed, failed, read from cache."""
        nOk = int(np.sum(self.ok))
        return (f"{len(self)} cases: {nOk} completed ({int(np.sum(self.cached))} from cache), "
                f"{len(self) - nOk} failed")

    def Columns(self):
        """Ordered dict-like list of (column name, list of cell values) used by :meth:`ToCsv`."""
        cols = [("case", list(range(len(self))))]
        for k, a in self.parameters.items():
            cols.append((k, list(a)))
        for k, a in self.outputs.items():
            if a.dtype != object and a.ndim > 1:
                for idx in np.ndindex(*a.shape[1:]):
                    label = f"{k}[{','.join(map(str, idx))}]"
                    cols.append((label, [a[(i,) + idx] for i in range(len(self))]))
            else:
                cols.append((k, list(a)))
        cols.append(("status", list(self.status)))
        cols.append(("error", list(self.errors)))
        return cols

    def ToCsv(self, path):
        """Write one row per case (parameters, outputs flattened as ``name[i,j]``, status, error)
        atomically to ``path``; floats with full precision (repr), failed cells empty.

        Returns:
            the Path written.
        """
        cols = self.Columns()

        def Cell(v):
            if v is None:
                return ""
            if isinstance(v, (float, np.floating)):
                return "" if math.isnan(v) else repr(float(v))
            if isinstance(v, (complex, np.complexfloating)):
                return "" if np.isnan(v) else repr(complex(v))
            if isinstance(v, np.ndarray):
                return json.dumps(v.tolist())
            if isinstance(v, (list, dict)):
                return json.dumps(v)
            if isinstance(v, np.generic):
                return str(v.item())
            return str(v)

        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow([c[0] for c in cols])
        for i in range(len(self)):
            w.writerow([Cell(c[1][i]) for c in cols])
        return WriteTextAtomic(path, buf.getvalue())


# --------------------------------------------------------------------------- case generators
def GridCases(grid, base=None, speeds=None, speedKey="speed"):
    """Full-factorial cases: every combination of the ``grid`` values, merged into ``base``.

    Args:
        grid: dict name -> list of values (first key varies slowest); may be empty ({}).
        base: dict of fixed parameters of every case (not repeated in ``grid``).
        speeds: optional list of speeds (rad/s), the innermost (fastest) axis, stored as ``speedKey``.
        speedKey: parameter name of the speed axis.

    Returns:
        list of dicts, len = product of the list lengths.

    Example:
        >>> [c["b"] for c in GridCases({"a": [1, 2], "b": [10, 20]})]
        [10, 20, 10, 20]
    """
    base = {} if base is None else base
    if not isinstance(grid, dict):
        raise InputError(f"grid = {grid!r}: must be a dict name -> list of values")
    if not isinstance(base, dict):
        raise InputError(f"base = {base!r}: must be a dict of fixed parameters")
    axes = dict(grid)
    if speeds is not None:
        if speedKey in axes:
            raise InputError(f"speeds: the grid already has {speedKey!r}; give the speeds once")
        axes[speedKey] = [CheckFinite(f"speeds[{i}]", s) for i, s in enumerate(np.atleast_1d(speeds))]
    for k, vals in axes.items():
        if not isinstance(k, str):
            raise InputError(f"grid: key {k!r}: parameter names must be strings")
        if k in base:
            raise InputError(f"grid[{k!r}]: also given as a fixed parameter; give it in one place only")
        if isinstance(vals, (str, bytes, dict)) or not hasattr(vals, "__len__"):
            raise InputError(f"grid[{k!r}] = {vals!r}: must be a list of values")
        if len(vals) == 0:
            raise InputError(f"grid[{k!r}]: is empty: give at least one value")
    base = _Plain(base, "base")
    keys = list(axes)
    lists = [[_Plain(v, f"grid[{k!r}][{j}]") for j, v in enumerate(axes[k])] for k in keys]
    out = []
    for combo in itertools.product(*lists):
        c = dict(base)
        c.update(zip(keys, combo))
        out.append(c)
    return out


def _CheckDistribution(name, d):
    w = f"distributions[{name!r}]"
    if not isinstance(d, dict):
        raise InputError(f"{w} = {d!r}: must be a dict like {{'kind': 'normal', 'mean': 1.0, 'std': 0.1}}")
    kind = CheckChoice(f"{w}.kind", d.get("kind"), tuple(DISTRIBUTIONS))
    need = DISTRIBUTIONS[kind]
    extra = set(d) - {"kind", *need}
    if extra:
        raise InputError(f"{w}: unknown key(s) {sorted(extra)} for kind {kind!r}; allowed {list(need)}")
    for k in need:
        if k not in d:
            raise InputError(f"{w}: missing {k!r} (a {kind} distribution needs {list(need)})")
    p = {}
    if kind == "normal":
        p["mean"] = CheckFinite(f"{w}.mean", d["mean"])
        p["std"] = CheckNonNegative(f"{w}.std", d["std"])
    elif kind == "uniform":
        p["low"] = CheckFinite(f"{w}.low", d["low"])
        p["high"] = CheckFinite(f"{w}.high", d["high"])
        if p["high"] < p["low"]:
            raise InputError(f"{w}.high = {p['high']!r}: must be >= low = {p['low']!r}")
    else:
        p["median"] = CheckPositive(f"{w}.median", d["median"])
        p["sigma"] = CheckNonNegative(f"{w}.sigma", d["sigma"])
    return kind, p


def MonteCarloCases(base, distributions, n, seed, sampleKey="sample"):
    """``n`` random cases: ``base`` plus one draw of every distributed parameter.

    Each parameter has its own random stream seeded by ``(seed, crc32(name))``, so the samples are
    reproducible, do not depend on the dict order, and adding a parameter leaves the others' samples
    unchanged.

    Args:
        base: dict of fixed parameters (may be {}).
        distributions: dict name -> ``{'kind': 'normal', 'mean': m, 'std': s}``,
            ``{'kind': 'uniform', 'low': a, 'high': b}`` or
            ``{'kind': 'lognormal', 'median': m, 'sigma': s}`` (ln x ~ N(ln m, s^2); e.g. a
            coefficient factor with median 1).
        n: number of samples, >= 1.
        seed: integer >= 0.
        sampleKey: name of the sample-index parameter added to each case (None: not added).

    Example:
        >>> cs = MonteCarloCases({}, {"k": {"kind": "uniform", "low": 1.0, "high": 2.0}}, 3, seed=7)
        >>> len(cs), all(1.0 <= c["k"] <= 2.0 for c in cs)
        (3, True)
    """
    base = {} if base is None else base
    if not isinstance(base, dict):
        raise InputError(f"base = {base!r}: must be a dict of fixed parameters")
    if not isinstance(distributions, dict) or not distributions:
        raise InputError(f"distributions = {distributions!r}: must be a non-empty dict name -> distribution")
    n = CheckInteger("n", n, low=1, high=10 ** 7)
    seed = CheckInteger("seed", seed, low=0)
    draws = {}
    for name, d in distributions.items():
        if not isinstance(name, str):
            raise InputError(f"distributions: key {name!r}: parameter names must be strings")
        if name in base:
            raise InputError(f"distributions[{name!r}]: also given as a fixed parameter; give it in one place only")
        kind, p = _CheckDistribution(name, d)
        rng = np.random.default_rng([seed, zlib.crc32(name.encode("utf-8"))])
        if kind == "normal":
            x = rng.normal(p["mean"], p["std"], n)
        elif kind == "uniform":
            x = rng.uniform(p["low"], p["high"], n)
        else:
            x = p["median"] * np.exp(rng.normal(0.0, p["sigma"], n))
        draws[name] = x
    if sampleKey is not None and (sampleKey in base or sampleKey in distributions):
        raise InputError(f"sampleKey = {sampleKey!r}: clashes with a parameter name")
    base = _Plain(base, "base")
    out = []
    for i in range(n):
        c = dict(base)
        if sampleKey is not None:
            c[sampleKey] = i
        for name, x in draws.items():
            c[name] = float(x[i])
        out.append(c)
    return out


# --------------------------------------------------------------------------- spec files
_SPEC_TABLES = ("sweep", "executor", "parameters", "grid", "montecarlo")
_SWEEP_KEYS = ("task", "model", "output", "cache", "progress", "speeds")
_EXECUTOR_KEYS = ("kind", "workers", "address")
_MC_KEYS = ("n", "seed", "distributions")


@dataclass
class SweepSpec:
    """A parameter study read from a TOML spec (see the module docstring).

    Attributes:
        path: the spec file.
        taskName: as written ('logdec', 'package.module:Function').
        task: the task function.
        parameters: fixed parameters (``model`` resolved to an absolute path).
        grid: dict name -> list (may be empty).
        speeds: list of speeds (rad/s) as the innermost grid axis ``speed``, or None.
        monteCarlo: dict with 'n', 'seed', 'distributions', or None.
        executorKind, workers, address: how to run.
        output: CSV path; cache: cache folder or None; progress: bool.
        cases: the list of case dicts.
    """
    path: Path
    taskName: str
    task: Any
    parameters: dict
    grid: dict
    speeds: Any
    monteCarlo: Any
    executorKind: str
    workers: int
    address: str
    output: Path
    cache: Any
    progress: bool
    cases: list = field(default_factory=list)

    def Run(self, executor=None, outPath=None):
        """Run the study (through ``executor`` if given, else the spec's own) and write the CSV.

        Returns:
            SweepResult.
        """
        out = Path(outPath) if outPath is not None else self.output
        if executor is not None:
            res = RunSweep(self.task, self.cases, executor, self.cache, self.progress)
        else:
            with MakeExecutor(self.executorKind, self.workers, self.address) as ex:
                res = RunSweep(self.task, self.cases, ex, self.cache, self.progress)
        res.ToCsv(out)
        return res


def _ResolveTask(path, name):
    from . import sweeptasks
    if not isinstance(name, str) or not name:
        raise ModelFileError(path, "sweep.task", f"= {name!r}: must be one of {sorted(sweeptasks.TASKS)} "
                             "or 'package.module:Function'")
    if name in sweeptasks.TASKS:
        return sweeptasks.TASKS[name]
    if ":" not in name:
        raise ModelFileError(path, "sweep.task", f"= {name!r}: unknown task; allowed {sorted(sweeptasks.TASKS)} "
                             "or 'package.module:Function'")
    mod, _, attr = name.partition(":")
    try:
        fn = getattr(importlib.import_module(mod), attr)
    except (ImportError, AttributeError) as e:
        raise ModelFileError(path, "sweep.task", f"= {name!r}: cannot be loaded ({type(e).__name__}: {e})") from None
    if not callable(fn):
        raise ModelFileError(path, "sweep.task", f"= {name!r}: is not callable")
    return fn


def _Table(path, data, key, allowed):
    t = data.get(key, {})
    if not isinstance(t, dict):
        raise ModelFileError(path, key, f"must be a table [{key}]")
    if allowed is not None:
        bad = sorted(set(t) - set(allowed))
        if bad:
            raise ModelFileError(path, f"{key}.{bad[0]}", f"unknown key; allowed {list(allowed)}")
    return t


def LoadSweepSpec(path):
    """Read and check a sweep spec (TOML); every problem raises ModelFileError naming file and key.

    Paths in the spec (``sweep.model``, ``sweep.output``, ``sweep.cache``) are relative to the spec
    file's folder. All cases are generated and checked with the task's ``Check`` here, so a bad
    parameter is reported before anything runs.

    Example:
        >>> spec = LoadSweepSpec("examples/sweep_bearing_montecarlo.toml")  # doctest: +SKIP
        >>> len(spec.cases)  # doctest: +SKIP
        64
    """
    path = Path(path)
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except FileNotFoundError:
        raise ModelFileError(path, "", "file not found") from None
    except OSError as e:
        raise ModelFileError(path, "", f"cannot be read ({e.strerror})") from None
    except tomllib.TOMLDecodeError as e:
        raise ModelFileError(path, "", f"TOML syntax error: {e}") from None
    bad = sorted(set(data) - set(_SPEC_TABLES))
    if bad:
        raise ModelFileError(path, bad[0], f"unknown table; allowed {list(_SPEC_TABLES)}")
    if "sweep" not in data:
        raise ModelFileError(path, "sweep", "missing table [sweep] (with at least task = ...)")
    here = path.resolve().parent
    sw = _Table(path, data, "sweep", _SWEEP_KEYS)
    if "task" not in sw:
        raise ModelFileError(path, "sweep.task", "missing (e.g. task = \"logdec\")")
    taskName = sw["task"]
    task = _ResolveTask(path, taskName)
    params = dict(_Table(path, data, "parameters", None))
    if "model" in params:
        raise ModelFileError(path, "parameters.model", "give the model file as sweep.model (a path "
                             "relative to the spec file)")
    if "model" in sw:
        if not isinstance(sw["model"], str):
            raise ModelFileError(path, "sweep.model", f"= {sw['model']!r}: must be a file path string")
        m = Path(sw["model"])
        params["model"] = str(m if m.is_absolute() else (here / m).resolve())
    out = sw.get("output", path.with_suffix(".csv").name)
    if not isinstance(out, str) or not out:
        raise ModelFileError(path, "sweep.output", f"= {out!r}: must be a CSV file path")
    out = Path(out) if Path(out).is_absolute() else here / out
    cache = sw.get("cache")
    if cache is not None:
        if not isinstance(cache, str) or not cache:
            raise ModelFileError(path, "sweep.cache", f"= {cache!r}: must be a folder path")
        cache = Path(cache) if Path(cache).is_absolute() else here / cache
    progress = sw.get("progress", True)
    if not isinstance(progress, bool):
        raise ModelFileError(path, "sweep.progress", f"= {progress!r}: must be true or false")
    speeds = sw.get("speeds")
    ex = _Table(path, data, "executor", _EXECUTOR_KEYS)
    kind = ex.get("kind", "serial")
    if kind not in EXECUTOR_KINDS:
        raise ModelFileError(path, "executor.kind", f"= {kind!r}: must be one of {list(EXECUTOR_KINDS)}")
    workers = ex.get("workers", 2)
    if isinstance(workers, bool) or not isinstance(workers, int) or not 1 <= workers <= 4096:
        raise ModelFileError(path, "executor.workers", f"= {workers!r}: must be an integer in [1, 4096]")
    address = ex.get("address", "local")
    if not isinstance(address, str) or not address:
        raise ModelFileError(path, "executor.address", f"= {address!r}: must be 'local' or a scheduler "
                             "address like 'tcp://host:8786'")
    if "address" in ex and kind != "dask":
        raise ModelFileError(path, "executor.address", f"is only used with kind = 'dask' (kind = {kind!r})")
    grid = _Table(path, data, "grid", None)
    for k, v in grid.items():
        if not isinstance(v, list) or not v:
            raise ModelFileError(path, f"grid.{k}", f"= {v!r}: must be a non-empty list of values")
        if k in params:
            raise ModelFileError(path, f"grid.{k}", "also given in [parameters]; give it once")
    mc = None
    if "montecarlo" in data:
        t = _Table(path, data, "montecarlo", _MC_KEYS)
        for k in _MC_KEYS:
            if k not in t:
                raise ModelFileError(path, f"montecarlo.{k}", "missing")
        dists = t["distributions"]
        if not isinstance(dists, dict) or not dists:
            raise ModelFileError(path, "montecarlo.distributions", "must be a non-empty table name -> "
                                 "{ kind = ..., ... }")
        for k, d in dists.items():
            if k in params or k in grid:
                raise ModelFileError(path, f"montecarlo.distributions.{k}",
                                     "also given in [parameters] or [grid]; give it once")
            try:
                _CheckDistribution(k, d)
            except InputError as e:
                raise ModelFileError(path, f"montecarlo.distributions.{k}", str(e)) from None
        for k in ("n", "seed"):
            v = t[k]
            lo = 1 if k == "n" else 0
            if isinstance(v, bool) or not isinstance(v, int) or v < lo:
                raise ModelFileError(path, f"montecarlo.{k}", f"= {v!r}: must be an integer >= {lo}")
        mc = {"n": t["n"], "seed": t["seed"], "distributions": dists}
    try:
        cases = GridCases(grid, params, speeds=speeds)
        if mc is not None:
            cases = [c for g in cases for c in MonteCarloCases(g, mc["distributions"], mc["n"], mc["seed"])]
    except InputError as e:
        raise ModelFileError(path, "", str(e)) from None
    spec = SweepSpec(path=path, taskName=taskName, task=task, parameters=params, grid=grid, speeds=speeds,
                     monteCarlo=mc, executorKind=kind, workers=workers, address=address, output=out,
                     cache=cache, progress=progress, cases=cases)
    check = getattr(task, "Check", None)
    if callable(check):
        for c in cases:
            try:
                check(c)
            except InputError as e:
                raise ModelFileError(path, _SpecKey(getattr(e, "key", ""), params, grid, mc),
                                     str(e)) from None
    return spec


def _SpecKey(name, params, grid, mc):
    """Dotted spec key of a parameter name (where the user wrote it)."""
    if not name:
        return "parameters"
    if name in grid:
        return f"grid.{name}"
    if mc is not None and name in mc["distributions"]:
        return f"montecarlo.distributions.{name}"
    if name == "model":  # sweep.model is the only place a spec gives the model file
        return "sweep.model"
    return f"parameters.{name}"


@contextmanager
def MakeExecutor(kind="serial", workers=2, address="local"):
    """Context manager giving an executor for RunSweep (None for 'serial'), closed on exit.

    Args:
        kind: 'serial', 'processes' (``ProcessPoolExecutor(workers)``) or 'dask'.
        workers: number of worker processes (processes; dask with address 'local').
        address: dask only: 'local' starts a ``distributed.LocalCluster(n_workers=workers,
            processes=True, threads_per_worker=1)``; otherwise a scheduler address to connect to.

    Example:
        >>> with MakeExecutor("serial") as ex:
        ...     ex is None
        True
    """
    CheckChoice("kind", kind, EXECUTOR_KINDS, where="MakeExecutor")
    workers = CheckInteger("workers", workers, low=1, where="MakeExecutor")
    if kind == "serial":
        yield None
    elif kind == "processes":
        ex = cf.ProcessPoolExecutor(max_workers=workers, initializer=LimitBlasThreads)
        try:
            yield ex
        finally:
            ex.shutdown(wait=True, cancel_futures=True)
    else:
        try:
            import distributed
        except ImportError:
            raise InputError("executor kind = 'dask': the dask distributed package is not installed "
                             "(pip install 'exurotor[dask]')") from None
        cluster = None
        if address == "local":
            cluster = distributed.LocalCluster(n_workers=workers, processes=True, threads_per_worker=1,
                                               dashboard_address=None)
            client = distributed.Client(cluster)
        else:
            client = distributed.Client(address)
        try:
            yield client.get_executor()
        finally:
            client.close()
            if cluster is not None:
                cluster.close()


def SweepMain(specPath, outPath=None, executor=None, workers=None, address=None, cacheDir=None,
              noCache=False, log=None):
    """Run a sweep spec for the command line (``exurotor sweep SPEC.toml``).

    Args:
        specPath: the TOML spec.
        outPath: CSV path overriding ``sweep.output``.
        executor: executor kind overriding ``executor.kind`` ('serial', 'processes', 'dask').
        workers: overrides ``executor.workers``.
        address: overrides ``executor.address`` (dask).
        cacheDir: overrides ``sweep.cache``; noCache: run without a cache.
        log: function for status lines (default: print to stderr).

    Runs with single-threaded BLAS in this process (the parallelism of a sweep is one case per
    worker; small eigen-problems get slower, not faster, with BLAS threads on a loaded machine).

    Returns:
        0 if every case completed, 1 if some failed (their errors are in the CSV and logged).

    Raises:
        InputError / ModelFileError: bad spec (the command line prints it and exits 2).
    """
    import sys
    if log is None:
        def log(msg):
            print(msg, file=sys.stderr, flush=True)
    spec = LoadSweepSpec(specPath)
    if executor is not None:
        spec.executorKind = CheckChoice("--executor", executor, EXECUTOR_KINDS)
    if workers is not None:
        spec.workers = CheckInteger("--workers", workers, low=1, high=4096)
    if address is not None:
        spec.address = str(address)
    if noCache:
        spec.cache = None
    elif cacheDir is not None:
        spec.cache = Path(cacheDir)
    out = Path(outPath) if outPath is not None else spec.output
    log(f"sweep {spec.path}: task {spec.taskName}, {len(spec.cases)} cases, executor {spec.executorKind}"
        + (f" ({spec.workers} workers)" if spec.executorKind != "serial" else "")
        + (f", cache {spec.cache}" if spec.cache else ""))
    with BlasThreadLimit(1):  # one case per core; BLAS threads on top only oversubscribe
        res = spec.Run(outPath=out)
    log(res.Summary())
    for i in res.failed[:10]:
        log(f"  case {i} failed: {res.errors[i]}")
    if len(res.failed) > 10:
        log(f"  ... and {len(res.failed) - 10} more (see the CSV)")
    log(f"wrote {out}")
    return 0 if not res.failed else 1
