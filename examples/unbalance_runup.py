"""Run-up of a flexible rotor through its first critical speed (ideal drive, Exudyn).

The 17-element benchmark rotor is spun up linearly from 0 to 6000 rpm in 4 s with a prescribed
speed (ideal source). The disc's vibration envelope peaks near the first forward critical speed that
the Campbell diagram predicts.
"""

import math
from pathlib import Path

import exudyn as exu
import numpy as np

from exurotor.analysis.campbell import Campbell
from exurotor.analysis.criticalspeeds import CriticalSpeeds
from exurotor.builders.flexible import CreateFlexibleRotor
from exurotor.builders.simulate import SimulateTime
from exurotor.laws.dcmotor import IdealSource
from exurotor.model.modelio import LoadRotorModel
from exurotor.plots import PlotTimeHistory

# figures go into a folder of their own in the working directory, not next to the sources
FIGURES = Path("example_figures")
FIGURES.mkdir(exist_ok=True)

rotor = LoadRotorModel(Path(__file__).resolve().parents[1] / "models" / "fe17_benchmark.toml")
disc = rotor.discs[0].node
endTime, topSpeed = 4.0, 6000.0 * math.pi / 30

SC = exu.SystemContainer()
mbs = SC.AddSystem()
ramp = IdealSource(([0.0, endTime], [0.0, topSpeed]))
items = CreateFlexibleRotor(mbs, rotor, speed=ramp, sensorNodes=[disc])
mbs.Assemble()
SimulateTime(mbs, endTime, stepSize=2e-4, solver="GeneralizedAlpha")

t, x, y = items.Displacement(disc)
r = np.hypot(x, y)
speedAtPeak = ramp.Speed(t[np.argmax(r)])
crit = CriticalSpeeds(Campbell(rotor, np.linspace(0.0, topSpeed, 41), nModes=4), refine=True, system=rotor)
forward = min(c.speed for c in crit if c.whirl == "forward")
print(f"peak radius {r.max() * 1e6:.1f} um at {speedAtPeak * 30 / math.pi:.0f} rpm; "
      f"first forward critical speed {forward * 30 / math.pi:.0f} rpm")
PlotTimeHistory(t, {"x disc (m)": x, "y disc (m)": y}, path=FIGURES / "runup.png")
# a run-up passes the resonance late (the peak lags the critical speed by a few per cent)
assert 0.97 < speedAtPeak / forward < 1.10
