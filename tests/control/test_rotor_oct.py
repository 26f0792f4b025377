"""Periodic optimal damper schedules on the 4-DOF blower rotor (one current, a current per direction)."""

import itertools

import numpy as np
import pytest
import scipy.optimize

from exurotor.analysis.periodicresponse import PeriodicScheduleResponse
from exurotor.control.oct.rotor import PeriodicRotorOCT, RotorOctProblem, SchedulePhaseShift
from exurotor.studies.blower_mrf import ConventionModel, DamperInputs
from exurotor.units import RpmToRadPerS

OMEGA = RpmToRadPerS(6600.0)


@pytest.fixture(scope="module")
def blower():
    return ConventionModel("R2", "consistent")


def test_gradient_against_finite_differences(blower):
    # the costate gradient (1/T) int_k lam^T dS/dc_j x dt against central differences of the exact
    # cost (step 0.1 % of c_max: truncation ~1e-7 relative; measured 1e-8)
    pr = RotorOctProblem(blower.rotor, OMEGA, DamperInputs(blower, 2), 16)
    c = np.random.default_rng(3).uniform(0.0, 2000.0, (2, 16))
    J, g, _ = pr.Evaluate(c)
    for j, k in ((0, 2), (1, 9), (1, 15)):
        d = 2.0
        cp, cm = c.copy(), c.copy()
        cp[j, k] += d
        cm[j, k] -= d
        fd = (pr.Evaluate(cp, False)[0] - pr.Evaluate(cm, False)[0]) / (2 * d)
        assert g[j, k] == pytest.approx(fd, rel=1e-6)
    # the cost is the mean mechanical energy of the periodic state: same as the LTP reference (1e-12)
    assert J == pytest.approx(PeriodicScheduleResponse(blower.rotor, OMEGA, DamperInputs(blower, 2), c).meanEnergy,
                              rel=1e-12)


def test_two_current_schedule_against_brute_force(blower):
    # independent check: every bang-bang two-current schedule with 4 pieces per direction per
    # revolution (2^8 = 256), evaluated by the LTP reference, then Powell (no gradient) from the best
    # one inside [0, c_max]. The costate solver on the same 4-piece grid must not lose to it (1e-9),
    # and on a nested finer grid (16 pieces) it can only gain.
    inputs = DamperInputs(blower, 2)
    cm = blower.mrf.maxCoefficient

    def E(x):
        return PeriodicScheduleResponse(blower.rotor, OMEGA, inputs, np.clip(x, 0, cm).reshape(2, 4)).meanEnergy
    best = min((np.array(bits, dtype=float) * cm for bits in itertools.product((0, 1), repeat=8)), key=E)
    res = scipy.optimize.minimize(E, best, method="Powell", bounds=[(0.0, cm)] * 8,
                                  options={"xtol": 1e-3, "ftol": 1e-13})
    brute = min(E(best), res.fun)
    oct4 = PeriodicRotorOCT(blower.rotor, OMEGA, inputs, cm, nPieces=4)
    oct16 = PeriodicRotorOCT(blower.rotor, OMEGA, inputs, cm, nPieces=16)
    assert oct4.meanEnergy <= brute * (1 + 1e-9)
    assert oct16.meanEnergy <= oct4.meanEnergy * (1 + 1e-12)
    assert oct16.ratioVsPassive < 1.0                    # a current per direction beats the full damper
    assert oct16.pmpAgreement == 1.0


def test_one_current_is_a_special_case_of_two(blower):
    # one current for both directions is a feasible two-current schedule: the two-current optimum is
    # never worse (1e-12). Isotropic bearings and damper under the forward unbalance whirl: the y
    # schedule is the x schedule a quarter revolution later (a symmetry of the model, exact on a grid
    # of 16 pieces; the whirl direction itself is checked in Exudyn, tests/builders/test_blower_exudyn.py)
    cm = blower.mrf.maxCoefficient
    one = PeriodicRotorOCT(blower.rotor, OMEGA, DamperInputs(blower, 1), cm, nPieces=16)
    two = PeriodicRotorOCT(blower.rotor, OMEGA, DamperInputs(blower, 2), cm, nPieces=16)
    assert two.meanEnergy <= one.meanEnergy * (1 + 1e-12)
    assert np.allclose(np.roll(two.coefficients[0], 4), two.coefficients[1], rtol=0, atol=1e-6 * cm)
    assert SchedulePhaseShift(two.coefficients[0], two.coefficients[1]) == pytest.approx(90.0, abs=1e-9)


def test_bad_inputs(blower):
    from exurotor.errors import InputError
    with pytest.raises(InputError, match="speed"):
        PeriodicRotorOCT(blower.rotor, 0.0, DamperInputs(blower, 2), 2000.0)
    with pytest.raises(InputError, match="cMax"):
        PeriodicRotorOCT(blower.rotor, OMEGA, DamperInputs(blower, 2), -1.0)
    with pytest.raises(InputError, match="damperInputs"):
        PeriodicRotorOCT(blower.rotor, OMEGA, [np.ones(3)], 2000.0)
