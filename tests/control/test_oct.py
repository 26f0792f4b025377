"""Szolc et al.: semi-active optimal control (Pontryagin) of the SDOF oscillator (items 19-28).

References: closed forms (passive energy, costate gains, the resonance theorem), second methods
(finite differences, solve_ivp, shooting against the direct method, solve_bvp), and the recomputed
map values of the Szolc et al. reference table.
"""

import math

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg

from exurotor.control.oct.baseline import NumericalOptimisationBaseline
from exurotor.control.oct.dimensional import SdofOscillator
from exurotor.control.oct.finite import FiniteHorizonBVP, FiniteHorizonOCT, SingleShootingOCT
from exurotor.control.oct.model import CostateGains, OptimalControlLaw, PassiveEnergy, StateCostateRhs
from exurotor.control.oct.periodic import PeriodicEnergy, PeriodicOCT, PeriodicPMPShooting, ReplayControl
from exurotor.control.oct.pieces import EvaluateSchedule, PieceCache
from exurotor.errors import ConvergenceError, InputError

CASE_B = (0.02457, 8.045, 0.14896)


def test_passive_energy_closed_form_vs_time_integration():
    # closed form against solve_ivp over many periods (rtol 1e-10 -> 1e-7 on the mean energy)
    z, r, w = 0.05, 0.7, 0.1
    T = 2 * math.pi / r
    sol = scipy.integrate.solve_ivp(lambda t, y: [y[1], -y[0] - 2 * (z + w) * y[1] + math.cos(r * t)],
                                    (0, 60 * T), [0.0, 0.0], rtol=1e-11, atol=1e-13, dense_output=True)
    t = np.linspace(59 * T, 60 * T, 4001)
    y = sol.sol(t)
    E = scipy.integrate.simpson(0.5 * (y[0] ** 2 + y[1] ** 2), x=t) / T
    assert E == pytest.approx(PassiveEnergy(z, r, w), rel=1e-7)
    # and the exact piecewise machinery with a constant schedule (round-off)
    assert PeriodicEnergy(z, r, np.full(16, w)) == pytest.approx(PassiveEnergy(z, r, w), rel=1e-12)
    # decreasing in w for rho below, at and above resonance
    for rho in (0.3, 1.0, 5.0):
        e = [PassiveEnergy(0.02, rho, wv) for wv in np.linspace(0, 2, 21)]
        assert np.all(np.diff(e) < 0)


def test_piecewise_energy_vs_solve_ivp():
    # exact matrix-exponential energy of a random schedule against an independent RK integration of
    # the periodic state (periodic start from the exact method; rtol 1e-11 -> 1e-8)
    z, r = 0.03, 1.7
    rng = np.random.default_rng(7)
    w = rng.uniform(0, 0.4, 8)
    T = 2 * math.pi / r
    h = T / 8
    cache = PieceCache(z, r, h)
    E, _, _, xs, _, _ = EvaluateSchedule(cache, w, True, 0.0, False)
    y = xs[0].copy()
    Eint = 0.0
    for k in range(8):
        sol = scipy.integrate.solve_ivp(lambda t, yy: StateCostateRhs(t, [yy[0], yy[1], 0, 0], z, r, w[k])[:2],
                                        (k * h, (k + 1) * h), y, rtol=1e-12, atol=1e-14, dense_output=True)
        t = np.linspace(k * h, (k + 1) * h, 801)
        yy = sol.sol(t)
        Eint += scipy.integrate.simpson(0.5 * (yy[0] ** 2 + yy[1] ** 2), x=t)
        y = sol.y[:, -1]
    assert np.max(np.abs(y - xs[0])) < 1e-8 * np.max(np.abs(xs))      # periodicity of the exact start
    assert Eint / T == pytest.approx(E / T, rel=1e-8)


def test_costate_closed_form():
    # [M] item 19: periodic costate of constant w from the exact adjoint equals lam2 = a x1 + b x2
    for z, r, w in ((0.02, 0.5, 0.1), (0.02, 1.0, 0.15), (0.05, 3.0, 0.4)):
        cache = PieceCache(z, r, 2 * math.pi / r / 32)
        _, _, _, xs, lams, _ = EvaluateSchedule(cache, np.full(32, w), True, 0.0, True)
        a, b = CostateGains(z, r, w)
        res = lams[:, 1] - (a * xs[:, 0] + b * xs[:, 1])
        assert np.max(np.abs(res)) < 1e-12 * np.max(np.abs(lams))
        # costate signs: the harmonic amplitudes also satisfy lam2' = -x2 - lam1 + 2 (zeta + w) lam2
        X = 1 / (1 - r * r + 2j * r * (z + w))
        L2 = a * X + b * 1j * r * X
        L1 = (L2 - X) / (1j * r)                       # from lam1' = -x1 + lam2
        assert abs(1j * r * L2 - (-1j * r * X - L1 + 2 * (z + w) * L2)) < 1e-12 * abs(L2)


def test_adjoint_gradient_vs_finite_differences():
    # [M] item 20: exact periodic adjoint gradient vs central differences (h = 1e-6: FD error ~1e-9;
    # tolerance 1e-5, far tighter than the paper's 1e-3 because the piece integrals are exact)
    rng = np.random.default_rng(0)
    z, r, wm = 0.02, 2.0, 0.15
    for eps in (0.0, 0.01):
        w = rng.uniform(0, wm, 256)
        _, _, g = PeriodicEnergy(z, r, w, epsilon=eps, gradient=True)
        h = 1e-6
        idx = range(0, 256, 23)
        fd = []
        for k in idx:
            e = np.zeros(256)
            e[k] = h
            fd.append((PeriodicEnergy(z, r, w + e, eps, True)[1] - PeriodicEnergy(z, r, w - e, eps, True)[1]) / (2 * h))
        assert np.max(np.abs(np.array(fd) - g[list(idx)])) < 1e-5 * np.max(np.abs(g))
    # finite horizon: gradient of J through x(0) = 0, lam(Tf) = 0
    cache = PieceCache(z, 0.5, 4 * math.pi / 32)
    w = rng.uniform(0, wm, 64)
    _, J, g, *_ = EvaluateSchedule(cache, w, False, 0.0, True)
    k = 17
    e = np.zeros(64)
    e[k] = 1e-6
    fd = (EvaluateSchedule(cache, w + e, False, 0.0, False)[1] - EvaluateSchedule(cache, w - e, False, 0.0, False)[1]) / 2e-6
    assert fd == pytest.approx(g[k], rel=1e-5)


def test_resonance_duty_is_one():
    # [M] item 21: at rho = 1 the PMP law is u = u_max (a = 0): duty 1, E_OCT = E_passive (1e-9)
    res = PeriodicOCT(0.02, 1.0, 0.15, nPieces=256, w0=np.zeros(256))
    assert res.duty == pytest.approx(1.0, abs=1e-9)
    assert res.energy == pytest.approx(PassiveEnergy(0.02, 1.0, 0.15), rel=1e-9)
    assert res.shooting["converged"] and res.shooting["energy"] == pytest.approx(res.energy, rel=1e-9)


@pytest.mark.parametrize("zeta,rho,wMax", [(0.02, 0.5, 0.15), (0.02, 2.0, 0.15), CASE_B, (0.02, 8.0, 2.0)])
def test_optimality_ordering(zeta, rho, wMax):
    # [M] item 22: E_OCT <= E_passive(wMax) <= E_none (the constant schedule is feasible)
    res = PeriodicOCT(zeta, rho, wMax, nPieces=128, polish=False)
    assert res.energy <= res.energyPassive * (1 + 1e-9)
    assert res.energyPassive <= res.energyNone * (1 + 1e-9)
    assert res.pmpAgreement >= 0.95       # direct optimum follows the sign rule away from switches


def test_case_b_ratio():
    # [R] item 23: +-0.002 (N = 256)
    res = PeriodicOCT(*CASE_B, nPieces=256)
    assert res.ratio == pytest.approx(0.9777, abs=0.002)
    assert res.switches == 4          # about 4 switches per period above resonance


@pytest.mark.parametrize("rho,wMax,ref", [(2.0, 0.15, 0.9131), (0.5, 0.15, 0.9281), (8.0, 2.0, 0.8678)])
def test_map_values(rho, wMax, ref):
    # [R] item 24: +-0.003 (N = 256)
    assert PeriodicOCT(0.02, rho, wMax, nPieces=256, polish=False).ratio == pytest.approx(ref, abs=0.003)


@pytest.mark.parametrize("zeta,rho,wMax", [(0.02, 0.5, 0.15), (0.02, 2.0, 0.15), CASE_B, (0.02, 8.0, 2.0)])
def test_shooting_agrees_with_direct(zeta, rho, wMax):
    # [M] item 25: two independent periodic solvers, |dE|/E < 1e-4; shooting locates the switches
    # exactly, so it may only be lower (by the O(h^2) switch-rounding of the grid)
    d = PeriodicOCT(zeta, rho, wMax, nPieces=256, polish=False)
    s = PeriodicPMPShooting(zeta, rho, wMax, np.concatenate([d.x0, d.lam0]))
    assert abs(s["energy"] / d.energy - 1) < 1e-4
    assert s["energy"] <= d.energy * (1 + 1e-9)
    assert len(s["switchTimes"]) == 4
    assert s["duty"] == pytest.approx(d.duty, abs=2.0 / 256)


def test_shooting_failure_raises():
    # the documented non-convergence at large authority, low rho (Szolc et al. §3) is an error, not a NaN
    d = PeriodicOCT(0.02, 0.25, 0.5, nPieces=64, polish=False)
    with pytest.raises(ConvergenceError, match="periodic direct"):
        PeriodicPMPShooting(0.02, 0.25, 0.5, np.concatenate([d.x0, d.lam0]), maxNewton=8)


def test_replay_from_rest_reaches_periodic_energy():
    # [M] item 26: the periodic solution attracts: replay from rest, last period energy (1e-6)
    p = PeriodicOCT(0.02, 2.0, 0.15, nPieces=256, polish=False)
    e = ReplayControl(0.02, 2.0, p.w, 160)
    assert e[-1] == pytest.approx(p.energy, rel=1e-6)
    assert abs(e[0] / p.energy - 1) > 1e-2                # the transient is real


def test_numerical_baseline_is_not_better_than_oct():
    # the PMP-free baseline (FD gradients, 16 pieces) lands between OCT(256) and passive
    z, r, wm = 0.02, 2.0, 0.15
    b = NumericalOptimisationBaseline(z, r, wm, nPieces=16)
    o = PeriodicOCT(z, r, wm, nPieces=256)
    assert o.bestEnergy <= b["energy"] * (1 + 1e-9)
    assert b["energy"] < PassiveEnergy(z, r, wm)
    assert b["ratio"] == pytest.approx(o.ratio, abs=0.01)   # a coarser schedule, same optimum within 1 %


@pytest.mark.parametrize("zeta,rho,wMax,nPeriods", [(0.02, 0.5, 0.15, 8), (*CASE_B, 32)])
def test_turnpike(zeta, rho, wMax, nPeriods):
    # [R] item 27: the middle period of the finite-horizon optimum tends to the periodic optimum (1 %)
    f = FiniteHorizonOCT(zeta, rho, wMax, nPeriods, nPieces=64)
    p = PeriodicOCT(zeta, rho, wMax, nPieces=64, polish=False)
    assert f.middleEnergy == pytest.approx(p.energy, rel=0.01)
    assert f.pmpAgreement > 0.9


def test_finite_horizon_three_methods_agree():
    # direct (N = 64), solve_bvp (tanh continuation) and the paper's single shooting on a short horizon
    z, r, wm = 0.02, 0.5, 0.15
    f = FiniteHorizonOCT(z, r, wm, 2, nPieces=64)
    b = FiniteHorizonBVP(z, r, wm, 2)
    s = SingleShootingOCT(z, r, wm, 2)
    assert s["cost"] == pytest.approx(b.cost, rel=1e-4)          # both locate switches (near) exactly
    assert f.cost == pytest.approx(s["cost"], rel=2e-3)          # grid rounding of the switches
    assert s["cost"] <= f.cost * (1 + 1e-9)


def test_single_shooting_raises_on_long_horizon():
    # [M/R] item 28: 16 periods at rho = 0.5 -> ConvergenceError with a huge conditioning number
    with pytest.raises(ConvergenceError) as ei:
        SingleShootingOCT(0.02, 0.5, 0.15, 16, nStepsPerPeriod=64, maxNewton=3)
    assert ei.value.conditioning > 1e5
    assert "unstable forward" in str(ei.value)
    # the diagnostic is the exact costate flow: without control it is ||expm(-A^T tau_f)|| (1e-8)
    s = SingleShootingOCT(0.02, 0.5, 0.0, 3)
    A = np.array([[0.0, 1.0], [-1.0, -0.04]])
    assert s["conditioning"] == pytest.approx(np.linalg.norm(scipy.linalg.expm(-A.T * 3 * 4 * math.pi), 2), rel=1e-8)


def test_control_law():
    # closed form of the minimiser of H over [0, wMax]: bang-bang by the sign of lam2 x2, or the clipped
    # ratio lam2 x2 / eps (exact arithmetic; 0.2 = 2 * 0.1 / 1 up to round-off)
    assert OptimalControlLaw(2.0, 3.0, 0.4) == 0.4
    assert OptimalControlLaw(2.0, -3.0, 0.4) == 0.0
    assert OptimalControlLaw(2.0, 0.1, 0.4, epsilon=1.0) == pytest.approx(0.2)


def test_dimensional_wrapper():
    # closed form: <1/2 (k q^2 + m q'^2)> = |Q|^2 (k + m nu^2) / 4, Q = f / (k - m nu^2 + i nu (c + u))
    o = SdofOscillator(mass=156.3, stiffness=1.1536e6, damping=659.8, forceAmplitude=3140.0,
                       frequency=691.15, uMax=4000.0)
    Q = 3140.0 / (1.1536e6 - 156.3 * 691.15 ** 2 + 1j * 691.15 * (659.8 + 4000.0))
    assert o.PassiveEnergy(4000.0) == pytest.approx(abs(Q) ** 2 * (1.1536e6 + 156.3 * 691.15 ** 2) / 4, rel=1e-12)
    res, dim = o.PeriodicOCT(nPieces=64, polish=False)
    assert dim["energy"] <= dim["energyPassive"] and np.max(dim["u"]) == pytest.approx(4000.0, rel=1e-9)


@pytest.mark.parametrize("call, match", [
    (lambda: PeriodicOCT(0.02, 1.0, -0.1), "wMax"),
    (lambda: SdofOscillator(1.0, 1.0, 0.0, 1.0, 1.0, uMax=-1.0), "uMax"),
    (lambda: SdofOscillator(0.0, 1.0, 0.0, 1.0, 1.0, uMax=1.0), "mass"),
    (lambda: SdofOscillator(1.0, -5.0, 0.0, 1.0, 1.0, uMax=1.0), "stiffness"),
    (lambda: FiniteHorizonOCT(0.02, 1.0, 0.1, 0), "nPeriods"),
    (lambda: SingleShootingOCT(0.02, 1.0, 0.1, 0.5), "one forcing period"),
    (lambda: SdofOscillator(1.0, 1.0, 0.1, 1.0, 1.0, uMax=1.0).FiniteHorizonOCT(horizon=1.0), "horizon"),
    (lambda: PassiveEnergy(0.02, 0.0), "rho"),
    (lambda: ReplayControl(0.02, 1.0, [0.1, -0.1, 0.1, 0.1], 3), "w must be"),
    (lambda: SingleShootingOCT(0.02, 0.5, 0.15, 1, start="zero"), "start"),
], ids=["wMax", "uMax", "mass", "stiffness", "nPeriods", "period", "horizon", "rho", "schedule", "start"])
def test_bad_inputs(call, match):
    with pytest.raises(InputError, match=match):
        call()
