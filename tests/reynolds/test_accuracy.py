"""Default Reynolds scheme and grid: accuracy against grid-converged solutions, oscillation check."""

import numpy as np
import pytest

from exurotor.reynolds.grid import Grid
from exurotor.reynolds.static import OscillationCount, SolveStatic
from exurotor.reynolds.validation import PlainBearing
from exurotor.studies.suites import reynolds_accuracy as ra


def _Solve(ld, eps, lam, **kw):
    b = PlainBearing(ld)
    s = SolveStatic(b, (0.0, -eps * b.clearance), bearingNumber=lam, **kw)
    return s.loadCapacityBar, s.attitudeAngle


@pytest.mark.parametrize("case", [(2.0, 0.8, 100.0), (0.5, 0.5, 30.0), (1.0, 0.2, 100.0)])
def test_default_within_requirement_and_hybrid_not(case):
    # the hardest corners of the requirement (0.5 % in load, 0.25 deg in attitude)
    wRef, aRef = ra.GRID_CONVERGED[case]
    w, a = _Solve(*case)
    assert abs(w / wRef - 1) < ra.LOAD_TOLERANCE and abs(a - aRef) < ra.ATTITUDE_TOLERANCE_DEG
    # the former default (hybrid upwinding) misses it on the same grid: the check can fail
    wh, ah = _Solve(*case, scheme="hybrid")
    assert abs(wh / wRef - 1) > ra.LOAD_TOLERANCE or abs(ah - aRef) > ra.ATTITUDE_TOLERANCE_DEG


def test_central_stays_monotone_far_beyond_the_requirement():
    # the compressible film convects P H, which stays smooth: even Lambda = 1e4 on a 16 x 6 grid at
    # eps = 0.9 gives no node-to-node wiggle (the check in scheme 'auto' is a safeguard)
    b = PlainBearing(1.0)
    s = SolveStatic(b, (0.0, -0.9 * b.clearance), bearingNumber=1e4, grid=Grid(16, 6, 0.0))
    assert OscillationCount(s.pressure) == 0


def test_smooth_field_has_no_oscillation():
    th = np.linspace(0, 2 * np.pi, 72, endpoint=False)
    assert OscillationCount(np.outer(np.ones(5), 1 + 0.5 * np.cos(th) + 0.2 * np.cos(4 * th))) == 0
    assert OscillationCount(np.ones((4, 36))) == 0


@pytest.mark.slow
def test_stored_reference_recomputed():
    # the stored grid-converged value is reproduced by its own procedure (Richardson, 192 x 64 / 384 x 128);
    # the table keeps 8 significant digits of the load (rounding up to 6e-9 relative) and the attitude
    # to 1e-6 deg (rounding up to 5e-7 deg)
    w, a = ra.GridConvergedReference(1.0, 0.5, 10.0)
    wRef, aRef = ra.GRID_CONVERGED[(1.0, 0.5, 10.0)]
    assert abs(w / wRef - 1) < 2e-8 and abs(a - aRef) < 1e-6
