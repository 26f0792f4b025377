"""Squeeze-film damper law against the short-bearing closed forms and an independent
brute-force integration of the pressure field."""

import math

import numpy as np
import pytest
from scipy.integrate import simpson

from exurotor.errors import InputError, NumericalError
from exurotor.laws.base import LateralLaw
from exurotor.laws.sfd import CircularOrbitForces, SqueezeFilmDamper

R, L, CL, MU = 0.05, 0.02, 2e-4, 0.01  # a 100 mm damper, 20 mm long, 0.2 mm clearance, ISO VG 10 oil


def test_centred_damping_closed_form_and_finite_differences():
    full = math.pi * MU * R * L ** 3 / CL ** 3  # = 1570.796 N s/m
    assert full == pytest.approx(1570.7963267948965, rel=1e-15)
    for film, cRef in (("2pi", full), ("pi", full / 2.0)):
        law = SqueezeFilmDamper(R, L, CL, MU, film=film, centeringStiffness=3e6)
        K, C = law.Linearization()  # closed form at the centre
        # the same formula evaluated in another order: equal to the last bits
        assert np.allclose(C, cRef * np.eye(2), rtol=1e-14, atol=0.0) and np.array_equal(K, 3e6 * np.eye(2))
        Kfd, Cfd = LateralLaw.Linearization(law)  # central differences of the nonlinear Force
        # at the centre the film force is exactly homogeneous of degree 1 in the velocity and the
        # quadratures of cos^2 are exact, so the differences agree to round-off (~1e-9 relative)
        assert np.allclose(Cfd, C, rtol=1e-7, atol=1e-7 * cRef)
        assert np.allclose(Kfd, K, rtol=1e-7, atol=1e-7 * 3e6)


@pytest.mark.parametrize("film", ["2pi", "pi"])
@pytest.mark.parametrize("eps", [0.3, 0.6, 0.85])
@pytest.mark.parametrize("whirl", [400.0, -250.0])
def test_centred_circular_orbit_closed_form(film, eps, whirl):
    law = SqueezeFilmDamper(R, L, CL, MU, film=film)
    fr0, ft0 = CircularOrbitForces(R, L, CL, MU, eps, abs(whirl), film)
    for phi in (0.0, 1.1, -2.7):
        e = eps * CL
        x, y = e * math.cos(phi), e * math.sin(phi)
        vx, vy = -e * whirl * math.sin(phi), e * whirl * math.cos(phi)
        fx, fy = law.Force(x, y, vx, vy)
        fr = fx * math.cos(phi) + fy * math.sin(phi)
        ft = (-fx * math.sin(phi) + fy * math.cos(phi)) * math.copysign(1.0, whirl)  # along the whirl
        # 64-point trapezoid (2pi) / 64-point Gauss (pi): converged to ~1e-12 up to eps = 0.85
        assert ft == pytest.approx(ft0, rel=1e-9)
        assert fr == pytest.approx(fr0, rel=1e-9, abs=1e-9 * abs(ft0))


def _BruteForce(x, y, vx, vy, film, nTheta=40001, nZ=21):
    """Pressure on a (theta, z) grid from the short-bearing solution, cavitation by clipping,
    integrated with Simpson's rule in z and the trapezoid rule in theta (numpy, vectorised)."""
    th = np.linspace(0.0, 2.0 * np.pi, nTheta)
    z = np.linspace(-L / 2, L / 2, nZ)
    h = CL - x * np.cos(th) - y * np.sin(th)
    hd = -(vx * np.cos(th) + vy * np.sin(th))
    p = 6.0 * MU * (hd / h ** 3)[:, None] * (z ** 2 - L ** 2 / 4.0)[None, :]
    if film == "pi":
        p = np.maximum(p, 0.0)
    pz = simpson(p, x=z, axis=1)
    fx = -np.trapezoid(pz * np.cos(th), th) * R
    fy = -np.trapezoid(pz * np.sin(th), th) * R
    return fx, fy


@pytest.mark.parametrize("film", ["2pi", "pi"])
def test_general_state_against_brute_force_pressure_integration(film):
    law = SqueezeFilmDamper(R, L, CL, MU, film=film)
    for x, y, vx, vy in ((4e-5, -7e-5, 0.03, 0.011), (-1.2e-4, 5e-5, -0.004, 0.05), (0.0, 1.5e-4, 0.02, 0.0)):
        f = law.Force(x, y, vx, vy)
        ref = _BruteForce(x, y, vx, vy, film)
        # the clipped pi-film integrand has kinks: the trapezoid rule with 40001 points is accurate
        # to ~1e-7 relative; 1e-6 leaves a margin
        scale = math.hypot(*ref)
        assert np.allclose(f, ref, rtol=0.0, atol=1e-6 * scale), (f, ref)


def test_off_centre_linear_damping_of_the_full_film():
    # static offset e = eps c along x, 2pi film: C = mu R L^3 / c^3 * int [cos^2, sin^2] / (1 - eps cos)^3
    eps = 0.5
    law = SqueezeFilmDamper(R, L, CL, MU, film="2pi")
    K, C = law.Linearization(x0=eps * CL, y0=0.0)
    a = MU * R * L ** 3 / CL ** 3
    cxx = a * math.pi * (1 + 2 * eps ** 2) / (1 - eps ** 2) ** 2.5
    cyy = a * math.pi / (1 - eps ** 2) ** 1.5
    # finite differences of a force linear in the velocity: exact up to round-off (~1e-8)
    assert C[0, 0] == pytest.approx(cxx, rel=1e-6) and C[1, 1] == pytest.approx(cyy, rel=1e-6)
    assert abs(C[0, 1]) < 1e-6 * cxx and abs(C[1, 0]) < 1e-6 * cxx
    assert np.allclose(K, 0.0, atol=1e-6 * cxx / CL)  # no force at rest: no film stiffness


def test_pi_film_is_half_the_full_film_in_the_mean():
    # squeezing in +v and -v uses the two complementary half circles: F_pi(v) - F_pi(-v) = F_2pi(v)
    full = SqueezeFilmDamper(R, L, CL, MU, film="2pi")
    half = SqueezeFilmDamper(R, L, CL, MU, film="pi")
    x, y, vx, vy = 6e-5, -3e-5, 0.02, -0.015
    fp = half.Force(x, y, vx, vy)
    fm = half.Force(x, y, -vx, -vy)
    ff = full.Force(x, y, vx, vy)
    assert np.allclose(np.subtract(fp, fm), ff, rtol=1e-9)


def test_errors():
    law = SqueezeFilmDamper(R, L, CL, MU)
    with pytest.raises(NumericalError, match="eccentricity ratio 1.0000 >= 1"):
        law.Force(CL, 0.0, 0.0, 0.1)
    with pytest.raises(InputError, match="clearance = 0.0"):
        SqueezeFilmDamper(R, L, 0.0, MU)
    with pytest.raises(InputError, match="film = 'half'"):
        SqueezeFilmDamper(R, L, CL, MU, film="half")
    with pytest.raises(NumericalError, match="eccentricityRatio = 1.2"):
        CircularOrbitForces(R, L, CL, MU, 1.2, 100.0)
    assert SqueezeFilmDamper.symbolic is False


@pytest.mark.parametrize("film", ["2pi", "pi"])
def test_rigid_rotor_on_two_dampers_reaches_the_circular_orbit_closed_form(film):
    """Worked example of docs/extending.md: the law attached to a rigid rotor without any builder
    change. Unbalance at the centre of mass, symmetric dampers: the steady state is a centred
    circular orbit of radius e with e |2k - m W^2 - 2 (Fr + i Ft)/e| = U W^2 (two dampers; Fr, Ft
    of one damper from the closed form), solved here with brentq."""
    import exudyn as exu
    from scipy.optimize import brentq

    from exurotor.builders.rigid import CreateRigidRotor
    from exurotor.builders.simulate import SimulateTime, SteadyStateAmplitude

    m, k, W = 10.0, 1e6, 300.0
    U = 2e-3 if film == "2pi" else 1.2e-3  # orbit radius about half the clearance
    law = SqueezeFilmDamper(R, L, CL, MU, film=film, centeringStiffness=k)
    mbs = exu.SystemContainer().AddSystem()
    items = CreateRigidRotor(mbs, mass=m, polarInertia=0.05, diametralInertia=0.025,
                             bearings=[(-0.2, law), (0.2, law)], speed=W, unbalanceMagnitude=U,
                             sensorPositions=[0.0])
    mbs.Assemble()
    tEnd, period = 0.2, 2 * math.pi / W
    SimulateTime(mbs, tEnd, stepSize=1e-4, progress=False)
    t, x, y = items.Displacement(0.0)
    window = (tEnd - 4 * period, tEnd)  # 4 whole periods, after > 25 decay times of the transient
    ax, ay = SteadyStateAmplitude(t, x, window), SteadyStateAmplitude(t, y, window)

    def Residual(e):
        fr, ft = CircularOrbitForces(R, L, CL, MU, e / CL, W, film)
        return e * abs(2 * k - m * W * W - 2 * (fr + 1j * ft) / e) - U * W * W

    e = brentq(Residual, 1e-9 * CL, (1 - 1e-9) * CL, xtol=1e-16, rtol=1e-14)
    assert 0.3 < e / CL < 0.7  # really nonlinear: the film damping is well above its centred value
    # RK44 at 1e-4 s (about 200 steps per whirl period): integration error ~1e-7; 1e-5 leaves margin
    assert ax == pytest.approx(e, rel=1e-5) and ay == pytest.approx(e, rel=1e-5)
