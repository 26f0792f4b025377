"""A machine component of your own: a rolling bearing with radial clearance and Hertzian contact.

A force law is a small class with the physics written once (plain arithmetic and ``ops``
functions); the builders wire it into Exudyn without any change to them. Here a horizontal rigid
rotor rests under gravity on two such bearings; the static sag must equal the closed form
clearance + (W / k_H)^(2/3) for a load W per bearing.
"""

import math

import exudyn as exu

from exurotor.builders.rigid import CreateRigidRotor
from exurotor.builders.simulate import SimulateTime
from exurotor.laws.base import FLOAT_OPS, LateralLaw


class ClearanceHertzBearing(LateralLaw):
    """F = -kH * max(r - clearance, 0)^1.5 along the radius, plus linear damping c (SI units)."""
    symbolic = False  # branches on the state: Python user function

    def __init__(self, contactStiffness, clearance, damping):
        self.kH, self.clearance, self.c = contactStiffness, clearance, damping

    def Force(self, x, y, vx, vy, speed=0.0, u=0.0, ops=FLOAT_OPS):
        r = math.sqrt(x * x + y * y)
        overlap = r - self.clearance
        f = self.kH * overlap ** 1.5 if overlap > 0.0 else 0.0
        fx = -f * x / r if r > 0.0 else 0.0
        fy = -f * y / r if r > 0.0 else 0.0
        return fx - self.c * vx, fy - self.c * vy


mass, g = 20.0, 9.81
bearing = ClearanceHertzBearing(contactStiffness=5e9, clearance=10e-6, damping=2000.0)
SC = exu.SystemContainer()
mbs = SC.AddSystem()
items = CreateRigidRotor(mbs, mass=mass, polarInertia=0.1, diametralInertia=0.3,
                         bearings=[(-0.15, bearing), (0.15, bearing)], speed=50.0,
                         gravity=[0.0, -g, 0.0], sensorPositions=[0.0])
mbs.Assemble()
SimulateTime(mbs, 0.5, stepSize=2e-5, solver="RK44")
t, x, y = items.Displacement(0.0)

expected = -(bearing.clearance + (mass * g / 2 / bearing.kH) ** (2.0 / 3.0))
print(f"static sag {y[-1] * 1e6:.4f} um, closed form {expected * 1e6:.4f} um")
assert abs(y[-1] - expected) < 1e-4 * abs(expected)
