"""Shaft element and material: element matrices against independent constructions and beam theory."""

import math

import numpy as np
import pytest
import scipy.linalg as sl

from exurotor.analysis.beamtheory import (SimplySupportedEulerBernoulli, SimplySupportedRayleigh,
                                          SimplySupportedTimoshenko)
from exurotor.errors import InputError
from exurotor.model.material import STEEL, Material
from exurotor.model.rotor import RotorModel
from exurotor.model.shaft import CowperShearCoefficient, ShaftElement

RHO, E, G = 7810.0, 211e9, 81.2e9


def _Rel(A, B):
    return np.abs(np.asarray(A) - np.asarray(B)).max() / np.abs(np.asarray(B)).max()


# ---------------------------------------------------------------------------- material
def test_material_derives_shear_modulus_and_poisson_ratio():
    # G = E/(2(1+nu)) by hand: 211e9 / 2.6 = 81.1538e9; nu = 211/(2*81.2) - 1 = 0.299261
    m = Material("s", RHO, E, poissonRatio=0.3)
    assert m.shearModulus == pytest.approx(211e9 / 2.6, rel=1e-15)  # one division: exact to rounding
    assert STEEL.poissonRatio == pytest.approx(0.2992610837, rel=1e-9)  # 10 digits computed by hand


def test_material_rejects_bad_values():
    with pytest.raises(InputError, match=r"density.*\(0, inf\)"):
        Material("s", -1.0, E, G)
    with pytest.raises(InputError, match=r"poissonRatio.*\(-1, 0.5\)"):
        Material("s", RHO, E, poissonRatio=0.5)
    with pytest.raises(InputError, match="shearModulus and poissonRatio"):
        Material("s", RHO, E)
    # G = 60e9 gives nu = 211/120 - 1 = 0.758 > 0.5
    with pytest.raises(InputError, match=r"poissonRatio = E/\(2G\) - 1 = 0.758"):
        Material("s", RHO, E, shearModulus=60e9)
    with pytest.raises(InputError, match="disagree"):
        Material("s", RHO, E, shearModulus=G, poissonRatio=0.25)


# ---------------------------------------------------------------------------- shear coefficient
def test_cowper_shear_coefficient_hand_values():
    # Cowper (1966), Table 1: solid circle 6(1+nu)/(7+6nu) = 7.8/8.8 at nu = 0.3
    assert CowperShearCoefficient(0.3) == pytest.approx(7.8 / 8.8, rel=1e-15)
    # thin-walled tube limit m -> 1: 2(1+nu)/(4+3nu) = 2.6/4.9; m = 1 - 1e-6 differs by O(1e-12)
    assert CowperShearCoefficient(0.3, 1.0 - 1e-6) == pytest.approx(2.6 / 4.9, rel=1e-9)
    e = ShaftElement(0.1, 0.08, STEEL, innerDiameter=0.04)
    m2 = 0.25
    nu = STEEL.poissonRatio
    hand = 6 * (1 + nu) * (1 + m2) ** 2 / ((7 + 6 * nu) * (1 + m2) ** 2 + (20 + 12 * nu) * m2)
    assert e.shearCoefficient == pytest.approx(hand, rel=1e-14)  # same formula, rounding only


def test_shaft_element_rejects_bad_geometry():
    with pytest.raises(InputError, match=r"length = -0.1.*\(0, inf\)"):
        ShaftElement(-0.1, 0.05, STEEL)
    with pytest.raises(InputError, match=r"innerDiameter = 0.05: allowed range \[0, outerDiameter"):
        ShaftElement(0.1, 0.05, STEEL, innerDiameter=0.05)
    with pytest.raises(InputError, match="shearCoefficient"):
        ShaftElement(0.1, 0.05, STEEL, shearCoefficient=1.5)


# ---------------------------------------------------------------------------- structure of the matrices
ELEMENTS = [ShaftElement(0.25, 0.05, STEEL),
            ShaftElement(0.05, 0.12, STEEL, innerDiameter=0.06),          # stubby: Phi ~ 3.5
            ShaftElement(0.2, 0.04, STEEL, shearDeformation=False, rotaryInertia=False)]


@pytest.mark.parametrize("e", ELEMENTS)
def test_element_symmetry_and_definiteness(e):
    M, K, Gm = e.MassMatrix(), e.StiffnessMatrix(), e.GyroscopicMatrix()
    # closed forms are symmetric entry by entry: only rounding (1e-15) may differ
    assert _Rel(M, M.T) < 1e-14 and _Rel(K, K.T) < 1e-14
    if e.gyroscopic:
        assert _Rel(Gm, -Gm.T) < 1e-14
    assert np.linalg.eigvalsh(M).min() > 0.0
    ev = np.linalg.eigvalsh(K)
    # 4 rigid-body modes: zero to rounding (1e-12 of the largest); the 4 flexible ones clearly not
    small = np.abs(ev) < 1e-12 * ev.max()
    assert small.sum() == 4
    assert ev[~small].min() > 1e-6 * ev.max()


@pytest.mark.parametrize("e", ELEMENTS)
def test_rigid_body_modes_follow_the_sign_convention(e):
    """thetaX = -dy/dz, thetaY = +dx/dz: rigid tilts cost no strain energy and have the inertia
    of a rigid cylinder; the opposite sign for thetaX does cost energy."""
    L = e.length
    tx = np.array([1, 0, 0, 0, 1, 0, 0, 0.0])
    ty = np.array([0, 1, 0, 0, 0, 1, 0, 0.0])
    rx = np.array([0, 0, 1, 0, 0, -L, 1, 0.0])      # tilt about x: y = -z theta, thetaX = theta
    ry = np.array([0, 0, 0, 1, L, 0, 0, 1.0])       # tilt about y: x = +z theta, thetaY = theta
    wrong = np.array([0, 0, 1, 0, 0, L, 1, 0.0])
    K, M, Gm = e.StiffnessMatrix(), e.MassMatrix(), e.GyroscopicMatrix()
    scale = np.abs(K).max() * L * L
    for r in (tx, ty, rx, ry):
        assert np.abs(K @ r).max() < 1e-12 * scale       # rounding only
    assert wrong @ K @ wrong > 1e-3 * scale              # a sign error would show here
    rhoA, rhoI = RHO * e.area, RHO * e.areaMoment
    # hand formulas for the rigid cylinder: m = rho A L; about node 1: rho A L^3/3 (+ rho I L)
    assert tx @ M @ tx == pytest.approx(rhoA * L, rel=1e-13)
    assert ty @ M @ ty == pytest.approx(rhoA * L, rel=1e-13)
    Jd = rhoA * L ** 3 / 3 + (rhoI * L if e.rotaryInertia else 0.0)
    assert rx @ M @ rx == pytest.approx(Jd, rel=1e-13)
    assert ry @ M @ ry == pytest.approx(Jd, rel=1e-13)
    # gyroscopic coupling of the rigid tilts: Jp = rho Ip L = 2 rho I L, sign as for a disc
    assert rx @ Gm @ ry == pytest.approx(2 * rhoI * L, rel=1e-13)


# ---------------------------------------------------------------------------- independent construction
def _Gauss(L, n=8):
    x, w = np.polynomial.legendre.leggauss(n)
    return (x + 1) * L / 2, w * L / 2


def _Assemble8(L, Nx, Ny, Tx, Ty, kGA, EI, rhoA, rhoI, zq, wq):
    """Element matrices from 8-wide fields given as callables z -> (8,) rows:
    Nx, Ny displacements, Tx, Ty section rotations thetaX, thetaY, and derivatives via polynomials."""
    M = np.zeros((8, 8))
    K = np.zeros((8, 8))
    Gm = np.zeros((8, 8))
    for z, w in zip(zq, wq):
        nx, ny, tx, ty = Nx(z, 0), Ny(z, 0), Tx(z, 0), Ty(z, 0)
        M += w * (rhoA * (np.outer(nx, nx) + np.outer(ny, ny)) + rhoI * (np.outer(tx, tx) + np.outer(ty, ty)))
        K += w * EI * (np.outer(Tx(z, 1), Tx(z, 1)) + np.outer(Ty(z, 1), Ty(z, 1)))
        if kGA is not None:
            gx = Nx(z, 1) - ty          # shear angle in x-z: dx/dz - thetaY
            gy = Ny(z, 1) + tx          # shear angle in y-z: dy/dz + thetaX
            K += w * kGA * (np.outer(gx, gx) + np.outer(gy, gy))
        Gm += w * 2 * rhoI * (np.outer(tx, ty) - np.outer(ty, tx))
    return M, K, Gm


def test_euler_bernoulli_element_equals_hermite_integration():
    """Phi = 0: M (translational + rotary), K, G integrated from the Hermite cubics (Gauss, 8 points,
    exact for these polynomial degrees) equal the closed forms to rounding (1e-13)."""
    e = ShaftElement(0.3, 0.06, STEEL, shearDeformation=False)
    L = e.length
    P = np.polynomial.Polynomial
    s = P([0, 1 / L])                                    # xi(z)
    H = [1 - 3 * s ** 2 + 2 * s ** 3, L * (s - 2 * s ** 2 + s ** 3), 3 * s ** 2 - 2 * s ** 3, L * (s ** 3 - s ** 2)]

    def Row(entries, z, d):
        r = np.zeros(8)
        for idx, sign, h in entries:
            r[idx] += sign * h.deriv(d)(z) if d else sign * h(z)
        return r

    # x = H1 x1 + H2 thetaY1 + ...; y = H1 y1 - H2 thetaX1 + ... (dy/dz = -thetaX)
    xe = [(0, 1, H[0]), (3, 1, H[1]), (4, 1, H[2]), (7, 1, H[3])]
    ye = [(1, 1, H[0]), (2, -1, H[1]), (5, 1, H[2]), (6, -1, H[3])]
    Nx = lambda z, d: Row(xe, z, d)
    Ny = lambda z, d: Row(ye, z, d)
    Ty = lambda z, d: Row(xe, z, d + 1)                  # thetaY = dx/dz
    Tx = lambda z, d: -Row(ye, z, d + 1)                 # thetaX = -dy/dz
    zq, wq = _Gauss(L)
    M, K, Gm = _Assemble8(L, Nx, Ny, Tx, Ty, None, E * e.areaMoment, RHO * e.area, RHO * e.areaMoment, zq, wq)
    assert _Rel(e.MassMatrix(), M) < 1e-13
    assert _Rel(e.StiffnessMatrix(), K) < 1e-13
    assert _Rel(e.GyroscopicMatrix(), Gm) < 1e-13


def test_timoshenko_element_equals_integration_of_static_solutions():
    """Phi > 0: the interpolation is the exact static Timoshenko solution of each unit nodal value,
    found here by solving the 7 polynomial coefficients numerically (w cubic, psi quadratic);
    the energy integrals of those fields equal the closed forms (1e-10: solve + quadrature rounding)."""
    e = ShaftElement(0.06, 0.1, STEEL, innerDiameter=0.03)
    L = e.length
    EI, kGA = E * e.areaMoment, e.shearCoefficient * G * e.area
    assert e.phi > 1.0                                   # shear really matters in this check
    P = np.polynomial.Polynomial
    W, Psi = [], []
    for j in range(4):                                   # planar [w1, psi1, w2, psi2]
        A = np.zeros((7, 7))
        b = np.zeros(7)
        A[0, [5, 2]] = [1, -2]                            # b1 = 2 a2   ((w' - psi)' = 0)
        A[1, [6, 3]] = [1, -3]                            # b2 = 3 a3
        A[2, [3, 1, 4]] = [6 * EI, kGA, -kGA]             # EI psi'' + kGA (w' - psi) = 0
        A[3, 0] = 1                                       # w(0)
        A[4, 4] = 1                                       # psi(0)
        A[5, :4] = [1, L, L ** 2, L ** 3]                 # w(L)
        A[6, 4:] = [1, L, L ** 2]                         # psi(L)
        b[3 + j] = 1.0
        c = np.linalg.solve(A, b)
        W.append(P(c[:4]))
        Psi.append(P(c[4:]))

    def Row(idx, sgn, funcs, z, d):
        r = np.zeros(8)
        for i, s, f in zip(idx, sgn, funcs):
            r[i] = s * (f.deriv(d)(z) if d else f(z))
        return r

    ix, iy, sy = [0, 3, 4, 7], [1, 2, 5, 6], [1, -1, 1, -1]
    Nx = lambda z, d: Row(ix, [1] * 4, W, z, d)
    Ty = lambda z, d: Row(ix, [1] * 4, Psi, z, d)
    Ny = lambda z, d: Row(iy, sy, W, z, d)               # y-plane coordinates [y, -thetaX]
    Tx = lambda z, d: -Row(iy, sy, Psi, z, d)            # psi_y = -thetaX
    zq, wq = _Gauss(L)
    M, K, Gm = _Assemble8(L, Nx, Ny, Tx, Ty, kGA, EI, RHO * e.area, RHO * e.areaMoment, zq, wq)
    assert _Rel(e.MassMatrix(), M) < 1e-10
    assert _Rel(e.StiffnessMatrix(), K) < 1e-10
    assert _Rel(e.GyroscopicMatrix(), Gm) < 1e-10


# ---------------------------------------------------------------------------- simply supported shaft
LENGTH, DIAMETER = 1.0, 0.1          # L/D = 10: shear changes the 3rd frequency by 9 %


def _PinnedFrequencies(nElements, nModes=3, **flags):
    """Lowest frequencies (rad/s) of a uniform shaft with x, y of both end nodes eliminated."""
    m = RotorModel([ShaftElement(LENGTH / nElements, DIAMETER, STEEL, **flags) for _ in range(nElements)])
    S = m.ConstantMatrices().Dense()
    keep = np.setdiff1d(np.arange(m.ndof), [0, 1, 4 * nElements, 4 * nElements + 1])
    w2 = sl.eigh(S.K[np.ix_(keep, keep)], S.M[np.ix_(keep, keep)], eigvals_only=True)[:2 * nModes]
    # x-z and y-z planes are mirror images: each frequency appears twice (1e-9: eigh rounding)
    np.testing.assert_allclose(w2[0::2], w2[1::2], rtol=1e-9)
    return np.sqrt(w2[0::2])


def _Reference(theory):
    e = ShaftElement(LENGTH, DIAMETER, STEEL)
    A, I = e.area, e.areaMoment
    if theory == "eb":
        return np.array([SimplySupportedEulerBernoulli(n, LENGTH, RHO, E, A, I) for n in (1, 2, 3)])
    return np.array([SimplySupportedTimoshenko(n, LENGTH, RHO, E, G, A, I, e.shearCoefficient) for n in (1, 2, 3)])


MESHES = (4, 8, 16, 32)


def _ErrorTable(theory):
    flags = dict(shearDeformation=False, rotaryInertia=False) if theory == "eb" else {}
    ref = _Reference(theory)
    return np.array([np.abs(_PinnedFrequencies(n, **flags) / ref - 1.0) for n in MESHES])


def test_simply_supported_euler_bernoulli_convergence():
    err = _ErrorTable("eb")
    # observed at 16 elements: 1.0e-6, 1.6e-5, 8.3e-5 (modes 1-3); tolerance 2e-4 for all three
    assert err[2].max() < 2e-4
    # Hermite cubics: frequency error O(h^4); observed order 16 -> 32 elements: 4.00, 4.00, 3.99
    order = np.log2(err[2] / err[3])
    assert np.all((order > 3.8) & (order < 4.2)), order


def test_simply_supported_timoshenko_convergence():
    err = _ErrorTable("timoshenko")
    ref_eb, ref_t = _Reference("eb"), _Reference("timoshenko")
    # the test discriminates: Timoshenko and Euler-Bernoulli differ by 1.2, 4.5, 9.1 %
    assert np.all(np.abs(ref_t / ref_eb - 1.0) > 0.01)
    # observed at 16 elements: 2.9e-5, 4.3e-4, 1.9e-3; tolerance 3e-3 (100x below the shear effect)
    assert err[2].max() < 3e-3
    # The element's shear strain is constant per element, so once the elements are shorter than about
    # the diameter (Phi > 1) the energy error is O(h) and the frequency error O(h^2). Observed order
    # 4 -> 8 elements: 2.4, 2.4, 2.3; 16 -> 32: 2.04, 2.03, 2.03.
    order = np.log2(err[2] / err[3])
    assert np.all((order > 1.9) & (order < 2.3)), order
    assert np.all(err[1:] < err[:-1])                   # monotone convergence on every refinement


def test_rayleigh_beam_reference_matches_element_without_shear():
    # rotary inertia without shear: 16 elements, Rayleigh closed form; observed error 1e-6 .. 8e-5
    ref = np.array([SimplySupportedRayleigh(n, LENGTH, RHO, E, math.pi * DIAMETER ** 2 / 4,
                                            math.pi * DIAMETER ** 4 / 64) for n in (1, 2, 3)])
    w = _PinnedFrequencies(16, shearDeformation=False)
    np.testing.assert_allclose(w, ref, rtol=2e-4)
