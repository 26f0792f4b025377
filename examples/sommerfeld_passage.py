"""Sommerfeld effect: a DC motor runs a hinged centrifuge rotor up through its resonance (Exudyn).

The rotor of seed 001 (rigid body on a lower spherical joint, cubic rubber support at 0.33 m,
gravity, unbalance as a centre-of-mass offset) is driven by a DC motor whose voltage ramps up
slowly. Near the critical speed the whirl absorbs the motor's extra power: the spin speed stays
"captured" below the motor's no-load speed U/c_e while the voltage keeps rising, then escapes with
a jump in speed and a drop in amplitude. The rig is the seed's with the eccentricity scaled to
1.93 mm so that the tilts stay below 0.13 rad (docs/centrifuge.md, section 6).

Run: .venv/bin/python examples/sommerfeld_passage.py   (headless, about 2 s)
"""

import exudyn as exu
import numpy as np

from exurotor.analysis.centrifuge import CriticalSpeeds
from exurotor.builders.simulate import SimulateTime
from exurotor.machines.centrifuge import LoadCentrifugeModel
from exurotor.studies.centrifuge_mbs import CreateCentrifugeMbs

SC = exu.SystemContainer()
mbs = SC.AddSystem()

model = LoadCentrifugeModel("centrifuge")
nu, tauEnd = 2.5e-4, 1600.0          # dimensionless voltage ramp u1 = 0.9 + nu tau (the paper's rate)
cm = CreateCentrifugeMbs(mbs, model, scale=0.1, source="nonIdeal", u1Start=0.9, rate=nu, tauEnd=tauEnd,
                         form="radial")
p, endTime = cm.timeScale, tauEnd / cm.timeScale
ce = cm.model.backEmfConstant
print(f"voltage {cm.motor.Voltage(0.0):.1f} -> {cm.motor.Voltage(endTime):.1f} V over {endTime:.1f} s; "
      f"forward critical speed {CriticalSpeeds(cm.model, isotropic=True)[1]:.2f} rad/s")

result = SimulateTime(mbs, endTime, stepSize=5e-4, solver="GeneralizedAlpha", progress=False)
print(f"Exudyn: {result.numberOfSteps} steps in {result.wallTime:.2f} s")

# spin speed averaged over one revolution, and the motor's no-load speed U(t)/c_e
t, angle, omega = cm.items.Spin()
tu = np.linspace(0.0, endTime, 20001)
speed = np.interp(tu, t, np.gradient(angle, t))
n = int(round(2 * np.pi / p / (tu[1] - tu[0])))
speed = np.convolve(speed, np.ones(n) / n, mode="same")
noLoad = np.array([cm.motor.Voltage(x) for x in tu]) / ce
ts, xs, ys = cm.items.Displacement(model.supportHeight)
radius = np.interp(tu, ts, np.hypot(xs, ys))

inner = slice(n, -n)                              # skip the filter's edges
k = n + int(np.argmax(np.gradient(speed, tu)[inner]))   # the escape: fastest speed rise
before = np.searchsorted(tu, tu[k] - 1.0)               # one second before the escape
print(f"one second before the escape: U = {ce * noLoad[before]:.2f} V, no-load speed {noLoad[before]:.2f} rad/s, "
      f"rotor {speed[before]:.2f} rad/s (captured, lag {noLoad[before] - speed[before]:.2f} rad/s), "
      f"support deflection {1e3 * radius[before]:.1f} mm")
print(f"escape at U = {ce * noLoad[k]:.2f} V; at the end: lag {noLoad[-n] - speed[-n]:.2f} rad/s, deflection "
      f"{1e3 * radius[-n]:.1f} mm")

lag = noLoad[before] - speed[before]
assert lag > 2.0, lag                                   # the whirl holds the motor back by > 2 rad/s
assert 1.15 < noLoad[k] / p < 1.20, noLoad[k] / p       # escape at u1 = 1.173 (dimensionless full equations)
