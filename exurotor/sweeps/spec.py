"""Parameter studies described by a TOML spec file, and the ``exurotor sweep SPEC.toml`` command.

A spec names a task, its fixed parameters, a grid and/or Monte Carlo samples, how to run them
(serial, a process pool or a Dask cluster) and where the CSV and the cache go::

    [sweep]
    task = "logdec"                      # campbell | unbalance | logdec | square | "package.module:Function"
    model = "../models/rotor.toml"       # relative to the spec file; becomes parameters.model
    output = "sweep.csv"                 # relative to the spec file (default: SPEC.csv)
    cache = "sweep_cache"                # optional cache folder
    progress = true                      # progress bar
    speeds = [0.0, 500.0, 1000.0]        # optional innermost grid axis "speed" (rad/s)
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

Every problem in a spec, including a parameter the task's ``Check`` refuses, raises
:class:`~exurotor.errors.ModelFileError` naming the file and the dotted key before any case runs.
The engine is :mod:`exurotor.sweeps`; the user guide is docs/sweeps.md.
"""

import concurrent.futures as cf
import importlib
import os
import sys
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .blasthreads import BlasThreadLimit
from .daskworkers import LocalDaskCluster
from .workers import IgnoringSigint, StopWorkers, WorkerStart
from ..checks import CheckChoice, CheckInteger, OutputProblem
from ..errors import ExurotorError, InputError, ModelFileError
from ..io import ReadTomlFile
from .engine import RunSweep
from .cases import CheckDistribution, GridCases, MonteCarloCases, PlainData

__all__ = ["SweepSpec", "LoadSweepSpec", "MakeExecutor", "SweepMain", "EXECUTOR_KINDS"]

#: executor kinds of a spec file
EXECUTOR_KINDS = ("serial", "processes", "dask")

_SPEC_TABLES = ("sweep", "executor", "parameters", "grid", "montecarlo")
_SWEEP_KEYS = ("task", "model", "output", "cache", "progress", "speeds")
_EXECUTOR_KEYS = ("kind", "workers", "address")
_MC_KEYS = ("n", "seed", "distributions")
_SPEED_KEY = "speed"  # the grid axis sweep.speeds becomes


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

        Args:
            executor: a ``concurrent.futures.Executor`` to use (not shut down), or None to make
                the spec's own with :func:`MakeExecutor`.
            outPath: CSV path overriding ``self.output``.

        Returns:
            SweepResult.

        Raises:
            ModelFileError / InputError: the CSV path (``sweep.output`` / ``outPath``) is a folder
                or cannot be created; raised before any case runs.
        """
        out = self.CheckedOutput(outPath)
        if executor is not None:
            res = RunSweep(self.task, self.cases, executor, self.cache, self.progress)
        else:
            with MakeExecutor(self.executorKind, self.workers, self.address) as ex:
                res = RunSweep(self.task, self.cases, ex, self.cache, self.progress)
        _WriteCsvOrRescue(res, out)
        return res

    def CheckedOutput(self, outPath=None):
        """The CSV path (``outPath`` or ``self.output``), checked now rather than after a long run.

        Raises:
            ModelFileError (``sweep.output``) / InputError (``outPath``): the path is a folder, or
                its folder is a file or not writable.
        """
        out = Path(outPath) if outPath is not None else self.output
        problem = OutputProblem(out)
        if problem and outPath is None:
            raise ModelFileError(self.path, "sweep.output", f"= {str(out)!r}: {problem}")
        if problem:
            raise InputError(f"output file {str(out)!r}: {problem}")
        return out


def _WriteCsvOrRescue(res, out):
    """Write the CSV; if ``out`` became unwritable during the run, keep the results elsewhere.

    Raises:
        ExurotorError: naming the file that could not be written and where the results are.
    """
    try:
        res.ToCsv(out)
        return
    except OSError as e:
        problem = e.strerror or str(e)
    import tempfile
    for folder in (Path.cwd(), Path(tempfile.gettempdir())):
        try:
            fd, rescue = tempfile.mkstemp(prefix=f"{Path(out).stem}-", suffix=".csv", dir=folder)
            os.close(fd)
            res.ToCsv(rescue)
        except OSError:
            continue
        raise ExurotorError(f"output file {str(out)!r}: cannot be written ({problem}); the results "
                            f"of the {len(res)} cases are in {rescue}")
    raise ExurotorError(f"output file {str(out)!r}: cannot be written ({problem}), nor a copy in the "
                        f"working or temporary folder")


# --------------------------------------------------------------------------- reading a spec
def _ResolveTask(path, name):
    from . import tasks as sweeptasks
    allowed = f"{sorted(sweeptasks.TASKS)} or 'package.module:Function'"
    if not isinstance(name, str) or not name:
        raise ModelFileError(path, "sweep.task", f"= {name!r}: must be one of {allowed}")
    if name in sweeptasks.TASKS:
        return sweeptasks.TASKS[name]
    if ":" not in name:
        raise ModelFileError(path, "sweep.task", f"= {name!r}: unknown task; allowed {allowed}")
    mod, _, attr = name.partition(":")
    try:
        fn = getattr(importlib.import_module(mod), attr)
    except Exception as e:  # noqa: BLE001 - any failure of a user's module on import is a spec problem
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


def _PlainTable(path, key, table):
    """The table's values as plain data; TOML dates and times are not parameters."""
    out = {}
    for k, v in table.items():
        try:
            out[k] = PlainData(v, k)
        except InputError as e:
            raise ModelFileError(path, f"{key}.{k}", str(e)) from None
    return out


def _SpecPath(here, p):
    """A path written in the spec: relative to the spec file's folder."""
    p = Path(p)
    return p if p.is_absolute() else here / p


def _ReadSweepTable(path, data, params):
    """[sweep] -> (taskName, task, output, cache, progress, speeds); sets params['model']."""
    here = path.resolve().parent
    sw = _Table(path, data, "sweep", _SWEEP_KEYS)
    if "task" not in sw:
        raise ModelFileError(path, "sweep.task", "missing (e.g. task = \"logdec\")")
    taskName = sw["task"]
    task = _ResolveTask(path, taskName)
    if "model" in params:
        raise ModelFileError(path, "parameters.model", "give the model file as sweep.model (a path "
                             "relative to the spec file)")
    if "model" in sw:
        if not isinstance(sw["model"], str):
            raise ModelFileError(path, "sweep.model", f"= {sw['model']!r}: must be a file path string")
        params["model"] = str(_SpecPath(here, sw["model"]).resolve())
    out = sw.get("output", path.with_suffix(".csv").name)
    if not isinstance(out, str) or not out:
        raise ModelFileError(path, "sweep.output", f"= {out!r}: must be a CSV file path")
    out = _SpecPath(here, out)
    cache = sw.get("cache")
    if cache is not None:
        if not isinstance(cache, str) or not cache:
            raise ModelFileError(path, "sweep.cache", f"= {cache!r}: must be a folder path")
        cache = _SpecPath(here, cache)
        if cache.exists() and not cache.is_dir():
            raise ModelFileError(path, "sweep.cache", f"= {sw['cache']!r}: exists and is not a folder")
    progress = sw.get("progress", True)
    if not isinstance(progress, bool):
        raise ModelFileError(path, "sweep.progress", f"= {progress!r}: must be true or false")
    speeds = sw.get("speeds")
    if speeds is not None and not (isinstance(speeds, list) and speeds and all(
            isinstance(s, (int, float)) and not isinstance(s, bool) for s in speeds)):
        raise ModelFileError(path, "sweep.speeds", f"= {speeds!r}: must be a non-empty list of speeds (rad/s)")
    return taskName, task, out, cache, progress, speeds


def _ReadExecutorTable(path, data):
    """[executor] -> (kind, workers, address)."""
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
    return kind, workers, address


def _ReadGridTable(path, data, params):
    grid = _Table(path, data, "grid", None)
    for k, v in grid.items():
        if not isinstance(v, list) or not v:
            raise ModelFileError(path, f"grid.{k}", f"= {v!r}: must be a non-empty list of values")
        if k in params:
            raise ModelFileError(path, f"grid.{k}", "also given in [parameters]; give it once")
    return _PlainTable(path, "grid", grid)


def _ReadMonteCarloTable(path, data, params, grid):
    """[montecarlo] -> dict with 'n', 'seed', 'distributions', or None."""
    if "montecarlo" not in data:
        return None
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
            CheckDistribution(k, d)
        except InputError as e:
            raise ModelFileError(path, f"montecarlo.distributions.{k}", str(e)) from None
    for k in ("n", "seed"):
        v = t[k]
        lo = 1 if k == "n" else 0
        if isinstance(v, bool) or not isinstance(v, int) or v < lo:
            raise ModelFileError(path, f"montecarlo.{k}", f"= {v!r}: must be an integer >= {lo}")
    return {"n": t["n"], "seed": t["seed"], "distributions": dists}


def LoadSweepSpec(path):
    """Read and check a sweep spec (TOML); every problem raises ModelFileError naming file and key.

    Paths in the spec (``sweep.model``, ``sweep.output``, ``sweep.cache``) are relative to the spec
    file's folder. All cases are generated and checked with the task's ``Check`` here, so a bad
    parameter is reported before anything runs.

    Args:
        path: the spec file (str or Path).

    Returns:
        SweepSpec with its cases.

    Example:
        >>> spec = LoadSweepSpec("examples/sweep_bearing_montecarlo.toml")  # doctest: +SKIP
        >>> len(spec.cases)  # doctest: +SKIP
        64
    """
    path = Path(path)
    data = ReadTomlFile(path)
    bad = sorted(set(data) - set(_SPEC_TABLES))
    if bad:
        raise ModelFileError(path, bad[0], f"unknown table; allowed {list(_SPEC_TABLES)}")
    if "sweep" not in data:
        raise ModelFileError(path, "sweep", "missing table [sweep] (with at least task = ...)")
    params = _PlainTable(path, "parameters", _Table(path, data, "parameters", None))
    taskName, task, out, cache, progress, speeds = _ReadSweepTable(path, data, params)
    kind, workers, address = _ReadExecutorTable(path, data)
    grid = _ReadGridTable(path, data, params)
    mc = _ReadMonteCarloTable(path, data, params, grid)
    if speeds is not None:
        for table, names in (("parameters", params), ("grid", grid),
                             ("montecarlo.distributions", mc["distributions"] if mc else {})):
            if _SPEED_KEY in names:
                raise ModelFileError(path, "sweep.speeds", f"the speeds make the grid axis {_SPEED_KEY!r}, "
                                     f"which [{table}] gives too; give it once")
    try:
        cases = GridCases(grid, params, speeds=speeds, speedKey=_SPEED_KEY)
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
                raise ModelFileError(path, _SpecKey(getattr(e, "key", ""), grid, mc, speeds),
                                     str(e)) from None
    return spec


def _SpecKey(name, grid, mc, speeds):
    """Dotted spec key of a parameter name (where the user wrote it)."""
    if not name:
        return "parameters"
    if speeds is not None and name == _SPEED_KEY:
        return "sweep.speeds"
    if name in grid:
        return f"grid.{name}"
    if mc is not None and name in mc["distributions"]:
        return f"montecarlo.distributions.{name}"
    if name == "model":  # sweep.model is the only place a spec gives the model file
        return "sweep.model"
    return f"parameters.{name}"


# --------------------------------------------------------------------------- running a spec
@contextmanager
def MakeExecutor(kind="serial", workers=2, address="local"):
    """Context manager giving an executor for RunSweep (None for 'serial'), closed on exit.

    Args:
        kind: 'serial', 'processes' (``ProcessPoolExecutor(workers)``, BLAS limited to one thread
            per worker, workers ended with the sweep: :mod:`exurotor.sweeps.workers`) or 'dask'
            (local workers started with SIGINT ignored: Ctrl-C reaches only the sweep).
        workers: number of worker processes (processes; dask with address 'local').
        address: dask only: 'local' starts a ``distributed.LocalCluster(n_workers=workers,
            processes=True, threads_per_worker=1)`` without Dask's malloc-trim setting and worker
            profiler (:mod:`exurotor.sweeps.daskworkers`); otherwise a scheduler address to connect to.

    Raises:
        InputError: bad kind or workers, dask not installed, or no scheduler at ``address``.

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
        ex = cf.ProcessPoolExecutor(max_workers=workers, initializer=WorkerStart, initargs=(os.getpid(),))
        try:
            yield ex
        except BaseException:  # interrupted or failed: do not wait for the running cases
            StopWorkers(ex)
            raise
        ex.shutdown(wait=True, cancel_futures=True)
    else:
        try:
            import distributed
        except ImportError:
            raise InputError("executor kind = 'dask': the dask distributed package is not installed "
                             "(pip install 'exurotor[dask]')") from None
        cluster = None
        if address == "local":
            with IgnoringSigint():  # the workers inherit it: Ctrl-C reaches only this process
                cluster = LocalDaskCluster(workers)
            client = distributed.Client(cluster)
        else:
            try:
                client = distributed.Client(address)
            except (OSError, ValueError) as e:  # unreachable scheduler or malformed address
                raise InputError(f"executor address = {address!r}: cannot connect to a Dask scheduler "
                                 f"({type(e).__name__}: {e})") from None
        try:
            yield client.get_executor()
        except BaseException:
            # interrupted: the cancelled tasks' warnings of the shutting-down workers are noise
            import logging
            logging.getLogger("distributed").setLevel(logging.ERROR)
            raise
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
        InputError / ModelFileError: bad spec or override (the command line prints it and exits 2),
            before any case runs.

    Example:
        >>> SweepMain("examples/sweep_bearing_montecarlo.toml", executor="serial")  # doctest: +SKIP
        0
    """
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
        if spec.cache.exists() and not spec.cache.is_dir():
            raise InputError(f"--cache = {str(cacheDir)!r}: exists and is not a folder")
    out = spec.CheckedOutput(outPath)
    where = ""
    if spec.executorKind == "dask" and spec.address != "local":
        where = f" at {spec.address}"  # the cluster's size is the scheduler's, not --workers
    elif spec.executorKind != "serial":
        where = f" ({spec.workers} workers)"
    log(f"sweep {spec.path}: task {spec.taskName}, {len(spec.cases)} cases, executor {spec.executorKind}{where}"
        + (f", cache {spec.cache}" if spec.cache else ""))
    with BlasThreadLimit(1):  # one case per core; BLAS threads on top only oversubscribe
        res = spec.Run(outPath=outPath)
    log(res.Summary())
    for i in res.failed[:10]:
        log(f"  case {i} failed: {res.errors[i]}")
    if len(res.failed) > 10:
        log(f"  ... and {len(res.failed) - 10} more (see the CSV)")
    log(f"wrote {out}")
    return 0 if not res.failed else 1
