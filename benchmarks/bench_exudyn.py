"""Exudyn time integration of the 17-element benchmark rotor (models/fe17_benchmark.toml) at 100 Hz.

Prints, per variant: wall time per simulated second, the disc amplitude error against the harmonic
(frequency-domain) solution, and the speed-up against the baseline run in the same process (dense
matrices, unbalance in the Python force user function). Profile (0.5 s runs, h = 2.5e-5): the C++
part alone (no user function) takes 0.34 s/s, the Python force function adds ~10 us per step
(0.74 s/s); the symbolic unbalance loads remove it (0.25 s/s). Target: <= 1 s wall per simulated second at validation accuracy (<= 1e-4).

Run: .venv/bin/python benchmarks/bench_exudyn.py [simulatedSeconds]
"""

import math
import os
import sys
from pathlib import Path

os.environ.setdefault("EXUDYN_SUPPRESS_UI_WINDOW_OPEN", "1")
os.environ.setdefault("EXUDYN_NO_USER_SETTINGS", "1")
os.environ.setdefault("EXUROTOR_NO_PROGRESS", "1")

import scipy.sparse.linalg as spl  # noqa: E402

import exudyn as exu  # noqa: E402

from exurotor.builders.flexible import CreateFlexibleRotor  # noqa: E402
from exurotor.builders.simulate import HarmonicComponent, SimulateTime  # noqa: E402
from exurotor.model.modelio import LoadRotorModel  # noqa: E402

MODEL = Path(__file__).resolve().parents[1] / "models" / "fe17_benchmark.toml"
SPEED = 2 * math.pi * 100.0
DISC = 6


def Run(model, X, endTime, h, useSparse=True, rho=0.9, unbalanceForm="auto"):
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, model, speed=SPEED, sensorNodes=[DISC], useSparse=useSparse,
                                unbalanceForm=unbalanceForm,
                                initialDisplacement=X.real, initialVelocity=(1j * SPEED * X).real)
    mbs.Assemble()
    res = SimulateTime(mbs, endTime, stepSize=h, solver="GeneralizedAlpha", spectralRadius=rho,
                       linearSolver="EigenSparse" if useSparse else "EXUdense", progress=False)
    t, x, y = items.Displacement(DISC)
    ix, iy = model.lateralDofs[DISC]
    win = (endTime - 0.1, endTime)
    ex = abs(HarmonicComponent(t, x, SPEED, window=win)) / abs(X[ix]) - 1
    ey = abs(HarmonicComponent(t, y, SPEED, window=win)) / abs(X[iy]) - 1
    return res.wallTimePerSimulatedSecond, max(abs(ex), abs(ey))


def main():
    endTime = float(sys.argv[1]) if len(sys.argv) > 1 else 1.0
    model = LoadRotorModel(MODEL)
    S = model.Matrices(SPEED)
    X = spl.spsolve((S.K - SPEED ** 2 * S.M + 1j * SPEED * (S.C + SPEED * S.G)).tocsc(),
                    model.UnbalanceForce(SPEED))
    print(f"fe17 benchmark: {model.ndof} FE coordinates + spin, spin 100 Hz, {endTime:g} s simulated")
    print(f"harmonic disc amplitude |X| = {abs(X[4 * DISC]):.6e} m, |Y| = {abs(X[4 * DISC + 1]):.6e} m")
    base, baseErr = Run(model, X, endTime, 2.5e-5, useSparse=False, unbalanceForm="python")
    print(f"{'variant (GA, rho_inf = 0.9)':52s} {'wall/sim s':>10s} {'amp. error':>11s} {'speed-up':>9s}")
    print(f"{'baseline: dense EXUdense, Python UF, h = 2.5e-5':52s} {base:10.3f} {baseErr:11.2e} {1.0:9.2f}")
    for form in ("python", "symbolic"):
        for h in (1e-4, 5e-5, 2.5e-5):
            wt, err = Run(model, X, endTime, h, unbalanceForm=form)
            label = f"sparse EigenSparse, {form} unbalance, h = {h:g}"
            print(f"{label:52s} {wt:10.3f} {err:11.2e} {base / wt:9.2f}")
    print("target: <= 1 s wall per simulated second at amplitude error <= 1e-4 (GA sparse, h = 2.5e-5)")


if __name__ == "__main__":
    main()
