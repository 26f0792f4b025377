"""Exudyn builders on the 17-element FE rotor: eigenvalues and unbalance response vs the matrix path."""

import math
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg as sl
import scipy.sparse.linalg as spl

import exudyn as exu

from exurotor.builders.eigen import ExudynEigenvalues, SetRotorSpeed
from exurotor.builders.flexible import CreateFlexibleRotor
from exurotor.builders.linearmodel import SpinInertia
from exurotor.builders.simulate import HarmonicComponent, SimulateTime
from exurotor.model.modelio import LoadRotorModel

MODEL = Path(__file__).resolve().parents[2] / "models" / "fe17_benchmark.toml"
SPEED = 2 * math.pi * 100.0
DISC = 6


@pytest.fixture(scope="module")
def rotor():
    return LoadRotorModel(MODEL)


def _StateSpaceEigenvalues(model, W):
    S = model.Matrices(W).Dense()
    n = model.ndof
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(S.M, S.K), -np.linalg.solve(S.M, S.C + W * S.G)]])
    lam = sl.eigvals(A)
    lam = lam[lam.imag > 0]
    return lam[np.argsort(lam.imag)]


def _Harmonic(model, W):
    S = model.Matrices(W)
    return spl.spsolve((S.K - W ** 2 * S.M + 1j * W * (S.C + W * S.G)).tocsc(), model.UnbalanceForce(W))


def test_spin_inertia_from_gyroscopic_matrix(rotor):
    # disc Jp plus the solid shaft rho*pi*d^4/32*L (steel, d = 40 mm, L = 1 m)
    ref = 0.08 + 7810.0 * math.pi * 0.04 ** 4 / 32 * 1.0
    assert abs(SpinInertia(rotor) - ref) / ref < 1e-12


def test_fe_eigenvalues_vs_matrix_path(rotor):
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, rotor, speed=0.0)
    mbs.Assemble()
    for W in (0.0, SPEED):
        SetRotorSpeed(mbs, items, W)
        lam = ExudynEigenvalues(mbs)
        ref = _StateSpaceEigenvalues(rotor, W)
        assert lam.shape == ref.shape == (rotor.ndof,)
        # constant parts are exact in C++; the unbalance Jacobian is analytic: only the
        # conditioning of the 146 x 146 eigenproblem remains (measured 1.5e-11)
        assert np.max(np.abs(lam - ref) / np.abs(ref)) < 1e-8


def _Run(rotor, h, endTime=0.1, useSparse=True, unbalanceForm="auto", history=False):
    X = _Harmonic(rotor, SPEED)
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, rotor, speed=SPEED, sensorNodes=[DISC], useSparse=useSparse,
                                initialDisplacement=X.real, initialVelocity=(1j * SPEED * X).real,
                                unbalanceForm=unbalanceForm)
    mbs.Assemble()
    SimulateTime(mbs, endTime, stepSize=h, solver="GeneralizedAlpha",
                 linearSolver="EigenSparse" if useSparse else "EXUdense")
    t, x, y = items.Displacement(DISC)
    if history:
        return t, x, y
    ix, iy = rotor.lateralDofs[DISC]
    Xe = HarmonicComponent(t, x, SPEED, window=(endTime / 2, endTime))
    Ye = HarmonicComponent(t, y, SPEED, window=(endTime / 2, endTime))
    return abs(Xe) / abs(X[ix]) - 1.0, abs(Ye) / abs(X[iy]) - 1.0


def test_fe_unbalance_amplitude_ga_vs_harmonic(rotor):
    ex1, ey1 = _Run(rotor, 1e-4)
    ex2, ey2 = _Run(rotor, 5e-5)
    # generalized-alpha (rho_inf = 0.9) has an O((W h)^2) amplitude error: 1.4e-3 at W h = 0.063
    assert abs(ex1) < 3e-3 and abs(ey1) < 3e-3
    # ... and it is numerical: halving h divides it by 4 (second order)
    assert 3.5 < ex1 / ex2 < 4.5 and 3.5 < ey1 / ey2 < 4.5


def test_fe_dense_equals_sparse(rotor):
    # same matrices in another container: identical up to the linear solver's round-off
    a = _Run(rotor, 1e-4, endTime=0.02, useSparse=True)
    b = _Run(rotor, 1e-4, endTime=0.02, useSparse=False)
    assert abs(a[0] - b[0]) < 1e-9 and abs(a[1] - b[1]) < 1e-9


def test_fe_symbolic_unbalance_equals_python(rotor):
    tp, xp, yp = _Run(rotor, 1e-4, endTime=0.02, unbalanceForm="python", history=True)
    ts, xs, ys = _Run(rotor, 1e-4, endTime=0.02, unbalanceForm="symbolic", history=True)
    scale = np.max(np.abs(xp))
    # Python force function from the spin state vs C++ symbolic loads from t (phi = Omega t
    # exactly): the same forcing, rounded differently; Newton tolerance 1e-10 bounds the difference
    assert np.max(np.abs(xp - xs)) < 1e-8 * scale and np.max(np.abs(yp - ys)) < 1e-8 * scale


@pytest.mark.slow
def test_fe_unbalance_amplitude_fine_step(rotor):
    ex, ey = _Run(rotor, 1.25e-5, endTime=0.1)
    # (W h)^2 scaling from 1.4e-3 at 1e-4: ~2.2e-5 at 1.25e-5
    assert abs(ex) < 5e-5 and abs(ey) < 5e-5


def test_fe_station_law_equals_matrix_bearing(rotor):
    """The second bearing as a nonlinear-law station (Python force + numerical law Jacobian) instead
    of in the C++ matrices: same eigenvalues and same unbalance response."""
    from exurotor.laws.linear import LinearBearingLaw
    from exurotor.model.rotor import RotorModel
    b = rotor.bearings[1]
    reduced = RotorModel(rotor.shaft, discs=rotor.discs, bearings=[rotor.bearings[0]],
                         unbalances=rotor.unbalances)
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, reduced, speed=SPEED, stationLaws=[(b.node, LinearBearingLaw.FromBearing(b))])
    mbs.Assemble()
    lam = ExudynEigenvalues(mbs)
    ref = _StateSpaceEigenvalues(rotor, SPEED)
    # the law is linear: its central-difference Jacobian is exact up to round-off (~1e-10)
    assert np.max(np.abs(lam - ref) / np.abs(ref)) < 1e-8
    X = _Harmonic(rotor, SPEED)
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, reduced, speed=SPEED, sensorNodes=[DISC],
                                stationLaws=[(b.node, LinearBearingLaw.FromBearing(b))],
                                initialDisplacement=X.real, initialVelocity=(1j * SPEED * X).real)
    mbs.Assemble()
    SimulateTime(mbs, 0.02, stepSize=1e-4, solver="GeneralizedAlpha")
    t, x, y = items.Displacement(DISC)
    tr, xr, yr = _Run(rotor, 1e-4, endTime=0.02, history=True)
    # same equations, force added in Python instead of C++: Newton tolerance level
    assert np.max(np.abs(x - xr)) < 1e-7 * np.max(np.abs(xr))
