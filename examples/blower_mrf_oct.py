"""Blower rotor with an MRF damper in bearing housing 1, driven by the periodic OCT schedule (Exudyn).

The rigid overhung blower rotor (models/blower_R2.toml) at 6600 rpm, on its two rubber bearings, with
the MRF damper law as a third connector at bearing 1. The coil current follows the periodic
Pontryagin (OCT) switching schedule of the 1F modal oscillator (case B of docs/blower.md), locked to
the rotor angle: a pre-step user function reads the spin angle and sets the current; the MRF
connector reads it (zero-order hold over one step).

The script compares the bearing-1 vibration RMS of the scheduled damper with the passive damper
(full current all the time), each run started on the passive steady state, and checks the scheduled
run against the exact periodic steady state of the same linear time-periodic system.

Run:  .venv/bin/python examples/blower_mrf_oct.py      (headless, about 5 s)
"""

import math

import numpy as np

import exudyn as exu

from exurotor.analysis.response import HarmonicResponse
from exurotor.builders.controls import AddControlInput
from exurotor.builders.rigid import CreateRigidRotor
from exurotor.builders.simulate import SimulateTime
from exurotor.laws.linear import LinearBearingLaw
from exurotor.machines.blower import RPM, LoadBlowerModel
from exurotor.studies.blower_matrix import CompareControls
from exurotor.studies.blower_mrf import OctSchedule, PeriodicScheduleResponse

blower = LoadBlowerModel("R2")
speed = 6600.0 * RPM                      # rad/s; the unbalance forcing is synchronous
nSteps = 128                              # time steps per revolution = schedule resolution
period = 2.0 * math.pi / speed
h = period / nSteps

# 1) the OCT schedule from the SDOF of the 1F mode (matrix path), sampled on the rotor angle
caseB = CompareControls(blower, "B", nPieces=256, nPeriodsHistory=2)
schedule = OctSchedule(caseB, stepsPerPeriod=nSteps, maxCurrent=blower.mrf.maxCurrent)
currents = schedule["current"]            # A, one value per angle step
print(f"SDOF case B: rho = {caseB['rho']:.3f}, E_OCT/E_passive = {caseB['octVsPassive']:.4f}, "
      f"schedule duty = {schedule['duty']:.3f}")

# 2) start on the passive steady state (c_MR = c_max): harmonic solution of the matrix path
cmax = blower.mrf.maxCoefficient
Q = HarmonicResponse(blower.rotor, speed, blower.rotor.UnbalanceForce(speed), speed,
                     extraDamping=blower.MrfDampingMatrix(cmax))
q0, v0 = Q.real.tolist(), (1j * speed * Q).real.tolist()
z1 = blower.rotor.bearings[0].axialPosition


def BearingRms(scheduled, nRev=12, window=6):
    """Build the Exudyn model, run nRev revolutions and return the bearing-1 radial RMS of the last window."""
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    bearings = [(b.axialPosition, LinearBearingLaw.FromBearing(b, speed)) for b in blower.rotor.bearings]
    bearings.append((blower.mrfPosition, blower.mrf, "mrfCurrent"))      # MRF connector reads mbs.variables
    items = CreateRigidRotor(mbs, rotorModel=blower.rotor, bearings=bearings, speed=speed,
                             initialDisplacement=q0, initialVelocity=v0, sensorPositions=[z1])
    mbs.Assemble()
    iSpin = mbs.GetNodeODE2Index(items.node) + 5                       # third Rxyz angle = spin

    def UFcurrent(mbs, t):
        theta = mbs.systemData.GetODE2Coordinates()[iSpin] + 0.5 * speed * h   # step midpoint
        k = int(nSteps * (theta % (2.0 * math.pi)) / (2.0 * math.pi)) % nSteps
        return float(currents[k]) if scheduled else blower.mrf.maxCurrent

    AddControlInput(mbs, "mrfCurrent", UFcurrent)
    SimulateTime(mbs, nRev * period, stepSize=h, solver="RK44", progress=False)
    t, x, y = items.Displacement(z1)
    sel = t > (nRev - window) * period + 0.5 * h
    return math.sqrt(np.mean(x[sel] ** 2 + y[sel] ** 2))


rmsPassive = BearingRms(scheduled=False)
rmsOct = BearingRms(scheduled=True, nRev=600, window=50)   # 5.5 s: the slow 1B transient decays
ratio = rmsOct / rmsPassive
print(f"bearing-1 RMS: passive {rmsPassive * 1e6:.5f} um, OCT schedule {rmsOct * 1e6:.5f} um, "
      f"ratio {ratio:.5f}")

# 3) second method: exact periodic steady states of the same schedule (matrix exponentials)
ltpOct = PeriodicScheduleResponse(blower, speed, schedule["coefficient"])["rms"][0]
ltpPassive = PeriodicScheduleResponse(blower, speed, np.full(nSteps, cmax))["rms"][0]
print(f"LTP reference ratio {ltpOct / ltpPassive:.5f}")
# the OCT run starts on the passive orbit; what is left of the slow 1B transient after 5.5 s is < 1e-3
assert abs(ratio / (ltpOct / ltpPassive) - 1.0) < 1e-3, (ratio, ltpOct / ltpPassive)
assert abs(rmsPassive / ltpPassive - 1.0) < 1e-5
