"""The same sweep through a process pool and a Dask cluster gives the serial numbers exactly."""

from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from exurotor.sweeps import BlasThreadLimit, GridCases, LimitBlasThreads, MonteCarloCases, RunSweep
from exurotor.sweeps.daskworkers import LocalDaskCluster
from exurotor.sweeps.spec import SweepMain
from exurotor.sweeps.tasks import LogDecTask, UnbalanceTask

FE17 = str(Path(__file__).resolve().parents[2] / "models" / "fe17_benchmark.toml")


def _Cases():
    # a grid on the FE model with one case that must fail in the worker (negative direct damping)
    return GridCases({"bearing.cxxFactor": [0.5, 1.0, -1.0, 2.0]}, base={"model": FE17, "rpm": [0.0, 30000.0, 6],
                                                                         "nModes": 4})


def _Same(a, b):
    assert a.status.tolist() == b.status.tolist()
    assert a.errors == b.errors
    for k in a.outputs:
        # same code on the same plain data in another process: bit-identical (NaN where failed)
        assert np.array_equal(a.outputs[k], b.outputs[k], equal_nan=True), k


def test_process_pool_equals_serial(tmp_path):
    cases = _Cases()
    # LAPACK's last bits depend on its thread count: the reference runs single-threaded like the workers
    with BlasThreadLimit(1):
        serial = RunSweep(LogDecTask, cases, progress=False)
    assert serial.failed == [2] and "direct damping must be >= 0" in serial.errors[2]
    with ProcessPoolExecutor(max_workers=2, initializer=LimitBlasThreads) as ex:
        pooled = RunSweep(LogDecTask, cases, executor=ex, cacheDir=tmp_path, progress=False)
        _Same(serial, pooled)
        resumed = RunSweep(LogDecTask, cases, executor=ex, cacheDir=tmp_path, progress=False)
    assert resumed.nComputed == 1  # only the failed case is tried again
    _Same(serial, resumed)
    # stronger damping in bearing 0 raises the minimum log decrement (a physical sanity check)
    d = serial.outputs["minLogDec"]
    assert d[0] < d[1] < d[3]


def _WorkerSettings():
    import os

    import dask
    return (os.environ.get("OPENBLAS_NUM_THREADS"), os.environ.get("MALLOC_TRIM_THRESHOLD_"),
            dask.config.get("distributed.worker.profile.enabled"))


def test_dask_executor_equals_serial():
    distributed = pytest.importorskip("distributed")
    cases = MonteCarloCases({"model": FE17, "rpm": [0.0, 20000.0, 5], "node": 6},
                            {"bearing[1].kxyFactor": {"kind": "uniform", "low": 0.5, "high": 2.0}}, 4, seed=3)
    with BlasThreadLimit(1):  # Dask workers run with OPENBLAS_NUM_THREADS=1
        serial = RunSweep(UnbalanceTask, cases, progress=False)
    with LocalDaskCluster(2) as cluster, distributed.Client(cluster) as client:
        dask = RunSweep(UnbalanceTask, cases, executor=client.get_executor(), progress=False)
        env = client.run(_WorkerSettings)
    _Same(serial, dask)
    # one BLAS thread per worker, and glibc's dynamic mmap threshold left on (no malloc trim)
    assert len(env) == 2 and all(e == ("1", None, False) for e in env.values()), env
    assert not dask.failed and dask.outputs["amplitude_m"].shape == (4, 5)


SPEC = """
[sweep]
task = "logdec"
model = "{model}"
output = "serial.csv"
progress = false
[parameters]
rpm = [0.0, 12000.0, 5]
nModes = 2
[grid]
"bearing[1].kxyFactor" = [0.0, 1.0, 2.0]
"""


@pytest.mark.parametrize("kind", ["processes", "dask"])
def test_sweep_main_executor_kinds_write_the_serial_csv(tmp_path, kind):
    if kind == "dask":
        pytest.importorskip("distributed")
    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC.format(model=FE17))
    assert SweepMain(spec, log=lambda s: None) == 0
    assert SweepMain(spec, outPath=tmp_path / f"{kind}.csv", executor=kind, workers=2,
                     address="local" if kind == "dask" else None, log=lambda s: None) == 0
    # single-threaded BLAS in the parent and in the workers: the same text, digit for digit
    assert (tmp_path / f"{kind}.csv").read_text() == (tmp_path / "serial.csv").read_text()
