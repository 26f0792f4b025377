"""Benchmark: Campbell diagram of the 17-element reference rotor (72 DOF), 50 speeds, 12 modes.

Times the reduced (modal basis + per-mode error control) solver against the dense state-space
eigen-solver measured in the same run, and prints the largest relative frequency difference.
Run: ``.venv/bin/python benchmarks/bench_campbell.py``. Exit status 0 unless the accuracy target
(1e-4 relative) is missed.
"""

import os

# the problems here are small (<= 144 states): threaded BLAS only adds contention on a shared
# machine, so time single-threaded unless the caller chose otherwise
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("EXUROTOR_NO_PROGRESS", "1")

import sys  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from exurotor.analysis.campbell import Campbell  # noqa: E402
from exurotor.analysis.criticalspeeds import CriticalSpeeds  # noqa: E402
from exurotor.model.modelio import LoadRotorModel  # noqa: E402

# the script's folder is on sys.path (Python adds it for `python benchmarks/<name>.py`)
from timing import BestOf  # noqa: E402

MODEL = Path(__file__).resolve().parents[1] / "models" / "fe17_benchmark.toml"
N_SPEEDS, N_MODES, MAX_SPEED = 50, 12, 3000.0


def main():
    rotor = LoadRotorModel(MODEL)
    speeds = np.linspace(0.0, MAX_SPEED, N_SPEEDS)
    Campbell(rotor, speeds[:2], nModes=N_MODES)            # warm-up (imports, caches)
    tDense, dense = BestOf(lambda: Campbell(rotor, speeds, nModes=N_MODES, method="dense"), 3)
    tRed, red = BestOf(lambda: Campbell(rotor, speeds, nModes=N_MODES, method="reduced"), 7)
    a, b = np.sort(dense.dampedFrequencies, 1), np.sort(red.dampedFrequencies, 1)
    an, bn = np.sort(dense.naturalFrequencies, 1), np.sort(red.naturalFrequencies, 1)
    errD = float(np.max(np.abs(a - b) / a))
    errN = float(np.max(np.abs(an - bn) / an))
    errZ = float(np.max(np.abs(np.sort(dense.dampingRatios, 1) - np.sort(red.dampingRatios, 1))))
    print(f"model: {MODEL.name}, ndof = {rotor.ndof}, {N_SPEEDS} speeds 0..{MAX_SPEED:g} rad/s, "
          f"{N_MODES} modes, OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}")
    print(f"dense   (state-space eig per speed): {tDense * 1e3:8.1f} ms  (best of 3)")
    print(f"reduced (modal basis, checked):      {tRed * 1e3:8.1f} ms  (best of 7)")
    print(f"speed-up dense / reduced:            {tDense / tRed:8.1f} x")
    print(f"max relative error damped freq:      {errD:.2e}")
    print(f"max relative error natural freq:     {errN:.2e}")
    print(f"max abs error damping ratio:         {errZ:.2e}")
    info = red.info
    print(f"reduced solver: basis {info['basisSize']}, enrichments {info['enrichments']}, "
          f"full-model fallbacks {info['fullFallbacks']}, max error estimate {info['maxErrorEstimate']:.2e}")
    crit = CriticalSpeeds(red)
    print("critical speeds (1X): " + ", ".join(f"{c.rpm:.0f} rpm ({c.whirl})" for c in crit))
    ok = errD < 1e-4 and errN < 1e-4
    print("accuracy target 1e-4:", "met" if ok else "MISSED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
