"""The controlled gas-bearing rig with the transient (nonlinear) film against its linear prediction.

The rig of the study gas_bearing_rig (Pierart & Santos), case D (Kp = -1.5e5 V/m), 0 rpm, in
Exudyn with the transient film at the gas bearing (:mod:`exurotor.studies.rig_transient`):

* small impulse (2e-3 N s at the disc, journal orbit about 2 % of the clearance), 0 and 4000 rpm:
  the damping ratio and frequency identified from the nonlinear run against the closed-loop
  eigenvalue of the rig's linear model on the same film grid; and at 0 rpm with the amplifier gain
  that gives the measured B of the paper (the actuator then matters: the linear side takes the
  film's active force B(w) at the mode frequency);
* large impulse (0.12 N s, journal swinging about one clearance from its equilibrium): the orbit
  stays inside the clearance (no stop at 0.9 of it) and its peak is compared with the linear
  Exudyn run of the same impulse.

Quick: film grid 36 x 12 (refined at the orifices); full: 72 x 24.
"""

import math

from ..base import ValidationCase

__all__ = ["TITLE", "ValidationCases", "DAMPING_TOLERANCE", "FREQUENCY_TOLERANCE", "LARGE_ORBIT_TOLERANCE",
           "SPIN_RPM", "SPIN_DAMPING_TOLERANCE", "RESPONSE_TOLERANCE"]

TITLE = "Controlled gas-bearing rig with the transient film: small impulse = linear prediction, large impulse bounded"

#: small impulse, identified vs eigenvalue damping ratio: the rig study's budget of the damped-sinusoid
#: fit (its identified-vs-predicted rows); the film's own errors (impedance 5e-4, trapezoidal frequency
#: shift (w h)^2/12 = 4e-6, rational fit 1e-3 of the linear side) are well inside it
DAMPING_TOLERANCE = 1e-2
#: small impulse, identified vs eigenvalue damped frequency: twice the rational fit's error of the linear film
FREQUENCY_TOLERANCE = 2e-3
#: large impulse, peak journal orbit nonlinear vs linear Exudyn run: the rig study's linear-film criterion
#: (film force departure 10 % at 0.2 C, its V&V row); beyond it the linear model would not be usable
LARGE_ORBIT_TOLERANCE = 0.1
#: spin speed (rpm) of the second small-impulse comparison (Table 1 of the paper: 0, 2000, 4000 rpm)
SPIN_RPM = 4000.0
#: with spin: the fit of two modes 4 % apart in the 45 ms record scatters by 1 % each way with its start
#: (measured on the linear Exudyn run alone: 0.3-0.6 %, on the transient run 0.7-1.2 %, 72 x 24)
SPIN_DAMPING_TOLERANCE = 2e-2
#: disc response of the small impulse, transient vs linear run, relative to the peak (no fit)
RESPONSE_TOLERANCE = 1e-2


def _SmallImpulseRows(ident, tag, fit="", dampingTolerance=DAMPING_TOLERANCE,
                      budget="1 %: the rig study's fit budget"):
    """Damping-ratio and frequency rows (vertical, horizontal) of an identified small-impulse run."""
    rows = []
    for d in ("vertical", "horizontal"):
        v = (ident or {}).get(d, {})
        rows.append(ValidationCase(
            f"rig case D, small impulse: damping ratio, transient film vs linear eigenvalue, {d}, {tag}",
            v.get("dampingRatio", math.nan), v.get("linearDampingRatio", math.nan), dampingTolerance,
            "second method", "-", "damped sinusoid + real exponential fitted after 15 ms to the Exudyn run with the "
                                  "transient film vs the closed-loop eigenvalue of the linear frequency-dependent film "
                                  f"(same grid, Reynolds actuator gain){fit}; {budget}"))
        rows.append(ValidationCase(
            f"rig case D, small impulse: damped frequency, transient film vs linear eigenvalue, {d}, {tag}",
            v.get("frequency_Hz", math.nan), v.get("linearFrequency_Hz", math.nan), FREQUENCY_TOLERANCE,
            "second method", "Hz", "same fit; 0.2 %: twice the rational-fit error of the linear film"))
    return rows


def ValidationCases(quick=False):
    """Rows: small-impulse damping and frequency (vertical, horizontal) at 0 and 4000 rpm and with the
    measured actuator gain, large-impulse peak orbit (0 rpm)."""
    from ..rig_transient import (CompareImpulses, IdentifyRun, LinearImpulse, LinearPrediction,
                                 LinearPredictionWithActuatorLag, LoadRigForFilm, MeasuredBAmplifierGain,
                                 ResponseDeviation, RigFilmGrid, SimulateRigTransient)
    rig = LoadRigForFilm(grid=RigFilmGrid(quick))
    c = CompareImpulses(rig)
    g = c["grid"]
    tag = f"{g.nTheta}x{g.nZ}"
    rows = _SmallImpulseRows(c["small"]["identified"], f"0 rpm, {tag}")
    rows.append(ValidationCase(
        f"rig case D, small impulse: disc response, transient film vs linear run, 0 rpm, {tag}",
        c["small"]["responseDeviation"], 0.0, RESPONSE_TOLERANCE, "second method", "-",
        "largest difference of x(t), y(t) over 60 ms / largest linear response (no fit); 1 %"))
    rig4 = LoadRigForFilm(grid=RigFilmGrid(quick), speedsRpm=[SPIN_RPM])
    run4 = SimulateRigTransient(rig4, speedRpm=SPIN_RPM)
    ident4 = None if run4.stopped else IdentifyRun(run4, LinearPrediction(rig4, speedRpm=SPIN_RPM), coupled=True)
    rows += _SmallImpulseRows(ident4, f"{SPIN_RPM:.0f} rpm, {tag}", "; two damped sinusoids (the modes couple with spin)",
                              SPIN_DAMPING_TOLERANCE, "2 %: two modes 4 % apart in a 45 ms record, the fit's start "
                                                      "(10/15/20 ms) moves the identified damping by up to 1 % each way")
    dev4 = ResponseDeviation(run4, LinearImpulse(rig4, speedRpm=SPIN_RPM))
    rows.append(ValidationCase(
        f"rig case D, small impulse: disc response, transient film vs linear run, {SPIN_RPM:.0f} rpm, {tag}", dev4, 0.0,
        RESPONSE_TOLERANCE, "second method", "-",
        "largest difference of x(t), y(t) over 60 ms / largest linear response (no fit); linear Exudyn run with the "
        "linear film connector; 1 %: a 1 % damping error gives about 0.3 %"))
    # the rig's actuator authority (Reynolds B_yy = the measured 11 N/V): the film's active-force lag matters
    rigB = LoadRigForFilm(grid=RigFilmGrid(quick), amplifierGain=MeasuredBAmplifierGain(rig))
    identB = IdentifyRun(SimulateRigTransient(rigB), LinearPredictionWithActuatorLag(rigB))
    rows += _SmallImpulseRows(identB, f"0 rpm, amplifier gain of the measured B, {tag}",
                              "; linear side with the film's active force B(w) at the mode frequency")
    large = c["large"]
    run = large["run"]
    note = (f"peak eccentricity ratio {run.peakEccentricityRatio:.3f} (equilibrium {run.eps[0]:.3f}), largest "
            f"piezo voltage {run.piezoPeak:.3g} V" + (", saturated" if run.saturated else "") +
            "; linear Exudyn run (linear film connector) as reference; 10 %: the rig study's linear-film criterion")
    if run.stopped:
        note = f"STOPPED: {run.message}; " + note
    rows.append(ValidationCase(
        f"rig case D, large impulse: peak journal orbit / C, transient film vs linear run, bounded, 0 rpm, {tag}",
        math.nan if run.stopped else run.peakOrbitRatio, large["linearPeakOrbitRatio"], LARGE_ORBIT_TOLERANCE,
        "second method", "-", note))
    return rows
