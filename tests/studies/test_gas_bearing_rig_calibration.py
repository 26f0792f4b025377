"""Calibration helpers of the gas-bearing rig: the gain limits against a dense scan (second method)."""

import numpy as np
import pytest

from exurotor.control.pd import ClosedLoopModes, RotorStateSpace, StableRange
from exurotor.machines.gasbearingrig import LoadGasBearingRig
from exurotor.reynolds.grid import Grid
from exurotor.studies.gas_bearing_rig_calibration import GainLimits, PAPER_GAIN_LIMITS, _Misfit


@pytest.fixture(scope="module")
def coarseRig(tmp_path_factory):
    # a coarse film grid: the check compares two ways of finding the same limits on one model
    return LoadGasBearingRig(cacheDir=tmp_path_factory.mktemp("gbc"), grid=Grid(48, 16, 0.0))


def test_gain_limits_bisection_vs_dense_scan(coarseRig):
    lim = GainLimits(coarseRig, relTol=1e-5)
    A, B, C = RotorStateSpace(coarseRig.rotor, 0.0, coarseRig.InputMatrix(), coarseRig.OutputMatrix())
    for d, ax in (("horizontal", 0), ("vertical", 1)):
        lo, hi = lim[d]
        assert lo < 0 < hi
        kp = np.linspace(1.5 * lo, 1.5 * hi, 601)
        lam, _ = ClosedLoopModes(A, B, C, kp, 0.0, 1e4, axes=[ax])
        live = np.abs(lam) > 1e-9 * np.max(np.abs(lam), axis=-1, keepdims=True)
        stable = np.all(np.where(live, lam.real < 0, True), axis=-1)
        slo, shi = StableRange(kp, stable)
        step = kp[1] - kp[0]
        # the scan brackets each bisection end within one scan step
        assert abs(slo - lo) <= step and abs(shi - hi) <= step


def test_misfit_is_zero_only_at_the_paper_limits():
    assert _Misfit(PAPER_GAIN_LIMITS) == 0.0
    off = {d: (2 * lo, hi) for d, (lo, hi) in PAPER_GAIN_LIMITS.items()}
    assert _Misfit(off) == pytest.approx(np.log(2) / np.sqrt(2), rel=1e-12)
    # a limit not found (None) or of the wrong sign counts as a factor 1000
    assert _Misfit({d: (None, hi) for d, (lo, hi) in PAPER_GAIN_LIMITS.items()}) > 3
