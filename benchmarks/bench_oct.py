"""Benchmark of the Szolc et al. matrix path: periodic OCT of one oscillator and the blower Campbell diagram.

Targets: periodic OCT (256 pieces per period) <= 0.5 s; Campbell at 145 speeds <= 50 ms.
Baselines measured in the same run:
  * OCT: one energy evaluation of the 256-piece schedule by scipy.integrate.solve_ivp (piece by
    piece, rtol 1e-10) against the exact matrix-exponential evaluation used by the optimiser;
  * Campbell: a loop of ComplexModes (scipy left/right eigen-solve per speed, with labels) against
    one batched numpy eig over all speeds.

Run:  .venv/bin/python benchmarks/bench_oct.py
"""

import math
import os

# tiny dense matrices: multi-threaded BLAS only adds overhead (and contends on a shared machine)
for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import numpy as np  # noqa: E402
import scipy.integrate  # noqa: E402

# the script's folder is on sys.path (Python adds it for `python benchmarks/<name>.py`)
from timing import BestOf  # noqa: E402


def BenchOct(zeta=0.02457, rho=8.045, wMax=0.14896):
    from exurotor.control.oct.periodic import PeriodicEnergy, PeriodicOCT
    PeriodicOCT(zeta, rho, wMax, nPieces=32, polish=False)   # warm-up (imports)
    tDirect, res = BestOf(lambda: PeriodicOCT(zeta, rho, wMax, nPieces=256, polish=False), 3)
    tFull, resP = BestOf(lambda: PeriodicOCT(zeta, rho, wMax, nPieces=256, polish=True), 3)
    w = res.w
    tExact, E = BestOf(lambda: PeriodicEnergy(zeta, rho, w), 5)

    def IvpEnergy():
        T = 2 * math.pi / rho
        h = T / w.size
        y = np.array([res.x0[0], res.x0[1], 0.0])
        for k in range(w.size):
            b = 2 * (zeta + w[k])
            sol = scipy.integrate.solve_ivp(
                lambda t, s: [s[1], -s[0] - b * s[1] + math.cos(rho * t), 0.5 * (s[0] ** 2 + s[1] ** 2)],
                (k * h, (k + 1) * h), y, rtol=1e-10, atol=1e-14)
            y = sol.y[:, -1]
        return y[2] / T
    tIvp, Eivp = BestOf(IvpEnergy, 1)
    print(f"Periodic OCT, one oscillator (zeta={zeta}, rho={rho}, wMax={wMax}), 256 pieces/period")
    print(f"  direct method (L-BFGS-B, exact adjoint):      {tDirect * 1e3:8.1f} ms  ({res.iterations} iterations), "
          f"target <= 500 ms: {'met' if tDirect <= 0.5 else 'NOT met'}")
    print(f"  direct + PMP-shooting polish:                 {tFull * 1e3:8.1f} ms, target <= 500 ms: "
          f"{'met' if tFull <= 0.5 else 'NOT met'}")
    print(f"  E_OCT/E_passive = {res.ratio:.5f} (direct), shooting energy / direct = "
          f"{resP.shooting['energy'] / res.energy:.8f}")
    print(f"  one energy evaluation: exact {tExact * 1e3:.2f} ms, solve_ivp {tIvp * 1e3:.1f} ms, "
          f"ratio {tIvp / tExact:.0f}x; relative difference {abs(Eivp / E - 1):.2e}")
    return tDirect, tFull


def BenchCampbell():
    from exurotor.analysis.complexmodes import ComplexModes
    from exurotor.machines.blower import RPM, LoadBlowerModel
    from exurotor.studies.blower_matrix import BlowerCampbell
    b = LoadBlowerModel("R2")
    rpm = np.linspace(0.0, 7200.0, 145)
    BlowerCampbell(b, rpm)   # warm-up
    tBatch, c = BestOf(lambda: BlowerCampbell(b, rpm), 5)

    def Loop():
        f = np.zeros((4, rpm.size))
        for k, s in enumerate(rpm):
            cm = ComplexModes(b.rotor, s * RPM)
            names = cm.ModeNames()
            for i, nm in enumerate(("1B", "1F", "2B", "2F")):
                f[i, k] = cm.frequencyHz[names.index(nm)]
        return f
    tLoop, f = BestOf(Loop, 2)
    err = np.max(np.abs(f - c["frequencyHz"]) / f)
    print("Campbell diagram of the blower (R2), 145 speeds 0..7200 rpm, 4 modes with labels")
    print(f"  batched numpy eig (8x8 x 145):                {tBatch * 1e3:8.2f} ms, target <= 50 ms: "
          f"{'met' if tBatch <= 0.05 else 'NOT met'}")
    print(f"  loop of ComplexModes (left+right eig):        {tLoop * 1e3:8.2f} ms, ratio {tLoop / tBatch:.1f}x; "
          f"max relative frequency difference {err:.1e}")
    return tBatch


if __name__ == "__main__":
    BenchOct()                      # case B of Szolc et al. (1F at 6600 rpm)
    BenchOct(0.02, 0.5, 0.15)       # below resonance: more optimiser iterations
    BenchCampbell()
