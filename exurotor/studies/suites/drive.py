"""Validation of the spin drive, spin couplings, the constrained eigen-solution and the static helper
in Exudyn against closed forms and the matrix path.

The torsional cases use a balanced rotor: an unbalance e couples the spin to the lateral modes (the
Sommerfeld coupling), which moves the torsional frequency by about m e^2/J (2e-8 for e = 10 um
here) away from the closed form of the uncoupled chain.
"""

import math

import numpy as np

from ..base import ValidationCase

TITLE = "Spin drive and couplings, constrained eigenvalues, static equilibrium (Exudyn)"

# test rotor: m = 10 kg, Jp = 0.05 kg m^2, Jd = 0.025 kg m^2 on two bearings at -0.2 / +0.2 m
MASS, JP, JD = 10.0, 0.05, 0.025


def _Bearings(cross=0.0):
    from ...model.components import LinearBearing
    return [LinearBearing(axialPosition=-0.2, kxx=1e6, kyy=1.5e6, kxy=cross, cxx=100.0, cyy=100.0),
            LinearBearing(axialPosition=0.3, kxx=2e6, kyy=1.2e6, cxx=100.0, cyy=100.0)]


def _Model(cross=0.0, unbalance=0.0):
    from ...model.rigidrotor import RigidRotorModel
    return RigidRotorModel(MASS, JP, JD, _Bearings(cross), unbalanceMagnitude=unbalance)


def _RotationalMass(mbs, J, speed=0.0, angle=0.0):
    from ...builders.drive import CreateRotationalMass
    return CreateRotationalMass(mbs, J, initialAngle=angle, initialSpeed=speed)


def _TorsionalCases(quick):
    """Rigid rotor (free spin) -> torsional spring k -> second body J2: w = sqrt(k (1/Jp + 1/J2))."""
    from ...builders.drive import CreateSpinCoupling
    from ...builders.eigen import ExudynEigenvalues
    from ...builders.rigid import CreateRigidRotor
    from ...builders.simulate import SimulateTime
    from ...builders.system import NewSystem
    k, J2, speed = 300.0, 0.08, 200.0
    wRef = math.sqrt(k * (1.0 / JP + 1.0 / J2))
    SC, mbs = NewSystem()
    rotor = CreateRigidRotor(mbs, _Model(), speed=speed, drive="none", show=False)
    twist0 = 1e-3  # rad, initial twist of the second body
    n2, m2 = _RotationalMass(mbs, J2, speed=speed, angle=twist0)
    CreateSpinCoupling(mbs, rotor, m2, stiffness=k)
    mbs.Assemble()
    wEig = float(ExudynEigenvalues(mbs)[0].imag)
    # the same frequency from the free torsional oscillation in time (RK44, 400 steps per period)
    period = 2.0 * math.pi / wRef
    nPer = 4 if quick else 10
    SimulateTime(mbs, nPer * period, stepSize=period / 400, solver="RK44", progress=False)
    t, angle, _ = rotor.Spin()
    # twist = phi2 - phi1 oscillates as (J1 twist0/(J1+J2)) cos(w t) about a constant; the rotor angle
    # minus its mean motion carries the same cos(w t): its up-crossings give the period
    momentum = speed  # both start at the same speed: the mean motion is speed*t + J2 twist0/(J1+J2)
    x = angle - momentum * t
    x = x - x.mean()
    up = np.flatnonzero((x[:-1] < 0.0) & (x[1:] >= 0.0))
    tc = t[up] - x[up] * (t[up + 1] - t[up]) / (x[up + 1] - x[up])
    wTime = 2.0 * math.pi * (len(tc) - 1) / (tc[-1] - tc[0])
    return [
        ValidationCase("torsional spring to a second body: frequency (Exudyn eigenvalues)",
                       wEig / (2 * math.pi), wRef / (2 * math.pi), 1e-9, "closed form", "Hz",
                       "rigid rotor, drive='none', k = 300 N m/rad, J2 = 0.08 kg m^2; linearisation exact"),
        ValidationCase("torsional spring to a second body: frequency (time integration, RK44)",
                       wTime / (2 * math.pi), wRef / (2 * math.pi), 1e-7, "closed form", "Hz",
                       "free oscillation after a 1 mrad twist, 400 steps per period (RK44 period error "
                       "~(w h)^4/120 = 2e-9); up-crossings interpolated linearly at the inflection points"),
    ]


def _ConstrainedCases():
    from ...builders.drive import CreateGearStage, CreateTorsionalSpring
    from ...builders.eigen import ExudynEigenvalues
    from ...builders.flexible import CreateFlexibleRotor
    from ...builders.hinged import CreateHingedRotor
    from ...builders.system import NewSystem
    from ...laws.linear import LinearBearingLaw
    # FE path (the 4-DOF model as GenericODE2) -> ideal gear r -> J2 -> spring k -> J3
    r, k, J2, J3 = 2.0, 500.0, 0.01, 0.02
    SC, mbs = NewSystem()
    rotor = CreateFlexibleRotor(mbs, _Model(), speed=100.0, drive="none", show=False)
    _, m2 = _RotationalMass(mbs, J2, speed=200.0)
    _, m3 = _RotationalMass(mbs, J3, speed=200.0)
    CreateGearStage(mbs, rotor, m2, ratio=r)
    CreateTorsionalSpring(mbs, m2, m3, stiffness=k)
    mbs.Assemble()
    wGear = float(ExudynEigenvalues(mbs)[0].imag)
    wGearRef = math.sqrt(k * (1.0 / (J2 + JP / r ** 2) + 1.0 / J3))
    # hinged rotor on an ideal spherical joint at rest: w = sqrt(k a^2 / (Jd + m zc^2))
    m, Jd, zc, zs, ks = 10.0, 0.1, 0.5, 0.3, 2e4
    SC, mbs = NewSystem()
    CreateHingedRotor(mbs, m, 0.02, Jd, centerOfMass=zc, supportPosition=zs,
                      support=LinearBearingLaw(kxx=ks, kyy=ks), speed=0.0)
    mbs.Assemble()
    wHinge = float(ExudynEigenvalues(mbs)[0].imag)
    wHingeRef = math.sqrt(ks * zs ** 2 / (Jd + m * zc ** 2))
    return [
        ValidationCase("ideal gear stage (constraint): torsional frequency", wGear / (2 * math.pi),
                       wGearRef / (2 * math.pi), 1e-9, "closed form", "Hz",
                       "FE-path rotor spin -> gear ratio 2 -> J2 -> spring -> J3; Exudyn's constrained "
                       "linearisation (nullspace projection)"),
        ValidationCase("ideal spherical joint (constraint): tilt frequency at rest", wHinge / (2 * math.pi),
                       wHingeRef / (2 * math.pi), 1e-9, "closed form", "Hz",
                       "hinged rotor, ideal joint, support 2e4 N/m at 0.3 m, no gravity"),
    ]


def _StaticCases():
    from ...builders.flexible import CreateFlexibleRotor
    from ...builders.linearmodel import Dense
    from ...builders.rigid import CreateRigidRotor
    from ...builders.static import AddRotorGravity, RotorGravityLoad, SolveStaticRotor
    from ...builders.system import NewSystem
    from ...model.modelio import LoadRotorModel
    from ...modelfiles import ModelFile
    g = [0.0, -9.81, 0.0]
    rm = LoadRotorModel(ModelFile("fe17_benchmark.toml"))
    SC, mbs = NewSystem()
    fe = CreateFlexibleRotor(mbs, rm, speed=300.0, show=False)
    AddRotorGravity(mbs, fe, g)
    mbs.Assemble()
    q = SolveStaticRotor(mbs).RotorCoordinates(fe)
    qRef = np.linalg.solve(Dense(rm.Matrices(300.0).K), RotorGravityLoad(rm, g))
    i = int(np.argmax(np.abs(qRef)))
    model = _Model(cross=1e5)
    SC, mbs = NewSystem()
    rig = CreateRigidRotor(mbs, model, speed=300.0, gravity=g, show=False)
    mbs.Assemble()
    qr = SolveStaticRotor(mbs).RotorCoordinates(rig)
    qrRef = np.linalg.solve(Dense(model.Matrices(300.0).K),
                            Dense(model.Matrices(0.0).M) @ np.array([0.0, g[1], 0.0, 0.0]))
    return [
        ValidationCase("static sag of the 17-element FE rotor (largest deflection)", q[i], qRef[i], 1e-8,
                       "second method", "m", "SolveStaticRotor (Exudyn static solver, spin held) vs "
                       "K(300 rad/s)^-1 M r g of the matrix path; Newton tolerance"),
        ValidationCase("static tilt of a rigid rotor on cross-coupled bearings", qr[3], qrRef[2], 1e-8,
                       "second method", "rad", "Rxyz body with gravity vs K^-1 M r g of the 4-DOF model"),
    ]


def _MotorCase(quick):
    """DC motor connector on the FE path: J w' = (cm/R)(U - ce w): w(tau) = (1 - 1/e) U/ce."""
    from ...builders.flexible import CreateFlexibleRotor
    from ...builders.simulate import SimulateTime
    from ...builders.system import NewSystem
    from ...laws.dcmotor import DCMotor
    from ...model.rigidrotor import RigidRotorModel
    motor = DCMotor(torqueConstant=0.5, backEmfConstant=0.5, resistance=2.0, voltage=50.0)
    tau = JP * 2.0 / 0.25
    SC, mbs = NewSystem()
    rotor = CreateFlexibleRotor(mbs, RigidRotorModel(MASS, JP, JD, _Bearings()), speed=0.0, drive=motor,
                                show=False)
    mbs.Assemble()
    SimulateTime(mbs, tau, stepSize=tau / (100 if quick else 400), solver="RK44", progress=False)
    _, _, w = rotor.Spin()
    return [ValidationCase("DC motor connector run-up: speed at t = tau", w[-1], 100.0 * (1.0 - math.exp(-1.0)),
                           1e-7, "closed form", "rad/s", "FE path, no unbalance; tau = J R/(cm ce) = 0.4 s, "
                           "RK44 with tau/100 (quick) or tau/400")]


def ValidationCases(quick=False):
    """The cases of this suite (a few seconds)."""
    return _TorsionalCases(quick) + _ConstrainedCases() + _StaticCases() + _MotorCase(quick)
