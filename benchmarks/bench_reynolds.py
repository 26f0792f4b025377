"""Benchmark of the compressible Reynolds solver (exurotor.reynolds).

Targets: static solve on a 72 x 24 grid <= 20 ms; dynamic coefficients at 20 frequencies <= 0.2 s;
near-linear growth of the solve time with the grid size; ratio against a generic approach on the
same grid (scipy.optimize.root with a finite-difference Jacobian) and accuracy of both.

Run:  .venv/bin/python benchmarks/bench_reynolds.py [--quick]
"""

import argparse
import math
import statistics
from pathlib import Path

import numpy as np
from scipy.optimize import root

from exurotor.reynolds.grid import Grid
from exurotor.reynolds.modelfile import LoadGasBearing
from exurotor.reynolds.perturbation import DynamicCoefficients
from exurotor.reynolds.static import FilmGridFor, FilmOperator, SolveStatic, StaticStiffness
from exurotor.reynolds.validation import FiniteDifferenceStiffness

# the script's folder is on sys.path (Python adds it for `python benchmarks/<name>.py`)
from timing import BestOf, Timings

MODEL = Path(__file__).resolve().parents[1] / "models" / "gas_bearing.toml"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    b = LoadGasBearing(MODEL)
    pos = (0.0, -0.1 * b.clearance)
    g = Grid(72, 24)
    SolveStatic(b, pos, grid=g)  # warm-up (grid geometry, imports)
    nRep = 5 if a.quick else 20

    print("== static solve, studied bearing (8 bar, 0 rpm, eps = 0.1), 72 x 24 ==")
    times, s = Timings(lambda: SolveStatic(b, pos, grid=g), nRep)
    tMed, tMin = statistics.median(times), min(times)
    print(f"time median {tMed * 1e3:.2f} ms (min {tMin * 1e3:.2f} ms), Newton iterations {s.iterations}; "
          f"target 20 ms -> ratio target/median {0.020 / tMed:.2f}")

    print("\n== dynamic coefficients at 20 frequencies (0..1 kHz), incl. B(w), 72 x 24 ==")
    w = 2 * math.pi * np.linspace(0.0, 1000.0, 20)
    times, r = Timings(lambda: DynamicCoefficients(s, w), max(3, nRep // 4))
    dMed, dMin = statistics.median(times), min(times)
    print(f"time median {dMed:.3f} s (min {dMin:.3f} s); target 0.2 s -> ratio target/median {0.2 / dMed:.2f}")

    print("\n== solve time vs grid (static + 20-frequency dynamic) ==")
    print(f"{'grid':>9} {'unknowns':>9} {'static ms':>10} {'dyn20 s':>9} {'static us/unknown':>18} {'Fy (N)':>10}")
    grids = [Grid(36, 12), Grid(72, 24), Grid(144, 48)] + ([] if a.quick else [Grid(288, 96)])
    rows = []
    for gg in grids:
        SolveStatic(b, pos, grid=gg)
        times, ss = Timings(lambda: SolveStatic(b, pos, grid=gg), 3)
        ts = statistics.median(times)
        td, _ = BestOf(lambda: DynamicCoefficients(ss, w), 1)
        n = gg.nUnknowns
        rows.append((n, ts, td))
        print(f"{gg.nTheta:>4}x{gg.nZ:<4} {n:>9} {ts * 1e3:>10.2f} {td:>9.3f} {ts / n * 1e6:>18.3f} {ss.force[1]:>10.4f}")
    for (n1, t1, d1), (n2, t2, d2) in zip(rows[:-1], rows[1:]):
        print(f"growth exponent {n1}->{n2} unknowns: static {math.log(t2 / t1) / math.log(n2 / n1):.2f}, "
              f"dynamic {math.log(d2 / d1) / math.log(n2 / n1):.2f} (1 = linear)")

    print("\n== generic approach on the same 72 x 24 grid: scipy.optimize.root('hybr'), finite-difference Jacobian ==")
    fg = FilmGridFor(b, g)
    op = FilmOperator(b, fg, 0.0, pos[0] / b.clearance, pos[1] / b.clearance, b.InjectorGaps(), "auto")
    p0 = op.AerostaticStart()
    tGen, sol = BestOf(lambda: root(op.Residual, p0, method="hybr", options={"xtol": 1e-12}), 1)
    pGen = op.Full(sol.x)
    fGen = -b.gas.ambientPressure * b.radius ** 2 * np.array([fg.areaFlat * (pGen - 1) @ fg.nodeCos,
                                                               fg.areaFlat * (pGen - 1) @ fg.nodeSin])
    print(f"generic: {tGen:.3f} s, success {sol.success}, nfev {sol.nfev}, |R|inf {np.max(np.abs(sol.fun)):.2e}, "
          f"Fy {fGen[1]:.8f} N")
    print(f"exurotor Newton: {tMed * 1e3:.2f} ms, |R|inf {s.residualHistory[-1]:.2e}, Fy {s.force[1]:.8f} N")
    print(f"speed-up (generic / exurotor): {tGen / tMed:.0f}x; force difference {abs(fGen[1] - s.force[1]):.2e} N")

    print("\n== generic stiffness: central finite differences of the nonlinear solver (5 solves) vs perturbation ==")
    tFd, (Kfd, _) = BestOf(lambda: FiniteDifferenceStiffness(b, pos, g), 1)
    times, K = Timings(lambda: StaticStiffness(s), nRep)
    kMed = statistics.median(times)
    print(f"FD: {tFd * 1e3:.1f} ms, perturbation: {kMed * 1e3:.2f} ms, ratio {tFd / kMed:.0f}x, "
          f"max rel difference {np.max(np.abs(K - Kfd)) / np.max(np.abs(Kfd)):.2e}")


if __name__ == "__main__":
    main()
