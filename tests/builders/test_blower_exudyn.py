"""Seed 000 in Exudyn: the blower rigid-rotor model with the MRF connector against the matrix path."""

import dataclasses
import math

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg

from exurotor.analysis.response import HarmonicResponse
from exurotor.errors import InputError
from exurotor.machines.blower import RPM, LoadBlowerModel
from exurotor.model.components import LinearBearing
from exurotor.model.rigidrotor import RigidRotorModel, StationMatrix
from exurotor.studies.blower_matrix import BlowerCampbell
from exurotor.analysis.periodicresponse import PeriodicScheduleResponse
from exurotor.builders.schedulerun import ExudynScheduleRun
from exurotor.studies.blower_mrf import (ConventionModel, DamperInputs, ExudynCampbellCheck, OctSchedule,
                                         RotorOctSchedules, ScheduleComparison)

OMEGA_B = 6600.0 * RPM


@pytest.fixture(scope="module")
def r2():
    return LoadBlowerModel("R2")


def _Eigs(b, speed, c):
    """Matrix-path eigenvalues (Im > 0, by frequency), written out here independently of the study."""
    m = b.rotor.Matrices(speed).Dense()
    T = StationMatrix(b.rotor.Arm(b.mrfPosition))
    C = m.C + c * T.T @ T + speed * m.G
    A = np.block([[np.zeros((4, 4)), np.eye(4)], [-np.linalg.solve(m.M, m.K), -np.linalg.solve(m.M, C)]])
    lam = scipy.linalg.eigvals(A)
    lam = lam[lam.imag > 0]
    return lam[np.argsort(lam.imag)]


@pytest.mark.parametrize("c", [0.0, 2000.0])
def test_exudyn_campbell_vs_matrix_campbell(r2, c):
    # Exudyn's linearisation of the Rxyz body + connector user functions is exact for linear laws:
    # measured <= 3e-15; 1e-10 leaves room for its finite-difference Jacobian of the user functions
    rpm = [0.0, 1000.0, 3080.0, 6600.0, 7200.0]
    ex = ExudynCampbellCheck(r2, rpm, mrfCoefficient=c)
    camp = BlowerCampbell(r2, rpm, mrfCoefficient=c)
    for k, lam in enumerate(ex.exudyn):
        f = np.sort(lam.imag / (2 * math.pi))
        d = -lam[np.argsort(lam.imag)].real
        order = np.argsort(camp["frequencyHz"][:, k])
        assert np.max(np.abs(f - camp["frequencyHz"][order, k]) / f) < 1e-10
        assert np.max(np.abs(d - camp["delta"][order, k]) / d) < 1e-10
    assert ex.maxRelError < 1e-10


def test_exudyn_eigenvalues_anisotropic_cross_coupled(r2):
    # anisotropic bearings with cross terms and the MRF at an intermediate current (1.2 A -> 1200 N s/m)
    bearings = [LinearBearing(axialPosition=-0.0837, kxx=4.0e5, kyy=6.0e5, kxy=5e4, kyx=-8e4, cxx=300.0, cyy=450.0,
                              cxy=30.0),
                LinearBearing(axialPosition=-0.3587, kxx=3.5e5, kyy=5.0e5, cxx=250.0, cyy=350.0)]
    r = r2.rotor
    rot = RigidRotorModel(r.mass, r.polarInertia, r.diametralInertia, bearings, centerOfMass=0.0)
    b = dataclasses.replace(r2, rotor=rot, mrfPosition=-0.0837)
    rpm = [0.0, 2500.0, 7200.0]
    ex = ExudynCampbellCheck(b, rpm, mrfCoefficient=1200.0)
    for k, s in enumerate(rpm):
        ref = _Eigs(b, s * RPM, 1200.0)
        got = np.asarray(ex.exudyn[k])
        got = got[np.argsort(got.imag)]
        assert got.shape == ref.shape == (4,)
        # same linear model two ways: round-off (measured ~1e-15)
        assert np.max(np.abs(got - ref) / np.abs(ref)) < 1e-10


@pytest.mark.parametrize("convention", ["consistent", "paper"])
def test_exudyn_passive_steady_state_vs_harmonic(r2, convention):
    # passive c_max: the Exudyn run started on the harmonic orbit stays on it. 'consistent' puts the
    # unbalance at the impeller station (COM offset plus products of inertia), 'paper' at the mass centre.
    b = ConventionModel(r2, convention)
    cmax = b.mrf.maxCoefficient
    Q = HarmonicResponse(b.rotor, OMEGA_B, b.rotor.UnbalanceForce(OMEGA_B), OMEGA_B,
                         extraDamping=b.MrfDampingMatrix(cmax))
    s0 = np.concatenate([Q.real, (1j * OMEGA_B * Q).real])
    run = ExudynScheduleRun(b.rotor, b.mrf, b.mrfPosition, OMEGA_B, cmax, nPeriods=6, windowPeriods=3, initialState=s0)
    X = StationMatrix(b.rotor.Arm(b.rotor.bearings[0].axialPosition)) @ Q
    t = run.time
    ex = run.x1 - (X[0] * np.exp(1j * OMEGA_B * t)).real
    ey = run.y1 - (X[1] * np.exp(1j * OMEGA_B * t)).real
    # RK44 with 128 steps per revolution (Omega h = 0.05): O(h^4) error, measured 2e-7 of |X|
    assert np.max(np.hypot(ex, ey)) / abs(X[0]) < 1e-5
    rmsRef = math.sqrt(0.5 * (abs(X[0]) ** 2 + abs(X[1]) ** 2))
    assert run.rms[0] == pytest.approx(rmsRef, rel=1e-5)


def test_symbolic_and_python_laws_give_the_same_scheduled_run(r2):
    # the MRF law's symbolic form reads the current through a named symbolic variable set in the same
    # pre-step as the Python form's mbs.variables entry: identical runs up to round-off (1e-10)
    b = ConventionModel(r2, "paper")
    c = np.where(np.arange(64) % 16 < 8, b.mrf.maxCoefficient, 0.0)     # 4 switches per revolution
    for c in (c, np.stack([c, np.roll(c, 5)])):                          # one current, then two
        py = ExudynScheduleRun(b.rotor, b.mrf, b.mrfPosition, OMEGA_B, c, nPeriods=3, windowPeriods=2)
        sy = ExudynScheduleRun(b.rotor, b.mrf, b.mrfPosition, OMEGA_B, c, nPeriods=3, windowPeriods=2, symbolic=True)
        assert sy.scheduleIndexError == 0
        assert np.max(np.abs(sy.x1 - py.x1)) < 1e-10 * np.max(np.abs(py.x1))
        assert np.max(np.abs(sy.y1 - py.y1)) < 1e-10 * np.max(np.abs(py.y1))


def test_ltp_constant_coefficient_equals_harmonic_solution(r2):
    # a constant schedule in the LTP reference is the harmonic solution (exact exponentials vs solve)
    b = ConventionModel(r2, "consistent")
    for c in (0.0, 750.0):
        ltp = PeriodicScheduleResponse(b.rotor, OMEGA_B, DamperInputs(b, 1), np.full(16, c))
        Q = HarmonicResponse(b.rotor, OMEGA_B, b.rotor.UnbalanceForce(OMEGA_B), OMEGA_B,
                             extraDamping=b.MrfDampingMatrix(c))
        assert np.max(np.abs(ltp.initialState[:4] - Q.real)) < 1e-9 * np.max(np.abs(Q))
        for i, z in enumerate(ltp.stations):
            X = StationMatrix(b.rotor.Arm(z)) @ Q
            assert ltp.rms[i] == pytest.approx(math.sqrt(0.5 * np.sum(np.abs(X) ** 2)), rel=1e-9)
        # mean energy of the harmonic state: 1/4 (Q^H K Q + Omega^2 Q^H M Q) (1e-9)
        m = b.rotor.Matrices(OMEGA_B).Dense()
        Eref = 0.25 * float(np.real(Q.conj() @ m.K @ Q + OMEGA_B ** 2 * Q.conj() @ m.M @ Q))
        assert ltp.meanEnergy == pytest.approx(Eref, rel=1e-9)


def test_ltp_orbit_against_solve_ivp(r2):
    # the periodic orbit of the OCT schedule, integrated independently with solve_ivp (piece by piece,
    # rtol 1e-11) over one revolution, closes on itself (1e-7 of the state norm)
    b = ConventionModel(r2, "consistent")
    sch = OctSchedule(_CaseB(b), stepsPerPeriod=32)
    ltp = PeriodicScheduleResponse(b.rotor, OMEGA_B, DamperInputs(b, 1), sch.coefficient)
    m = b.rotor.Matrices(OMEGA_B).Dense()
    F = b.rotor.UnbalanceForce(OMEGA_B)
    T1 = b.mrfStation
    Minv = np.linalg.inv(m.M)
    h = 2 * math.pi / OMEGA_B / 32
    s = ltp.initialState.copy()
    for k, c in enumerate(sch.coefficient):
        D = m.C + OMEGA_B * m.G + c * T1.T @ T1

        def Rhs(t, y, D=D):
            f = (F * np.exp(1j * OMEGA_B * t)).real
            return np.concatenate([y[4:], Minv @ (f - m.K @ y[:4] - D @ y[4:])])
        s = scipy.integrate.solve_ivp(Rhs, (k * h, (k + 1) * h), s, method="DOP853", rtol=1e-11,
                                      atol=1e-16).y[:, -1]
    assert np.linalg.norm(s - ltp.initialState) < 1e-7 * np.linalg.norm(ltp.initialState)


_CASE = {}


def _CaseB(b):
    from exurotor.studies.blower_matrix import CompareControls
    key = (b.mrfPosition, b.rotor.unbalancePosition)
    if key not in _CASE:
        _CASE[key] = CompareControls(b, "B", nPieces=128, nPeriodsHistory=2)
    return _CASE[key]


@pytest.mark.parametrize("convention", ["consistent", "paper"])
def test_oct_schedule_in_exudyn_vs_ltp(r2, convention):
    # The OCT schedule of the case-B SDOF, locked to the rotor angle in Exudyn, against the LTP periodic
    # steady state of the same schedule (second method). The ordering OCT vs passive is whatever the
    # physics gives; the two methods must agree on the ratios (1e-5; measured ~2e-9) and on its sign.
    b = ConventionModel(r2, convention)
    cmp = ScheduleComparison(b, convention, caseB=_CaseB(b), stepsPerPeriod=128, nPeriods=6, windowPeriods=3,
                             octPieces=16)
    for law in ("none", "passive", "oneCurrent", "twoCurrents"):
        run = cmp.runs[law]
        assert run.exudyn.scheduleIndexError == 0        # the angle lookup hit every step in order
        for i in range(2):
            assert run.exudyn.rms[i] == pytest.approx(run.ltp.rms[i], rel=1e-5)
        # energy from step-end samples of the velocity, which has a kink at each switch of the damper:
        # the rectangle rule is O(h^2) there (measured up to 1.2e-5)
        assert run.exudyn.meanEnergy == pytest.approx(run.ltp.meanEnergy, rel=1e-4)
    for law, ref in (("oneCurrent", "passive"), ("oneCurrent", "none"), ("twoCurrents", "passive"),
                     ("passive", "none")):
        for q, tol in (("rms", 1e-5), ("energy", 1e-4)):
            e, l = cmp.Ratio(law, ref, q), cmp.Ratio(law, ref, q, source="ltp")
            assert e == pytest.approx(l, rel=tol)
            assert np.sign(e - 1.0) == np.sign(l - 1.0)
    # passive (constant c_max) is never worse than no damper in either method for this forcing
    assert cmp.Ratio("passive", "none", source="ltp") < 1.0


def test_isotropic_rotor_rms_does_not_depend_on_schedule_phase(r2):
    # isotropic bearings and damper: rotating the unbalance by alpha rotates the periodic solution by
    # alpha, so a cyclic shift of the schedule leaves every bearing RMS unchanged (symmetry; 1e-10)
    b = ConventionModel(r2, "consistent")
    c = OctSchedule(_CaseB(b), stepsPerPeriod=64).coefficient
    ref = PeriodicScheduleResponse(b.rotor, OMEGA_B, DamperInputs(b, 1), c).rms
    for shift in (5, 16, 41):
        got = PeriodicScheduleResponse(b.rotor, OMEGA_B, DamperInputs(b, 1), np.roll(c, shift)).rms
        assert np.allclose(got, ref, rtol=1e-10, atol=0)


def test_schedule_mapping_to_rotor_angle(r2):
    # the 256-piece OCT solution sampled at 256 angle steps reproduces the pieces shifted by the force
    # phase phi (exact index arithmetic), and the coefficients are c_MR,max times w/wMax
    b = ConventionModel(r2, "consistent")
    cb = _CaseB(b)
    sch = OctSchedule(cb, stepsPerPeriod=256)
    frac = sch.octFraction
    shift = sch.forcePhase / (2 * math.pi) * 256
    k = np.floor(np.mod(np.arange(256) + 0.5 - shift, 256)).astype(int) % 256
    assert np.array_equal(sch.fraction, frac[k])
    assert np.allclose(sch.coefficient, sch.fraction * b.mrf.maxCoefficient, rtol=0, atol=1e-12)
    assert abs(sch.duty - frac.mean()) < 1e-12     # a cyclic shift keeps the duty


def test_bad_inputs(r2):
    with pytest.raises(InputError, match="schedules"):
        PeriodicScheduleResponse(r2.rotor, OMEGA_B, DamperInputs(r2, 1), [100.0, -1.0])
    with pytest.raises(InputError, match="speed"):
        PeriodicScheduleResponse(r2.rotor, 0.0, DamperInputs(r2, 1), [100.0])
    with pytest.raises(InputError, match="schedules"):
        PeriodicScheduleResponse(r2.rotor, OMEGA_B, DamperInputs(r2, 2), np.ones((3, 4)))
    with pytest.raises(InputError, match="nPeriods"):
        ExudynScheduleRun(r2.rotor, r2.mrf, r2.mrfPosition, OMEGA_B, 100.0, nPeriods=0)
    with pytest.raises(InputError, match="coefficients"):
        ExudynScheduleRun(r2.rotor, r2.mrf, r2.mrfPosition, OMEGA_B, np.ones((3, 8)), nPeriods=1)
    with pytest.raises(InputError, match="coefficient"):
        ExudynCampbellCheck(r2, [0.0], mrfCoefficient=5000.0)      # beyond c_MR,max of the law
    with pytest.raises(InputError, match="convention"):
        ConventionModel(r2, "sideways")


class _FlippedGyroscopics:
    """The rotor with the gyroscopic matrix of the opposite sign (a model error to be detected)."""

    def __init__(self, rotor):
        self._rotor = rotor

    def __getattr__(self, name):
        return getattr(self._rotor, name)

    def Matrices(self, speed):
        m = self._rotor.Matrices(speed).Dense()
        return dataclasses.replace(m, G=-m.G)


def test_two_current_run_fails_with_wrong_whirl_or_gyroscopic_sign(r2):
    # Exudyn's rigid body carries its own gyroscopics and its own spin sense; the matrix path writes
    # G and the unbalance whirl by hand. The two-current OCT schedule (phase-locked to the rotor angle)
    # run in Exudyn must match the exact periodic solution of the matrix model (measured 2e-7), and
    # must NOT match the same model with the gyroscopic sign flipped or with the unbalance whirling the
    # other way (the y schedule then meets the whirl a half switching period late): both change the
    # bearing-1 RMS and the energy by far more than the tolerance, so the test fails for either error.
    b = ConventionModel(r2, "consistent")
    cmax = b.mrf.maxCoefficient
    c = np.repeat(RotorOctSchedules(b, OMEGA_B, nPieces=16).twoCurrents.coefficients, 8, axis=1)
    inputs = DamperInputs(b, 2)
    ltp = PeriodicScheduleResponse(b.rotor, OMEGA_B, inputs, c)
    ex = ExudynScheduleRun(b.rotor, b.mrf, b.mrfPosition, OMEGA_B, c, nPeriods=6, windowPeriods=3,
                           initialState=ltp.initialState)
    tol = 1e-4        # RK44 at Omega h = 0.05: O(h^4) ~ 1e-7 in RMS; energy from step-end samples ~1e-5
    assert ex.rms[0] == pytest.approx(ltp.rms[0], rel=tol / 10)
    assert ex.meanEnergy == pytest.approx(ltp.meanEnergy, rel=tol)
    flipped = PeriodicScheduleResponse(_FlippedGyroscopics(b.rotor), OMEGA_B, inputs, c)
    F = b.rotor.UnbalanceForce(OMEGA_B)
    backward = PeriodicScheduleResponse(b.rotor, OMEGA_B, inputs, c, force=F * np.array([1.0, -1.0, -1.0, 1.0]))
    passive = PeriodicScheduleResponse(b.rotor, OMEGA_B, inputs, np.full((2, 128), cmax))
    for wrong in (flipped, backward):
        assert abs(wrong.rms[0] / ex.rms[0] - 1.0) > 100 * tol / 10
        assert abs(wrong.meanEnergy / ex.meanEnergy - 1.0) > 10 * tol
    assert ex.meanEnergy < passive.meanEnergy     # the two-current optimum beats the full damper
