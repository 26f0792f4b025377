"""Benchmark: unbalance response of the 17-element reference rotor (72 DOF) at 500 speeds.

Times the fast banded solve against a dense LU solve per speed measured in the same run, prints
the largest difference between the two and the extra memory of the fast run (tracemalloc peak).
Run: ``.venv/bin/python benchmarks/bench_unbalance.py``. Exit status 0 unless the fast and dense
results disagree by more than the conditioning allows.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("EXUROTOR_NO_PROGRESS", "1")

import sys  # noqa: E402
import tracemalloc  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from exurotor.analysis.response import UnbalanceResponse  # noqa: E402
from exurotor.model.modelio import LoadRotorModel  # noqa: E402

# the script's folder is on sys.path (Python adds it for `python benchmarks/<name>.py`)
from timing import BestOf  # noqa: E402

MODEL = Path(__file__).resolve().parents[1] / "models" / "fe17_benchmark.toml"
N_SPEEDS, MAX_SPEED = 500, 3000.0


def main():
    rotor = LoadRotorModel(MODEL)
    speeds = np.linspace(10.0, MAX_SPEED, N_SPEEDS)
    UnbalanceResponse(rotor, speeds[:2])                   # warm-up
    tDense, dense = BestOf(lambda: UnbalanceResponse(rotor, speeds, method="dense"), 3)
    tFast, fast = BestOf(lambda: UnbalanceResponse(rotor, speeds), 7)
    tracemalloc.start()
    UnbalanceResponse(rotor, speeds)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    A = np.c_[fast.X, fast.Y]
    B = np.c_[dense.X, dense.Y]
    err = np.linalg.norm(A - B, axis=1) / np.linalg.norm(B, axis=1)
    # condition number of the dynamic stiffness where the two differ most
    i = int(np.argmax(err))
    S = rotor.Matrices(speeds[i]).Dense()
    s = speeds[i]
    cond = np.linalg.cond(S.K - s * s * S.M + 1j * s * (S.C + s * S.G))
    print(f"model: {MODEL.name}, ndof = {rotor.ndof}, {N_SPEEDS} speeds 10..{MAX_SPEED:g} rad/s, "
          f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}, solver {fast.info}")
    print(f"dense LU per speed:            {tDense * 1e3:8.1f} ms  (best of 3)")
    print(f"fast banded solve:             {tFast * 1e3:8.1f} ms  (best of 7)")
    print(f"speed-up dense / fast:         {tDense / tFast:8.1f} x")
    print(f"extra memory (tracemalloc):    {peak / 1e6:8.2f} MB peak")
    print(f"max rel difference fast/dense: {err.max():.2e} at {s:.1f} rad/s (cond(Z) = {cond:.1e}, "
          f"cond*eps = {cond * np.finfo(float).eps:.1e}); median {np.median(err):.1e}")
    ok = err.max() < max(1e-10, 10 * cond * np.finfo(float).eps)
    print("agreement within conditioning:", "yes" if ok else "NO")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
