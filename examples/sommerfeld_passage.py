"""Sommerfeld effect: a DC motor runs a hinged centrifuge rotor up through its resonance (Exudyn).

The Iskakov et al. 2022 rig (models/centrifuge.toml: rigid rotor on a lower spherical joint, cubic rubber
support at 0.33 m, gravity, unbalance as a centre-of-mass offset) is built with
CreateCentrifugeRotor (on CreateHingedRotor), a CubicSupport and a DCMotor whose voltage ramps slowly. Near the critical speed the whirl absorbs
the motor's extra power: the spin stays "captured" below the no-load speed U/c_e, then escapes
with a jump. Tilts are scaled by eps = 0.1 (ScaledCentrifugeModel, docs/centrifuge.md section 6)
so they stay below 0.13 rad. Headless, about 2 s.
"""

from dataclasses import replace

import numpy as np

from exurotor.analysis.averaging import JumpPoints
from exurotor.analysis.centrifuge import CentrifugeCriticalSpeeds, EquivalentParameters, StationaryStart, WhirlState
from exurotor.builders import NewSystem, SimulateTime
from exurotor.builders.centrifuge import CreateCentrifugeRotor
from exurotor.laws.dcmotor import Schedule
from exurotor.machines.centrifuge import LoadCentrifugeModel, ScaledCentrifugeModel

eps = 0.1
paperModel = LoadCentrifugeModel("centrifuge")
rig = replace(ScaledCentrifugeModel(paperModel, eps), supportForm="radial")   # radial: exact circular whirl
par, dim = EquivalentParameters(paperModel, eps, form="radial")  # dimensionless (averaged) parameters of this rig
p, ce = dim.timeScale, rig.backEmfConstant                 # tau = p t; no-load speed U / c_e
u1Start, nu, tauEnd = 0.9, 2.5e-4, 1600.0                  # slow ramp u1 = U / (c_e p) = 0.9 + nu tau
endTime = tauEnd / p
voltage = Schedule([0.0, endTime], [ce * p * u1Start, ce * p * (u1Start + nu * tauEnd)], name="voltage")

a, psi, W = StationaryStart(par, u1=u1Start)               # start on the stationary whirl at u1Start
x, vx, y, vy = WhirlState(a, psi, W)
SC, mbs = NewSystem()
items = CreateCentrifugeRotor(mbs, rig, speed=W * p, driveTorque=rig.Motor(voltage), isotropic=True,
                              initialTilt=[eps * x, eps * y], initialTiltRate=[eps * p * vx, eps * p * vy],
                              symbolic=True)
mbs.Assemble()
res = SimulateTime(mbs, endTime, stepSize=5e-4, solver="GeneralizedAlpha", progress=False)
wCrit = CentrifugeCriticalSpeeds(rig, isotropic=True)[1]
print(f"U {voltage.Value(0):.1f} -> {voltage.Value(endTime):.1f} V in {endTime:.1f} s; forward critical speed "
      f"{wCrit:.2f} rad/s; Exudyn {res.numberOfSteps} steps in {res.wallTime:.2f} s")

# spin speed averaged over one revolution (removes the whirl ripple), and the no-load speed U/c_e
t, angle, _ = items.Spin()
tu = np.linspace(0.0, endTime, 20001)
n = int(round(2 * np.pi / p / (tu[1] - tu[0])))
speed = np.convolve(np.interp(tu, t, np.gradient(angle, t)), np.ones(n) / n, mode="same")
noLoad = np.array([voltage.Value(s) for s in tu]) / ce
k = n + int(np.argmax(np.gradient(speed, tu)[n:-n]))      # the escape: fastest speed rise
before = np.searchsorted(tu, tu[k] - 1.0)                 # one second before it
lag = noLoad[before] - speed[before]
uJump = JumpPoints(par, "nonIdeal")[0]                    # averaged equations: fold where capture ends
assert uJump.direction == "up"
wFold = p * uJump.speed                                   # averaged speed at that fold (rad/s)
print(f"1 s before the escape: no-load {noLoad[before]:.2f} rad/s, rotor {speed[before]:.2f} rad/s (captured, "
      f"lag {lag:.2f} rad/s; averaged fold speed {wFold:.2f} rad/s)")
print(f"escape at U = {ce * noLoad[k]:.2f} V (u1 = {noLoad[k] / p:.4f}); averaged-equation jump u1 = "
      f"{uJump.controlParameter:.4f} ({ce * p * uJump.controlParameter:.2f} V); "
      f"end lag {noLoad[-n] - speed[-n]:.2f} rad/s")

# the motor alone would be far past resonance; the whirl holds the rotor back by > 2 rad/s, near the fold
assert noLoad[before] > wCrit and lag > 2.0, lag
assert abs(speed[before] / wFold - 1) < 0.03, speed[before] / wFold    # hardening support: fold above wCrit
# a slow passage leaves the fold late (the capture persists a little past it): 0 to +5 % in voltage
assert 1.0 < noLoad[k] / p / uJump.controlParameter < 1.05
