"""Symbolic (recorded) and Python forms of the force laws: equal forces and equal time histories."""

import math

import numpy as np
import pytest

import exudyn as exu
from exudyn.rigidBodyUtilities import InertiaCuboid

from exurotor.builders.controls import AddControlInput, ControlSymbol
from exurotor.builders.rigid import CreateRigidRotor
from exurotor.builders.simulate import SimulateTime
from exurotor.builders.symbolic import SymbolicLateralForceUF, SymbolicTorqueUF
from exurotor.laws.cubic import CubicSupport
from exurotor.laws.dcmotor import DCMotor
from exurotor.laws.linear import LinearBearingLaw
from exurotor.laws.mrf import MRFDamper


def _Connector(mbs):
    ground = mbs.CreateGround()
    body = mbs.CreateMassPoint(referencePosition=[0, 0, 0], mass=1.0, show=False)
    return mbs.CreateCartesianSpringDamper(itemNumbers=[ground, body], stiffness=[0, 0, 3e5],
                                           damping=[0, 0, 7.0], show=False)


LAWS = [LinearBearingLaw(kxx=1e6, kxy=2e5, kyx=-3e5, kyy=1.5e6, cxx=100, cxy=10, cyx=-5, cyy=150),
        CubicSupport(stiffnessX=1e5, stiffnessY=2e5, cubicStiffness=3e11, damping=50.0, cubicDamping=1e3),
        MRFDamper(maxCurrent=2.0, coefficientSlope=800.0, zeroCurrentCoefficient=100.0, saturationCurrent=1.5)]


@pytest.mark.parametrize("law", LAWS, ids=lambda l: type(l).__name__)
def test_symbolic_force_equals_python(law):
    mbs = exu.SystemContainer().AddSystem()
    con = _Connector(mbs)
    u = ControlSymbol(mbs, "u") if law.usesControl else 0.0
    uf = SymbolicLateralForceUF(mbs, law, con, speed=300.0, control=u)
    rng = np.random.default_rng(1)
    for _ in range(20):
        d = (rng.standard_normal(3) * 1e-4).tolist()
        v = (rng.standard_normal(3) * 1e-1).tolist()
        uval = float(rng.uniform(-0.5, 2.5))  # also outside [0, maxCurrent]: saturation branch
        if law.usesControl:
            u.SetValue(uval)
        got = uf.Evaluate(mbs, 0.0, int(con), d, v, [0, 0, 3e5], [0, 0, 7.0], [0, 0, 0])
        fx, fy = law.Force(d[0], d[1], v[0], v[1], speed=300.0, u=uval if law.usesControl else 0.0)
        ref = [-fx, -fy, 3e5 * d[2] + 7.0 * v[2]]
        # the same arithmetic evaluated in C++ instead of Python: round-off only
        assert np.allclose(got, ref, rtol=1e-13, atol=1e-13 * max(map(abs, ref)))


def test_symbolic_torque_equals_python():
    motor = DCMotor(torqueConstant=0.5, backEmfConstant=0.5, resistance=2.0, voltage=200.0, lossTorque=0.1)
    mbs = exu.SystemContainer().AddSystem()
    ground = mbs.CreateGround()
    body = mbs.CreateRigidBody(inertia=InertiaCuboid(1000, [0.1, 0.1, 0.1]),
                               nodeType=exu.NodeType.RotationRxyz, show=False)
    con = mbs.CreateTorsionalSpringDamper(itemNumbers=[ground, body], position=[0, 0, 0], axis=[0, 0, 1],
                                          show=False)
    uf = SymbolicTorqueUF(mbs, motor, con)
    for t, w in ((0.0, 0.0), (0.3, 150.0), (2.0, 390.0)):
        got = uf.Evaluate(mbs, t, int(con), 1.0, w, 0.0, 0.0, 0.0)
        assert abs(got + motor.Torque(t, 1.0, w)) <= 1e-13 * max(1.0, abs(motor.Torque(t, 1.0, w)))


def _MRFRun(symbolic):
    """Rigid rotor on a linear bearing and an MRF damper whose current switches in a pre-step (ZOH)."""
    mbs = exu.SystemContainer().AddSystem()
    bearing = LinearBearingLaw(kxx=7e5, kyy=9e5, cxx=50.0, cyy=50.0)
    damper = MRFDamper(maxCurrent=2.0, coefficientSlope=400.0, zeroCurrentCoefficient=20.0)
    items = CreateRigidRotor(mbs, mass=10.0, polarInertia=0.05, diametralInertia=0.025,
                             bearings=[(-0.2, bearing), (0.2, bearing), (0.2, damper, "current")],
                             speed=2 * math.pi * 50, unbalanceMagnitude=1e-3, sensorPositions=[0.2],
                             symbolic=symbolic)
    AddControlInput(mbs, "current", lambda mbs, t: 2.0 if (t % 0.02) < 0.01 else 0.0)
    mbs.Assemble()
    SimulateTime(mbs, 0.1, stepSize=1e-4, solver="RK44")
    return items.Displacement(0.2)


def test_symbolic_time_history_equals_python():
    tp, xp, yp = _MRFRun(False)
    ts, xs, ys = _MRFRun(True)
    scale = np.max(np.abs(xp))
    assert scale > 1e-6  # the rotor moves
    # identical equations and zero-order-hold inputs; C++ and Python round differently (1e-12)
    assert np.max(np.abs(xp - xs)) < 1e-10 * scale and np.max(np.abs(yp - ys)) < 1e-10 * scale


def _FreeSpinRun(symbolic):
    """DC-motor run-up (free spin) of a rigid rotor with the unbalance outboard of the centre of mass."""
    mbs = exu.SystemContainer().AddSystem()
    motor = DCMotor(torqueConstant=0.5, backEmfConstant=0.5, resistance=2.0, voltage=300.0)
    law = LinearBearingLaw(kxx=1e6, kyy=1.5e6, cxx=200.0, cyy=200.0)
    items = CreateRigidRotor(mbs, mass=10.0, polarInertia=0.05, diametralInertia=0.025,
                             bearings=[(-0.2, law), (0.2, law)], speed=0.0, driveTorque=motor,
                             unbalanceMagnitude=1e-3, unbalancePosition=0.1, sensorPositions=[0.2],
                             symbolic=symbolic)
    mbs.Assemble()
    SimulateTime(mbs, 0.1, stepSize=1e-4, solver="RK44")
    return items.Displacement(0.2)[1], items.Spin()[2]


def test_symbolic_free_spin_equals_python():
    xp, wp = _FreeSpinRun(False)
    xs, ws = _FreeSpinRun(True)
    assert wp[-1] > 100.0 and np.max(np.abs(xp)) > 1e-6  # it spins up and whirls
    # the recorded motor law and the bearing laws with a symbolic speed variable: same equations (1e-10)
    assert np.max(np.abs(xp - xs)) < 1e-10 * np.max(np.abs(xp))
    assert np.max(np.abs(wp - ws)) < 1e-10 * np.max(wp)
