"""Seed 001 averaged (first-approximation) model: thresholds vs the paper, frequency response vs
independent solutions, analytic Jacobian vs finite differences, Routh-Hurwitz vs eigenvalues."""

import math

import numpy as np
import pytest

from exurotor.analysis.averaging import (
    AmplitudesAtSpeed, AveragedJacobian, AveragedRates, AveragedRotorParameters, BackbonePeak,
    BistabilityThreshold, FrequencyResponseCurve, FrequencyResponseDerivatives,
    FrequencyResponseFunction, IdealInstabilityThreshold, JumpPoints, KononenkoThresholdClosedForm,
    NonIdealInstabilityThreshold, PeakAmplitude, Phase, RouthHurwitz, SpeedsAtAmplitude)
from exurotor.errors import InputError

PAPER_IDEAL = 0.03788      # paper: instability region vanishes (ideal source)
PAPER_NONIDEAL = 0.0565    # paper: instability region vanishes (non-ideal source)


def P(**kw):
    base = dict(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1, chi=1.0)
    base.update(kw)
    return AveragedRotorParameters(**base)


# ------------------------------------------------------------------ thresholds

def test_ideal_threshold_vs_paper():
    # reconstruction gives 0.03812; the paper prints 0.03788. 1 % covers the unknown convention
    # (docs/centrifuge.md: mu1, w0^2 or j within their printed rounding move it by this much)
    mu3 = IdealInstabilityThreshold(P())
    assert mu3 == pytest.approx(PAPER_IDEAL, rel=0.01)


def test_ideal_threshold_exact_invariants():
    # homogeneity: dG/ds = 0 depends on (C3, mu3) only through mu3/C3 after s -> s/lambda, and not on q
    # or kappa -> exact scalings; tolerance = brentq xtol
    base = IdealInstabilityThreshold(P())
    assert IdealInstabilityThreshold(P(C3=0.2)) == pytest.approx(2 * base, rel=1e-7)
    assert IdealInstabilityThreshold(P(q=0.08)) == pytest.approx(base, rel=1e-9)
    assert IdealInstabilityThreshold(P(kappa=1.0)) == pytest.approx(base, rel=1e-9)


def test_nonideal_threshold_hypothesis_A_vs_paper_and_closed_form():
    # Hypothesis A (Kononenko form): judged in the plotted window W <= 1.5 -> 0.0564 vs the paper's 0.0565
    # (1 % as for the ideal value); unbounded window -> C3/(sqrt 3 lambda^3) (closed form, 1e-6 via a
    # wide window where the margin tends to its limit as 1/W)
    assert NonIdealInstabilityThreshold(P(), "A") == pytest.approx(PAPER_NONIDEAL, rel=0.01)
    assert NonIdealInstabilityThreshold(P(), "A", speedRange=(0.05, math.inf)) == pytest.approx(
        0.1 / math.sqrt(3), rel=1e-12)
    wide = NonIdealInstabilityThreshold(P(), "A", speedRange=(0.05, 2000.0))
    assert wide == pytest.approx(KononenkoThresholdClosedForm(0.1, 1.0), rel=1e-3)
    # independent of chi, mu1 and q (exactly: none enters the vertical-tangent condition except mu1 via
    # the finite window -> only chi and q checked exactly)
    assert NonIdealInstabilityThreshold(P(chi=50.0, q=0.05), "A") == pytest.approx(
        NonIdealInstabilityThreshold(P(), "A"), rel=1e-9)


def test_nonideal_threshold_hypothesis_B():
    # Hypothesis B (det condition du1/dW = 0): the paper's 0.0565 needs chi = 11.17 (docs/centrifuge.md)
    assert NonIdealInstabilityThreshold(P(chi=11.17), "B") == pytest.approx(PAPER_NONIDEAL, rel=0.01)
    # stiff motor -> ideal source: Phi/chi -> G_s, so the threshold tends to the ideal one (1 % at chi = 1e4)
    ideal = IdealInstabilityThreshold(P())
    assert NonIdealInstabilityThreshold(P(chi=1e4), "B") == pytest.approx(ideal, rel=0.01)
    # a softer motor needs more cubic damping (monotone in chi, docs/centrifuge.md)
    assert NonIdealInstabilityThreshold(P(chi=5.0), "B") > NonIdealInstabilityThreshold(P(chi=20.0), "B")


def test_bistability_threshold_for_paper_q():
    # the response for q = 0.0346 loses its folds at 0.0363 (hard) and 0.0457 (soft) per the
    # reconstruction's independent computation (§4.1 table); 1 % for its 3-digit rounding and sampling
    assert BistabilityThreshold(P()) == pytest.approx(0.0363, rel=0.01)
    assert BistabilityThreshold(P(C3=-0.1)) == pytest.approx(0.0457, rel=0.01)


# ------------------------------------------------------------------ stationary response

def test_linear_limit_closed_form():
    # C3 = mu3 = 0: a = q W^2 / sqrt(D^2 + mu1^2 W^2) (linear unbalance response), exact to root rounding
    p = P(C3=0.0, mu3=0.0)
    for W in (0.5, 0.99, 1.0107, 1.3):
        D = 1.0 - (1 - 0.021) * W ** 2
        amps = AmplitudesAtSpeed(W, p)
        assert len(amps) == 1
        assert amps[0] == pytest.approx(0.0346 * W ** 2 / math.hypot(D, 0.01 * W), rel=1e-10)


@pytest.mark.parametrize("kappa,C3", [(0.75, 0.1), (1.0, 0.1), (0.75, -0.1)])
def test_frequency_response_on_curve_and_through_folds(kappa, C3):
    p = P(kappa=kappa, C3=C3)
    frc = FrequencyResponseCurve(p, nPoints=500)
    assert len(frc.speed) == 500
    G = FrequencyResponseFunction(frc.amplitude ** 2, frc.speed, p)
    # every point solves (26): relative residual at root-finding precision
    assert np.max(np.abs(G - p.q ** 2 * frc.speed ** 4) / (p.q ** 2 * frc.speed ** 4)) < 1e-8
    # the traced curve contains the fold: speed is not monotonic along it (three amplitudes at one W)
    Wf = JumpPoints(p, "ideal")[0].speed
    assert len(AmplitudesAtSpeed(Wf - 1e-3, p)) == 3
    # stationary points have zero averaged rates (phase (27) consistent with (26)); 1e-9 of q W
    for k in range(0, 500, 37):
        a, W = frc.amplitude[k], frc.speed[k]
        da, dpsi, _ = AveragedRates(a, Phase(a, W, p), W, p)
        assert abs(da) < 1e-9 * p.q and abs(dpsi * a) < 1e-9 * p.q


def test_peak_vs_dense_scan_and_backbone():
    p = P()
    aM, WM = PeakAmplitude(p)
    # independent: maximum over a fine speed grid of the largest root of the cubic in s
    Ws = np.linspace(WM - 2e-3, WM + 2e-3, 4001)
    best = max(AmplitudesAtSpeed(w, p).max() for w in Ws)
    assert aM == pytest.approx(best, rel=1e-7)
    # reconstruction §5: a_m = 1.389 (per-axis) and 1.280 (radial); 3-digit rounding
    assert aM == pytest.approx(1.389, abs=5e-4)
    assert PeakAmplitude(P(kappa=1.0))[0] == pytest.approx(1.280, abs=5e-4)
    # backbone estimate (paper's (50)-(51)) is within O(damping) of the exact peak
    ab, Wb = BackbonePeak(p)
    assert ab == pytest.approx(aM, rel=1e-3) and Wb == pytest.approx(WM, rel=1e-3)


def test_speeds_at_amplitude_vs_amplitudes_at_speed():
    # two different cubics (in W^2 and in a^2) must describe the same curve
    p = P()
    for a in (0.2, 0.7, 1.2):
        for W in SpeedsAtAmplitude(a, p):
            assert np.min(np.abs(AmplitudesAtSpeed(W, p) - a)) < 1e-9


# ------------------------------------------------------------------ Jacobian and stability

def _FDJacobian(a, psi, W, p, u1, h=1e-6):
    def F(x):
        return np.array(AveragedRates(x[0], x[1], x[2], p, u1=u1))

    x0 = np.array([a, psi, W])
    J = np.zeros((3, 3))
    for k in range(3):
        e = np.zeros(3)
        e[k] = h
        J[:, k] = (F(x0 + e) - F(x0 - e)) / (2 * h)
    return J


@pytest.mark.parametrize("state", [(0.5, -0.7, 1.02), (1.2, -1.9, 1.08), (0.2, -2.8, 0.93)])
def test_analytic_jacobian_vs_finite_differences(state):
    # central differences, h = 1e-6: truncation ~ h^2 * third derivatives, rounding ~ 1e-16/h -> 1e-8
    p = P(chi=2.0)
    a, psi, W = state
    J = AveragedJacobian(a, psi, W, p)
    Jfd = _FDJacobian(a, psi, W, p, u1=1.1)
    assert np.allclose(J, Jfd, rtol=1e-7, atol=1e-8)
    assert np.allclose(AveragedJacobian(a, psi, W, p, source="ideal"), Jfd[:2, :2], rtol=1e-7, atol=1e-8)


@pytest.mark.parametrize("chi", [1.0, 11.2])
def test_routh_hurwitz_vs_eigenvalues_on_response(chi):
    p = P(chi=chi)
    frc = FrequencyResponseCurve(p, nPoints=300)
    disagree = 0
    for k in range(300):
        a, W = frc.amplitude[k], frc.speed[k]
        J = AveragedJacobian(a, Phase(a, W, p), W, p)
        ev = np.linalg.eigvals(J)
        if abs(ev.real).min() < 1e-10:
            continue  # marginal point: both tests are decided by rounding
        (_, stable) = RouthHurwitz(J)
        disagree += stable != bool(np.all(ev.real < 0))
        assert stable == frc.stableNonIdeal[k]     # vectorised path == scalar path
        # ideal 2x2: stable iff dG/ds > 0 (identity in docs/centrifuge.md)
        J2 = AveragedJacobian(a, Phase(a, W, p), W, p, source="ideal")
        ev2 = np.linalg.eigvals(J2)
        if abs(ev2.real).min() > 1e-10:
            assert bool(np.all(ev2.real < 0)) == frc.stableIdeal[k]
    assert disagree == 0


def test_nonideal_det_identity():
    # c3 = -det J has the sign of dG/ds * du1/dW along the response (Kononenko's criterion);
    # du1/dW from neighbouring points of the curve (second method)
    p = P(chi=1.0)
    frc = FrequencyResponseCurve(p, nPoints=800)
    a, W, u1 = frc.amplitude, frc.speed, frc.controlParameter
    checked = 0
    for k in range(1, 799):
        dW = W[k + 1] - W[k - 1]
        du = u1[k + 1] - u1[k - 1]
        if abs(dW) < 1e-9 or abs(du) < 1e-9:
            continue
        if (u1[k + 1] - u1[k]) * (u1[k] - u1[k - 1]) <= 0 or (W[k + 1] - W[k]) * (W[k] - W[k - 1]) <= 0:
            continue  # the centred difference straddles an extremum of u1 or W: sign undefined there
        Gs = FrequencyResponseDerivatives(a[k] ** 2, W[k], p)[1]
        c3 = -np.linalg.det(AveragedJacobian(a[k], Phase(a[k], W[k], p), W[k], p))
        if abs(c3) < 1e-6 or abs(Gs) < 1e-6:
            continue
        assert np.sign(c3) == np.sign(Gs * du / dW)
        checked += 1
    assert checked > 600


def test_jump_points_ideal_and_nonideal():
    p = P(chi=1.0)
    up, down = JumpPoints(p, "ideal")
    for j in (up, down):
        G, Gs, _ = FrequencyResponseDerivatives(j.amplitude ** 2, j.speed, p)
        assert abs(G / (p.q ** 2 * j.speed ** 4) - 1) < 1e-8      # on the curve
        assert abs(Gs) < 1e-8 * (1 + j.speed ** 2)                 # vertical tangent
        # the landing amplitude is another stationary amplitude at the same speed
        assert np.min(np.abs(AmplitudesAtSpeed(j.speed, p) - j.landingAmplitude)) < 1e-9
    assert up.speed > down.speed and up.amplitude > up.landingAmplitude
    nup, ndown = JumpPoints(p, "nonIdeal")
    # the non-ideal jump is the extremum of u1 along the curve: compare with a dense sample (second method)
    frc = FrequencyResponseCurve(p, nPoints=4000, speedRange=(1.0, 1.2))
    seg = frc.half == 1
    assert nup.controlParameter == pytest.approx(np.max(frc.controlParameter[seg & (frc.amplitude > 0.8)]),
                                                 abs=1e-5)
    # reconstruction §5: escape at u1 = 1.138 for chi = 1 (3 digits)
    assert nup.controlParameter == pytest.approx(1.138, abs=5e-4)
    assert ndown.controlParameter < nup.controlParameter


def test_validity_flags():
    # per-axis near the peak (a = 1.39): kappa C3 a^2 = 0.145 > 0.05 -> flagged; radial (exact whirl) not
    frc = FrequencyResponseCurve(P(), nPoints=200)
    k = int(np.argmax(frc.amplitude))
    assert not frc.valid[k]
    assert frc.nonlinearity[k] == pytest.approx(0.75 * 0.1 * frc.amplitude[k] ** 2, rel=1e-12)
    assert not frc.allValid
    frcR = FrequencyResponseCurve(P(kappa=1.0), nPoints=200)
    assert frcR.valid[int(np.argmax(frcR.amplitude))]
    # strong detuning (W = 0.3, |W - wn|/wn = 0.70 > 0.5) is flagged in both forms
    frcL = FrequencyResponseCurve(P(kappa=1.0), nPoints=200, speedRange=(0.3, 1.5))
    assert not frcL.valid[np.argmin(frcL.speed)]


@pytest.mark.parametrize("kw", [dict(q=0.0), dict(j=1.0), dict(j=-0.1), dict(mu1=-0.01), dict(mu3=-1e-3),
                                dict(kappa=0.5), dict(chi=0.0), dict(omega0Sq=0.0), dict(mu1=0.0, mu3=0.0),
                                dict(C3=float("nan"))])
def test_parameters_bad_input(kw):
    with pytest.raises(InputError):
        P(**kw)


def test_functions_bad_input():
    with pytest.raises(InputError):
        FrequencyResponseCurve(P(), speedRange=(1.2, 1.0))
    with pytest.raises(InputError):
        FrequencyResponseCurve(P(), nPoints=5)
    with pytest.raises(InputError):
        NonIdealInstabilityThreshold(P(), "C")
    with pytest.raises(InputError):
        NonIdealInstabilityThreshold(P(chi=math.inf), "B")
    with pytest.raises(InputError):
        JumpPoints(P(chi=math.inf), "nonIdeal")
    with pytest.raises(InputError):
        AveragedJacobian(0.5, -1.0, 1.0, P(chi=math.inf))
    with pytest.raises(InputError):
        SpeedsAtAmplitude(-1.0, P())
