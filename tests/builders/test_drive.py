"""The spin drive as connectors, couplings of the spin to other Exudyn items, and the guard against
loading a prescribed spin; references are closed forms of the torsional systems."""

import math

import numpy as np
import pytest

import exudyn as exu
from exudyn.itemInterface import (LoadCoordinate, MarkerNodeCoordinate, Node1D,
                                  ObjectConnectorCoordinateSpringDamper, ObjectRotationalMass1D)

from exurotor.builders.drive import (AddSpinTorque, CreateGearStage, CreateSpinCoupling, SpinCouplings,
                                     SpinMarker)
from exurotor.builders.eigen import ExudynEigenvalues
from exurotor.builders.flexible import CreateFlexibleRotor
from exurotor.builders.rigid import CreateRigidRotor
from exurotor.builders.simulate import SimulateTime
from exurotor.errors import InputError
from exurotor.laws.dcmotor import DCMotor
from exurotor.model.components import LinearBearing
from exurotor.model.rigidrotor import RigidRotorModel

JP = 0.05  # kg m^2, polar inertia of the test rotor
BUILDERS = [CreateRigidRotor, CreateFlexibleRotor]


def Rotor():
    b = [LinearBearing(axialPosition=z, kxx=1e6, kyy=1.5e6, cxx=100.0, cyy=100.0) for z in (-0.2, 0.2)]
    return RigidRotorModel(10.0, JP, 0.025, b)


def RotationalMass(mbs, J, speed=0.0):
    n = mbs.AddNode(Node1D(referenceCoordinates=[0.0], initialVelocities=[speed]))
    mbs.AddObject(ObjectRotationalMass1D(nodeNumber=n, inertia=J))
    return n, mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=n, coordinate=0))


def LateralFrequencies(builder):
    mbs = exu.SystemContainer().AddSystem()
    builder(mbs, Rotor(), speed=100.0, drive="none")
    mbs.Assemble()
    return ExudynEigenvalues(mbs)


@pytest.mark.parametrize("builder", BUILDERS)
def test_torsional_spring_to_second_body_gives_closed_form_frequency(builder):
    # rotor (free spin, Jp) --k--> rotational mass J2: w = sqrt(k (1/Jp + 1/J2)); the lateral
    # modes must stay untouched and no spurious mode may appear
    k, J2 = 300.0, 0.08
    mbs = exu.SystemContainer().AddSystem()
    rotor = builder(mbs, Rotor(), speed=100.0, drive="none")
    _, m2 = RotationalMass(mbs, J2, speed=100.0)
    CreateSpinCoupling(mbs, rotor, m2, stiffness=k)
    mbs.Assemble()
    assert SpinCouplings(mbs, rotor) == [f"{mbs.GetObject(rotor.body if hasattr(rotor, 'body') else rotor.object)['name']}:coupling0"]
    lam = ExudynEigenvalues(mbs)
    lateral = LateralFrequencies(builder)
    assert lam.size == lateral.size + 1
    wt = math.sqrt(k * (1.0 / JP + 1.0 / J2))
    assert abs(lam[0].imag - wt) / wt < 1e-9
    assert abs(lam[0].real) < 1e-9 * wt       # no damping in the spring
    np.testing.assert_allclose(lam[1:], lateral, rtol=1e-9)


@pytest.mark.parametrize("builder", BUILDERS)
def test_ideal_gear_stage_constrained_eigenvalue(builder):
    # rotor spin --gear (ratio r)--> J2 --k--> J3: the constraint is projected out by Exudyn's
    # constrained linearisation; w = sqrt(k (1/(J2 + Jp/r^2) + 1/J3))
    r, k, J2, J3 = 2.0, 500.0, 0.01, 0.02
    mbs = exu.SystemContainer().AddSystem()
    rotor = builder(mbs, Rotor(), speed=50.0, drive="none")
    _, m2 = RotationalMass(mbs, J2, speed=100.0)
    _, m3 = RotationalMass(mbs, J3, speed=100.0)
    CreateGearStage(mbs, rotor, m2, ratio=r)
    mbs.AddObject(ObjectConnectorCoordinateSpringDamper(markerNumbers=[m2, m3], stiffness=k))
    mbs.Assemble()
    lam, vec = ExudynEigenvalues(mbs, returnVectors=True)
    wt = math.sqrt(k * (1.0 / (J2 + JP / r ** 2) + 1.0 / J3))
    assert abs(lam[0].imag - wt) / wt < 1e-9
    assert lam.size == LateralFrequencies(builder).size + 1
    # the eigenvector, mapped back from the nullspace, obeys the gear: q2 = r phi (and q2_t = r phi_t)
    n = vec.shape[0] // 2
    iPhi = int(mbs.GetNodeODE2Index(rotor.node)) + 5 if hasattr(rotor, "body") else \
        int(mbs.GetNodeODE2Index(rotor.spinNode))
    i2 = int(mbs.GetNodeODE2Index(mbs.GetMarker(m2)["nodeNumber"]))
    v = vec[:, 0]
    assert abs(v[i2] - r * v[iPhi]) < 1e-9 * abs(v[i2]) and abs(v[n + i2] - r * v[n + iPhi]) < 1e-9 * abs(v[n + i2])


@pytest.mark.parametrize("builder", BUILDERS)
def test_dc_motor_connector_run_up_follows_first_order_law(builder):
    # J w' = (cm/R)(U - ce w): w(t) = (U/ce)(1 - exp(-t/tau)), tau = J R/(cm ce) (no unbalance)
    motor = DCMotor(torqueConstant=0.5, backEmfConstant=0.5, resistance=2.0, voltage=50.0)
    tau = JP * 2.0 / 0.25
    mbs = exu.SystemContainer().AddSystem()
    rotor = builder(mbs, Rotor(), speed=0.0, drive=motor)
    mbs.Assemble()
    SimulateTime(mbs, 2 * tau, stepSize=tau / 200, solver="RK44", progress=False)
    t, _, w = rotor.Spin()
    ref = 100.0 * (1.0 - np.exp(-t / tau))
    assert np.max(np.abs(w - ref)) < 1e-6 * 100.0


@pytest.mark.parametrize("builder", BUILDERS)
def test_free_spin_and_torque_load_closed_form(builder):
    # drive='none': no drive item; a constant torque T accelerates the spin, w = w0 + T t / J
    mbs = exu.SystemContainer().AddSystem()
    rotor = builder(mbs, Rotor(), speed=20.0, drive="none")
    assert (rotor.drive if hasattr(rotor, "body") else rotor.state.get("driveItem")) is None
    AddSpinTorque(mbs, rotor, torque=0.3)
    mbs.Assemble()
    SimulateTime(mbs, 0.5, stepSize=1e-3, solver="RK44", progress=False)
    t, _, w = rotor.Spin()
    np.testing.assert_allclose(w, 20.0 + 0.3 * t / JP, rtol=1e-9, atol=1e-9)


def test_ideal_drive_connector_carries_a_load_on_the_spin():
    # FE rotor, drive='ideal': the stiff PD connector keeps the speed and lags by T/kp,
    # kp = J wc^2 (closed form of the critically damped tracking loop at steady state)
    wc, T, speed = 2000.0, -2.0, 150.0
    mbs = exu.SystemContainer().AddSystem()
    rotor = CreateFlexibleRotor(mbs, Rotor(), speed=speed, drive="ideal", driveBandwidth=wc)
    AddSpinTorque(mbs, rotor, torque=T)
    mbs.Assemble()
    SimulateTime(mbs, 0.02, stepSize=2e-5, solver="RK44", progress=False)
    t, angle, w = rotor.Spin()
    lag = angle[-1] - speed * t[-1]
    assert abs(w[-1] - speed) < 1e-6 * speed
    assert abs(lag - T / (JP * wc * wc)) < 1e-3 * abs(T / (JP * wc * wc))


def test_loading_a_prescribed_fe_spin_is_an_error():
    mbs = exu.SystemContainer().AddSystem()
    rotor = CreateFlexibleRotor(mbs, Rotor(), speed=100.0)
    with pytest.raises(InputError, match="prescribed-speed FE rotor"):
        AddSpinTorque(mbs, rotor, torque=1.0)
    _, m2 = RotationalMass(mbs, 0.1)
    with pytest.raises(InputError, match="drive='ideal'"):
        CreateSpinCoupling(mbs, rotor, m2, stiffness=10.0)
    # a plain Exudyn load on the spin marker is caught before solving and before eigen-analysis
    mbs.AddLoad(LoadCoordinate(name="userTorque", markerNumber=rotor.markers["spin"], load=1.0))
    mbs.Assemble()
    with pytest.raises(InputError, match="userTorque"):
        SimulateTime(mbs, 0.01, stepSize=1e-3, progress=False)
    with pytest.raises(InputError, match="userTorque"):
        ExudynEigenvalues(mbs)


def test_rigid_spin_marker_is_the_third_rxyz_angle_and_drive_choices_are_checked():
    mbs = exu.SystemContainer().AddSystem()
    rotor = CreateRigidRotor(mbs, Rotor(), speed=10.0)
    assert mbs.GetMarker(SpinMarker(mbs, rotor))["coordinate"] == 5
    with pytest.raises(InputError, match="drive = 'free'"):
        CreateRigidRotor(mbs, Rotor(), drive="free")
    with pytest.raises(InputError, match="give one of them"):
        CreateFlexibleRotor(mbs, Rotor(), drive="none",
                            driveTorque=DCMotor(0.5, 0.5, 1.0, voltage=10.0))


def test_two_rotors_in_one_system_get_distinct_default_names():
    mbs = exu.SystemContainer().AddSystem()
    a = CreateFlexibleRotor(mbs, Rotor(), speed=10.0)
    b = CreateFlexibleRotor(mbs, Rotor(), speed=10.0)
    c = CreateRigidRotor(mbs, Rotor(), speed=10.0)
    names = [mbs.GetObject(i.object)["name"] for i in (a, b)] + [mbs.GetObject(c.body)["name"]]
    assert names == ["rotor", "rotor1", "rotor2"]
    mbs.Assemble()


def test_dc_motor_connector_forms_agree():
    # built-in damper with velocity offset, symbolic and Python user functions: the same run-up
    from exurotor.builders.drive import AddFlexibleSpinDrive
    motor = DCMotor(torqueConstant=0.5, backEmfConstant=0.5, resistance=2.0, voltage=50.0, lossTorque=0.2,
                    viscousLoss=1e-3)
    speeds = {}
    for form in ("builtin", "symbolic", "python"):
        mbs = exu.SystemContainer().AddSystem()
        rotor = CreateFlexibleRotor(mbs, Rotor(), speed=0.0, drive="none", show=False)
        AddFlexibleSpinDrive(mbs, rotor, motor, form=form)
        mbs.Assemble()
        SimulateTime(mbs, 0.4, stepSize=1e-3, solver="RK44", progress=False)
        speeds[form] = rotor.Spin()[2]
    np.testing.assert_allclose(speeds["symbolic"], speeds["builtin"], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(speeds["python"], speeds["builtin"], rtol=1e-12, atol=1e-12)
    assert speeds["builtin"][-1] > 0.5 * motor.NoLoadSpeed()
    with pytest.raises(InputError, match="constant voltage"):
        AddFlexibleSpinDrive(mbs, rotor, DCMotor(0.5, 0.5, 2.0, voltage=([0.0, 1.0], [0.0, 50.0])),
                             form="builtin")
