"""Exudyn builders on rigid rotors: Jeffcott/Laval unbalance response and rigid-rotor eigenvalues."""

import math

import numpy as np
import pytest
import scipy.linalg as sl

import exudyn as exu

from exurotor.builders.eigen import ExudynEigenvalues, SetRotorSpeed
from exurotor.builders.flexible import CreateFlexibleRotor
from exurotor.builders.rigid import CreateRigidRotor
from exurotor.builders.simulate import HarmonicComponent, SimulateTime
from exurotor.model.components import LinearBearing
from exurotor.model.rigidrotor import RigidRotorModel

MASS = 10.0
SPEED = 2 * math.pi * 100.0


def _Laval():
    """Symmetric bearings about the centre of mass: lateral and tilt motion decouple (Jeffcott)."""
    kx = MASS * (2 * math.pi * 60.0) ** 2 / 2
    ky = MASS * (2 * math.pi * 75.0) ** 2 / 2
    c = 0.05 * math.sqrt(2 * kx * MASS)  # 5 % of critical in x, per bearing half
    b = [LinearBearing(axialPosition=z, kxx=kx, kyy=ky, cxx=c, cyy=c) for z in (-0.2, 0.2)]
    model = RigidRotorModel(MASS, 0.05, 0.025, b, unbalanceMagnitude=MASS * 1e-4, unbalancePhase=0.3)
    return model, 2 * kx, 2 * ky, 2 * c


def _ClosedForm(k, c, U, phase, W):
    """Jeffcott amplitude X with x = Re(X e^{i W t}): X = U W^2 e^{i phase} / (k - m W^2 + i c W)."""
    return U * W ** 2 * complex(math.cos(phase), math.sin(phase)) / complex(k - MASS * W ** 2, c * W)


def _MatrixPath(model, W):
    S = model.Matrices(W)
    return np.linalg.solve(S.K - W ** 2 * S.M + 1j * W * (S.C + W * S.G), model.UnbalanceForce(W))


def _Check(t, x, y, Xc, Yc):
    """Largest deviation of the time history from the closed form, relative to |X|."""
    ex = np.max(np.abs(x - (Xc * np.exp(1j * SPEED * t)).real))
    ey = np.max(np.abs(y - (Yc * np.exp(1j * SPEED * t)).real))
    return max(ex, ey) / abs(Xc)


def test_jeffcott_matrix_path_equals_closed_form():
    model, kx, ky, c = _Laval()
    X = _MatrixPath(model, SPEED)
    Xc = _ClosedForm(kx, c, model.unbalanceMagnitude, 0.3, SPEED)
    Yc = -1j * _ClosedForm(ky, c, model.unbalanceMagnitude, 0.3, SPEED)
    # same linear equations, solved two ways: round-off only
    assert abs(X[0] - Xc) / abs(Xc) < 1e-12
    assert abs(X[1] - Yc) / abs(Yc) < 1e-12


@pytest.mark.parametrize("builder", ["rigidBody", "genericODE2"])
def test_jeffcott_unbalance_response_vs_closed_form(builder):
    model, kx, ky, c = _Laval()
    Xc = _ClosedForm(kx, c, model.unbalanceMagnitude, 0.3, SPEED)
    Yc = -1j * _ClosedForm(ky, c, model.unbalanceMagnitude, 0.3, SPEED)
    q0 = _MatrixPath(model, SPEED)
    mbs = exu.SystemContainer().AddSystem()
    kw = dict(initialDisplacement=q0.real, initialVelocity=(1j * SPEED * q0).real)
    if builder == "rigidBody":
        items = CreateRigidRotor(mbs, model, speed=SPEED, sensorPositions=[0.0], **kw)
    else:
        items = CreateFlexibleRotor(mbs, model, speed=SPEED, sensorNodes=[0], **kw)
    mbs.Assemble()
    SimulateTime(mbs, 0.2, stepSize=1e-4, solver="DOPRI5", tolerance=1e-10)
    t, x, y = items.Displacement(0.0 if builder == "rigidBody" else 0)
    # started on the harmonic solution, so the whole history is steady state; DOPRI5 at tol 1e-10
    # reaches ~5e-9 (rigid body: the stiff PD spin drive adds ~1e-8 rad of tracking error)
    assert _Check(t, x, y, Xc, Yc) < 1e-6
    X = HarmonicComponent(t, x, SPEED, window=(0.1, 0.2))
    assert abs(abs(X) / abs(Xc) - 1) < 1e-6
    assert abs(np.angle(X) - np.angle(Xc)) < 1e-6


def test_jeffcott_rk44_and_symbolic():
    """Fixed-step RK44 (h = T/100) and the symbolic bearing/drive form give the same response."""
    model, kx, ky, c = _Laval()
    Xc = _ClosedForm(kx, c, model.unbalanceMagnitude, 0.3, SPEED)
    Yc = -1j * _ClosedForm(ky, c, model.unbalanceMagnitude, 0.3, SPEED)
    q0 = _MatrixPath(model, SPEED)
    out = []
    for symbolic in (False, True):
        mbs = exu.SystemContainer().AddSystem()
        items = CreateRigidRotor(mbs, model, speed=SPEED, sensorPositions=[0.0], symbolic=symbolic,
                                 initialDisplacement=q0.real, initialVelocity=(1j * SPEED * q0).real)
        mbs.Assemble()
        SimulateTime(mbs, 0.1, stepSize=1e-4, solver="RK44")
        out.append(items.Displacement(0.0))
    # RK44 at W h = 0.063: global error ~ (W h)^4 / 30 ~ 6e-7
    assert _Check(*out[0], Xc, Yc) < 2e-6
    # same equations, recorded in C++ instead of Python: equal to round-off
    assert np.max(np.abs(out[0][1] - out[1][1])) < 1e-12 * abs(Xc)


def _AnisotropicModel(unbalance=0.0):
    b = [LinearBearing(axialPosition=-0.2, kxx=7e5, kyy=1.1e6, kxy=1e5, kyx=-2e5, cxx=200.0,
                       cyy=300.0, cxy=20.0),
         LinearBearing(axialPosition=0.3, kxx=8e5, kyy=1.2e6, cxx=250.0, cyy=350.0)]
    return RigidRotorModel(MASS, 0.05, 0.025, b, centerOfMass=0.05, unbalanceMagnitude=unbalance)


def _StateSpaceEigenvalues(model, W):
    S = model.Matrices(W)
    n = model.ndof
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(S.M, S.K), -np.linalg.solve(S.M, S.C + W * S.G)]])
    lam = sl.eigvals(A)
    lam = lam[lam.imag > 0]
    return lam[np.argsort(lam.imag)]


@pytest.mark.parametrize("builder", ["rigidBody", "rigidBodyConstraint", "genericODE2"])
def test_rigid_eigenvalues_vs_matrix_path(builder):
    model = _AnisotropicModel(unbalance=1e-3 if builder == "genericODE2" else 0.0)
    mbs = exu.SystemContainer().AddSystem()
    if builder == "genericODE2":
        items = CreateFlexibleRotor(mbs, model, speed=0.0)
    else:
        items = CreateRigidRotor(mbs, model, speed=0.0,
                                 prescribedSpin="constraint" if builder.endswith("Constraint") else "pd")
    mbs.Assemble()
    for W in (0.0, 300.0, 600.0, 1200.0):
        SetRotorSpeed(mbs, items, W)
        lam = ExudynEigenvalues(mbs)
        ref = _StateSpaceEigenvalues(model, W)
        assert lam.shape == ref.shape
        # the Rxyz body and the GenericODE2 are linearised exactly (analytic Jacobians): round-off
        assert np.max(np.abs(lam - ref) / np.abs(ref)) < 1e-8


def test_rigid_eigenvalues_vs_closed_form_isotropic():
    """Undamped isotropic rigid rotor: omega_t = sqrt(k/m); tilt roots of Jd w^2 -+ Jp W w - kt = 0."""
    k = 1e6
    b = [LinearBearing(axialPosition=z, kxx=k, kyy=k) for z in (-0.2, 0.2)]
    model = RigidRotorModel(MASS, 0.05, 0.025, b)
    mbs = exu.SystemContainer().AddSystem()
    items = CreateRigidRotor(mbs, model, speed=0.0)
    mbs.Assemble()
    kt = 2 * k * 0.2 ** 2
    for W in (0.0, 500.0, 2000.0):
        SetRotorSpeed(mbs, items, W)
        lam = ExudynEigenvalues(mbs)
        wt = math.sqrt(2 * k / MASS)
        disc = math.sqrt((0.05 * W) ** 2 + 4 * 0.025 * kt)
        bw, fw = (disc - 0.05 * W) / (2 * 0.025), (disc + 0.05 * W) / (2 * 0.025)
        ref = np.sort([wt, wt, bw, fw])
        assert np.max(np.abs(np.sort(lam.imag) - ref) / ref) < 1e-8
        assert np.max(np.abs(lam.real)) < 1e-6 * wt  # undamped


@pytest.mark.parametrize("joint", ["ideal", "penalty"])
def test_hinged_vertical_rotor_with_gravity(joint):
    """Upright rotor on a spherical joint at z = 0, lateral spring k at z = L, gravity -z, not
    spinning: (Jd + m a^2) theta'' = -(k L^2 - m g a) theta (gravity softens by 0.8 %)."""
    from exurotor.laws.linear import LinearBearingLaw
    m, a, L, Jd, k, g = 10.0, 0.3, 0.6, 0.1, 1e4, 9.81
    omega = math.sqrt((k * L ** 2 - m * g * a) / (Jd + m * a ** 2))
    theta = 1e-4
    mbs = exu.SystemContainer().AddSystem()
    items = CreateRigidRotor(mbs, mass=m, polarInertia=0.02, diametralInertia=Jd, centerOfMass=a,
                             bearings=[(L, LinearBearingLaw(kxx=k, kyy=k))], speed=0.0,
                             sphericalJoint=0.0, gravity=[0.0, 0.0, -g],
                             jointStiffness=None if joint == "ideal" else 1e9,
                             initialDisplacement=[a * theta, 0.0, 0.0, theta], sensorPositions=[L])
    mbs.Assemble()
    if joint == "ideal":  # a constraint: implicit solver
        SimulateTime(mbs, 0.5, stepSize=1e-4, solver="GeneralizedAlpha", spectralRadius=1.0)
    else:  # penalty joint (omega ~ 1.5e4 rad/s): explicit with a small step
        SimulateTime(mbs, 0.5, stepSize=2e-5, solver="RK44")
    t, x, y = items.Displacement(L)
    # period from the upward zero crossings (linear interpolation, ~6000 samples per period)
    s = np.flatnonzero((x[:-1] < 0) & (x[1:] >= 0))
    tc = t[s] - x[s] * (t[s + 1] - t[s]) / (x[s + 1] - x[s])
    measured = 2 * math.pi * (len(tc) - 1) / (tc[-1] - tc[0])
    # measured 3e-6 (both joints): solver period errors (omega h)^2/12 < 3e-6, zero-crossing
    # interpolation; the gravity term is 4e-3 of omega, so 2e-5 discriminates
    assert abs(measured / omega - 1) < 2e-5
    assert abs(np.max(x) / (L * theta) - 1) < 1e-3  # amplitude L*theta (sqrt(1-1e-8) nonlinearity)


@pytest.mark.parametrize("builder", ["rigidBody", "rigidBodySymbolic", "genericODE2"])
def test_eigenvalues_with_speed_tables_follow_set_rotor_speed(builder):
    """Bearing coefficients tabulated against speed: SetRotorSpeed re-evaluates them."""
    b = [LinearBearing(axialPosition=z, speeds=[0.0, 600.0, 1500.0], kxx=[7e5, 1.2e6, 2e6],
                       kyy=[1.1e6, 1.6e6, 2.5e6], kxy=[0.0, 1e5, 3e5], kyx=[0.0, -1e5, -3e5],
                       cxx=[200.0, 250.0, 300.0], cyy=[300.0, 300.0, 350.0]) for z in (-0.2, 0.3)]
    model = RigidRotorModel(MASS, 0.05, 0.025, b, centerOfMass=0.05)
    mbs = exu.SystemContainer().AddSystem()
    if builder == "genericODE2":
        items = CreateFlexibleRotor(mbs, model, speed=0.0)
    else:
        items = CreateRigidRotor(mbs, model, speed=0.0, symbolic=builder.endswith("Symbolic"))
    mbs.Assemble()
    for W in (0.0, 400.0, 1000.0):
        SetRotorSpeed(mbs, items, W)
        lam = ExudynEigenvalues(mbs)
        ref = _StateSpaceEigenvalues(model, W)
        # exact linearisation at the new speed's coefficients: round-off only
        assert np.max(np.abs(lam - ref) / np.abs(ref)) < 1e-8


def test_unbalance_at_a_station_vs_matrix_path():
    """Static unbalance at z_u != z_c (centre-of-mass offset + products of inertia) against the
    harmonic solution of RigidRotorModel(..., unbalancePosition=z_u) (rotating force at z_u)."""
    zu, U = 0.25, 1e-4
    b = _AnisotropicModel().bearings
    model = RigidRotorModel(MASS, 0.05, 0.025, b, centerOfMass=0.05, unbalanceMagnitude=U, unbalancePhase=0.7,
                            unbalancePosition=zu)
    q0 = _MatrixPath(model, SPEED)
    mbs = exu.SystemContainer().AddSystem()
    items = CreateRigidRotor(mbs, model, speed=SPEED, sensorPositions=[-0.2, 0.3], initialDisplacement=q0.real,
                             initialVelocity=(1j * SPEED * q0).real)
    mbs.Assemble()
    SimulateTime(mbs, 0.1, stepSize=1e-4, solver="DOPRI5", tolerance=1e-10)
    from exurotor.model.rigidrotor import StationMatrix
    for z in (-0.2, 0.3):
        t, x, y = items.Displacement(z)
        X = StationMatrix(model.Arm(z)) @ q0
        # started on the harmonic orbit: measured 8e-9 / 3e-8 of |X| (DOPRI5 1e-10 and the rigid
        # body's terms of second order in the motion, ~ (U a) theta, which the matrix path drops)
        assert _Check(t, x, y, X[0], X[1]) * abs(X[0]) / np.max(np.abs(X)) < 1e-6
    # the tilt forcing is there: the same U at the centre of mass gives another orbit at z = 0.3
    # (the assertion above would fail by > 10 %)
    atCom = RigidRotorModel(MASS, 0.05, 0.025, b, centerOfMass=0.05, unbalanceMagnitude=U, unbalancePhase=0.7)
    Xc = StationMatrix(model.Arm(0.3)) @ _MatrixPath(atCom, SPEED)
    assert np.max(np.abs(Xc - StationMatrix(model.Arm(0.3)) @ q0)) > 0.1 * np.max(np.abs(Xc))


def test_unbalanced_inertia_equals_point_mass_limit():
    """Products of inertia and centre of mass of the redistribution equal those of a point mass m_u
    at (e cos, e sin, a) with m_u e = U (Exudyn's own parallel-axis theorem), up to the m_u e^2,
    m_u a^2 terms that the redistribution leaves out (here 1e-10 of Jd)."""
    from exudyn.rigidBodyUtilities import InertiaMassPoint
    from exurotor.builders.rigid import UnbalancedInertia
    U, phase, a = 2e-3, 1.1, -0.15
    mu = 1e-8
    e = U / mu
    i = UnbalancedInertia(MASS, 0.05, 0.025, U, phase, a)
    p = InertiaMassPoint(mu).Translated([e * math.cos(phase), e * math.sin(phase), a])
    # first moments (kg m) and the xz/yz products (kg m^2): the same closed form, round-off only
    assert np.allclose(MASS * i.com[:2], mu * p.com[:2], rtol=1e-12, atol=0.0)
    assert i.inertiaTensor[0, 2] == pytest.approx(p.inertiaTensor[0, 2], rel=1e-12)
    assert i.inertiaTensor[1, 2] == pytest.approx(p.inertiaTensor[1, 2], rel=1e-12)
    assert i.inertiaTensor[0, 2] == i.inertiaTensor[2, 0] and i.com[2] == 0.0


def test_unbalance_station_input_errors():
    from exurotor.errors import InputError
    from exurotor.laws.linear import LinearBearingLaw
    law = LinearBearingLaw(kxx=1e6, kyy=1e6)
    mbs = exu.SystemContainer().AddSystem()
    with pytest.raises(InputError, match="unbalancePosition"):
        CreateRigidRotor(mbs, mass=10.0, polarInertia=0.05, diametralInertia=0.025, bearings=[(0.0, law)],
                         unbalanceMagnitude=1e-3, unbalancePosition=float("nan"))
    # U a = 0.1 kg m^2 at a = 1 m: (U a)^2 = 1e-2 > Jd Jp = 1.25e-3, no such mass distribution exists
    with pytest.raises(InputError, match="indefinite"):
        CreateRigidRotor(mbs, mass=10.0, polarInertia=0.05, diametralInertia=0.025, bearings=[(0.0, law)],
                         unbalanceMagnitude=0.1, unbalancePosition=1.0)


def test_rotor_without_bearing_laws_carried_by_own_connectors():
    """bearings=[] with axialStiffness: the lateral support comes from the user's own connectors (here linear
    CartesianSpringDampers at z = -+0.2 m); Exudyn's eigenvalues must then be the closed-form ones of the
    isotropic rigid rotor (as test_rigid_eigenvalues_vs_closed_form_isotropic), backward and forward tilt
    split by the gyroscopic term."""
    from exurotor.errors import InputError
    k, W = 1e6, 500.0
    mbs = exu.SystemContainer().AddSystem()
    with pytest.raises(InputError, match="axialStiffness"):
        CreateRigidRotor(mbs, mass=MASS, polarInertia=0.05, diametralInertia=0.025, bearings=[], speed=W)
    items = CreateRigidRotor(mbs, mass=MASS, polarInertia=0.05, diametralInertia=0.025, bearings=[],
                             axialStiffness=2e6, speed=W)
    assert items.bearings == [] and items.axialSpring is not None
    for z in (-0.2, 0.2):
        mbs.CreateCartesianSpringDamper(itemNumbers=[items.ground, items.body], localPosition0=[0.0, 0.0, z],
                                        localPosition1=[0.0, 0.0, z], stiffness=[k, k, 0.0], damping=[0.0] * 3,
                                        show=False)
    mbs.Assemble()
    lam = ExudynEigenvalues(mbs)
    kt = 2 * k * 0.2 ** 2
    disc = math.sqrt((0.05 * W) ** 2 + 4 * 0.025 * kt)
    wt = math.sqrt(2 * k / MASS)
    ref = np.sort([wt, wt, (disc - 0.05 * W) / (2 * 0.025), (disc + 0.05 * W) / (2 * 0.025)])
    assert np.max(np.abs(np.sort(lam.imag) - ref) / ref) < 1e-8
