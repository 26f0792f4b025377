"""Coupling of the transient gas film to the Exudyn rotor: cost per rotor step and growth-rate accuracy.

The validation rotor of models/gas_bearing_transient.toml on two plain transient films (coarse
36 x 12 grid), generalized-alpha without numerical damping, 8900 rpm (below the onset near
9340 rpm), started at the static equilibrium with 0.2 mm/s vertical velocity. For each coupling of
:mod:`exurotor.builders.transientfilm` it prints CPU time per rotor step (this process: robust on a
shared machine), the ratio to the implicit coupling measured in the same
run and the growth rate of the whirl mode from the orbit envelope (against the implicit coupling,
which solves the film at every Newton iterate). Then the cost a film held as Exudyn ODE1
coordinates would have: Exudyn's numerical Jacobian takes one residual evaluation per coordinate
and a dense LU of their number (both measured here on the same grid), per Jacobian update.

Run: .venv/bin/python benchmarks/bench_film_coupling.py [simulatedSeconds]
"""

import os
import sys
import time

os.environ.setdefault("EXUDYN_SUPPRESS_UI_WINDOW_OPEN", "1")
os.environ.setdefault("EXUROTOR_NO_PROGRESS", "1")

import numpy as np
import scipy.linalg as sla

from exurotor.analysis.gaswhirl import OrbitGrowth
from exurotor.reynolds.static import FilmGridFor, FilmOperator, SolveStatic
from exurotor.reynolds.transient import CoarseGrid
from exurotor.studies.gas_bearing_transient import LoadWhirlModel, SimulateWhirl
from exurotor.units import RpmToRadPerS


def Main(endTime):
    m = LoadWhirlModel()
    grid = CoarseGrid(m.plain)
    speed = RpmToRadPerS(8900.0)
    h = 1e-4                                            # 64 steps per revolution at 9340 rpm
    rows = {}
    for coupling in ("linearised", "implicit"):
        c0 = time.process_time()
        run = SimulateWhirl(m, m.plain, speed, endTime, grid, coupling=coupling, stepSize=h)
        cpu = time.process_time() - c0
        g, w = OrbitGrowth(run.t, run.x, run.y, start=0.25)
        rows[coupling] = (cpu / run.steps, g, w / speed)
        print(f"{coupling:>10}: {1e3 * cpu / run.steps:7.2f} ms CPU per rotor step, growth rate {g:8.3f} 1/s, "
              f"whirl frequency ratio {w / speed:.4f}", flush=True)
    base, ref = rows["implicit"][0], rows["implicit"][1]
    for k, (c, g, _) in rows.items():
        print(f"{k:>10}: cost ratio to implicit {c / base:5.2f}, growth-rate error vs implicit {g - ref:+.4f} 1/s")
    # ODE1 alternative: n film unknowns per bearing as Exudyn coordinates
    sol = SolveStatic(m.plain, (10e-6, -3e-6), speed, grid)
    op = FilmOperator(m.plain, FilmGridFor(m.plain, grid), sol.bearingNumber, 0.4, -0.12, sol.gaps)
    p = sol.pressure.ravel()[op.fg.interior]
    n = 2 * p.size
    c0 = time.process_time()
    for _ in range(n):
        op.Residual(p)
    res = time.process_time() - c0
    A = np.random.default_rng(0).standard_normal((n, n)) + n * np.eye(n)
    c0 = time.process_time()
    sla.lu_factor(A)
    lu = time.process_time() - c0
    print(f"ODE1 film states: {n} coordinates (2 bearings); one numerical Jacobian = {n} residuals {1e3 * res:.1f} ms "
          f"+ dense LU {1e3 * lu:.1f} ms = {(res + lu) / rows['linearised'][0]:.1f} linearised rotor steps")


if __name__ == "__main__":
    Main(float(sys.argv[1]) if len(sys.argv) > 1 else 0.1)
