"""RationalFit.FitWithPoles: residues for fixed poles against a synthetic Maxwell model; bad input."""

import numpy as np
import pytest

from exurotor.errors import InputError
from exurotor.reynolds.rationalfit import RationalFit

POLES = np.array([800.0, 6000.0])                                   # rad/s
K0 = np.array([[2e6, 3e5], [-3e5, 2.5e6]])                          # N/m
KM = np.array([[[4e5, 1e5], [0.0, 5e5]], [[8e5, -2e5], [1e5, 6e5]]])  # N/m


def _Synthetic(w, poles=POLES, k0=K0, km=KM):
    """Z(w) = k0 + sum_m k_m s / (s + a_m), s = i w (the model's own form, built independently)."""
    s = 1j * np.asarray(w)[:, None, None]
    return k0 + sum(s / (s + a) * k for a, k in zip(poles, km))


def test_fixed_pole_fit_recovers_known_residues():
    w = np.linspace(0.0, 2e4, 40)
    f = RationalFit.FitWithPoles(w, _Synthetic(w), POLES)
    # exact data and a well-conditioned 3-column basis: only round-off of the least-squares solve
    # remains (~1e-15 relative); 1e-10 of the largest coefficient leaves a wide margin
    assert np.array_equal(f.poles, POLES)
    assert np.max(np.abs(f.k0 - K0)) < 1e-10 * np.max(np.abs(K0))
    assert np.max(np.abs(f.residues - KM)) < 1e-10 * np.max(np.abs(KM))
    # fitError is relative to max_w |Z_ij|: at round-off level for an exact model
    assert f.fitError < 1e-10
    # the zero residue km[0][1, 0] is recovered as zero to the same absolute tolerance
    assert abs(f.residues[0, 1, 0]) < 1e-10 * np.max(np.abs(KM))


def test_fixed_pole_fit_keeps_the_given_pole_order():
    w = np.linspace(0.0, 2e4, 40)
    f = RationalFit.FitWithPoles(w, _Synthetic(w), POLES[::-1])
    # residues follow their poles: the same model written with the poles swapped (tolerance as above)
    assert np.array_equal(f.poles, POLES[::-1])
    assert np.max(np.abs(f.residues - KM[::-1])) < 1e-10 * np.max(np.abs(KM))


def test_fixed_pole_fit_with_wrong_poles_reports_its_error():
    # one pole for a two-pole model: the least-squares residual must show up in fitError, and it must
    # equal the error recomputed here from Evaluate (same definition: max_w |Z_fit - Z| / max_w |Z_ij|)
    w = np.linspace(0.0, 2e4, 40)
    Z = _Synthetic(w)
    f = RationalFit.FitWithPoles(w, Z, [2000.0])
    ref = np.max(np.abs(f.Evaluate(w) - Z), axis=0) / np.max(np.abs(Z), axis=0)
    assert np.allclose(f.coefficientErrors, ref, rtol=1e-12, atol=0.0)   # same formula: round-off only
    assert f.fitError > 1e-3                                             # a real misfit, not round-off


def test_fit_ends_with_the_fixed_pole_solve():
    # Fit's residues are the fixed-pole least-squares residues for its own poles: a refit with them
    # must give the same numbers bit for bit (same code path), and the poles must be the model's
    w = np.linspace(0.0, 2e4, 40)
    Z = _Synthetic(w)
    f = RationalFit.Fit(w, Z, nPoles=2)
    g = RationalFit.FitWithPoles(w, Z, f.poles)
    assert np.allclose(f.poles, POLES, rtol=1e-6)       # variable projection converges to the true poles
    assert np.array_equal(f.k0, g.k0) and np.array_equal(f.residues, g.residues)
    assert f.fitError == g.fitError


@pytest.mark.parametrize("poles", [[], [-1.0], [0.0], [np.nan], np.ones(9), "abc"])
def test_fixed_pole_fit_bad_poles(poles):
    w = np.linspace(0.0, 2e4, 40)
    with pytest.raises(InputError, match="poles"):
        RationalFit.FitWithPoles(w, _Synthetic(w), poles)


def test_fixed_pole_fit_bad_samples():
    w = np.linspace(0.0, 2e4, 40)
    Z = _Synthetic(w)
    with pytest.raises(InputError, match="impedance"):
        RationalFit.FitWithPoles(w[:-1], Z, POLES)
    with pytest.raises(InputError, match="frequencies"):
        RationalFit.FitWithPoles(w[:3], Z[:3], POLES)       # 3 < len(poles) + 2 = 4 distinct values
    with pytest.raises(InputError, match="impedance"):
        RationalFit.FitWithPoles(w, np.where(w[:, None, None] > 1e4, np.nan, Z), POLES)
