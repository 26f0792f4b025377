"""PD-controlled gas bearing rig in Exudyn: impulse response of case C (Kp = -1e5 V/m) at 0 rpm.

The rig of models/gas_bearing_rig.toml (FE shaft, disc, ball bearing, gas film as extra coordinates)
is built with CreateFlexibleRotor; an actuator at the gas bearing (F = B u) is driven by the PD law
u = (Kp + Kd N s/(s+N)) (0 - y_disc), sampled once per step. The damping identified from the disc's
decay is checked against the closed-loop eigenvalue of the linear model. Headless, about 5 s.
"""

import numpy as np

from exurotor.builders import AddControlInput, CreateFlexibleRotor, NewSystem, NodeCoordinates, SimulateTime
from exurotor.control.pd import ClosedLoopModes, PDController, RotorStateSpace
from exurotor.laws.base import FLOAT_OPS, LateralLaw
from exurotor.analysis.identification import IdentifyDamping
from exurotor.studies.gas_bearing_rig import LoadGasBearingRig


class Actuator(LateralLaw):
    """Force B*u (N) on one axis of the station, u the control voltage (V)."""
    symbolic, usesControl = False, True

    def __init__(self, gain, axis):
        self.gain, self.axis = gain, axis

    def Force(self, x, y, vx, vy, speed=0.0, u=0.0, ops=FLOAT_OPS):
        return (self.gain * u, 0.0) if self.axis == 0 else (0.0, self.gain * u)


rig = LoadGasBearingRig()                          # rotor model incl. the gas film (Reynolds table, cached)
pd = PDController(Kp=-1e5, Kd=0.0, N=1e4)          # seed case C; the filter corner N is reconstructed
h, uMax, endTime = 1e-5, 100.0, 0.05               # step (s), amplifier limit (V), duration (s)

P = np.zeros(rig.rotor.ndof)                       # impulse 1e-3 N s on x, y of the disc: q'(0) = M^-1 P
P[rig.rotor.NodeDofs(rig.sensorNode)[:2]] = 1e-3
v0 = np.linalg.solve(rig.rotor.Matrices(0.0).M.toarray(), P)

SC, mbs = NewSystem()
laws = [(rig.gasNode, Actuator(rig.measuredB[0], 0), "ux"), (rig.gasNode, Actuator(rig.measuredB[1], 1), "uy")]
items = CreateFlexibleRotor(mbs, rig.rotor, speed=0.0, stationLaws=laws, sensorNodes=[rig.sensorNode],
                            initialVelocity=v0)
node, disc = items.NodeCoordinates(rig.sensorNode)
alpha = 1.0 - np.exp(-pd.N * h)                    # exact one-step update of the filter z' = N (e - z)


def MakePD(axis):
    z = [0.0]                                      # filtered error of this axis

    def UFcontrol(mbs, t):
        e = -float(NodeCoordinates(mbs, node)[disc[axis]])   # e = r - y, r = 0
        u = pd.Kp * e + pd.Kd * pd.N * (e - z[0])            # = (Kp + Kd N s/(s+N)) e
        z[0] += alpha * (e - z[0])
        return max(-uMax, min(uMax, u))                      # amplifier saturation
    return UFcontrol


for axis, name in enumerate(("ux", "uy")):
    AddControlInput(mbs, name, MakePD(axis), samplePeriod=h)
mbs.Assemble()
res = SimulateTime(mbs, endTime, stepSize=h, solver="GeneralizedAlpha", spectralRadius=1.0, progress=False)
t, _, y = items.Displacement(rig.sensorNode)

# prediction: closed loop of the linear model with the same PD on both axes; vertical = |y| > |x| at the disc
A, B, C = RotorStateSpace(rig.rotor, 0.0, rig.InputMatrix(), rig.OutputMatrix())
lam, vec = ClosedLoopModes(A, B, C, pd.Kp, pd.Kd, pd.N)
s = C @ vec[:A.shape[0]]                           # sensor shape (x, y) of every closed-loop mode
vertical = [lam[k] for k in np.argsort(lam.imag)   # oscillatory modes, not the film / filter poles
            if lam[k].imag > 1.0 and -lam[k].real < 0.5 * abs(lam[k]) and abs(s[1, k]) > abs(s[0, k])]
zetaPred = -vertical[0].real / abs(vertical[0])
# identification: two damped sinusoids (first two vertical modes) fitted to the disc's y decay
guess = [(-v.real / abs(v), v.imag) for v in vertical[:2]]
zeta, w = IdentifyDamping(t, y, guess)
print(f"Exudyn: {res.numberOfSteps} steps in {res.wallTime:.2f} s; peak disc y {1e6 * np.abs(y).max():.2f} um")
print(f"case C, first vertical mode: predicted zeta = {zetaPred:.4f} at {vertical[0].imag / 2 / np.pi:.1f} Hz, "
      f"identified {zeta:.4f} at {w / 2 / np.pi:.1f} Hz, error {100 * abs(zeta / zetaPred - 1):.2f} %")
assert abs(zeta - zetaPred) / zetaPred < 0.05      # sample delay and fit leave ~1 %: 5 % is the margin
