"""Lund perturbation: K(w), D(w), active-force coefficients B(w) against closed forms and finite differences."""

import numpy as np
import pytest

from exurotor.reynolds import closedform as cf
from exurotor.reynolds.grid import Grid
from exurotor.reynolds.modelfile import LoadGasBearing
from exurotor.reynolds.perturbation import ActiveForceCoefficients, DynamicCoefficients
from exurotor.reynolds.static import SolveStatic, StaticStiffness
from exurotor.reynolds.validation import FiniteDifferenceActiveForce, FiniteDifferenceStiffness, PlainBearing


@pytest.fixture(scope="module")
def seed():
    return LoadGasBearing("models/gas_bearing.toml")


@pytest.mark.parametrize("lam,gam", [(1.0, 0.0), (1.0, 0.25), (1.0, 2.0), (5.0, 0.25), (5.0, 1.0)])
def test_concentric_exact_coefficients(lam, gam):
    # exact eps = 0 solution (Sec. 3.1e); Richardson of two nested grids removes the h^2 error,
    # leaving O(h^4) ~1e-5; tolerance 2e-4 of the largest coefficient
    b = PlainBearing(1.0)
    vals = []
    for g in (Grid(48, 16), Grid(96, 31)):
        s = SolveStatic(b, bearingNumber=lam, grid=g, scheme="central")
        r = DynamicCoefficients(s, [gam * s.speed], includeInputs=False)
        vals.append(r.impedance[0] * b.clearance / b.forceScale)
    z = (4 * vals[1] - vals[0]) / 3
    Z = cf.ConcentricImpedance(lam, gam, 1.0)
    assert np.max(np.abs(z - Z)) / np.max(np.abs(Z)) < 2e-4
    assert np.allclose(z[0, 0], z[1, 1], rtol=1e-10) and np.allclose(z[0, 1], -z[1, 0], rtol=1e-10)


def test_negative_direct_damping_half_speed_whirl():
    # concentric, L/D = 1, Lambda = 5, gamma = 0.25: D_xx = -0.1737 (physical); single 72x24 grid ~1.5 %
    b = PlainBearing(1.0)
    s = SolveStatic(b, bearingNumber=5.0, grid=Grid(72, 24), scheme="central")
    kb, db = DynamicCoefficients(s, [0.25 * s.speed]).Normalised(b)
    assert abs(db[0, 0, 0] / -0.17370 - 1) < 2.5e-2


@pytest.mark.parametrize("which", ["plain", "seed"])
def test_zero_frequency_stiffness_equals_fd_of_film_force(which, seed):
    # the perturbation reuses the exact Jacobian, so K(0) = -dF/dX to FD truncation (~1e-10): 5 digits
    if which == "plain":
        b, kw = PlainBearing(1.0), {"bearingNumber": 1.0}
        pos = (0.1 * 25e-6, -0.5 * 25e-6)
    else:
        b, kw, pos = seed, {"speed": 0.0}, (0.05 * 25e-6, -0.3 * 25e-6)
    Kfd, base = FiniteDifferenceStiffness(b, pos, Grid(48, 16), **kw)
    K = DynamicCoefficients(base, [0.0]).stiffness[0]
    assert np.max(np.abs(K - Kfd)) / np.max(np.abs(Kfd)) < 1e-5
    assert np.allclose(K, StaticStiffness(base), rtol=1e-12, atol=0)


def test_zero_frequency_damping_is_the_limit():
    # D(0) (exact derivative) must match Im Z(w)/w at a tiny frequency (O(w^2) difference)
    b = PlainBearing(1.0)
    s = SolveStatic(b, (0.0, -0.4 * b.clearance), bearingNumber=2.0, grid=Grid(36, 13))
    r = DynamicCoefficients(s, [0.0, 1e-4 * s.speed])
    assert np.max(np.abs(r.damping[0] - r.damping[1])) / np.max(np.abs(r.damping[0])) < 1e-7


def test_ocvirk_dynamic_coefficients():
    # short-bearing incompressible coefficients (line-of-centres frame), L/D = 1/16: 1-2 % finite-length effect
    b = PlainBearing(1.0 / 16.0)
    eps = 0.5
    s = SolveStatic(b, (0.0, -eps * b.clearance), bearingNumber=1e-3, grid=Grid(72, 17), scheme="central")
    kb, db = DynamicCoefficients(s, [s.speed]).Normalised(b)
    f = 1e-3 / 16 ** 2
    er, et = np.array([0.0, -1.0]), np.array([1.0, 0.0])
    oc = cf.OcvirkCoefficients(eps)
    assert abs(abs(et @ kb[0] @ er) / f / oc["Ktr"] - 1) < 2e-2
    assert abs(abs(er @ kb[0] @ et) / f / oc["Krt"] - 1) < 2e-2
    assert abs(er @ db[0] @ er / f / oc["Drr"] - 1) < 2e-2
    assert abs(et @ db[0] @ et / f / oc["Dtt"] - 1) < 2e-2
    assert abs(er @ kb[0] @ er / f) < 0.01 * oc["Ktr"]        # K_rr -> 0 in the incompressible limit


def test_active_force_equals_fd_of_film_force(seed):
    # B(0) = dF/du of the nonlinear solver (gap perturbation through the actuator map): 5 digits
    pos = (0.05 * seed.clearance, -0.3 * seed.clearance)
    Bfd, base = FiniteDifferenceActiveForce(seed, pos, Grid(48, 16))
    B = ActiveForceCoefficients(base, [0.0])[0]
    assert np.max(np.abs(B.real - Bfd)) / np.max(np.abs(Bfd)) < 1e-5
    assert B[0, 0].real > 0 and B[1, 1].real > 0        # +ux pushes toward +x, +uy toward +y


def test_block_and_complex_solves_agree(seed):
    s = SolveStatic(seed, (0.0, -0.2 * seed.clearance), grid=Grid(36, 12))
    w = np.linspace(0, 2 * np.pi * 2000, 5)
    a = DynamicCoefficients(s, w, method="complex")
    c = DynamicCoefficients(s, w, method="block")
    assert np.max(np.abs(a.impedance - c.impedance)) / np.max(np.abs(a.impedance)) < 1e-11
    assert np.max(np.abs(a.activeForce - c.activeForce)) / np.max(np.abs(a.activeForce)) < 1e-11


def test_bad_frequencies():
    from exurotor.errors import InputError
    b = PlainBearing()
    s = SolveStatic(b, bearingNumber=1.0, grid=Grid(16, 7))
    with pytest.raises(InputError, match="frequencies"):
        DynamicCoefficients(s, [-1.0])
    with pytest.raises(InputError, match="no actuator inputs"):
        ActiveForceCoefficients(s)
