"""Benchmark: static analysis, undamped critical speed map (50 stiffnesses) and API 617 level I
(30 cross-coupling values) on the 17-element reference rotor (72 DOF), each against a baseline
measured in the same run: the way ROSS computes them (a new rotor and a full damped eigen-solution
per stiffness or Q; a dense solve for the static case).

Targets: each < 0.5 s. Run: ``.venv/bin/python benchmarks/bench_ross_analyses.py``.
Exit status 0 if the targets are met and the fast and baseline results agree.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("EXUROTOR_NO_PROGRESS", "1")

import math  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from exurotor.analysis.modalanalysis import ModalAnalysis  # noqa: E402
from exurotor.analysis.stability import LevelOneStability  # noqa: E402
from exurotor.analysis.static import StaticAnalysis  # noqa: E402
from exurotor.analysis.ucs import UndampedCriticalSpeedMap  # noqa: E402
from exurotor.model.components import LinearBearing  # noqa: E402
from exurotor.model.modelio import LoadRotorModel  # noqa: E402
from exurotor.model.rotor import RotorModel  # noqa: E402

from timing import BestOf  # noqa: E402

MODEL = Path(__file__).resolve().parents[1] / "models" / "fe17_benchmark.toml"
TARGET = 0.5          # s
STIFFNESSES = np.logspace(5, 10, 50)
MCS = 3000.0 * math.pi / 30.0
QA = 2e5


def StaticBaseline(rotor):
    S = rotor.Matrices(0.0).Dense()
    r = np.zeros(rotor.ndof)
    r[1::4] = -9.80665
    return np.linalg.solve(S.K, S.M @ r)


def UcsBaseline(rotor):
    """A new rotor per stiffness (isotropic springs, no damping), full damped modes at speed 0."""
    out = np.empty((len(STIFFNESSES), 4))
    for j, k in enumerate(STIFFNESSES):
        b = [LinearBearing(int(x.node), kxx=k, kyy=k) for x in rotor.bearings]
        m = ModalAnalysis(RotorModel(rotor.shaft, rotor.discs, b), 0.0)
        wn = np.sort(m.naturalFrequencies)
        out[j] = wn[::2][:4]           # x and y planes give equal pairs
    return out


def LevelOneBaseline(rotor, Q):
    """A new rotor per Q (cross-coupling at the disc), full damped modes, first non-backward mode."""
    ld = []
    for q in Q:
        b = list(rotor.bearings) + [LinearBearing(6, kxy=q, kyx=-q)]
        m = ModalAnalysis(RotorModel(rotor.shaft, rotor.discs, b), MCS)
        j = next(i for i, w in enumerate(m.whirl) if w != "backward")
        ld.append(m.logDecrements[j])
    ld = np.array(ld)
    i = int(np.nonzero((ld[:-1] > 0) & (ld[1:] <= 0))[0][0])
    return ld, Q[i] + ld[i] / (ld[i] - ld[i + 1]) * (Q[i + 1] - Q[i])     # linear interpolation


def main():
    rotor = LoadRotorModel(MODEL)
    StaticAnalysis(rotor)                                        # warm-up (imports, assembly)
    tS, st = BestOf(lambda: StaticAnalysis(LoadRotorModel(MODEL)), 5)
    tSb, qb = BestOf(lambda: StaticBaseline(LoadRotorModel(MODEL)), 5)
    errS = np.abs(st.nodeDisplacements[:, 1] - qb[1::4]).max() / np.abs(qb[1::4]).max()

    UndampedCriticalSpeedMap(rotor, STIFFNESSES[:2])
    tU, ucs = BestOf(lambda: UndampedCriticalSpeedMap(LoadRotorModel(MODEL), STIFFNESSES), 3)
    tUb, base = BestOf(lambda: UcsBaseline(rotor), 1)
    errU = np.abs(ucs.frequencies - base).max() / base.max()

    Q = np.linspace(0.0, 10 * QA, 30)
    tL, l1 = BestOf(lambda: LevelOneStability(LoadRotorModel(MODEL), MCS, [6], crossCouplings=Q, qA=QA), 3)
    tLb, (ldb, q0b) = BestOf(lambda: LevelOneBaseline(rotor, Q), 1)
    errL = np.abs(l1.logDecrements - ldb).max()

    print(f"model: {MODEL.name}, ndof = {rotor.ndof}, OPENBLAS_NUM_THREADS="
          f"{os.environ.get('OPENBLAS_NUM_THREADS')} (wall times on a shared machine are pessimistic)")
    print(f"static (sparse LU, diagrams):    {tS * 1e3:8.1f} ms   baseline dense solve {tSb * 1e3:7.1f} ms "
          f"({tSb / tS:5.2f}x); max sag difference {errS:.1e}")
    print(f"UCS, 50 stiffnesses, 4 modes:    {tU * 1e3:8.1f} ms   baseline new rotor + damped modes "
          f"{tUb * 1e3:7.1f} ms ({tUb / tU:5.1f}x); max rel. difference {errU:.1e}")
    print(f"level I, 30 Q values (+ Q0):     {tL * 1e3:8.1f} ms   baseline new rotor + damped modes "
          f"{tLb * 1e3:7.1f} ms ({tLb / tL:5.1f}x); max log-dec difference {errL:.1e}; "
          f"Q0 {l1.q0:.6g} N/m (baseline, linear interpolation: {q0b:.6g})")
    ok = (max(tS, tU, tL) < TARGET and errS < 1e-9 and errU < 1e-8 and errL < 1e-8)
    print(f"targets (each < {TARGET} s, results agree):", "met" if ok else "NOT met")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
