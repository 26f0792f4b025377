"""Exudyn time integration of the 17-element benchmark rotor (models/fe17_benchmark.toml) at 100 Hz:
where the time of a generalized-alpha step goes, and what each solver setting does to it.

Every run starts on the harmonic (frequency-domain) solution and integrates 0.2 s (8000 steps at
h = 2.5e-5 s, the validation step); printed per variant: CPU time of this process per simulated
second and per step (best of 3; robust when the machine is shared), the disc amplitude error
against the harmonic solution over the last 0.1 s, and the ratio to the default in the same run.

* Exudyn's floor: one ObjectGenericODE2 with the same constant matrices and nothing else;
* the default rotor (``CreateFlexibleRotor``, prescribed speed, symbolic unbalance loads, station
  nodes, sensors) with ``SimulateTime``'s defaults (modified Newton, EigenSparse, constant mass
  matrix reused, analytic Jacobian of the rotor object);
* one setting changed at a time: full Newton, a Jacobian update per step, the mass matrix
  recomputed per step, dense matrices with EXUdense, the former numerically differentiated rotor
  object, two threads, sensors written every 4th step, the unbalance in the Python force user
  function, Exudyn's fast module (``EXUDYN_MODULE=fast``, no range checks, AVX2; a subprocess);
* step sizes 1e-4 / 5e-5 / 2.5e-5 s for the accuracy–cost trade.

A fixed numpy workload (``timing.NumpyReference``) shows how fast the machine was in the same run.

Run: .venv/bin/python benchmarks/bench_exudyn.py
"""

import math
import os
import subprocess
import sys
import time
from pathlib import Path

from timing import QuietEnvironment  # noqa: E402  (standard library only: numpy is not loaded yet)

QuietEnvironment()

import scipy.sparse.linalg as spl  # noqa: E402

import exudyn as exu  # noqa: E402

from exurotor.builders.flexible import CreateFlexibleRotor  # noqa: E402
from exurotor.builders.simulate import HarmonicComponent, SimulateTime  # noqa: E402
from exurotor.model.modelio import LoadRotorModel  # noqa: E402

# the script's folder is on sys.path (Python adds it for `python benchmarks/<name>.py`)
from timing import NumpyReference  # noqa: E402

MODEL = Path(__file__).resolve().parents[1] / "models" / "fe17_benchmark.toml"
SPEED = 2 * math.pi * 100.0
DISC = 6
H = 2.5e-5
END_TIME = 0.2
REPEAT = 3


def Harmonic(model):
    S = model.Matrices(SPEED)
    return spl.spsolve((S.K - SPEED ** 2 * S.M + 1j * SPEED * (S.C + SPEED * S.G)).tocsc(),
                       model.UnbalanceForce(SPEED))


def Run(model, X, h=H, build=None, settings=None, numericalJacobian=False, **simulate):
    """(CPU s per simulated s, disc amplitude error), best of REPEAT."""
    build = dict(build or {})
    best, err = math.inf, math.nan
    for _ in range(REPEAT):
        mbs = exu.SystemContainer().AddSystem()
        items = CreateFlexibleRotor(mbs, model, speed=SPEED, sensorNodes=[DISC], initialDisplacement=X.real,
                                    initialVelocity=(1j * SPEED * X).real, **build)
        if numericalJacobian:
            mbs.SetObjectParameter(items.object, "jacobianUserFunction", 0)
        mbs.Assemble()
        s = exu.SimulationSettings()
        if settings is not None:
            settings(s)
        c = time.process_time()
        SimulateTime(mbs, END_TIME, stepSize=h, solver="GeneralizedAlpha", progress=False, settings=s, **simulate)
        best = min(best, (time.process_time() - c) / END_TIME)
        t, x, y = items.Displacement(DISC)
        ix, iy = model.lateralDofs[DISC]
        win = (END_TIME - 0.1, END_TIME)
        err = max(abs(abs(HarmonicComponent(t, x, SPEED, window=win)) / abs(X[ix]) - 1),
                  abs(abs(HarmonicComponent(t, y, SPEED, window=win)) / abs(X[iy]) - 1))
    return best, err


def Floor(model, X):
    """CPU s per simulated s of one ObjectGenericODE2 with the rotor's constant matrices alone."""
    from exudyn.itemInterface import NodeGenericODE2, ObjectGenericODE2
    from exurotor.builders.linearmodel import Container, ExtendedMatrices, SpinInertia
    Mx, Kx, Dx, _ = ExtendedMatrices(model, SPEED, SpinInertia(model))
    q0 = list(X.real) + [0.0]
    v0 = list((1j * SPEED * X).real) + [SPEED]
    best = math.inf
    for _ in range(REPEAT):
        mbs = exu.SystemContainer().AddSystem()
        nd = mbs.AddNode(NodeGenericODE2(referenceCoordinates=[0.0] * len(q0), initialCoordinates=q0,
                                         initialCoordinates_t=v0, numberOfODE2Coordinates=len(q0)))
        mbs.AddObject(ObjectGenericODE2(nodeNumbers=[nd], massMatrix=Container(Mx, True),
                                        stiffnessMatrix=Container(Kx, True), dampingMatrix=Container(Dx, True),
                                        forceVector=[0.0] * len(q0)))
        mbs.Assemble()
        c = time.process_time()
        SimulateTime(mbs, END_TIME, stepSize=H, solver="GeneralizedAlpha", progress=False)
        best = min(best, (time.process_time() - c) / END_TIME)
    return best


def FastModule():
    """The default variant in a child process with Exudyn's fast module, or None if it fails."""
    env = dict(os.environ, EXUDYN_MODULE="fast")
    out = subprocess.run([sys.executable, __file__, "--default-only"], env=env, capture_output=True, text=True)
    for line in out.stdout.splitlines():
        if line.startswith("DEFAULT "):
            cpu, err = (float(v) for v in line.split()[1:3])
            return cpu, err
    return None


def Settings(**changes):
    def Apply(s):
        for path, value in changes.items():
            obj = s
            *head, last = path.split(".")
            for part in head:
                obj = getattr(obj, part)
            setattr(obj, last, value)
    return Apply


def main():
    model = LoadRotorModel(MODEL)
    X = Harmonic(model)
    if "--default-only" in sys.argv:
        cpu, err = Run(model, X)
        print(f"DEFAULT {cpu:.6f} {err:.6e}")
        return
    print(f"fe17 benchmark: {model.ndof} FE coordinates + spin, 100 Hz, GA rho_inf = 0.9, {END_TIME:g} s "
          f"simulated per run, best of {REPEAT} (CPU); load average {os.getloadavg()[0]:.2f} (2 cores)")
    print(f"machine reference: numpy workload {NumpyReference():.1f} ms CPU (100 solves 200 x 200, one thread)")
    print(f"harmonic disc amplitude |X| = {abs(X[4 * DISC]):.6e} m, |Y| = {abs(X[4 * DISC + 1]):.6e} m")
    floor = Floor(model, X)
    base = Run(model, X)
    rows = [("Exudyn floor: bare ObjectGenericODE2, same matrices", (floor, math.nan)),
            ("default (h = 2.5e-5)", base),
            ("full Newton (modifiedNewton=False)", Run(model, X, modifiedNewton=False)),
            ("modified Newton, Jacobian update every step",
             Run(model, X, settings=Settings(**{"timeIntegration.newton.modifiedNewtonJacUpdatePerStep": True}))),
            ("mass matrix recomputed (reuseConstantMassMatrix=False)",
             Run(model, X, settings=Settings(**{"timeIntegration.reuseConstantMassMatrix": False}))),
            ("dense matrices, EXUdense", Run(model, X, build={"useSparse": False}, linearSolver="EXUdense")),
            ("rotor object differentiated numerically (former)", Run(model, X, numericalJacobian=True)),
            ("parallel.numberOfThreads = 2", Run(model, X, settings=Settings(**{"parallel.numberOfThreads": 2}))),
            ("sensors written every 4th step (sampleTime = 4 h)", Run(model, X, sampleTime=4 * H)),
            ("unbalance in the Python force user function", Run(model, X, build={"unbalanceForm": "python"}))]
    fast = FastModule()
    if fast is not None:
        rows.append(("Exudyn fast module (EXUDYN_MODULE=fast)", fast))
    rows = [(label, result, H) for label, result in rows]
    for h in (1e-4, 5e-5):
        rows.append((f"default, h = {h:g}", Run(model, X, h=h), h))
    print(f"{'variant':58s} {'CPU/sim s':>9s} {'us/step':>8s} {'amp. error':>10s} {'/ default':>9s}")
    for label, (cpu, err), h in rows:
        print(f"{label:58s} {cpu:9.3f} {1e6 * cpu * h:8.2f} {err:10.2e} {cpu / base[0]:9.2f}")
    print("accuracy tolerance of the validation: 2e-4")


if __name__ == "__main__":
    main()
