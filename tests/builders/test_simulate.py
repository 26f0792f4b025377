"""SimulateTime (NaN detection, no stray files), amplitude evaluation, free-spin coupling, input checks."""

import math
import os

import numpy as np
import pytest

import exudyn as exu

from exurotor.builders.controls import AddControlInput
from exurotor.builders.flexible import CreateFlexibleRotor
from exurotor.builders.rigid import CreateRigidRotor
from exurotor.builders.simulate import HarmonicComponent, SimulateTime, SteadyStateAmplitude
from exurotor.errors import InputError, NumericalError
from exurotor.laws.dcmotor import DCMotor
from exurotor.model.components import LinearBearing
from exurotor.model.rigidrotor import RigidRotorModel


def _Model(k=1e6, unbalance=1e-3, damping=200.0):
    b = [LinearBearing(axialPosition=z, kxx=k, kyy=k, cxx=damping, cyy=damping) for z in (-0.2, 0.2)]
    return RigidRotorModel(10.0, 0.05, 0.025, b, unbalanceMagnitude=unbalance)


def test_unstable_explicit_step_raises_numerical_error():
    # fastest mode: tilt, omega = sqrt(2 k a^2 / Jd) = 1.8e5 rad/s; RK44 needs h < 2.83/omega = 1.6e-5
    mbs = exu.SystemContainer().AddSystem()
    CreateFlexibleRotor(mbs, _Model(k=1e10), speed=300.0, sensorNodes=[0])
    mbs.Assemble()
    with pytest.raises(NumericalError) as info:
        SimulateTime(mbs, 0.5, stepSize=1e-3, solver="RK44")
    msg = str(info.value)
    assert "RK44" in msg and "0.001" in msg and "h <" in msg
    hint = float(msg.split("h < ")[1].split(" s")[0])
    assert abs(hint - 2.83 / math.sqrt(2e10 * 0.2 ** 2 / 0.025)) / hint < 0.05  # the hint is right


def test_no_solution_files_in_working_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    mbs = exu.SystemContainer().AddSystem()
    CreateRigidRotor(mbs, _Model(), speed=300.0, sensorPositions=[0.0])
    mbs.Assemble()
    SimulateTime(mbs, 0.01, stepSize=1e-4, solver="RK44")
    assert sorted(os.listdir(tmp_path)) == []


def test_steady_state_amplitude_irregular_samples():
    rng = np.random.default_rng(3)
    t = np.sort(np.concatenate([[0.0, 1.0], rng.uniform(0.0, 1.0, 20000)]))
    w = 2 * math.pi * 50
    x = 2e-5 * np.cos(w * t + 0.4) + 1e-6
    # cubic-spline resampling of ~400 random samples per period: error O((w h)^4)
    assert abs(SteadyStateAmplitude(t, x, window=(0.5, 1.0)) / 2e-5 - 1) < 1e-5
    X = HarmonicComponent(t, x, w, window=(0.5, 1.0))
    assert abs(abs(X) / 2e-5 - 1) < 1e-5 and abs(np.angle(X) - 0.4) < 1e-5


def test_free_spin_sommerfeld_genericode2_equals_rigid_body():
    """Run-up through the critical speed under a DC motor: the GenericODE2 with the mass-matrix
    coupling and the rigid body with a COM offset are the same equations."""
    e = 1e-3
    model = _Model(k=10.0 * (2 * math.pi * 60) ** 2 / 2, unbalance=10.0 * e, damping=30.0)
    motor = DCMotor(torqueConstant=0.5, backEmfConstant=0.5, resistance=2.0, voltage=2 * math.pi * 100 * 0.5)
    out = {}
    for kind in ("rigid", "generic"):
        mbs = exu.SystemContainer().AddSystem()
        if kind == "rigid":
            items = CreateRigidRotor(mbs, model, speed=0.0, driveTorque=motor, sensorPositions=[0.0])
        else:
            items = CreateFlexibleRotor(mbs, model, speed=0.0, driveTorque=motor, sensorNodes=[0],
                                        spinInertia=0.05 + 10.0 * e * e)
        mbs.Assemble()
        SimulateTime(mbs, 0.3, stepSize=1e-4, solver="RK44")
        t, x, y = items.Displacement(0.0 if kind == "rigid" else 0)
        out[kind] = (x, items.Spin()[2])
    xr, wr = out["rigid"]
    xg, wg = out["generic"]
    assert wr[-1] > 100.0  # it did run up
    # the rigid-body equations linearised in the tilt only differ at O(e * theta): measured 1e-14
    assert np.max(np.abs(wg - wr)) < 1e-9 * np.max(wr)
    assert np.max(np.abs(xg - xr)) < 1e-8 * np.max(np.abs(xr))


def test_control_input_zero_order_hold():
    mbs = exu.SystemContainer().AddSystem()
    CreateRigidRotor(mbs, _Model(), speed=100.0)
    seen = []
    AddControlInput(mbs, "u", lambda mbs, t: t, samplePeriod=0.01)
    AddControlInput(mbs, "v", lambda mbs, t: seen.append(t) or 2.0 * t)
    mbs.Assemble()
    SimulateTime(mbs, 0.05, stepSize=1e-4, solver="RK44")
    # v is updated every step with the step's end time, u only every 100 steps (0.01 s)
    assert abs(mbs.variables["v"] - 2 * 0.05) < 1e-12
    assert abs(mbs.variables["u"] - 0.0401) < 1e-9
    assert len(seen) == 500


def test_input_errors():
    mbs = exu.SystemContainer().AddSystem()
    with pytest.raises(InputError, match="stationLaws"):
        CreateFlexibleRotor(mbs, _Model(), stationLaws=[(5, None)])
    with pytest.raises(InputError, match="solver"):
        SimulateTime(mbs, 1.0, solver="RK5")
    with pytest.raises(InputError, match="endTime"):
        SimulateTime(mbs, -1.0)
    with pytest.raises(InputError, match="prescribedSpin"):
        CreateRigidRotor(mbs, _Model(), prescribedSpin="motor")


def test_free_spin_speed_dependent_bearings_follow_the_spin():
    """The spin runs from 300 to ~500 rad/s under a stiff DC motor; the bearing coefficients (speed
    tables) must follow it: the steady orbit matches the harmonic solution with K(500), C(500)."""
    speeds = [0.0, 1000.0]
    b = [LinearBearing(axialPosition=z, speeds=speeds, kxx=[1e6, 3e6], kyy=[1.5e6, 4e6], kxy=[0.0, 5e5],
                       cxx=[200.0, 400.0], cyy=[200.0, 400.0]) for z in (-0.2, 0.2)]
    model = RigidRotorModel(10.0, 0.05, 0.025, b, unbalanceMagnitude=1e-4)
    motor = DCMotor(torqueConstant=1.0, backEmfConstant=1.0, resistance=0.1, voltage=500.0)
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, model, speed=300.0, driveTorque=motor, sensorNodes=[0])
    mbs.Assemble()
    SimulateTime(mbs, 0.6, stepSize=1e-4, solver="RK44")
    t, x, y = items.Displacement(0)
    ts, _, w = items.Spin()
    W1 = float(np.mean(w[ts > 0.45]))
    assert abs(W1 - 500.0) < 0.01  # settled at the no-load speed (slip ~2e-3 rad/s)

    def Amplitudes(Wcoef):
        S = model.Matrices(Wcoef)
        X = np.linalg.solve(S.K - W1 ** 2 * S.M + 1j * W1 * (S.C + W1 * S.G), model.UnbalanceForce(W1))
        return abs(X[0]), abs(X[1])
    ax = abs(HarmonicComponent(t, x, W1, window=(0.45, 0.6)))
    ay = abs(HarmonicComponent(t, y, W1, window=(0.45, 0.6)))
    X1, Y1 = Amplitudes(W1)
    X0, Y0 = Amplitudes(300.0)
    # lateral transient decays as exp(-30 t) (2e-6 left at 0.45 s); RK44 error ~1e-7
    assert abs(ax / X1 - 1) < 1e-4 and abs(ay / Y1 - 1) < 1e-4
    assert abs(X0 / X1 - 1) > 0.1  # frozen coefficients would be far off: the check discriminates


def test_prescribed_speed_ramp_genericode2_equals_rigid_body():
    """Ideal source ramping 200 -> 500 rad/s through the 377 rad/s critical speed: the GenericODE2
    (kinematic forcing from t) and the rigid body (stiff PD drive on the angle) agree."""
    from exurotor.laws.dcmotor import IdealSource
    source = IdealSource(([0.0, 0.4], [200.0, 500.0]))
    model = _Model(k=10.0 * (2 * math.pi * 60) ** 2 / 2, unbalance=1e-3, damping=30.0)
    out = []
    for kind in ("rigid", "generic"):
        mbs = exu.SystemContainer().AddSystem()
        if kind == "rigid":
            items = CreateRigidRotor(mbs, model, speed=source, sensorPositions=[0.0])
        else:
            items = CreateFlexibleRotor(mbs, model, speed=source, sensorNodes=[0])
        mbs.Assemble()
        SimulateTime(mbs, 0.5, stepSize=5e-5, solver="RK44")
        t, x, y = items.Displacement(0.0 if kind == "rigid" else 0)
        out.append((t, x, items.Spin()[2]))
    (t, xr, wr), (_, xg, wg) = out
    # the spin coordinate integrates the schedule's acceleration (its kink inside a step costs
    # ~acc*h/6 = 6e-3 rad/s); the forcing itself uses the exact schedule from t
    assert abs(wr[-1] - 500.0) < 1e-3 and abs(wg[-1] - 500.0) < 1e-2
    scale = np.max(np.abs(xr))
    assert scale > 5 * np.max(np.abs(xr[t < 0.1]))  # the resonance amplified the orbit
    # measured 7.6e-6: RK44 at h = 5e-5 on the resonant transient, PD tracking error ~1e-7 rad
    assert np.max(np.abs(xg - xr)) < 5e-5 * scale


@pytest.mark.parametrize("solver, endTime, minSpeed", [("RK44", 0.3, 300.0), ("GeneralizedAlpha", 0.1, 100.0)])
def test_run_up_with_speed_tables_rigid_body_equals_genericode2(solver, endTime, minSpeed):
    """Free run-up with speed-tabulated bearings: the rigid body's bearing laws read the spin speed,
    the GenericODE2 corrects K_b(phi_t) - K_b(Omega_r); both are the same equations. The implicit
    solver also uses the analytic Jacobian with its bearing correction."""
    b = [LinearBearing(axialPosition=z, speeds=[0.0, 1000.0], kxx=[1e6, 3e6], kyy=[1.5e6, 4e6],
                       cxx=[200.0, 400.0], cyy=[200.0, 400.0]) for z in (-0.2, 0.2)]
    model = RigidRotorModel(10.0, 0.05, 0.025, b, unbalanceMagnitude=1e-3)
    motor = DCMotor(torqueConstant=0.5, backEmfConstant=0.5, resistance=2.0, voltage=300.0)
    out = []
    for kind in ("rigid", "generic"):
        mbs = exu.SystemContainer().AddSystem()
        if kind == "rigid":
            items = CreateRigidRotor(mbs, model, speed=0.0, driveTorque=motor, sensorPositions=[0.0])
        else:
            items = CreateFlexibleRotor(mbs, model, speed=0.0, driveTorque=motor, sensorNodes=[0],
                                        spinInertia=0.05 + 10.0 * 1e-4 ** 2)
        mbs.Assemble()
        SimulateTime(mbs, endTime, stepSize=1e-4, solver=solver, modifiedNewton=False)
        out.append((items.Displacement(0.0 if kind == "rigid" else 0)[1], items.Spin()[2]))
    (xr, wr), (xg, wg) = out
    assert wr[-1] > minSpeed
    # measured 1e-15 (RK44) / 3e-13 (GA, full Newton): identical physics
    assert np.max(np.abs(xg - xr)) < 1e-9 * np.max(np.abs(xr))
    assert np.max(np.abs(wg - wr)) < 1e-9 * np.max(wr)


def test_free_spin_with_unbalance_at_a_station_rigid_body_equals_genericode2():
    """DC-motor run-up with the unbalance outboard of the centre of mass: the reaction of the tilt
    motion on the spin comes from the products of inertia (rigid body) and from the mass-matrix
    coupling of the tilt rows (GenericODE2); the two must agree."""
    e, zu = 1e-3, 0.15
    b = [LinearBearing(axialPosition=z, kxx=10.0 * (2 * math.pi * 60) ** 2 / 2, kyy=10.0 * (2 * math.pi * 60) ** 2 / 2,
                       cxx=30.0, cyy=30.0) for z in (-0.2, 0.2)]
    motor = DCMotor(torqueConstant=0.5, backEmfConstant=0.5, resistance=2.0, voltage=2 * math.pi * 100 * 0.5)
    spin = {}
    for kind, z in (("rigid", zu), ("generic", zu), ("rigid", 0.0)):
        model = RigidRotorModel(10.0, 0.05, 0.025, b, unbalanceMagnitude=10.0 * e, unbalancePosition=z)
        mbs = exu.SystemContainer().AddSystem()
        if kind == "rigid":
            items = CreateRigidRotor(mbs, model, speed=0.0, driveTorque=motor)
        else:
            items = CreateFlexibleRotor(mbs, model, speed=0.0, driveTorque=motor, spinInertia=0.05 + 10.0 * e * e)
        mbs.Assemble()
        SimulateTime(mbs, 0.3, stepSize=1e-4, solver="RK44")
        spin[kind, z] = items.Spin()[2]
    w = spin["rigid", zu]
    assert w[-1] > 300.0  # it ran up through the critical speeds
    effect = np.max(np.abs(w - spin["rigid", 0.0])) / np.max(w)
    diff = np.max(np.abs(w - spin["generic", zu])) / np.max(w)
    # moving the unbalance to z_u changes the speed history by 1.5e-4; the two formulations agree
    # to 3.8e-6 (they differ at O(theta) ~ 1e-2 of that effect: the rigid body's exact tilt kinematics)
    assert effect > 1e-4
    assert diff < 1e-5

