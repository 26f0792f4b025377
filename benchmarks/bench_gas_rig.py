"""Benchmark: Campbell of the gas-bearing rig (frequency-dependent film, extra coordinates) and a 50 x 50
(Kp, Kd) damping map on the 4-mode reduced model; ratios against baselines measured in the same run.

Targets: Campbell with 100 speeds <= 1 s; damping map 50 x 50 <= 2 s.
Run: .venv/bin/python benchmarks/bench_gas_rig.py
"""

import time

import numpy as np

from exurotor.analysis.campbell import Campbell
from exurotor.control.pd import ClosedLoopModes, DampingMap, RotorStateSpace
from exurotor.control.reduction import PseudoModalReduction
from exurotor.studies.gas_bearing_rig import LoadGasBearingRig


def Main():
    rig = LoadGasBearingRig(speedsRpm=[0, 2000, 4000, 6000, 9000, 12000, 15000, 18000])
    speeds = np.linspace(0, 300, 100) * 2 * np.pi
    Campbell(rig.rotor, speeds[:3], nModes=4)       # warm-up
    t = time.perf_counter()
    cr = Campbell(rig.rotor, speeds, nModes=4, method="reduced", track=False, keepShapes=False)
    tRed = time.perf_counter() - t
    t = time.perf_counter()
    cd = Campbell(rig.rotor, speeds, nModes=4, method="dense", track=False, keepShapes=False)
    tDen = time.perf_counter() - t
    err = np.nanmax(np.abs(cr.dampedFrequencies[:, :4] - cd.dampedFrequencies[:, :4]) / cd.dampedFrequencies[:, :4])
    print(f"Campbell, 100 speeds, ndof {rig.rotor.ndof}: reduced {tRed:.3f} s, dense {tDen:.3f} s "
          f"(ratio {tDen / tRed:.1f}x), max rel. freq. difference {err:.1e}; target <= 1 s: "
          f"{'met' if tRed <= 1.0 else 'NOT met'}")

    rig0 = LoadGasBearingRig()
    A, B, C = RotorStateSpace(rig0.rotor, 0.0, rig0.InputMatrix(), rig0.OutputMatrix())
    red = PseudoModalReduction(A, B, C, nModes=4)
    kp = np.linspace(-2e6, 1e6, 50)
    kd = np.linspace(-300, 300, 50)
    t = time.perf_counter()
    dm = DampingMap(red, kp, kd, 1e4)
    tMap = time.perf_counter() - t
    # baseline: python-control closed loop per gain pair (same reduced plant), on 5 x 5 gains
    from exurotor.control.pd import ClosedLoop, PDController
    P = red.StateSpace()
    t = time.perf_counter()
    n = 0
    for a in kp[::10]:
        for b in kd[::10]:
            ClosedLoop(P, PDController(a, b, 1e4)).poles()
            n += 1
    tLoop = (time.perf_counter() - t) / n * 2500
    # loop over np.linalg.eig one gain at a time
    t = time.perf_counter()
    for a in kp[::5]:
        for b in kd[::5]:
            ClosedLoopModes(red.A, red.B, red.C, a, b, 1e4)
    tEig = (time.perf_counter() - t) / 100 * 2500
    print(f"damping map 50 x 50 (reduced, batched eig): {tMap:.3f} s; python-control per gain (extrapolated "
          f"from 25): {tLoop:.2f} s (ratio {tLoop / tMap:.0f}x); per-gain numpy eig: {tEig:.2f} s "
          f"(ratio {tEig / tMap:.0f}x); stable points {int(dm['stable'].sum())}; target <= 2 s: "
          f"{'met' if tMap <= 2.0 else 'NOT met'}")


if __name__ == "__main__":
    Main()
