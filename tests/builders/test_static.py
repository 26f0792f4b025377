"""Static equilibrium with the spin held (Exudyn's static solver) against K^-1 f of the matrix path,
and the analysis guards: replaced pre-step function, coarse sensor sampling, ideal joints in the
eigen-solution."""

import math
import warnings

import numpy as np
import pytest

import exudyn as exu

from exurotor.builders.controls import AddControlInput, SetPreStepUserFunction
from exurotor.builders.eigen import ExudynEigenvalues
from exurotor.builders.flexible import CreateFlexibleRotor
from exurotor.builders.hinged import CreateHingedRotor
from exurotor.builders.linearmodel import Dense
from exurotor.builders.rigid import CreateRigidRotor
from exurotor.builders.simulate import (CoarseSamplingWarning, HarmonicComponent, SimulateTime,
                                        SteadyStateAmplitude)
from exurotor.builders.static import AddRotorGravity, RotorGravityLoad, SolveStaticRotor
from exurotor.errors import InputError
from exurotor.laws.dcmotor import DCMotor
from exurotor.laws.linear import LinearBearingLaw
from exurotor.model.components import LinearBearing
from exurotor.model.modelio import LoadRotorModel
from exurotor.model.rigidrotor import RigidRotorModel
from exurotor.modelfiles import ModelFile

G = [0.0, -9.81, 0.0]


def RigidModel():
    # unsymmetric bearings (arms -0.2 / +0.3 m, cross-coupled) so that the sag tilts the rotor
    b = [LinearBearing(axialPosition=-0.2, kxx=1e6, kyy=1.2e6, kxy=1e5),
         LinearBearing(axialPosition=0.3, kxx=2e6, kyy=1.5e6)]
    return RigidRotorModel(10.0, 0.05, 0.025, b, unbalanceMagnitude=1e-4)


@pytest.mark.parametrize("drive", ["prescribed", "none", "ideal", "motor"])
def test_fe_gravity_sag_matches_k_inverse_f(drive):
    # 17-element FE rotor with unbalance, spinning: the static solve is at rest with the spin held,
    # so it must equal K(speed)^-1 M r g of the matrix path; Newton tolerance ~1e-10
    rm = LoadRotorModel(ModelFile("fe17_benchmark.toml"))
    speed = 300.0
    d = DCMotor(0.5, 0.5, 1.0, voltage=200.0) if drive == "motor" else drive
    mbs = exu.SystemContainer().AddSystem()
    rotor = CreateFlexibleRotor(mbs, rm, speed=speed, drive=d)
    AddRotorGravity(mbs, rotor, G)
    mbs.Assemble()
    st = SolveStaticRotor(mbs)
    f = RotorGravityLoad(rm, G)
    qref = np.linalg.solve(Dense(rm.Matrices(speed).K), f)
    q = st.RotorCoordinates(rotor)
    assert np.max(np.abs(q - qref)) < 1e-8 * np.max(np.abs(qref))
    # the bearing loads carry the weight
    loads = st.BearingLoads(rotor)
    assert abs(loads[:, 1].sum() + f[rm.lateralDofs[:, 1]].sum()) < 1e-8 * abs(f.sum())
    # the spin is back to its drive and speed after the solve
    assert float(mbs.GetNodeParameter(rotor.spinNode, "initialCoordinates_t")[0]) == speed


def test_rigid_gravity_sag_matches_k_inverse_f():
    rm = RigidModel()
    mbs = exu.SystemContainer().AddSystem()
    rotor = CreateRigidRotor(mbs, rm, speed=300.0, gravity=G)
    mbs.Assemble()
    q = SolveStaticRotor(mbs, setInitial=True).RotorCoordinates(rotor)
    qref = np.linalg.solve(Dense(rm.Matrices(300.0).K), Dense(rm.Matrices(0.0).M) @ np.array([0.0, G[1], 0.0, 0.0]))
    # Rxyz node [x, y, z, angle about x, angle about y, spin] vs [x, y, thetaX, thetaY]
    np.testing.assert_allclose(q[[0, 1, 3, 4]], qref, rtol=1e-8, atol=1e-8 * np.max(np.abs(qref)))
    # setInitial: the equilibrium is the initial state; the spin is held near 0: the weight at the
    # unbalance offset e twists the hold by m g e / (1e8 Jp) = 1.96e-10 rad
    assert abs(mbs.GetNodeParameter(rotor.node, "initialCoordinates")[1] - qref[1]) < 1e-8 * abs(qref[1])
    assert abs(q[5] + 10.0 * 9.81 * 1e-5 / (1e8 * 0.05)) < 1e-13


def test_replaced_pre_step_function_is_an_error_and_can_be_chained():
    mbs = exu.SystemContainer().AddSystem()
    CreateRigidRotor(mbs, RigidModel(), speed=100.0)
    AddControlInput(mbs, "u", lambda mbs, t: 1.0)
    calls = []

    def UFmine(mbs, t):
        calls.append(t)
        return True
    mbs.SetPreStepUserFunction(UFmine)
    mbs.Assemble()
    with pytest.raises(InputError, match="UFmine.*SetPreStepUserFunction"):
        SimulateTime(mbs, 0.01, stepSize=1e-4, progress=False)
    SetPreStepUserFunction(mbs, UFmine)
    SimulateTime(mbs, 0.01, stepSize=1e-4, progress=False)
    assert mbs.variables["u"] == 1.0 and len(calls) == 100


def test_coarse_sampling_warns_in_displacement_and_harmonic_analyses():
    # default SimulationSettings: sensors every 0.01 s, i.e. once per revolution at 100 Hz
    mbs = exu.SystemContainer().AddSystem()
    rotor = CreateRigidRotor(mbs, RigidModel(), speed=2 * math.pi * 100.0, sensorPositions=[0.0])
    mbs.Assemble()
    s = exu.SimulationSettings()
    s.timeIntegration.endTime = 0.2
    s.timeIntegration.numberOfSteps = 2000
    s.solution.file.write = False
    s.timeIntegration.verboseMode = 0
    mbs.SolveDynamic(s, solverType=exu.DynamicSolverType.RK44)
    with pytest.warns(CoarseSamplingWarning, match="per period"):
        t, x, _ = rotor.Displacement(0.0)
    with pytest.warns(CoarseSamplingWarning):
        HarmonicComponent(t, x, 2 * math.pi * 100.0)
    with pytest.warns(CoarseSamplingWarning):
        SteadyStateAmplitude(t, x, frequency=2 * math.pi * 100.0)
    # fine sampling: no warning
    tf = np.linspace(0.0, 0.2, 4001)
    with warnings.catch_warnings():
        warnings.simplefilter("error", CoarseSamplingWarning)
        SteadyStateAmplitude(tf, np.cos(2 * math.pi * 100.0 * tf))
        SteadyStateAmplitude(tf, np.cos(2 * math.pi * 100.0 * tf), frequency=2 * math.pi * 100.0)


def test_ideal_spherical_joint_eigenvalues_by_constraint_projection():
    # hinged rotor, ideal joint, no gravity, at rest: w = sqrt(k a^2 / J_h), J_h = Jd + m (zc - zh)^2;
    # before, the joint was ignored (free translation modes appeared)
    m, Jp, Jd, zc, zs, k = 10.0, 0.02, 0.1, 0.5, 0.3, 2e4
    mbs = exu.SystemContainer().AddSystem()
    CreateHingedRotor(mbs, m, Jp, Jd, centerOfMass=zc, supportPosition=zs,
                      support=LinearBearingLaw(kxx=k, kyy=k), speed=0.0)
    mbs.Assemble()
    lam = ExudynEigenvalues(mbs)
    w = math.sqrt(k * zs ** 2 / (Jd + m * zc ** 2))
    np.testing.assert_allclose(lam.imag, [w, w], rtol=1e-9)


@pytest.mark.parametrize("bearingForm", ["matrix", "auto"])
def test_gravity_sag_on_pedestals_matches_k_inverse_f(bearingForm):
    # rotor on two pedestal masses ([[support]]): in the rotor object (matrix) or as mass points on
    # connectors (auto); the weight of the pedestals counts, the reference is K^-1 M r g of the
    # matrix path with the pedestal coordinates
    rm = LoadRotorModel(ModelFile("rotor_on_pedestals.toml"))
    mbs = exu.SystemContainer().AddSystem()
    rotor = CreateFlexibleRotor(mbs, rm, speed=200.0, bearingForm=bearingForm)
    AddRotorGravity(mbs, rotor, G)
    mbs.Assemble()
    st = SolveStaticRotor(mbs)
    qref = np.linalg.solve(Dense(rm.Matrices(200.0).K), RotorGravityLoad(rm, G))
    n = 4 * rm.nNodes
    q = st.RotorCoordinates(rotor)[:n]
    assert np.max(np.abs(q - qref[:n])) < 1e-8 * np.max(np.abs(qref))
    for sup in rm.supports:   # the pedestals sag too
        iy = rm.SupportDofs(sup.name)[1]
        y = (st.coordinates[int(mbs.GetNodeODE2Index(rotor.supports[sup.name].node)) + 1]
             if bearingForm == "auto" else st.RotorCoordinates(rotor)[iy])
        assert abs(y - qref[iy]) < 1e-8 * abs(qref[iy])
