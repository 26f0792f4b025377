"""Exudyn time integration of the reduced (Craig–Bampton) FE rotor against the full FE model.

Part 1, the 17-element rig (models/fe17_benchmark.toml) at 100 Hz spin: per variant (model,
integrator, step, reducedSlopes), the wall and CPU time (``time.process_time``) of the simulation, the disc
amplitude error against the full model's harmonic solution, and the ratios against the baseline
measured in the same run (full model, GA, h = 25 us, the baseline of the issue) and against the
full model at its own largest step meeting the 2e-4 amplitude error (GA, h = 40 us: equal accuracy). Each
run starts on its own model's harmonic solution (steady state from t = 0) and the amplitude is the
harmonic component of the last 0.1 s. Build time (with the reduction) is given separately.

Part 2, a 1088-element shaft (4356 coordinates) with two cubic supports as symbolic station connectors and
a disc: wall and CPU time per simulated second, full (0.002 s simulated, 40 steps: it is slow) vs reduced.

The machine may be shared: CPU time is less sensitive to load than wall time; ratios in the same
run are the robust numbers.

Run: .venv/bin/python benchmarks/bench_time_reduced.py [simulatedSeconds]
"""

import math
import sys
import time
from pathlib import Path

from timing import QuietEnvironment  # noqa: E402  (standard library only: numpy is not loaded yet)

QuietEnvironment(oneBlasThread=False)

import numpy as np  # noqa: E402
import scipy.sparse.linalg as spl  # noqa: E402

import exudyn as exu  # noqa: E402

from exurotor.builders.flexible import CreateFlexibleRotor  # noqa: E402
from exurotor.builders.simulate import HarmonicComponent, SimulateTime  # noqa: E402
from exurotor.laws.cubic import CubicSupport  # noqa: E402
from exurotor.model.components import Disc, LinearBearing, Unbalance  # noqa: E402
from exurotor.model.material import STEEL  # noqa: E402
from exurotor.model.modelio import LoadRotorModel  # noqa: E402
from exurotor.model.rotor import RotorModel  # noqa: E402
from exurotor.model.shaft import ShaftElement  # noqa: E402

MODEL = Path(__file__).resolve().parents[1] / "models" / "fe17_benchmark.toml"
SPEED = 2 * math.pi * 100.0
DISC = 6


def Harmonic(model):
    S = model.Matrices(SPEED)
    return spl.spsolve((S.K - SPEED ** 2 * S.M + 1j * (SPEED * (S.C + SPEED * S.G))).tocsc(),
                       model.UnbalanceForce(SPEED))


def Clocks(function):
    """(wall s, CPU s, result) of one call."""
    w, c = time.perf_counter(), time.process_time()
    out = function()
    return time.perf_counter() - w, time.process_time() - c, out


def Run(model, Xfull, endTime, solver, h, N=None, useSparse=True, slopes="all"):
    """(build wall s, wall s, CPU s, amplitude error) of one 100 Hz run of the fe17 rig."""
    def Build():
        mbs = exu.SystemContainer().AddSystem()
        probe = None
        if N is not None:
            probe = CreateFlexibleRotor(exu.SystemContainer().AddSystem(), model, speed=SPEED, reducedModes=N,
                                        reducedSlopes=slopes)
        X0 = Xfull if probe is None else probe.rotorModel.Expand(Harmonic(probe.rotorModel))
        items = CreateFlexibleRotor(mbs, model, speed=SPEED, sensorNodes=[DISC], useSparse=useSparse,
                                    reducedModes=N, reducedSlopes=slopes, initialDisplacement=X0.real,
                                    initialVelocity=(1j * SPEED * X0).real)
        mbs.Assemble()
        return mbs, items
    tb, _, (mbs, items) = Clocks(Build)
    linear = "EigenSparse" if useSparse else "EXUdense"
    tw, tc, _ = Clocks(lambda: SimulateTime(mbs, endTime, stepSize=h, solver=solver, linearSolver=linear,
                                            progress=False))
    t, x, y = items.Displacement(DISC)
    win = (endTime - 0.1, endTime)
    ex = abs(HarmonicComponent(t, x, SPEED, window=win)) / abs(Xfull[4 * DISC]) - 1
    ey = abs(HarmonicComponent(t, y, SPEED, window=win)) / abs(Xfull[4 * DISC + 1]) - 1
    return tb, tw, tc, max(abs(ex), abs(ey))


def LongShaft(nElements=1088):
    """A 1.088 m, 40 mm shaft of ``nElements`` elements, disc in the middle, rigid-ish bearing at node 0."""
    L = 1.088 / nElements
    mid = nElements // 2
    return RotorModel([ShaftElement(L, 0.04, STEEL)] * nElements,
                      discs=[Disc(mid, 8.0, 0.08, 0.045)],
                      bearings=[LinearBearing(0, kxx=2e7, kyy=3e7, cxx=200.0, cyy=200.0)],
                      unbalances=[Unbalance(mid, 2e-4)]), nElements


def RunLong(model, nEnd, endTime, N):
    law = CubicSupport(1e6, 1.5e6, cubicStiffness=5e11, damping=300.0, cubicDamping=1e3, form="radial")
    laws = [(nEnd, law), (nEnd // 4 * 3, CubicSupport(5e5, 5e5, cubicStiffness=1e11, damping=100.0))]

    def Build():
        mbs = exu.SystemContainer().AddSystem()
        # sparse matrices for the full model, dense ones for the small reduced model
        items = CreateFlexibleRotor(mbs, model, speed=SPEED, stationLaws=laws, sensorNodes=[nEnd], reducedModes=N,
                                    symbolic=True, useSparse=N is None)
        mbs.Assemble()
        return mbs, items
    tb, _, (mbs, items) = Clocks(Build)
    linear = "EigenSparse" if N is None else "EXUdense"
    tw, tc, _ = Clocks(lambda: SimulateTime(mbs, endTime, stepSize=5e-5, solver="GeneralizedAlpha",
                                            linearSolver=linear, progress=False))
    return tb, tw / endTime, tc / endTime, items


def main():
    endTime = float(sys.argv[1]) if len(sys.argv) > 1 else 1.0
    model = LoadRotorModel(MODEL)
    Xfull = Harmonic(model)
    print(f"Part 1: fe17 rig, {model.ndof} FE coordinates + spin, spin 100 Hz, {endTime:g} s simulated")
    # (label, solver, h, N, sparse, reducedSlopes); the first is the stated baseline, the third the
    # full model at its largest step meeting 2e-4 (the equal-accuracy reference)
    variants = [
        ("full, GA, h = 25 us (baseline)", "GeneralizedAlpha", 2.5e-5, None, True, "all"),
        ("full, GA, h = 25 us, dense", "GeneralizedAlpha", 2.5e-5, None, False, "all"),
        ("full, GA, h = 40 us (equal accuracy)", "GeneralizedAlpha", 4e-5, None, True, "all"),
        ("reduced N = 8, GA, h = 25 us", "GeneralizedAlpha", 2.5e-5, 8, True, "all"),
        ("reduced N = 8, GA, h = 25 us, dense", "GeneralizedAlpha", 2.5e-5, 8, False, "all"),
        ("reduced N = 8, GA, h = 40 us, dense", "GeneralizedAlpha", 4e-5, 8, False, "all"),
        ("reduced N = 16, GA, h = 25 us, dense", "GeneralizedAlpha", 2.5e-5, 16, False, "all"),
        ("reduced N = 8, RK44, h = 40 us", "RK44", 4e-5, 8, True, "all"),
        ("reduced N = 8, RK44, h = 50 us", "RK44", 5e-5, 8, True, "all"),
        ("reduced N = 8, RK44, h = 40 us, dense", "RK44", 4e-5, 8, False, "all"),
        ("reduced N = 8 discs, GA, h = 40 us, dense", "GeneralizedAlpha", 4e-5, 8, False, "discs"),
        ("reduced N = 8 discs, RK44, h = 125 us, dense", "RK44", 1.25e-4, 8, False, "discs"),
        ("reduced N = 8 discs, RK44, h = 160 us, dense", "RK44", 1.6e-4, 8, False, "discs"),
    ]
    print("'discs': reducedSlopes='discs' (only the disc station keeps its slopes)")
    print(f"{'variant':46s} {'build s':>8s} {'wall s':>8s} {'CPU s':>8s} {'amp. err':>9s} "
          f"{'wall x':>7s} {'CPU x':>7s} {'CPU x eq.':>9s}")
    base = equal = None
    for label, solver, h, N, sparse, slopes in variants:
        tb, tw, tc, err = Run(model, Xfull, endTime, solver, h, N, sparse, slopes)
        if base is None:
            base = (tw, tc)
        if equal is None and "equal accuracy" in label:
            equal = tc
        eq = f"{equal / tc:9.2f}" if equal is not None else f"{'':9s}"
        print(f"{label:46s} {tb:8.3f} {tw:8.3f} {tc:8.3f} {err:9.2e} {base[0] / tw:7.2f} {base[1] / tc:7.2f} {eq}",
              flush=True)
    print("x: against the baseline; x eq.: CPU against the full model at its largest step meeting 2e-4 (h = 40 us)")
    print("target: amplitude error <= 2e-4 at >= 3x the speed of the full model (GA, h = 25 us)")

    longModel, nEl = LongShaft()
    short = min(endTime, 0.002)
    print(f"\nPart 2: {nEl}-element shaft ({longModel.ndof} coordinates), two cubic supports as station "
          f"connectors, GA h = 50 us, 100 Hz")
    print(f"{'variant':40s} {'build s':>8s} {'wall/sim s':>10s} {'CPU/sim s':>10s}")
    tb, tw, tc, _ = RunLong(longModel, nEl, short, None)
    print(f"{f'full ({short:g} s simulated)':40s} {tb:8.3f} {tw:10.3f} {tc:10.3f}", flush=True)
    tbr, twr, tcr, items = RunLong(longModel, nEl, endTime, 16)
    red = items.rotorModel
    print(f"{f'reduced N = 16 ({endTime:g} s simulated)':40s} {tbr:8.3f} {twr:10.3f} {tcr:10.3f}")
    print(f"reduced: {red.ndof} coordinates, cut-off {red.cutoffFrequency:.0f} Hz, first neglected "
          f"{red.firstNeglectedFrequency:.0f} Hz; ratio full/reduced: wall {tw / twr:.1f}x, CPU {tc / tcr:.1f}x")
    print("target: <= 1 s wall per simulated second")


if __name__ == "__main__":
    np.seterr(all="raise")
    main()
