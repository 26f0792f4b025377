"""Whirl onset of a rigid rotor with frequency-dependent film impedances (exurotor.analysis.gaswhirl).

References: closed-form thresholds of a rigid symmetric rotor on two equal linear bearings with
stiffness k, damping c and speed-proportional cross-coupling q = c Omega / 2 (the classical
half-frequency whirl): the cylindrical mode goes unstable at Omega = 2 sqrt(2k/m) with whirl ratio
1/2, the conical mode at Omega^2 = 2 a^2 k / (Jd/4 - Jp/2) (gyroscopic stiffening of forward whirl).
"""

import math

import numpy as np
import pytest

from exurotor.analysis.gaswhirl import DynamicStiffness, FilmImpedance, GasRotor, GrowthRate, WhirlOnset
from exurotor.errors import InputError

K, C, A = 1.0e6, 100.0, 0.1


def LinearFilm(speed, w):
    """k, c and cross-coupling q = c Omega / 2 (N/m); frequency-independent."""
    w = np.atleast_1d(np.asarray(w, float))
    q = 0.5 * C * speed
    return np.array([[[K + 1j * x * C, q], [-q, K + 1j * x * C]] for x in w])


def Rotor(Jd, Jp=0.001, m=2.0):
    return GasRotor(m, Jp, Jd, [-A, A], [LinearFilm, LinearFilm])


def test_cylindrical_onset_matches_closed_form():
    # Jd = 0.01: conical threshold sqrt(2e4 / (0.0025 - 0.0005)) = 3162 rad/s is above the cylindrical 2000 rad/s
    r = WhirlOnset(Rotor(0.01), np.linspace(1000.0, 3000.0, 5))
    ref = 2.0 * math.sqrt(2 * K / 2.0)
    assert r.speed == pytest.approx(ref, rel=1e-6)              # det S = 0 solved to ~1e-9
    assert r.whirlFrequencyRatio == pytest.approx(0.5, rel=1e-6)
    assert r.direction == "forward" and r.forwardRatio > 0.99


def test_conical_onset_needs_the_right_gyroscopic_sign():
    # Jd = 0.03: conical first; with the gyroscopic sign flipped it would be sqrt(2e4 / 0.008) = 1581 rad/s
    Jd, Jp = 0.03, 0.001
    r = WhirlOnset(Rotor(Jd, Jp), np.linspace(1000.0, 2500.0, 7))
    ref = math.sqrt(2 * A * A * K / (Jd / 4 - Jp / 2))
    assert ref == pytest.approx(1690.3, abs=0.1)
    assert r.speed == pytest.approx(ref, rel=1e-6)
    assert r.whirlFrequencyRatio == pytest.approx(0.5, rel=1e-6)


def test_reversed_spin_reverses_the_whirl_about_z():
    fw = WhirlOnset(Rotor(0.01), np.linspace(1000.0, 3000.0, 5))
    bw = WhirlOnset(Rotor(0.01), -np.linspace(1000.0, 3000.0, 5))
    assert bw.speed == pytest.approx(-fw.speed, rel=1e-6)
    assert bw.direction == "forward"                            # forward relative to the spin ...
    assert bw.forwardRatio < 0.01 and fw.forwardRatio > 0.99    # ... so opposite about +z


def test_growth_rate_of_the_fit_changes_sign_at_onset():
    r = Rotor(0.01)
    below, above = GrowthRate(r, 1900.0)[0], GrowthRate(r, 2100.0)[0]
    assert below < 0 < above
    # exact: roots of m s^2 + c s + k - i q in z = x + i y (cylindrical mode, totals of both bearings)
    ref = max(np.roots([2.0, 2 * C, 2 * K - 1j * C * 2100.0]), key=lambda s: s.real)
    assert above == pytest.approx(ref.real, rel=0.02)           # the scan's rational fit of the damper


def test_dynamic_stiffness_is_singular_at_a_free_undamped_mode():
    # no damping, no cross-coupling, Omega = 0: S(wn) singular at wn = sqrt(2k/m)
    def Film(speed, w):
        return np.array([[[K, 0.0], [0.0, K]]] * len(np.atleast_1d(w)), dtype=complex)
    r = GasRotor(2.0, 0.001, 0.01, [-A, A], [Film, Film])
    s = np.linalg.svd(DynamicStiffness(r, 0.0, math.sqrt(2 * K / 2.0)), compute_uv=False)
    assert s[-1] < 1e-9 * s[0]


def test_bad_input_is_refused():
    with pytest.raises(InputError, match="films"):
        GasRotor(2.0, 0.001, 0.01, [-A, A], [LinearFilm])
    with pytest.raises(InputError, match="no onset"):
        WhirlOnset(Rotor(0.01), [100.0, 200.0])
    with pytest.raises(InputError, match="speeds"):
        WhirlOnset(Rotor(0.01), [100.0, -200.0])
    from exurotor.reynolds.geometry import GasBearing
    with pytest.raises(InputError, match="load"):
        FilmImpedance(GasBearing(radius=0.02, length=0.04, clearance=25e-6), load=(1.0,))


def test_orbit_growth_and_direction_of_a_decaying_ellipse():
    from exurotor.analysis.gaswhirl import OrbitGrowth, ZeroCrossing
    t = np.linspace(0.0, 0.5, 5001)
    env = 1e-6 * np.exp(-3.0 * t)
    g, w = OrbitGrowth(t, env * 2.0 * np.cos(400.0 * t + 0.3), -env * np.sin(400.0 * t + 0.3))
    assert g == pytest.approx(-3.0, rel=0.02)       # envelope maxima of an ellipse: the decay itself
    assert w == pytest.approx(-400.0, rel=1e-3)     # clockwise about +z
    assert ZeroCrossing([8900.0, 9800.0], [-9.0, 9.0]) == pytest.approx(9350.0)
    with pytest.raises(InputError, match="sign change"):
        ZeroCrossing([1.0, 2.0], [1.0, 2.0])


def test_film_impedance_of_a_negative_frequency_is_the_conjugate():
    from exurotor.reynolds.geometry import GasBearing
    from exurotor.reynolds.grid import Grid
    f = FilmImpedance(GasBearing(radius=0.02, length=0.04, clearance=25e-6), load=(0.0, -10.0), grid=Grid(24, 8, 0.7))
    Z = f(1000.0, [-300.0, 300.0])
    assert np.allclose(Z[0], Z[1].conj(), rtol=0, atol=1e-12 * np.abs(Z).max())
    assert abs(Z[1, 0, 1].imag) > 1e-3 * np.abs(Z).max()      # not trivially real
