"""Scaling benchmark: cost against model size, sparse paths against the dense ones in the same run.

Models: the 17-element benchmark rotor (models/fe17_benchmark.toml) with every element split into
k equal parts, k = 1, 4, 16, 64, 256, 1024: 17 ... 17 408 elements, 72 ... 69 636 coordinates (disc,
unbalance and bearings at the same axial positions). Printed, per size:

* Campbell diagram, 20 speeds 0..3000 rad/s, 12 modes (``Campbell``, reduced basis; sparse basis
  above ``DENSE_BASIS_MAX_DOF``), against (a) the same reduced method with the basis from the dense
  symmetric eigen-solve (the former path) and (b) the dense state space at every speed, where they
  run in reasonable time; largest relative difference of the 12 eigenvalues against each;
* damped modes at one speed (``ModalAnalysis``, 12 modes), sparse Arnoldi against the dense state space;
* unbalance response, 200 speeds (banded LU) against a dense LU per speed;
* peak traced memory (tracemalloc) of the Campbell run, per coordinate;
* fitted exponent t ~ n^p of the sparse paths over all sizes;
* the crossover sizes (dense vs sparse undamped and damped eigen-solutions on small models);
* Exudyn: set-up and per-step CPU time of the generalized-alpha integration of the full FE rotor
  (68 ... 4352 elements), against the former numerically differentiated rotor object;
* a Dask sweep (2 local workers of ``MakeExecutor("dask")``) of 40 cases on the 4352-element model
  against serial, with the CPU time of every process.

Timings are the best of a few runs on a shared, loaded 2-core machine, single BLAS thread: the
absolute times are pessimistic, the ratios within one run are the steadier figures.

    .venv/bin/python benchmarks/bench_scaling.py [--quick] [--no-dask] [--no-exudyn]
"""

import os

from timing import QuietEnvironment  # noqa: E402  (standard library only: numpy is not loaded yet)

QuietEnvironment()

import argparse  # noqa: E402
import re  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
import tracemalloc  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import scipy.linalg as sla  # noqa: E402

import exurotor.analysis.reducedbasis as reducedbasis  # noqa: E402
from exurotor.analysis.campbell import Campbell  # noqa: E402
from exurotor.analysis.modalanalysis import ModalAnalysis  # noqa: E402
from exurotor.analysis.response import UnbalanceResponse  # noqa: E402
from exurotor.analysis.sparseeigen import SparseDampedEigenvalues, UndampedModes  # noqa: E402
from exurotor.analysis.statespace import DampedEigenvalues, ZeroLevel  # noqa: E402
from exurotor.model.modelio import LoadRotorModel  # noqa: E402

# the script's folder is on sys.path (Python adds it for `python benchmarks/<name>.py`)
from timing import BestOf  # noqa: E402

MODEL = Path(__file__).resolve().parents[1] / "models" / "fe17_benchmark.toml"
FACTORS = (1, 4, 16, 64, 256, 1024)
QUICK_FACTORS = (1, 4)
N_SPEEDS, N_MODES, MAX_SPEED = 20, 12, 3000.0
N_UNBALANCE = 200
#: error tolerance of the reduced Campbell here: its estimate is within a few per cent of the true
#: error (tests/analysis/test_reducedbasis.py), so 1e-7 meets the 1e-6 accuracy target with margin
#: (the default 1e-5 gives ~2e-6)
TOLERANCE = 1e-7
#: largest model (coordinates) on which each dense reference runs over the full grid here
DENSE_CAMPBELL_MAX, DENSE_BASIS_MAX, DENSE_LU_MAX = 300, 4400, 1100


def ScaledModelText(k):
    """Model-file text of the benchmark rotor with each shaft element split into k parts."""
    text = MODEL.read_text()
    nE = 17 * k

    def Count(m):
        return f"count = {17 * k}"

    def Length(m):
        return f"length = {float(m.group(1)) / k!r}"

    text = re.sub(r"^count = 17\b", Count, text, flags=re.M)
    text = re.sub(r"^length = ([0-9.eE+-]+)", Length, text, flags=re.M)
    text = re.sub(r"^node = 6\b", f"node = {6 * k}", text, flags=re.M)
    text = re.sub(r"^node = 17\b", f"node = {nE}", text, flags=re.M)
    return text


def Write(folder, k):
    path = Path(folder) / f"fe{17 * k}.toml"
    path.write_text(ScaledModelText(k))
    return path


def Sorted(cr):
    return np.sort_complex(np.where(np.isfinite(cr.eigenvalues), cr.eigenvalues, np.inf))[:, :N_MODES]


def MaxRel(a, b):
    return float(np.max(np.abs(a - b) / np.abs(b)))


def BestWallAndCpu(function, repeat):
    """(best wall time, best CPU time of this process, result) over ``repeat`` calls (s).

    On a loaded machine the CPU time of a single-threaded run is far less disturbed by the other
    load than the wall time; the exponents are fitted to both.
    """
    walls, cpus, result = [], [], None
    for _ in range(repeat):
        w, c = time.perf_counter(), time.process_time()
        result = function()
        walls.append(time.perf_counter() - w)
        cpus.append(time.process_time() - c)
    return min(walls), min(cpus), result


def FitExponent(n, t):
    return float(np.polyfit(np.log(n), np.log(t), 1)[0])


def DenseBasisCampbell(rotor, speeds):
    """The reduced method with its basis from the dense symmetric eigen-solve (the former path)."""
    old = reducedbasis.DENSE_BASIS_MAX_DOF
    reducedbasis.DENSE_BASIS_MAX_DOF = 10 ** 9
    try:
        return Campbell(rotor, speeds, nModes=N_MODES, tolerance=TOLERANCE)
    finally:
        reducedbasis.DENSE_BASIS_MAX_DOF = old


def Crossover():
    print("\ncrossover (best of 3, ms): undamped basis 17 modes, damped modes 12 at 2000 rad/s")
    print(f"{'n':>6s} {'eigh dense':>11s} {'Lanczos':>9s} {'eig dense':>10s} {'Arnoldi':>9s}")
    for k in (1, 2, 3, 4, 8):
        with tempfile.TemporaryDirectory() as d:
            rotor = LoadRotorModel(Write(d, k))
        m = rotor.Matrices(0.0)
        dm = m.Dense()
        z = ZeroLevel(m)
        D, Dd = m.C + 2000.0 * m.G, dm.C + 2000.0 * dm.G
        a, _ = BestOf(lambda: sla.eigh(0.5 * (dm.K + dm.K.T), dm.M), 3)
        b, _ = BestOf(lambda: UndampedModes(m.M, m.K, 17), 3)
        c, _ = BestOf(lambda: DampedEigenvalues(dm.M, dm.K, Dd), 3)
        e, _ = BestOf(lambda: SparseDampedEigenvalues(m.M, m.K, D, N_MODES, z), 3)
        print(f"{rotor.ndof:6d} {a * 1e3:11.1f} {b * 1e3:9.1f} {c * 1e3:10.1f} {e * 1e3:9.1f}")


def Scaling(folder, quick, noDense=False):
    speeds = np.linspace(0.0, MAX_SPEED, N_SPEEDS)
    uspeeds = np.linspace(10.0, MAX_SPEED, N_UNBALANCE)
    rows = []
    factors = QUICK_FACTORS if quick else FACTORS
    print(f"\nCampbell {N_SPEEDS} speeds x {N_MODES} modes (tolerance {TOLERANCE:g}); unbalance {N_UNBALANCE} speeds; "
          f"modal = one speed (2000 rad/s), 12 modes")
    hdr = (f"{'elem':>6s} {'n':>6s} | {'Campbell':>9s} {'dense-basis':>11s} {'x':>6s} {'err':>8s} "
           f"{'state-sp.':>11s} {'x':>6s} {'err':>8s} | {'modal':>7s} {'dense':>7s} {'err':>8s} | "
           f"{'unbal.':>7s} {'dense LU':>8s} {'x':>6s} | {'peak MB':>7s} {'B/dof':>6s}")
    print(hdr)
    for k in factors:
        rotor = LoadRotorModel(Write(folder, k))
        n = rotor.ndof
        rep = 3 if n < 20000 else 1
        Campbell(rotor, speeds[:2], nModes=N_MODES)                     # warm-up
        tC, cC, cr = BestWallAndCpu(lambda: Campbell(rotor, speeds, nModes=N_MODES, tolerance=TOLERANCE), rep)
        ref = Sorted(cr)
        tB = errB = tD = errD = None
        dense = not noDense
        if dense and DENSE_BASIS_MAX >= n > reducedbasis.DENSE_BASIS_MAX_DOF:
            tB, crB = BestOf(lambda: DenseBasisCampbell(rotor, speeds), 1)
            errB = MaxRel(ref, Sorted(crB))
        if dense and n <= DENSE_CAMPBELL_MAX:
            tD, crD = BestOf(lambda: Campbell(rotor, speeds, nModes=N_MODES, method="dense"), 1)
            errD = MaxRel(ref, Sorted(crD))
        elif dense and n <= DENSE_LU_MAX:
            # first and last speed only; the time is scaled to the whole grid (marked ~)
            two = speeds[[0, -1]]
            t2, crD = BestOf(lambda: Campbell(rotor, two, nModes=N_MODES, method="dense", track=False), 1)
            tD = t2 * N_SPEEDS / 2
            errD = MaxRel(ref[[0, -1]], Sorted(crD))
        tM, cM, mr = BestWallAndCpu(lambda: ModalAnalysis(rotor, 2000.0, nModes=N_MODES), rep)
        tMd = errM = None
        if dense and n <= DENSE_LU_MAX:
            tMd, md = BestOf(lambda: ModalAnalysis(rotor, 2000.0, nModes=N_MODES, method="dense"), 1)
            errM = MaxRel(mr.eigenvalues, md.eigenvalues)
        tU, cU, ur = BestWallAndCpu(lambda: UnbalanceResponse(rotor, uspeeds), rep)
        tUd = None
        if dense and n <= DENSE_LU_MAX:
            tUd, ud = BestOf(lambda: UnbalanceResponse(rotor, uspeeds, method="dense"), 1)
        tracemalloc.start()
        Campbell(rotor, speeds, nModes=N_MODES, tolerance=TOLERANCE)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        rows.append((n, tC, tM, tU, peak, cC, cM, cU))

        def F(v, fmt):
            return format(v, fmt) if v is not None else "-".rjust(len(format(1.0, fmt)))
        print(f"{17 * k:6d} {n:6d} | {tC:9.3f} {F(tB, '11.2f')} {F(tB and tB / tC, '6.1f')} "
              f"{F(errB, '8.1e')} {F(tD, '11.2f')} {F(tD and tD / tC, '6.1f')} {F(errD, '8.1e')} | "
              f"{tM:7.3f} {F(tMd, '7.2f')} {F(errM, '8.1e')} | {tU:7.3f} {F(tUd, '8.2f')} "
              f"{F(tUd and tUd / tU, '6.1f')} | {peak / 1e6:7.1f} {peak / n:6.0f}", flush=True)
        print(f"{'':15s}CPU time: Campbell {cC:.3f} s, modal {cM:.3f} s, unbalance {cU:.3f} s; "
              f"load average {os.getloadavg()[0]:.1f}")
        print(f"{'':15s}Campbell info: basis {cr.info.get('basisSize')}, enrichments "
              f"{cr.info.get('enrichments')}, full-model fallbacks {cr.info.get('fullFallbacks')}, "
              f"modes checked with explicit residuals {cr.info.get('explicitResiduals')}, "
              f"max error estimate {cr.info.get('maxErrorEstimate', 0.0):.1e}", flush=True)
    n = np.array([r[0] for r in rows], float)
    big = n >= 1000
    for j, name in ((1, "Campbell"), (2, "modal (one speed)"), (3, "unbalance")):
        for kind, jj in (("wall", j), ("CPU", j + 4)):
            t = np.array([r[jj] for r in rows])
            print(f"fitted exponent {name:18s} ({kind:4s}): all sizes {FitExponent(n, t):.2f}; n >= 1000: "
                  f"{FitExponent(n[big], t[big]) if big.sum() > 1 else float('nan'):.2f}")
    peak = np.array([r[4] for r in rows], float)
    print(f"fitted exponent peak memory      : {FitExponent(n, peak):.2f}; n >= 1000: "
          f"{FitExponent(n[n >= 1000], peak[n >= 1000]) if (n >= 1000).sum() > 1 else float('nan'):.2f}")


#: Newton tolerance of the Exudyn rows (see ExudynSteps)
NEWTON_TOLERANCE = 1e-8


def ExudynSteps(folder):
    """Set-up and per-step CPU cost of Exudyn's generalized-alpha on the full FE rotor.

    ``CreateFlexibleRotor`` at a prescribed 50 Hz (sparse constant matrices, symbolic unbalance
    loads, EigenSparse, modified Newton), h = 1e-5 s. Set-up = build + Assemble + the first
    Jacobian and its factorisation (a 10-step run minus 10 steps); per step = the difference of a
    110-step and a 10-step run over 100 steps; best of 2, CPU time of this process. Newton tolerance
    1e-8 (Exudyn's default): SimulateTime's 1e-10 lies below the residual's round-off on the finest
    meshes (0.23 mm elements, stiffness entries ~1e16 N/m), where Newton then fails and Exudyn
    halves the step again and again (one Newton iteration per step at 1e-8). Reference in
    the same run: the same rotor object without its jacobianUserFunction (Exudyn then
    differentiates the object numerically: the former default), up to 2180 coordinates.
    """
    import exudyn as exu

    from exurotor.builders.flexible import CreateFlexibleRotor
    from exurotor.builders.simulate import SimulateTime
    h = 1e-5
    print(f"\nExudyn: generalized-alpha on CreateFlexibleRotor (sparse, EigenSparse), h = {h:g} s, CPU time")

    def Run(rotor, steps, numericalJacobian):
        c = time.process_time()
        mbs = exu.SystemContainer().AddSystem()
        items = CreateFlexibleRotor(mbs, rotor, speed=2 * np.pi * 50.0, useSparse=True, reducedModes=None)
        if numericalJacobian:
            mbs.SetObjectParameter(items.object, "jacobianUserFunction", 0)
        mbs.Assemble()
        SimulateTime(mbs, steps * h, stepSize=h, solver="GeneralizedAlpha", linearSolver="EigenSparse",
                     newtonTolerance=NEWTON_TOLERANCE, progress=False)
        return time.process_time() - c

    rows = {False: [], True: []}
    print(f"{'elements':>8s} {'n':>6s} {'set-up s':>9s} {'us/step':>8s} {'us/step/n':>9s} | "
          f"{'former: set-up s':>16s} {'us/step':>8s}")
    for k in (4, 8, 16, 32, 64, 256):
        rotor = LoadRotorModel(Write(folder, k))
        out = []
        for numerical in (False, True):
            if numerical and rotor.ndof > 2200:
                out.append(None)
                continue
            t10 = min(Run(rotor, 10, numerical) for _ in range(2))
            t110 = min(Run(rotor, 110, numerical) for _ in range(2))
            step = max((t110 - t10) / 100, 1e-9)
            setup = max(t10 - 10 * step, 1e-9)
            rows[numerical].append((rotor.ndof, setup, step))
            out.append((setup, step))
        (su, st), former = out
        fs = f"{former[0]:16.3f} {former[1] * 1e6:8.1f}" if former else f"{'-':>16s} {'-':>8s}"
        print(f"{17 * k:8d} {rotor.ndof:6d} {su:9.3f} {st * 1e6:8.1f} {st * 1e6 / rotor.ndof:9.3f} | {fs}",
              flush=True)
    for numerical, label in ((False, "analytic Jacobian (default)"), (True, "numerical Jacobian (former)")):
        r = np.array(rows[numerical], float)
        r = r[r[:, 2] > 1e-8]   # a step cost below the run-to-run scatter of the set-up is not resolved
        big = r[:, 0] >= 1000
        print(f"fitted exponent, {label}: set-up {FitExponent(r[:, 0], r[:, 1]):.2f}, per step "
              f"{FitExponent(r[:, 0], r[:, 2]):.2f} (n >= 1000: set-up "
              f"{FitExponent(r[big, 0], r[big, 1]) if big.sum() > 1 else float('nan'):.2f}, per step "
              f"{FitExponent(r[big, 0], r[big, 2]) if big.sum() > 1 else float('nan'):.2f})")


def _ProcessCpu():
    """CPU time (user + system, s) of the calling process, all its threads."""
    import resource
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def _WarmUp(case):
    """Imports and the model file, in a worker (as the serial run's warm-up does in this process)."""
    from exurotor.sweeps.tasks import LogDecTask
    LogDecTask(dict(case))


def _SchedulerGroups():
    """How the kernel shares the CPU: 'per session' with autogroup scheduling, else 'per process'."""
    try:
        with open("/proc/sys/kernel/sched_autogroup_enabled") as f:
            return "per session (autogroup)" if f.read().strip() == "1" else "per process"
    except OSError:
        return "unknown"


def DaskSweep(folder):
    """40 LogDecTask cases on the 4352-element model: serial, then 2 local Dask workers.

    The workers are those of ``MakeExecutor("dask")`` (:mod:`exurotor.sweeps.daskworkers`). Their
    start-up and warm-up (imports, model file) are timed apart from the sweep, as the serial run's
    warm-up is; CPU time is counted per process (workers from ``getrusage`` inside them, the
    scheduler and client in this process).
    """
    import distributed

    from exurotor.sweeps import BlasThreadLimit, MonteCarloCases, RunSweep
    from exurotor.sweeps.daskworkers import LocalDaskCluster
    from exurotor.sweeps.tasks import LogDecTask
    model = str(Write(folder, 256))
    cases = MonteCarloCases({"model": model, "rpm": [0.0, 15000.0, 3], "nModes": 4},
                            {"bearing.cxxFactor": {"kind": "lognormal", "median": 2.5, "sigma": 0.4},
                             "bearing[1].kxyFactor": {"kind": "uniform", "low": 0.5, "high": 1.5}},
                            40, seed=1)
    _WarmUp(cases[0])
    load0 = os.getloadavg()[0]
    with BlasThreadLimit(1):
        t0, c0 = time.perf_counter(), _ProcessCpu()
        serial = RunSweep(LogDecTask, cases, progress=False)
        tSerial, cSerial = time.perf_counter() - t0, _ProcessCpu() - c0
    load1 = os.getloadavg()[0]
    t0 = time.perf_counter()
    with LocalDaskCluster(2) as cluster, distributed.Client(cluster) as client:
        tStart = time.perf_counter() - t0
        t1 = time.perf_counter()
        client.run(_WarmUp, cases[0])
        tWarm = time.perf_counter() - t1
        w0, p0 = client.run(_ProcessCpu), _ProcessCpu()
        t1 = time.perf_counter()
        pooled = RunSweep(LogDecTask, cases, executor=client.get_executor(), progress=False)
        tDask = time.perf_counter() - t1
        w1, p1 = client.run(_ProcessCpu), _ProcessCpu()
    load2 = os.getloadavg()[0]
    cWorkers = [w1[k] - w0[k] for k in w1]
    same = np.array_equal(serial.outputs["minLogDec"], pooled.outputs["minLogDec"])
    print(f"\nDask sweep: 40 cases of LogDecTask (3 speeds, 4 modes) on the 4352-element model "
          f"(n = {4 * 4353}), 2 local workers (MakeExecutor('dask')); CPU shared {_SchedulerGroups()}")
    print(f"serial: wall {tSerial:.1f} s, CPU {cSerial:.1f} s ({cSerial / len(cases):.2f} s per case; the process "
          f"had {100 * cSerial / tSerial:.0f} % of a core)")
    print(f"Dask: cluster start-up {tStart:.1f} s, worker warm-up {tWarm:.1f} s, sweep wall {tDask:.1f} s; "
          f"worker CPU {' + '.join(f'{c:.1f}' for c in cWorkers)} s ({sum(cWorkers) / len(cases):.2f} s per case), "
          f"scheduler and client {p1 - p0:.1f} s; the workers had {100 * sum(cWorkers) / tDask:.0f} % of a core together")
    print(f"wall speed-up: sweep {tSerial / tDask:.2f}x, with start-up and warm-up "
          f"{tSerial / (tDask + tStart + tWarm):.2f}x; CPU-bound speed-up (serial CPU / busiest worker's CPU, "
          f"what two free cores would give): {cSerial / max(cWorkers):.2f}x; results identical: {same}")
    print(f"load average (1 min) before serial / before Dask / after: {load0:.1f} / {load1:.1f} / {load2:.1f} (2 cores)")


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="the two smallest sizes only (a check that the script runs)")
    ap.add_argument("--no-dask", action="store_true")
    ap.add_argument("--no-exudyn", action="store_true")
    ap.add_argument("--no-dense", action="store_true", help="sparse paths only (no dense references)")
    a = ap.parse_args(argv)
    print(f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}, load average "
          f"{os.getloadavg()[0]:.2f} (2 cores), DENSE_BASIS_MAX_DOF = {reducedbasis.DENSE_BASIS_MAX_DOF}")
    with tempfile.TemporaryDirectory() as folder:
        if not a.no_dense:
            Crossover()
        Scaling(folder, a.quick, a.no_dense)
        if not a.no_exudyn:
            ExudynSteps(folder)
        if not a.no_dask:
            DaskSweep(folder)
    return 0


if __name__ == "__main__":
    sys.exit(main())
