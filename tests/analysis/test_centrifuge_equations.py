"""Seed 001: averaged solutions vs direct integration of the full dimensionless equations."""

import math

import numpy as np
import pytest

from exurotor.analysis.averaging import AveragedRotorParameters, CheckValidity, JumpPoints
from exurotor.analysis.centrifuge import (PassageSummary, SimulateAveraged, SimulateFull, StationaryAmplitudeFull,
                                          StationaryStart)
from exurotor.errors import InputError


def P(**kw):
    base = dict(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1, chi=1.0)
    base.update(kw)
    return AveragedRotorParameters(**base)


@pytest.mark.parametrize("W", [0.9, 1.0, 1.05, 1.2])
def test_radial_stationary_exact(W):
    # radial cubic terms: the circular whirl is an exact solution of the full equations at constant
    # speed, so the averaged amplitude must be reproduced to the integrator tolerance (rtol 1e-11) -> 1e-7
    p = P(kappa=1.0)
    a = StationaryStart(p, W=W)[0]
    fwd, rmax = StationaryAmplitudeFull(p, W, form="radial", tauEnd=300.0)
    assert fwd == pytest.approx(a, rel=1e-7)
    assert rmax == pytest.approx(a, rel=1e-7)


def test_radial_stationary_attracts():
    # start 10 % off: the transient decays at >= mu1/2 = 0.005 -> e^-12.5 ~ 4e-6 of the offset after 2500;
    # tolerance 1e-5 relative
    p = P(kappa=1.0)
    a = StationaryStart(p, W=1.0)[0]
    fwd, _ = StationaryAmplitudeFull(p, 1.0, form="radial", tauEnd=2500.0, perturbation=0.1, rtol=1e-9,
                                     atol=1e-11)
    assert fwd == pytest.approx(a, rel=1e-5)


@pytest.mark.parametrize("W", [0.9, 1.0])
def test_per_axis_stationary_within_2_percent(W):
    # per-axis cubic terms: the averaged model neglects third harmonics and the backward whirl;
    # docs/centrifuge.md: agreement within 2 % for a <~ 0.65 (here a = 0.13 and 0.64), started 5 % off
    p = P(kappa=0.75)
    a = StationaryStart(p, W=W)[0]
    assert a < 0.65
    fwd, _ = StationaryAmplitudeFull(p, W, form="perAxis", tauEnd=2500.0, perturbation=0.05, rtol=1e-9,
                                     atol=1e-11)
    assert fwd == pytest.approx(a, rel=0.02)
    assert CheckValidity(a, W, p)[0]


def test_per_axis_large_amplitude_is_flagged():
    # near the peak (W = 1.05, a = 1.17) the per-axis averaged amplitude is off by > 2 % and the
    # validity criterion flags it
    p = P(kappa=0.75)
    a = StationaryStart(p, W=1.05)[0]
    fwd, _ = StationaryAmplitudeFull(p, 1.05, form="perAxis", tauEnd=600.0)
    assert abs(fwd / a - 1) > 0.02
    assert not CheckValidity(a, 1.05, p)[0]


def test_nonideal_radial_stationary_exact():
    # constant u1, radial: the whirl with constant W is exact for the full equations too (the motor
    # equation averages exactly); the averaged (a, W) must hold to the integrator tolerance
    p = P(kappa=1.0)
    a, psi, W = StationaryStart(p, u1=1.0)
    run = SimulateFull(p, 400.0, form="radial", source="nonIdeal", u1Start=1.0, rate=0.0, rtol=1e-11, atol=1e-13)
    assert np.max(np.abs(run.amplitude / a - 1)) < 1e-6
    assert np.max(np.abs(run.speed / W - 1)) < 1e-6


def test_simulation_bad_input():
    with pytest.raises(InputError):
        SimulateFull(P(), -1.0, u1Start=1.0)
    with pytest.raises(InputError):
        SimulateFull(P(), 10.0, form="square", u1Start=1.0)
    with pytest.raises(InputError):
        SimulateFull(P(chi=math.inf), 10.0, source="nonIdeal", u1Start=1.0)
    with pytest.raises(InputError):
        SimulateAveraged(P(), 10.0, source="ideal", speedStart=0.0)
    with pytest.raises(InputError):
        StationaryStart(P(), u1=1.0, W=1.0)


@pytest.mark.slow
@pytest.mark.parametrize("rate,u1Start,tolA", [(0.00025, 0.8, 0.02), (-0.00025, 1.4, 0.05)])
def test_nonideal_passage_averaged_vs_full_radial(rate, u1Start, tolA):
    # slow passage nu = +-0.00025, chi = 1, radial form: the averaged model drops the W' terms and uses
    # I = j instead of j - q^2 (6 % less inertia). Measured: aMax 0.4 % (up) and 2.3 % (down, the
    # overshoot after the jump up is a transient), u1 at the jump within 0.0012 -> tolerances 2 % / 5 %
    # and 0.005
    p = P(kappa=1.0)
    av = PassageSummary(SimulateAveraged(p, 2400.0, u1Start=u1Start, rate=rate))
    fu = PassageSummary(SimulateFull(p, 2400.0, form="radial", u1Start=u1Start, rate=rate))
    assert fu["aMax"] == pytest.approx(av["aMax"], rel=tolA)
    assert fu["u1AtJump"] == pytest.approx(av["u1AtJump"], abs=0.005)
    # the up-passage escapes after the stationary fold (delayed bifurcation), never before
    if rate > 0:
        assert av["u1AtJump"] > JumpPoints(p, "nonIdeal")[0].controlParameter


@pytest.mark.slow
def test_ideal_passage_averaged_vs_full_radial():
    # ideal source, W ramp 0.9 -> 1.3 at nu = 0.00025: same quantities, same tolerances
    p = P(kappa=1.0, chi=math.inf)
    av = PassageSummary(SimulateAveraged(p, 1600.0, source="ideal", speedStart=0.9, rate=0.00025))
    fu = PassageSummary(SimulateFull(p, 1600.0, form="radial", source="ideal", speedStart=0.9, rate=0.00025))
    assert fu["aMax"] == pytest.approx(av["aMax"], rel=0.02)
    assert fu["OmegaAtMax"] == pytest.approx(av["OmegaAtMax"], abs=0.005)


def test_anisotropic_linear_full_vs_harmonic_solution():
    # C3 = mu3 = 0, w_y^2 = 1.2 (the seed's anisotropic support), constant speed: the full equations are
    # linear with the exact harmonic solution [X, Y] e^{iW tau}; started on it, the run must stay on it to
    # the integrator tolerance (rtol 1e-11) -> 1e-7 of the amplitude
    p = P(C3=0.0, mu3=0.0, kappa=1.0)
    W, wy2 = 1.05, 1.2
    A = np.array([[1.0 - W ** 2 + 1j * p.mu1 * W, 1j * p.j * W * W],
                  [-1j * p.j * W * W, wy2 - W ** 2 + 1j * p.mu1 * W]])
    X, Y = np.linalg.solve(A, p.q * W ** 2 * np.array([1.0, -1j]))
    init = [X.real, (1j * W * X).real, Y.real, (1j * W * Y).real]
    run = SimulateFull(p, 200.0, form="radial", source="ideal", speedStart=W, rate=0.0, omegaYSq=wy2,
                       initial=init, sampleStep=0.1, rtol=1e-11, atol=1e-13)
    xr = (X * np.exp(1j * W * run.tau)).real
    yr = (Y * np.exp(1j * W * run.tau)).real
    scale = max(abs(X), abs(Y))
    assert np.max(np.abs(run.x - xr)) < 1e-7 * scale
    assert np.max(np.abs(run.y - yr)) < 1e-7 * scale
