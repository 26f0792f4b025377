"""Self-excited whirl of a rigid rotor on two transient gas films (Exudyn).

A horizontal rigid rotor (4 kg) is built with ``mbs.CreateRigidRotor`` and carried by two plain gas
journal bearings made with ``mbs.CreateTransientGasBearing``: each bearing force is the pressure of
the transient compressible Reynolds film, stepped with the rotor. The rotor starts at its static
equilibrium with a small vertical velocity and runs at 10 500 rpm, above the onset of whirl that
the linear analysis with the frequency-dependent film coefficients predicts (about 9 340 rpm on
this grid): the orbit grows and whirls forward at just under half the spin speed. Headless, about
half a minute on the coarse 36 x 12 film grid.
"""

import math
from pathlib import Path

import exudyn as exu
import numpy as np

import exurotor.builders  # noqa: F401  (binds mbs.CreateRigidRotor, mbs.CreateTransientGasBearing)
from exurotor.analysis.gaswhirl import OrbitGrowth
from exurotor.builders.transientfilm import RotorPointMarker, SimulateTransient
from exurotor.plots import Pyplot
from exurotor.reynolds.geometry import GasBearing
from exurotor.reynolds.static import EquilibriumPosition
from exurotor.reynolds.transient import CoarseGrid
from exurotor.units import RpmToRadPerS

# figures go into a folder of their own in the working directory, not next to the sources
FIGURES = Path("example_figures")
FIGURES.mkdir(exist_ok=True)

mass, Jp, Jd, zBearings = 4.0, 2e-3, 1.5e-2, (-0.06, 0.06)       # kg, kg m^2, kg m^2, m
bearing = GasBearing(radius=0.02, length=0.04, clearance=25e-6)  # plain, self-acting
grid = CoarseGrid(bearing)
speed = RpmToRadPerS(10500.0)
h, endTime = 2 * math.pi / (32 * speed), 0.15                   # 32 steps per revolution (s), duration (s)

# the journals start at the static equilibrium under their share of the weight
load = (0.0, -mass * 9.81 / 2)
eq = EquilibriumPosition(bearing, load, speed, grid=grid).position

mbs = exu.SystemContainer().AddSystem()
# no bearing law: the films carry the rotor; an axial spring holds it along the axis
rotor = mbs.CreateRigidRotor(mass=mass, polarInertia=Jp, diametralInertia=Jd, bearings=[],
                             axialStiffness=1e6, speed=speed, gravity=[0.0, -9.81, 0.0],
                             initialDisplacement=[eq[0], eq[1], 0.0, 0.0], initialVelocity=[0.0, 2e-4, 0.0, 0.0],
                             sensorPositions=[zBearings[1]], show=False)
films = [mbs.CreateTransientGasBearing(RotorPointMarker(mbs, rotor, z), bearing, speed, localPosition=(0.0, 0.0, z),
                                       grid=grid, startPosition=eq) for z in zBearings]
mbs.Assemble()
run = SimulateTransient(mbs, endTime, h, progress=False)

t, x, y = rotor.Displacement(zBearings[1])
growth, whirl = OrbitGrowth(t, x - eq[0], y - eq[1], start=0.25)
print(f"{run.numberOfSteps} steps in {run.wallTime:.1f} s; growth rate {growth:.1f} 1/s, "
      f"whirl frequency ratio {whirl / speed:.3f}, largest eccentricity ratio {films[1].EccentricityHistory()[1].max():.3f}")

plt = Pyplot()
fig, ax = plt.subplots(1, 2, figsize=(10, 4))
ax[0].plot((x - eq[0]) * 1e6, (y - eq[1]) * 1e6, lw=0.6)
ax[0].set_aspect("equal")
ax[0].set_xlabel("x - x_eq (um)")
ax[0].set_ylabel("y - y_eq (um)")
ax[0].set_title("journal orbit at 10 500 rpm (second bearing)")
ax[1].semilogy(t, np.hypot(x - eq[0], y - eq[1]) * 1e6)
ax[1].set_xlabel("t (s)")
ax[1].set_ylabel("orbit radius (um)")
fig.tight_layout()
fig.savefig(FIGURES / "gas_bearing_whirl.png", dpi=100)

# above the linear onset: the orbit grows, whirling forward at 0.4-0.5 of the spin speed
assert growth > 5.0, growth
assert 0.40 < whirl / speed < 0.50, whirl / speed
