"""PD-controlled gas bearing rig: Exudyn impulse response of case C (Kp = -1e5 V/m) at 0 rpm.

Builds the rig of models/gas_bearing_rig.toml (gas film from the Reynolds solver, frequency-dependent
coefficients as extra coordinates), simulates the impulse response with the PD law in a pre-step
function (zero-order hold) and compares the identified damping with the closed-loop eigenvalue.
Headless, about 5 s.
"""

import matplotlib
matplotlib.use("Agg")

from exurotor.studies.gas_bearing_rig import ClosedLoopTable, IdentifyDamping, LoadGasBearingRig, SimulateImpulse

rig = LoadGasBearingRig()                         # 72 shaft DOF + 6 gas-film coordinates
kp = -1e5                                         # V/m, seed case C; u = Kp (0 - y_disc), F = B u
pred = ClosedLoopTable(rig, 0.0, kp)              # python-control/numpy closed loop, full model
res = SimulateImpulse(rig, kp, endTime=0.05)      # Exudyn, GeneralizedAlpha, 1e-5 s step
lam = complex(*pred["eigenvalues"]["vertical"])
zeta, w = IdentifyDamping(res["t"], res["y"], [(pred["vertical"], lam.imag), (0.09, 2.3 * lam.imag)])
print(f"case C, first vertical mode: predicted zeta = {pred['vertical']:.4f}, identified {zeta:.4f} "
      f"at {w / 6.2832:.1f} Hz")
assert abs(zeta - pred["vertical"]) / pred["vertical"] < 0.05
