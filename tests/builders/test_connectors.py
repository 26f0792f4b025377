"""Machine components as connectors on FE stations: pedestals, bearings, gas bearing, MRF damper
and cubic support, each against an independent reference (matrix path or the in-object law)."""

import math
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg as sl

import exudyn as exu

from exurotor.builders.controls import AddControlInput
from exurotor.builders.eigen import ExudynEigenvalues, SetRotorSpeed
from exurotor.builders.flexible import CreateFlexibleRotor
from exurotor.builders.simulate import SimulateTime
from exurotor.laws.cubic import CubicSupport
from exurotor.laws.mrf import MRFDamper
from exurotor.machines.gasbearingelement import FrequencyDependentBearing
from exurotor.model.components import LinearBearing, Support
from exurotor.model.modelio import LoadRotorModel
from exurotor.model.rotor import RotorModel
from exurotor.reynolds.rationalfit import RationalFit

MODEL = Path(__file__).resolve().parents[2] / "models" / "fe17_benchmark.toml"
SPEED = 2 * math.pi * 100.0


@pytest.fixture(scope="module")
def rotor():
    return LoadRotorModel(MODEL)


def _Reference(model, W):
    S = model.Matrices(W).Dense()
    n = model.ndof
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(S.M, S.K), -np.linalg.solve(S.M, S.C + W * S.G)]])
    lam = sl.eigvals(A)
    lam = lam[lam.imag > 1e-9 * np.abs(lam)]
    return lam[np.argsort(lam.imag)]


def _OnPedestals(rotor, tabulated=False):
    b0, b1 = rotor.bearings
    speeds = [0.0, SPEED, 2 * SPEED]
    if tabulated:
        b1 = LinearBearing(b1.node, speeds=speeds, support="pedB",
                           **{k: [b1.Value(k, 0) * (1 + 0.2 * i) for i in range(3)]
                              for k in ("kxx", "kxy", "kyx", "kyy", "cxx", "cyy")})
    else:
        b1 = LinearBearing(b1.node, support="pedB",
                           **{k: b1.Value(k, 0) for k in ("kxx", "kxy", "kyx", "kyy", "cxx", "cyy")})
    b0 = LinearBearing(b0.node, support="pedA", **{k: b0.Value(k, 0) for k in ("kxx", "kyy", "cxx", "cyy")})
    sups = [Support("pedA", 2.0, kxx=5e6, kyy=3e6, cxx=400.0, cyy=300.0),
            Support("pedB", 3.0, kxx=4e6, kyy=6e6, kxy=2e5, cxx=300.0, cyy=300.0)]
    return RotorModel(rotor.shaft, discs=rotor.discs, bearings=[b0, b1], unbalances=rotor.unbalances,
                      supports=sups)


@pytest.mark.parametrize("form", ["auto", "connector", "matrix"])
def test_rotor_on_pedestals_eigenvalues_vs_matrix_path(rotor, form):
    model = _OnPedestals(rotor)
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, model, speed=0.0, bearingForm=form)
    assert sorted(items.supports) == ([] if form == "matrix" else ["pedA", "pedB"])
    mbs.Assemble()
    for W in (0.0, SPEED):
        SetRotorSpeed(mbs, items, W)
        lam = ExudynEigenvalues(mbs)
        ref = _Reference(model, W)
        assert lam.shape == ref.shape == (model.ndof,)
        # all connectors are constant C++ matrices (built-in diagonal ones, cross-coupled pedB
        # bearing and support as constant-matrix objects): only the eigen-solver's round-off remains
        assert np.max(np.abs(lam - ref) / np.abs(ref)) < 1e-8


@pytest.mark.parametrize("form", ["builtin", "python", "symbolic"])
def test_cross_coupled_bearing_connector_forms_vs_matrix_path(rotor, form):
    # node 17 (kxy = 1e5, kyx = -1e5) as a connector on its station; the matrix path holds it in K
    from exurotor.builders.connectors import CreateStationConnector
    b0, b1 = rotor.bearings
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, RotorModel(rotor.shaft, discs=rotor.discs, bearings=[b0],
                                                unbalances=rotor.unbalances), speed=0.0, stations=[17])
    con = CreateStationConnector(mbs, items.Station(17), b1, symbolic=form == "symbolic",
                                 userFunction=form != "builtin")
    kind = mbs.GetObject(con)["objectType"]
    # the default needs no user function: a constant-matrix ObjectGenericODE2
    assert kind == ("GenericODE2" if form == "builtin" else "ConnectorCartesianSpringDamper")
    mbs.Assemble()
    for W in (0.0, SPEED):
        SetRotorSpeed(mbs, items, W)
        lam = ExudynEigenvalues(mbs)
        ref = _Reference(rotor, W)
        assert lam.shape == ref.shape == (rotor.ndof,)
        # flipping the cross-coupling signs moves the eigenvalues at 100 Hz by 1.1e-2 (at rest
        # the flipped bearing is a mirror image with the same eigenvalues): far outside 1e-8
        assert np.max(np.abs(lam - ref) / np.abs(ref)) < 1e-8


def test_tabulated_bearing_connector_follows_the_speed(rotor):
    model = _OnPedestals(rotor, tabulated=True)
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, model, speed=0.0, bearingForm="connector")
    mbs.Assemble()
    for W in (0.5 * SPEED, 1.5 * SPEED):
        SetRotorSpeed(mbs, items, W)
        lam = ExudynEigenvalues(mbs)
        ref = _Reference(model, W)
        assert np.max(np.abs(lam - ref) / np.abs(ref)) < 1e-8


def _GasBearing(node, kxy=2e5):
    w = np.linspace(0.0, 2e4, 40)
    s = 1j * w
    Zd = 1e6 + 5e5 * s / (s + 3e3) + 2e5 * s / (s + 1.2e4)
    Z = np.zeros((w.size, 2, 2), dtype=complex)
    Z[:, 0, 0] = Z[:, 1, 1] = Zd
    Z[:, 0, 1], Z[:, 1, 0] = kxy, -kxy
    return FrequencyDependentBearing(node, RationalFit.Fit(w, Z, nPoles=2))


def test_gas_bearing_connector_eigenvalues_vs_matrix_path(rotor):
    gb = _GasBearing(rotor.bearings[1].node)
    model = RotorModel(rotor.shaft, discs=rotor.discs, bearings=[rotor.bearings[0], gb], unbalances=rotor.unbalances)
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, model, speed=SPEED, bearingForm="connector")
    # the fit states live in the connector's own node, not in the rotor object
    assert items.rotorModel.ndof == 4 * model.nNodes
    mbs.Assemble()
    lam = ExudynEigenvalues(mbs)
    ref = _Reference(model, SPEED)
    # the fit states' integration constants (lambda = 0, split by round-off into +-1e-9j) are no modes
    lam, ref = lam[np.abs(lam) > 1.0], ref[np.abs(ref) > 1.0]
    # constant matrices on both sides: only the eigen-solver's round-off remains
    assert lam.shape == ref.shape
    assert np.max(np.abs(lam - ref) / np.abs(ref)) < 1e-8


def _RunLaw(model, law, form, symbolic, control=None):
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, model, speed=SPEED, stationLaws=[(17, law)], sensorNodes=[6, 17],
                                stationLawForm=form, symbolic=symbolic)
    if control is not None:
        AddControlInput(mbs, "u", control)
    mbs.Assemble()
    SimulateTime(mbs, 0.004, stepSize=4e-6, solver="RK44")
    return items.Displacement(6), items.Displacement(17)


@pytest.mark.parametrize("name", ["mrf", "cubic"])
def test_mrf_and_cubic_connectors_equal_the_in_object_law(rotor, name):
    # the node-17 bearing softened and an MRF damper / cubic support added there; an unbalance
    # large enough to make the cubic terms matter (r ~ 1 mm)
    from exurotor.model.components import Unbalance
    model = RotorModel(rotor.shaft, discs=rotor.discs, bearings=[rotor.bearings[0]],
                       unbalances=[Unbalance(6, 2e-2)])
    if name == "mrf":
        law = MRFDamper(maxCurrent=2.0, coefficientSlope=800.0, zeroCurrentCoefficient=50.0)
        control = lambda mbs, t: 1.0 + 0.5 * math.sin(400.0 * t)   # noqa: E731
    else:
        law = CubicSupport(1e6, 1.5e6, cubicStiffness=5e11, damping=300.0, cubicDamping=1e3, form="radial")
        control = None
    ref = _RunLaw(model, law, "object", False, control)
    for symbolic in (False, True):
        out = _RunLaw(model, law, "connector", symbolic, control)
        for (t, x, y), (tr, xr, yr) in zip(out, ref):
            scale = np.max(np.abs(xr))
            assert scale > 1e-4 if name == "cubic" else scale > 0
            # same force law, same explicit integrator: agreement to round-off
            assert np.max(np.abs(x - xr)) < 1e-10 * scale
            assert np.max(np.abs(y - yr)) < 1e-10 * scale


def _RigidOnPedestals():
    from exurotor.model.rigidrotor import RigidRotorModel
    b = [LinearBearing(axialPosition=-0.2, kxx=1e6, kyy=1.5e6, cxx=200.0, cyy=200.0, support="pA"),
         LinearBearing(axialPosition=0.25, kxx=1.2e6, kyy=1.4e6, kxy=1e5, kyx=-1e5, cxx=150.0, cyy=250.0, support="pB")]
    sups = [Support("pA", 3.0, kxx=4e6, kyy=3e6, cxx=300.0, cyy=300.0),
            Support("pB", 2.0, kxx=5e6, kyy=5e6, cxx=200.0, cyy=400.0)]
    return RigidRotorModel(10.0, 0.05, 0.025, b, supports=sups)


@pytest.mark.parametrize("symbolic", [False, True])
def test_rigid_rotor_on_pedestals_eigenvalues_vs_matrix_path(symbolic):
    from exurotor.builders.rigid import CreateRigidRotor
    model = _RigidOnPedestals()
    mbs = exu.SystemContainer().AddSystem()
    items = CreateRigidRotor(mbs, model, speed=SPEED, symbolic=symbolic)
    assert sorted(items.supports) == ["pA", "pB"] and items.axialSpring is not None
    assert items.spinCoordinate == (items.node, 5)
    mbs.Assemble()
    lam = ExudynEigenvalues(mbs)
    ref = _Reference(model, SPEED)
    assert lam.shape == ref.shape == (8,)
    # Rxyz body about z linearises exactly; the prescribed-speed PD drive and the axial spring are
    # dropped as registered non-lateral coordinates; numerical Jacobians of the linear UF forces
    assert np.max(np.abs(lam - ref) / np.abs(ref)) < 1e-8


def test_rigid_rotor_bearings_in_user_housing_bodies():
    # the same pedestals as rigid housing bodies of the user's (6-DOF springs, bearing at the centre
    # of mass), attached with bearingSupports: every matrix-path eigenvalue is an Exudyn eigenvalue
    # (the housings' own axial and tilt modes come on top)
    from exurotor.builders.connectors import CreateHousingBody
    from exurotor.builders.rigid import CreateRigidRotor
    from exurotor.laws.linear import LinearBearingLaw
    model = _RigidOnPedestals()
    mbs = exu.SystemContainer().AddSystem()
    housings = [CreateHousingBody(mbs, s, position=(0.0, 0.0, b.axialPosition), name=s.name)
                for s, b in zip(model.supports, model.bearings)]
    bearings = [(b.axialPosition, LinearBearingLaw.FromBearing(b)) for b in model.bearings]
    CreateRigidRotor(mbs, mass=model.mass, polarInertia=model.polarInertia, diametralInertia=model.diametralInertia,
                     bearings=bearings, speed=SPEED, bearingSupports={0: housings[0].body, 1: housings[1].markerPosition})
    mbs.Assemble()
    lam = ExudynEigenvalues(mbs)
    ref = _Reference(model, SPEED)
    nearest = np.array([np.min(np.abs(lam - r) / np.abs(r)) for r in ref])
    assert np.max(nearest) < 1e-8


def _SpeedLaw(k0, a, c):
    """A symbolic, speed-dependent law of the user's: kxx = kyy = k0 + a * speed (N/m)."""
    from exurotor.laws.base import FLOAT_OPS, LateralLaw

    class SpeedStiffened(LateralLaw):
        symbolic = True
        usesControl = False
        isSpeedDependent = True

        def Force(self, x, y, vx, vy, speed=0.0, u=0.0, ops=FLOAT_OPS):
            k = k0 + a * speed
            return -k * x - c * vx, -k * y - c * vy
    return SpeedStiffened()


@pytest.mark.parametrize("symbolic", [False, True])
def test_speed_dependent_connector_law_follows_set_rotor_speed(rotor, symbolic):
    # Python form reads the reference speed per call, symbolic form a named variable that
    # SetRotorSpeed sets: both must give the matrix path with the bearing at that speed
    k0, a, c = 1e6, 2e3, 600.0
    reduced = RotorModel(rotor.shaft, discs=rotor.discs, bearings=[rotor.bearings[0]], unbalances=rotor.unbalances)
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, reduced, speed=0.0, stationLaws=[(17, _SpeedLaw(k0, a, c))], symbolic=symbolic)
    mbs.Assemble()
    for W in (0.5 * SPEED, SPEED):
        SetRotorSpeed(mbs, items, W)
        ref = RotorModel(rotor.shaft, discs=rotor.discs, unbalances=rotor.unbalances,
                         bearings=[rotor.bearings[0], LinearBearing(17, kxx=k0 + a * W, kyy=k0 + a * W, cxx=c, cyy=c)])
        lam = ExudynEigenvalues(mbs)
        assert np.max(np.abs(lam - _Reference(ref, W)) / np.abs(_Reference(ref, W))) < 1e-8


def test_free_run_up_connector_form_equals_matrix_form():
    # a DC-motor run-up of the pedestal rotor with a speed-tabulated cross-coupled bearing on
    # pedestal B: in 'connector' form the bearing reads the spin speed per call, in 'matrix' form the
    # rotor object corrects K(s), C(s) in its force function; same equations, same RK44 steps
    from exurotor.laws.dcmotor import DCMotor
    model = LoadRotorModel(MODEL.parent / "rotor_on_pedestals.toml")
    b0, b1 = model.bearings
    tab = LinearBearing(b1.node, speeds=[0.0, 100.0, 400.0], support=b1.support,
                        **{k: [b1.Value(k, 0) * f for f in (1.0, 1.3, 1.8)] for k in ("kxx", "kxy", "kyx", "kyy")},
                        cxx=b1.Value("cxx", 0), cyy=b1.Value("cyy", 0))
    model = RotorModel(model.shaft, discs=model.discs, bearings=[b0, tab], unbalances=model.unbalances,
                       supports=model.supports)
    motor = DCMotor(torqueConstant=0.5, backEmfConstant=0.5, resistance=2.0, voltage=150.0)
    out = {}
    for form in ("connector", "matrix"):
        mbs = exu.SystemContainer().AddSystem()
        items = CreateFlexibleRotor(mbs, model, speed=150.0, driveTorque=motor, sensorNodes=[4], bearingForm=form)
        mbs.Assemble()
        SimulateTime(mbs, 0.005, stepSize=5e-6, solver="RK44")   # explicit: h < 2.8 / omega_max
        out[form] = (items.Displacement(4)[1], items.Spin()[2])
    (xc, wc), (xm, wm) = out["connector"], out["matrix"]
    assert wc[-1] > 151.0 and np.max(np.abs(xm)) > 0.0   # it runs up through the table
    assert np.max(np.abs(wc - wm)) < 1e-10 * np.max(wm)
    assert np.max(np.abs(xc - xm)) < 1e-8 * np.max(np.abs(xm))


def test_bad_connector_arguments_are_named(rotor):
    from exurotor.errors import InputError
    from exurotor.builders.connectors import CreateStationConnector
    from exurotor.model.rigidrotor import RigidRotorModel
    mbs = exu.SystemContainer().AddSystem()
    with pytest.raises(InputError, match="bearingForm"):
        CreateFlexibleRotor(mbs, rotor, bearingForm="inside")
    r = RigidRotorModel(10.0, 0.05, 0.025, [LinearBearing(axialPosition=0.0, kxx=1e6, kyy=1e6)])
    with pytest.raises(InputError, match="bearingForm = 'connector'.*RigidRotorModel"):
        CreateFlexibleRotor(mbs, r, bearingForm="connector")
    with pytest.raises(InputError, match="station = 3"):
        CreateStationConnector(mbs, 3, MRFDamper(maxCurrent=1.0, coefficientSlope=1.0))
    items = CreateFlexibleRotor(mbs, rotor, stations=[2])
    with pytest.raises(InputError, match="cannot be recorded symbolically"):
        from exurotor.laws.sfd import SqueezeFilmDamper
        CreateStationConnector(mbs, items.Station(2), SqueezeFilmDamper(0.03, 0.01, 1e-4, 0.01), symbolic=True)


def test_gas_bearing_connector_on_a_pedestal(rotor):
    # the film acts on the journal motion relative to a pedestal (mass mp on springs kp): reference
    # = the rotor's matrices augmented by hand with the pedestal (x, y) and the fit states w,
    # force on the journal -(Kxx x_rel - Kxw w), on the pedestal the opposite, w rows Mww w'' +
    # Dww w' + Dwx x_rel' = 0
    from exurotor.builders.connectors import CreateGasBearingConnector, CreateSupport
    gb = _GasBearing(rotor.bearings[1].node)
    sup = Support("ped", 4.0, kxx=3e6, kyy=3e6, cxx=200.0, cyy=200.0)
    base = RotorModel(rotor.shaft, discs=rotor.discs, bearings=[rotor.bearings[0]], unbalances=rotor.unbalances)
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, base, speed=SPEED, stations=[gb.node])
    ped = CreateSupport(mbs, sup)
    CreateGasBearingConnector(mbs, items.Station(gb.node), gb, support=ped, speed=SPEED)
    mbs.Assemble()
    lam = ExudynEigenvalues(mbs)
    S = base.Matrices(SPEED).Dense()
    b = gb.Blocks(SPEED)
    n, nW = base.ndof, b["Mww"].shape[0]
    N = n + 2 + nW
    M, K, C = (np.zeros((N, N)) for _ in range(3))
    M[:n, :n], K[:n, :n], C[:n, :n] = S.M, S.K, S.C + SPEED * S.G
    p, w = slice(n, n + 2), slice(n + 2, N)
    T = np.zeros((2, N))
    T[:, base.lateralDofs[gb.node]] = np.eye(2)
    T[:, p] = -np.eye(2)
    Ks, Cs = sup.Coefficients()
    M[p, p] = sup.mass * np.eye(2)
    K[p, p] += Ks
    C[p, p] += Cs
    K += T.T @ b["Kxx"] @ T
    K[:, w] += T.T @ b["Kxw"]
    M[w, w] = b["Mww"]
    C[w, w] = b["Dww"]
    C[w, :] += b["Dwx"] @ T
    A = np.block([[np.zeros((N, N)), np.eye(N)], [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    ref = sl.eigvals(A)
    ref = ref[(ref.imag > 1e-9 * np.abs(ref)) & (np.abs(ref) > 1.0)]
    ref = ref[np.argsort(ref.imag)]
    lam = lam[np.abs(lam) > 1.0]
    assert lam.shape == ref.shape
    assert np.max(np.abs(lam - ref) / np.abs(ref)) < 1e-8
