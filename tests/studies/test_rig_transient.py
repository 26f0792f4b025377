"""The controlled gas-bearing rig with the transient film (exurotor.studies.rig_transient)."""

import numpy as np
import pytest

from exurotor.errors import InputError
from exurotor.studies import rig_transient as rt
from exurotor.studies.gas_bearing_rig import CASES, PIEZO_LIMIT_V


@pytest.fixture(scope="module")
def rig():
    return rt.LoadRigForFilm()


def test_controlled_film_holds_the_step_gaps_through_its_commit(rig):
    """The trial step sets the gaps of the step; its commit uses them even after the next voltages were set."""
    from exurotor.reynolds.transient import TransientFilm
    x0 = np.asarray(rig.table.positions[0])
    cf = rt.ControlledFilm(TransientFilm(rig.bearing, grid=rig.grid))
    ref = TransientFilm(rig.bearing, grid=rig.grid)
    cf.Start(x0, 0.0)
    ref.Start(x0, 0.0)
    u = [30.0, -20.0]
    gaps = rig.bearing.InjectorGaps(u)
    # the bearing file's actuator: 0.15 um of pin gap per piezo volt, injector 1 (90 deg) closes with +u_y
    assert gaps[1] - rig.bearing.injectors[1].gap == pytest.approx(rig.bearing.gapPerInput * 20.0)
    cf.SetInputs(u)
    cf.Advance(1e-5, x0, (0.0, 0.0), 0.0, commit=False)
    cf.SetInputs([0.0, 0.0])                  # the controller's next step, before the commit
    f = cf.Advance(1e-5, x0, (0.0, 0.0), 0.0, commit=True)
    fr = ref.Advance(1e-5, x0, (0.0, 0.0), 0.0, gaps=gaps)
    # same step to the Newton tolerance (1e-6 of P; the trial left another start iterate)
    assert np.allclose(f, fr, rtol=0.0, atol=1e-5 * np.linalg.norm(fr))
    f0 = TransientFilm(rig.bearing, grid=rig.grid).Start(x0, 0.0)
    assert np.max(np.abs(f - f0)) > 1e-3       # the inputs did move the force


def test_bad_input_is_refused_before_work(rig):
    with pytest.raises(InputError, match="stepSize"):
        rt.SimulateRigTransient(rig, stepSize=-1e-5)
    with pytest.raises(InputError, match="impulse"):
        rt.SimulateRigTransient(rig, impulse=float("nan"))


def test_measured_b_gain_gives_the_measured_vertical_gain(rig):
    g = rt.MeasuredBAmplifierGain(rig)
    r2 = rt.LoadRigForFilm(amplifierGain=g)
    assert r2.reynoldsB[1, 1] == pytest.approx(rig.measuredB[1], rel=1e-9)
    assert 20.0 < g < 80.0          # the Reynolds actuator is 40-50x weaker per volt than the measured B


def test_short_run_starts_at_the_film_equilibrium_and_moves_with_the_impulse(rig):
    """2 ms of the rig: the static load is carried by the film at the start (the journal stays at the
    equilibrium without impulse) and the impulse moves the disc in +x, +y first."""
    still = rt.SimulateRigTransient(rig, impulse=0.0, endTime=2e-3)
    assert still.peakOrbitRatio < 1e-3
    run = rt.SimulateRigTransient(rig, impulse=2e-3, endTime=2e-3)
    assert not run.stopped and np.all(np.isfinite(run.y))
    assert run.x[np.argmax(np.abs(run.x))] > 0 and run.y[np.argmax(np.abs(run.y))] > 0
    assert run.eps[0] == pytest.approx(np.hypot(*rig.table.positions[0]) / rig.bearing.clearance, rel=1e-9)
    # the PD law u = Kp e, e = r - y_s (r = 0), sampled at each step start (zero-order hold), Kd = 0
    n = run.uy.size
    assert np.allclose(run.uy, -CASES["D"] * run.y[:n], rtol=1e-12, atol=0.0)
    assert np.allclose(run.ux, -CASES["D"] * run.x[:n], rtol=1e-12, atol=0.0)
    assert run.piezoPeak == pytest.approx(rig.amplifierGain * max(np.abs(run.ux).max(), np.abs(run.uy).max()))


def test_stop_at_the_clearance_fraction_is_reported_not_raised(rig):
    run = rt.SimulateRigTransient(rig, impulse=rt.LARGE_IMPULSE, endTime=5e-3, stopFraction=0.5)
    assert run.stopped and "stopFraction" in run.message
    assert run.eps[-1] >= 0.5 > run.eps[-2]
    assert np.all(np.isfinite(run.y))


@pytest.mark.slow
def test_small_impulse_matches_the_linear_prediction_and_large_one_is_bounded(rig):
    """Second method: the closed-loop eigenvalue of the linear frequency-dependent film (damping 1 %,
    frequency 0.2 %); a flipped actuator sign would move the damping by ~8 % (case D vs -D)."""
    from exurotor.studies.suites.rig_transient import ValidationCases
    rows = ValidationCases(quick=True)
    assert len(rows) == 15
    failed = [(r.name, r.computed, r.reference) for r in rows if not r.passed]
    assert not failed, failed
    flipped = rt.LinearPrediction(rig, -CASES["D"])
    right = rt.LinearPrediction(rig, CASES["D"])
    assert abs(flipped.vertical / right.vertical - 1.0) > 4 * 1e-2


@pytest.mark.slow
def test_saturated_actuator_with_the_measured_b(rig):
    """With the amplifier gain of the measured B the large impulse saturates the piezo at its limit."""
    r2 = rt.LoadRigForFilm(amplifierGain=rt.MeasuredBAmplifierGain(rig))
    run = rt.SimulateRigTransient(r2, impulse=rt.LARGE_IMPULSE, endTime=0.01)
    assert run.saturated and run.piezoPeak == pytest.approx(PIEZO_LIMIT_V)
    assert np.max(np.abs(np.concatenate([run.ux, run.uy]))) <= PIEZO_LIMIT_V / r2.amplifierGain * (1 + 1e-12)


@pytest.mark.slow
def test_study_summary_keys_and_figure(tmp_path):
    """The gas_bearing_transient study's rig step: keys and figure; small-impulse keys agree with the
    linear eigenvalue (as the V&V rows), the large orbit stays inside the clearance."""
    from exurotor.studies import gas_bearing_transient as study
    keys, comp = study._RigImpulses(True)
    assert (tmp_path / rt.FigureImpulses(tmp_path, comp)).is_file()
    for d in ("vertical", "horizontal"):
        assert keys[f"rig.smallImpulse.{d}.dampingRatio"] == pytest.approx(
            keys[f"rig.smallImpulse.{d}.linearDampingRatio"], rel=1e-2)
    assert not keys["rig.largeImpulse.stopped"]
    assert keys["rig.smallImpulse.peakOrbitRatio"] < 0.05 < 0.5 < keys["rig.largeImpulse.peakOrbitRatio"]
    assert keys["rig.largeImpulse.peakEccentricityRatio"] < 0.9


def test_actuator_lag_prediction_reduces_to_the_static_gain_without_lag(rig):
    """With B(w) = B(0) at every frequency the lag prediction is the study's linear prediction; with the
    film's B(w) (pressure lagging the gap) the modes move, more with the measured-B amplifier gain."""
    from dataclasses import replace
    flat = np.broadcast_to(rig.table.activeForce[:, :1], rig.table.activeForce.shape).copy()
    noLag = replace(rig, table=replace(rig.table, activeForce=flat))
    a, b = rt.LinearPredictionWithActuatorLag(noLag), rt.LinearPrediction(rig)
    for d in ("vertical", "horizontal"):
        assert a.eigenvalues[d] == pytest.approx(b.eigenvalues[d], rel=1e-8)   # eigen-solver round-off
    strong = rt.LoadRigForFilm(amplifierGain=rt.MeasuredBAmplifierGain(rig))
    lag, static = rt.LinearPredictionWithActuatorLag(strong), rt.LinearPrediction(strong)
    # the lag raises the frequency of both modes (measured: +0.4 % vertical, +1.1 % horizontal on 36 x 12)
    assert lag.eigenvalues["vertical"].imag > static.eigenvalues["vertical"].imag * 1.002
    assert lag.eigenvalues["horizontal"].imag > static.eigenvalues["horizontal"].imag * 1.005
