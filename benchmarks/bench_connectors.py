"""Machine components as connectors on an FE station vs the same law inside the rotor object.

The 17-element benchmark rotor (models/fe17_benchmark.toml) at a prescribed 100 Hz spin, generalized-
alpha at the validation step h = 2.5e-5 s (amplitude error ~1e-4), started on the harmonic solution.
Printed per variant: CPU time of this process per simulated second (robust when the machine is
shared), best of 3 runs, the cost per step (40 000 steps per simulated second) and the ratio to the
baseline measured in the same run (both bearings in the C++ matrices, symbolic unbalance loads, no
Python in the loop). Per component the ratio Python / symbolic connector is printed as well.

Machine references in the same run, so that a reader can see how fast (or loaded) the machine was:
a fixed numpy workload, and Exudyn's floor for this model: one ObjectGenericODE2 with the same
constant matrices and nothing else (no loads, sensors, stations or connectors).

Variants:
* bearings as connectors: node 0 a built-in diagonal CartesianSpringDamper, node 17 (cross-coupled)
  the default constant-matrix ObjectGenericODE2 or, for the comparison, a Python or symbolic UF;
* at node 17 an MRF damper, a cubic rubber support, a squeeze-film damper (Python only: the law
  branches on the state) added to the bearings: in the rotor's force user function ('object'),
  or as a connector (Python / symbolic);
* the bearing connectors on the shaft reduced to its stations plus N = 8 or 16 fixed-interface
  modes (``reducedModes``; disc amplitude error 2.4e-5 at N = 8, see the reduced suite), also with
  slopes kept at the disc station only (``reducedSlopes='discs'``);
* a frequency-dependent gas bearing at node 17 (2-pole rational fit): its states in the rotor object
  ('matrix') or in a connector object of its own; both all-C++.

Run: .venv/bin/python benchmarks/bench_connectors.py [simulatedSeconds]
"""

import math
import os
import sys
import time
from pathlib import Path

from timing import QuietEnvironment  # noqa: E402  (standard library only: numpy is not loaded yet)

QuietEnvironment()

import numpy as np  # noqa: E402
import scipy.sparse.linalg as spl  # noqa: E402

import exudyn as exu  # noqa: E402

from exurotor.builders.connectors import CreateStationConnector  # noqa: E402
from exurotor.builders.controls import AddControlInput  # noqa: E402
from exurotor.builders.flexible import CreateFlexibleRotor  # noqa: E402
from exurotor.builders.simulate import SimulateTime  # noqa: E402
from exurotor.laws.cubic import CubicSupport  # noqa: E402
from exurotor.laws.mrf import MRFDamper  # noqa: E402
from exurotor.laws.sfd import SqueezeFilmDamper  # noqa: E402
from exurotor.machines.gasbearingelement import FrequencyDependentBearing  # noqa: E402
from exurotor.model.modelio import LoadRotorModel  # noqa: E402
from exurotor.model.rotor import RotorModel  # noqa: E402
from exurotor.reynolds.rationalfit import RationalFit  # noqa: E402

# the script's folder is on sys.path (Python adds it for `python benchmarks/<name>.py`)
from timing import NumpyReference  # noqa: E402

MODEL = Path(__file__).resolve().parents[1] / "models" / "fe17_benchmark.toml"
SPEED = 2 * math.pi * 100.0
H = 2.5e-5


def Harmonic(model):
    S = model.Matrices(SPEED)
    return spl.spsolve((S.K - SPEED ** 2 * S.M + 1j * SPEED * (S.C + SPEED * S.G)).tocsc(),
                       model.UnbalanceForce(SPEED))


REPEAT = 3


def Run(model, endTime, laws=(), crossBearing=None, **kwargs):
    """(wall, CPU) s per simulated second, best of REPEAT runs (the build is not timed).

    ``crossBearing`` 'python' / 'symbolic': the cross-coupled bearing at node 17 as a user-function
    connector of that kind (``CreateStationConnector(userFunction=True)``) instead of the default
    all-C++ constant-matrix connector.
    """
    X = Harmonic(model)
    built = model
    if crossBearing is not None:
        built = RotorModel(model.shaft, discs=model.discs, bearings=[model.bearings[0]], unbalances=model.unbalances)
        kwargs = dict(kwargs, stations=[17])
    walls, cpus = [], []
    for _ in range(REPEAT):
        mbs = exu.SystemContainer().AddSystem()
        items = CreateFlexibleRotor(mbs, built, speed=SPEED, stationLaws=laws, initialDisplacement=X.real,
                                    initialVelocity=(1j * SPEED * X).real, **kwargs)
        if crossBearing is not None:
            CreateStationConnector(mbs, items.Station(17), model.bearings[1], symbolic=crossBearing == "symbolic",
                                   userFunction=True, name="bearing17")
        if any(getattr(law, "usesControl", False) for _, law in laws):
            AddControlInput(mbs, "u", lambda mbs, t: 1.0)
        mbs.Assemble()
        cpu = time.process_time()
        res = SimulateTime(mbs, endTime, stepSize=H, solver="GeneralizedAlpha", progress=False)
        cpus.append((time.process_time() - cpu) / endTime)
        walls.append(res.wallTimePerSimulatedSecond)
    return min(walls), min(cpus)


def ExudynFloor(model, endTime):
    """(wall, CPU) s per simulated second of one ObjectGenericODE2 with the rotor's constant
    matrices and nothing else: what Exudyn's generalized-alpha needs for this many coordinates."""
    from exudyn.itemInterface import NodeGenericODE2, ObjectGenericODE2
    from exurotor.builders.linearmodel import Container, ExtendedMatrices, SpinInertia
    Mx, Kx, Dx, _ = ExtendedMatrices(model, SPEED, SpinInertia(model))
    X = Harmonic(model)
    q0 = list(X.real) + [0.0]
    v0 = list((1j * SPEED * X).real) + [SPEED]
    walls, cpus = [], []
    for _ in range(REPEAT):
        mbs = exu.SystemContainer().AddSystem()
        nd = mbs.AddNode(NodeGenericODE2(referenceCoordinates=[0.0] * len(q0), initialCoordinates=q0,
                                         initialCoordinates_t=v0, numberOfODE2Coordinates=len(q0)))
        mbs.AddObject(ObjectGenericODE2(nodeNumbers=[nd], massMatrix=Container(Mx, True),
                                        stiffnessMatrix=Container(Kx, True), dampingMatrix=Container(Dx, True),
                                        forceVector=[0.0] * len(q0)))
        mbs.Assemble()
        cpu = time.process_time()
        res = SimulateTime(mbs, endTime, stepSize=H, solver="GeneralizedAlpha", progress=False)
        cpus.append((time.process_time() - cpu) / endTime)
        walls.append(res.wallTimePerSimulatedSecond)
    return min(walls), min(cpus)


def GasBearingModel(rotor):
    w = np.linspace(0.0, 2e4, 40)
    s = 1j * w
    Z = np.zeros((w.size, 2, 2), dtype=complex)
    Z[:, 0, 0] = Z[:, 1, 1] = 1e6 + 5e5 * s / (s + 3e3) + 2e5 * s / (s + 1.2e4)
    Z[:, 0, 1], Z[:, 1, 0] = 1e5, -1e5
    gb = FrequencyDependentBearing(17, RationalFit.Fit(w, Z, nPoles=2))
    return RotorModel(rotor.shaft, discs=rotor.discs, bearings=[rotor.bearings[0], gb], unbalances=rotor.unbalances)


def main():
    endTime = float(sys.argv[1]) if len(sys.argv) > 1 else 0.2
    rotor = LoadRotorModel(MODEL)
    steps = 1.0 / H
    print(f"fe17 rotor, spin 100 Hz, GA h = {H:g} s, {endTime:g} s simulated per variant, best of {REPEAT} "
          f"(CPU); load average {os.getloadavg()[0]:.2f} (2 cores)")
    print(f"machine reference: numpy workload {NumpyReference():.1f} ms CPU")
    floor = ExudynFloor(rotor, endTime)
    base = Run(rotor, endTime, bearingForm="matrix")
    rows = [("Exudyn floor: bare ObjectGenericODE2, same matrices", floor),
            ("baseline: bearings in K (bearingForm='matrix')", base)]
    con = Run(rotor, endTime, bearingForm="connector")
    py = Run(rotor, endTime, bearingForm="connector", crossBearing="python")
    sy = Run(rotor, endTime, bearingForm="connector", crossBearing="symbolic")
    rows += [("bearings as connectors (default: all C++)", con),
             ("bearings as connectors, node 17 Python UF", py), ("bearings as connectors, node 17 symbolic UF", sy)]
    for n in (8, 16):   # the same rotor with its shaft in a Craig-Bampton basis (stations kept)
        rows.append((f"reduced shaft N = {n}: bearings in K", Run(rotor, endTime, bearingForm="matrix", reducedModes=n)))
        rows.append((f"reduced shaft N = {n}: bearings as connectors (all C++)",
                     Run(rotor, endTime, bearingForm="connector", reducedModes=n)))
    # slopes kept only at the disc: the bearing stations take lateral forces only (fewer coordinates)
    rows.append(("reduced N = 8, reducedSlopes='discs': bearings in K",
                 Run(rotor, endTime, bearingForm="matrix", reducedModes=8, reducedSlopes="discs")))
    rows.append(("reduced N = 8, reducedSlopes='discs': connectors (all C++)",
                 Run(rotor, endTime, bearingForm="connector", reducedModes=8, reducedSlopes="discs")))
    for form in ("symbolic", "python"):
        rows.append((f"reduced shaft N = 8: connectors, node 17 {form} UF",
                     Run(rotor, endTime, bearingForm="connector", crossBearing=form, reducedModes=8)))
    ratios = [("linear cross-coupled bearing", py[1] / sy[1])]
    laws = {"MRF damper": MRFDamper(maxCurrent=2.0, coefficientSlope=800.0, zeroCurrentCoefficient=50.0),
            "cubic support": CubicSupport(1e5, 1e5, cubicStiffness=5e11, damping=30.0, cubicDamping=1e3),
            "squeeze-film damper": SqueezeFilmDamper(0.03, 0.01, 1e-4, 0.01, nPoints=32)}
    for label, law in laws.items():
        obj = Run(rotor, endTime, laws=[(17, law)], stationLawForm="object", bearingForm="matrix")
        con = Run(rotor, endTime, laws=[(17, law)], stationLawForm="connector", bearingForm="matrix")
        rows += [(f"{label}: in the rotor object (Python force UF)", obj), (f"{label}: connector, Python UF", con)]
        if law.symbolic:
            sym = Run(rotor, endTime, laws=[(17, law)], stationLawForm="connector", bearingForm="matrix", symbolic=True)
            rows.append((f"{label}: connector, symbolic UF", sym))
            ratios.append((label, con[1] / sym[1]))
    gbModel = GasBearingModel(rotor)
    rows += [("gas bearing: fit states in the rotor object", Run(gbModel, endTime, bearingForm="matrix")),
             ("gas bearing: connector object with its own states", Run(gbModel, endTime, bearingForm="connector"))]
    print(f"{'variant':62s} {'wall/sim s':>10s} {'CPU/sim s':>10s} {'us/step':>8s} {'/ baseline':>10s}")
    for label, (wall, cpu) in rows:
        print(f"{label:62s} {wall:10.3f} {cpu:10.3f} {1e6 * cpu / steps:8.2f} {cpu / base[1]:10.2f}")
    print("Python / symbolic connector, CPU time (same run):")
    for label, r in ratios:
        print(f"  {label:40s} {r:6.2f}")
    print(f"target: FE rotor with station connectors <= 0.3 s per simulated second (GA, h = {H:g} s), "
          f"i.e. <= {0.3e6 / steps:.1f} us per step; Exudyn's floor for the full model here: "
          f"{1e6 * floor[1] / steps:.1f} us per step")


if __name__ == "__main__":
    main()
