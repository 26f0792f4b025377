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
        # built-in diagonal connectors are exact; the cross-coupled ones (pedB bearing and
        # support) go through Exudyn's numerical Jacobian of a linear force: ~1e-10 measured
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
