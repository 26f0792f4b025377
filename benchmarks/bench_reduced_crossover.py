"""Crossover of the reduced (Craig–Bampton) FE rotor against the full FE model in Exudyn, at equal accuracy.

The 1 m, 40 mm shaft of models/fe17_benchmark.toml (disc at 6/17 of the length, its bearings at
the ends, 100 Hz unbalance) meshed with n = 4 ... 272 equal elements. Per mesh and model (full:
sparse matrices; reduced: stations 0, disc, n plus N fixed-interface modes, N by the automatic rule
``AutoModeCount`` at the 100 Hz spin, dense matrices), GA (spectral radius 0.9) at the largest step
of STEPS whose disc amplitude error against the harmonic solution of the *full* model of that mesh
is <= 2e-4 (both models started on their own harmonic solutions; harmonic component of the last
0.1 s of SIMULATED seconds). Printed: that step, the error, the CPU time per simulated second
(``time.process_time``), the build time (Assemble included; the reduction's eigen-solution for the
reduced model) and the ratio full / reduced. The crossover is the smallest n from which the
reduced model is faster.

The machine may be shared: CPU time is less sensitive to load than wall time; ratios in the same
run are the robust numbers.

Run: .venv/bin/python benchmarks/bench_reduced_crossover.py [n1 n2 ...]
"""

import sys
import time

from timing import QuietEnvironment  # noqa: E402  (standard library only: numpy is not loaded yet)

QuietEnvironment(oneBlasThread=False)

import numpy as np  # noqa: E402
import scipy.sparse.linalg as spl  # noqa: E402

import exudyn as exu  # noqa: E402

from exurotor.builders.flexible import CreateFlexibleRotor  # noqa: E402
from exurotor.builders.simulate import HarmonicComponent, SimulateTime  # noqa: E402
from exurotor.model.components import Disc, LinearBearing, Unbalance  # noqa: E402
from exurotor.model.material import STEEL  # noqa: E402
from exurotor.model.reduction import AutoModeCount, ReducedRotorModel  # noqa: E402
from exurotor.model.rotor import RotorModel  # noqa: E402
from exurotor.model.shaft import ShaftElement  # noqa: E402
from exurotor.units import TWO_PI  # noqa: E402

SPEED = TWO_PI * 100.0
TOLERANCE = 2e-4
SIMULATED = 0.3
STEPS = (6.25e-5, 5e-5, 4e-5, 3.2e-5, 2.5e-5)
MESHES = (4, 8, 17, 34, 68, 136, 272)


def Shaft(n):
    """The fe17 benchmark rotor's shaft, disc, bearings and unbalance on n equal elements."""
    disc = int(round(6 * n / 17))
    return RotorModel([ShaftElement(1.0 / n, 0.04, STEEL)] * n,
                      discs=[Disc(disc, 8.0, 0.08, 0.045)],
                      bearings=[LinearBearing(0, kxx=2e7, kyy=3e7, cxx=200.0, cyy=200.0),
                                LinearBearing(n, kxx=1e6, kyy=1.5e6, kxy=1e5, kyx=-1e5, cxx=600.0, cyy=600.0)],
                      unbalances=[Unbalance(disc, 2e-4)]), disc


def Harmonic(model):
    S = model.Matrices(SPEED)
    return spl.spsolve((S.K - SPEED ** 2 * S.M + 1j * (SPEED * (S.C + SPEED * S.G))).tocsc(),
                       model.UnbalanceForce(SPEED))


def AutoN(model, disc):
    """N of the automatic rule at the 100 Hz spin (docs/exudyn_layer.md)."""
    probe = ReducedRotorModel(model, [0, disc, model.nNodes - 1], min(40, 4 * (model.nNodes - 3)))
    f = np.r_[probe.basis.modeFrequencies, probe.basis.firstNeglectedFrequency] / TWO_PI
    return AutoModeCount(f, SPEED / TWO_PI)


def Run(model, disc, Xref, h, N):
    """(build CPU s, CPU s per simulated s, amplitude error) of one run."""
    c = time.process_time()
    mbs = exu.SystemContainer().AddSystem()
    X0 = Xref
    if N is not None:
        X0 = ReducedRotorModel(model, [0, disc, model.nNodes - 1], N)
        X0 = X0.Expand(Harmonic(X0))
    items = CreateFlexibleRotor(mbs, model, speed=SPEED, sensorNodes=[disc], useSparse=N is None,
                                reducedModes=N, initialDisplacement=X0.real, initialVelocity=(1j * SPEED * X0).real)
    mbs.Assemble()
    tb = time.process_time() - c
    c = time.process_time()
    SimulateTime(mbs, SIMULATED, stepSize=h, solver="GeneralizedAlpha",
                 linearSolver="EigenSparse" if N is None else "EXUdense", progress=False)
    tc = (time.process_time() - c) / SIMULATED
    t, x, y = items.Displacement(disc)
    win = (SIMULATED - 0.1, SIMULATED)
    err = max(abs(abs(HarmonicComponent(t, s, SPEED, window=win)) / abs(Xref[4 * disc + k]) - 1)
              for k, s in enumerate((x, y)))
    return tb, tc, err


def BestStep(model, disc, Xref, N):
    """(h, build s, CPU s per simulated s, error) at the largest step of STEPS meeting TOLERANCE."""
    for h in STEPS:
        tb, tc, err = Run(model, disc, Xref, h, N)
        if err <= TOLERANCE:
            return h, tb, tc, err
    raise RuntimeError(f"no step of {STEPS} meets {TOLERANCE} (N = {N})")


def main():
    meshes = [int(a) for a in sys.argv[1:]] or list(MESHES)
    print(f"GA (rho 0.9), 100 Hz unbalance, amplitude error <= {TOLERANCE:g}, each model at its largest step "
          f"of {[f'{h * 1e6:g}' for h in STEPS]} us; CPU s per simulated s ({SIMULATED:g} s simulated)")
    print(f"{'elements':>8s} {'coords':>6s} | {'full h us':>9s} {'err':>8s} {'CPU/s':>7s} {'build':>6s} | "
          f"{'N':>3s} {'coords':>6s} {'h us':>5s} {'err':>8s} {'CPU/s':>7s} {'build':>6s} | {'full/red':>8s}")
    for n in meshes:
        model, disc = Shaft(n)
        Xref = Harmonic(model)
        hf, bf, cf, ef = BestStep(model, disc, Xref, None)
        N = AutoN(model, disc)
        hr, br, cr, er = BestStep(model, disc, Xref, N)
        print(f"{n:8d} {model.ndof:6d} | {hf * 1e6:9.1f} {ef:8.1e} {cf:7.3f} {bf:6.3f} | {N:3d} {12 + N:6d} "
              f"{hr * 1e6:5.1f} {er:8.1e} {cr:7.3f} {br:6.3f} | {cf / cr:8.2f}", flush=True)


if __name__ == "__main__":
    main()
