"""PD-controlled gas bearing rig in Exudyn: impulse response of case C (Kp = -1e5 V/m) at 0 rpm.

The rig of models/gas_bearing_rig.toml (FE shaft, disc, ball bearing, gas film as extra coordinates)
is built with CreateFlexibleRotor; an actuator at the gas bearing (F = B u) is driven by the PD law
u = (Kp + Kd N s/(s+N)) (0 - y_disc), sampled once per step. The damping identified from the disc's
decay is checked against the closed-loop eigenvalue of the linear model. Headless, about 5 s.
"""

import numpy as np

from exurotor.builders import AddControlInput, CreateFlexibleRotor, NewSystem, NodeCoordinates, SimulateTime
from exurotor.control.digital import ActuatorForce, DigitalPD
from exurotor.control.modefilter import ClosedLoopDamping
from exurotor.control.pd import PDController
from exurotor.analysis.identification import IdentifyDamping
from exurotor.machines.gasbearingrig import LoadGasBearingRig

rig = LoadGasBearingRig()                          # rotor model incl. the gas film (Reynolds table, cached)
pd = PDController(Kp=-1e5, Kd=0.0, N=1e4)          # the paper's case C; the filter corner N is reconstructed
h, uMax, endTime = 1e-5, 10.0, 0.08                # step (s), controller output limit (V), duration (s)

P = np.zeros(rig.rotor.ndof)                       # impulse 1e-3 N s on x, y of the disc: q'(0) = M^-1 P
P[rig.rotor.NodeDofs(rig.sensorNode)[:2]] = 1e-3
v0 = np.linalg.solve(rig.rotor.Matrices(0.0).M.toarray(), P)

SC, mbs = NewSystem()
laws = [(rig.gasNode, ActuatorForce(rig.measuredB[0], "x"), "ux"), (rig.gasNode, ActuatorForce(rig.measuredB[1], "y"), "uy")]
items = CreateFlexibleRotor(mbs, rig.rotor, speed=0.0, stationLaws=laws, sensorNodes=[rig.sensorNode],
                            initialVelocity=v0)
node, disc = items.NodeCoordinates(rig.sensorNode)


def MakePD(axis):
    law = DigitalPD(pd, h, uLimit=uMax)            # zero-order hold, exact one-step filter update, limit

    def UFcontrol(mbs, t):
        return law.Step(-float(NodeCoordinates(mbs, node)[disc[axis]]))   # e = r - y, r = 0
    return UFcontrol


for axis, name in enumerate(("ux", "uy")):
    AddControlInput(mbs, name, MakePD(axis), samplePeriod=h)
mbs.Assemble()
res = SimulateTime(mbs, endTime, stepSize=h, solver="GeneralizedAlpha", spectralRadius=1.0, progress=False)
t, _, y = items.Displacement(rig.sensorNode)

# prediction: closed loop of the linear model with the same PD on both axes (first vertical mode)
modes = ClosedLoopDamping(rig.rotor, 0.0, rig.InputMatrix(), rig.OutputMatrix(), pd.Kp, pd.Kd, pd.N)
lam1 = modes.eigenvalues["vertical"]
zetaPred = modes.vertical
# identification: one damped sinusoid fitted to the disc's y decay after the film-damped modes died out
zeta, w = IdentifyDamping(t, y, [(zetaPred, lam1.imag)], tStart=0.015)
print(f"Exudyn: {res.numberOfSteps} steps in {res.wallTime:.2f} s; peak disc y {1e6 * np.abs(y).max():.2f} um")
print(f"case C, first vertical mode: predicted zeta = {zetaPred:.4f} at {lam1.imag / 2 / np.pi:.1f} Hz, "
      f"identified {zeta:.4f} at {w / 2 / np.pi:.1f} Hz, error {100 * abs(zeta / zetaPred - 1):.2f} %")
assert abs(zeta - zetaPred) / zetaPred < 0.05      # sample delay and fit leave ~1 %: 5 % is the margin
