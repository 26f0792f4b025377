"""Benchmark: a 500-point stationary frequency response of the Iskakov et al. 2022 rotor (hard support, C3 = 0.1).

Method: exurotor.analysis.averaging.FrequencyResponseCurve (amplitude parametrisation, batched cubic
roots in W^2, traced through the folds). Baseline, measured in the same run: for each of 500 speeds,
bracket all roots of G(a^2, W) = q^2 W^4 in a on a 200-point scan and refine each with
scipy.optimize.brentq (the usual 'root-find every point' approach; it needs the scan to catch the three
branches in the fold region). Accuracy: relative residual of (26) on both point sets, and the peak
amplitude of each against PeakAmplitude. Target: <= 0.5 s for the method.

Run: .venv/bin/python benchmarks/bench_averaging.py
"""


import numpy as np
from scipy.optimize import brentq

from exurotor.analysis.averaging import (AveragedRotorParameters, FrequencyResponseCurve, FrequencyResponseFunction,
                                         PeakAmplitude)

# the script's folder is on sys.path (Python adds it for `python benchmarks/<name>.py`)
from timing import BestOf


def Baseline(par, speeds, nScan=200, aMax=2.0):
    """All stationary amplitudes at each speed by scanning + brentq."""
    out = []
    grid = np.linspace(1e-6, aMax, nScan)
    for W in speeds:
        f = lambda a: FrequencyResponseFunction(a * a, W, par) - par.q ** 2 * W ** 4  # noqa: E731
        vals = f(grid)
        for k in np.nonzero(np.sign(vals[:-1]) * np.sign(vals[1:]) < 0)[0]:
            out.append((W, brentq(f, grid[k], grid[k + 1], xtol=1e-14)))
    return np.array(out)


def main():
    par = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1, chi=1.0)
    PeakAmplitude(par)  # warm-up (imports)
    tM, frc = BestOf(lambda: FrequencyResponseCurve(par, nPoints=500, speedRange=(0.5, 1.5)), 5)
    speeds = np.linspace(0.5, 1.5, 500)
    tB, base = BestOf(lambda: Baseline(par, speeds), 3)
    aM, WM = PeakAmplitude(par)

    def Res(W, a):
        return np.max(np.abs(FrequencyResponseFunction(a * a, W, par) / (par.q ** 2 * W ** 4) - 1))

    print("Iskakov et al. 2022 frequency response, 500 points, W in [0.5, 1.5], C3 = 0.1, mu3 = 0.01, kappa = 3/4")
    print(f"  method  FrequencyResponseCurve : {tM * 1e3:8.2f} ms  (target <= 500 ms)  "
          f"max rel residual {Res(frc.speed, frc.amplitude):.1e}  peak {frc.amplitude.max():.6f}")
    print(f"  baseline scan + brentq        : {tB * 1e3:8.2f} ms  ({len(base)} roots)  "
          f"max rel residual {Res(base[:, 0], base[:, 1]):.1e}  peak {base[:, 1].max():.6f}")
    print(f"  exact peak (PeakAmplitude)    : a = {aM:.6f} at W = {WM:.6f}")
    print(f"  speed-up baseline / method    : {tB / tM:.1f}x")
    print(f"  peak error: method {abs(frc.amplitude.max() / aM - 1):.1e}, baseline {abs(base[:, 1].max() / aM - 1):.1e}")


if __name__ == "__main__":
    main()
