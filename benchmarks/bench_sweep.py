"""Sweep speed-up with 2 local worker processes on a CPU-bound study.

40 Monte Carlo cases of LogDecTask on models/fe17_benchmark.toml (72 coordinates, 30 speeds,
lowest 4 modes; ~0.2-0.3 s per case). Baseline: the same sweep serial in this process, measured
in the same run. Both runs use single-threaded BLAS (a case per core is the sweep's parallelism;
BLAS threads on top of 2 workers would oversubscribe 2 cores); the default-threaded serial time
is printed as well. The pool's start-up is included in its time. Results must be identical.

    .venv/bin/python benchmarks/bench_sweep.py [--cases N] [--workers W]
"""

import argparse
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

os.environ.setdefault("EXUROTOR_NO_PROGRESS", "1")

import numpy as np  # noqa: E402

from exurotor.sweeps import BlasThreadLimit, LimitBlasThreads, MonteCarloCases, RunSweep  # noqa: E402
from exurotor.sweeps.tasks import LogDecTask  # noqa: E402

MODEL = str(Path(__file__).resolve().parents[1] / "models" / "fe17_benchmark.toml")


def Cases(n):
    return MonteCarloCases({"model": MODEL, "rpm": [0.0, 15000.0, 30], "nModes": 4},
                           {"bearing.cxxFactor": {"kind": "lognormal", "median": 2.5, "sigma": 0.4},
                            "bearing[1].kxyFactor": {"kind": "uniform", "low": 0.5, "high": 1.5}}, n, seed=1)


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, default=40)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--default-threads", action="store_true",
                    help="also time the serial run with the default BLAS threads (slow on a busy machine)")
    a = ap.parse_args(argv)
    cases = Cases(a.cases)
    LogDecTask(dict(cases[0]))  # warm up imports and the model-file cache

    load0 = os.getloadavg()[0]
    tDefault = serialDefault = None
    if a.default_threads:
        t0 = time.perf_counter()
        serialDefault = RunSweep(LogDecTask, cases, progress=False)
        tDefault = time.perf_counter() - t0

    with BlasThreadLimit(1):
        t0 = time.perf_counter()
        serial = RunSweep(LogDecTask, cases, progress=False)
        tSerial = time.perf_counter() - t0

    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=a.workers, initializer=LimitBlasThreads) as ex:
        pooled = RunSweep(LogDecTask, cases, executor=ex, progress=False)
    tPool = time.perf_counter() - t0

    same = all(np.array_equal(serial.outputs[k], pooled.outputs[k], equal_nan=True) for k in serial.outputs)
    print(f"cases: {len(cases)}, per case (serial, 1 BLAS thread): {tSerial / len(cases) * 1e3:.0f} ms")
    if tDefault is not None:
        print(f"serial, default BLAS threads : {tDefault:7.2f} s")
    print(f"serial, 1 BLAS thread        : {tSerial:7.2f} s")
    print(f"{a.workers} worker processes           : {tPool:7.2f} s")
    print(f"speed-up vs serial (1 thread) : {tSerial / tPool:5.2f}x   (target >= 1.7x with 2 workers)")
    if tDefault is not None:
        dev = float(np.max(np.abs(serialDefault.outputs["minLogDec"] - serial.outputs["minLogDec"])))
        print(f"speed-up vs serial (default)  : {tDefault / tPool:5.2f}x; max |minLogDec| difference "
              f"default vs 1 thread: {dev:.2e}")
    print(f"pool results identical to serial (1 thread): {same}")
    print(f"load average before / after: {load0:.2f} / {os.getloadavg()[0]:.2f} "
          "(2 cores: above ~0.5 before the run, other work shares the cores)")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
