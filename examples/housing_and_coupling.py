"""A rotor in moving bearing housings, driven by a DC motor, driving a second machine through a coupling.

The shaft and disc of ``models/rotor_on_pedestals.toml`` become an FE rotor of their own; each
bearing is a connector between its station and a rigid housing body (``CreateHousingBody``: a
rigid body on springs to ground with the pedestal's mass, stiffness and damping). The DC motor is a
connector on the rotor's spin coordinate; the spin drives a second machine (an Exudyn
``ObjectRotationalMass1D``, J2) through a torsional spring-damper coupling, and the machine carries
a constant load torque (a plain Exudyn ``LoadCoordinate``). Checked against independent references:

* every eigenvalue of the pedestal model's matrix path (the housings as pedestal masses) is an
  eigenvalue of the Exudyn system (its extra ones are the housings' axial and rotational modes);
* the torsional mode against the two-inertia chain J1 - k, d - J2 with the motor's speed slope as
  damping on J1;
* the static sag under gravity (``SolveStaticRotor``, spin held) against K^-1 M r g of the
  pedestal model;
* the run-up's steady state: the speed where the motor torque equals the load,
  omega = (U - R T_L / c_m) / c_e, and the coupling twist T_L / k.
"""

import math

import numpy as np
import scipy.linalg as sl

import exudyn as exu
from exudyn.itemInterface import (LoadCoordinate, LoadMassProportional, MarkerBodyMass, MarkerNodeCoordinate,
                                  Node1D, ObjectRotationalMass1D)

import exurotor
from exurotor.builders.connectors import CreateHousingBody, CreateStationConnector
from exurotor.builders.drive import CreateSpinCoupling
from exurotor.builders.eigen import ExudynEigenvalues
from exurotor.builders.linearmodel import Dense, SpinInertia
from exurotor.builders.simulate import SimulateTime
from exurotor.builders.static import AddRotorGravity, RotorGravityLoad, SolveStaticRotor
from exurotor.laws.dcmotor import DCMotor
from exurotor.model.components import LinearBearing
from exurotor.model.rotor import RotorModel
from exurotor.modelfiles import ModelFile

model = exurotor.LoadRotorModel(ModelFile("rotor_on_pedestals.toml"))
rotorOnly = RotorModel(model.shaft, discs=model.discs, unbalances=model.unbalances)
J1 = SpinInertia(rotorOnly)                      # kg m^2
J2, k, d, loadTorque = 0.5 * J1, 200.0, 1.5, 0.5    # kg m^2, N m/rad, N m s/rad, N m
slope = 2.0 * (J1 + J2) / 0.1                    # N m s: mechanical time constant (J1 + J2)/slope = 0.05 s
motor = DCMotor(torqueConstant=1.0, backEmfConstant=1.0, resistance=1.0 / slope, voltage=150.0)
g = [0.0, -9.81, 0.0]                            # m/s^2

SC = exu.SystemContainer()
mbs = SC.AddSystem()
rotor = mbs.CreateFlexibleRotor(rotorOnly, speed=0.0, drive=motor, stations=[0, rotorOnly.nNodes - 1])
housings = []
for b in model.bearings:
    support = next(s for s in model.supports if s.name == b.support)
    housing = CreateHousingBody(mbs, support, position=(0.0, 0.0, float(model.nodePositions[b.node])),
                                name=f"housing:{support.name}")
    bearing = LinearBearing(b.node, **{c: b.Value(c, 0.0) for c in ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy")})
    CreateStationConnector(mbs, rotor.Station(b.node), bearing, support=housing.body, name=f"bearing{b.node}")
    housings.append(housing)
machine = mbs.AddNode(Node1D(referenceCoordinates=[0.0]))
mbs.AddObject(ObjectRotationalMass1D(nodeNumber=machine, inertia=J2))
mMachine = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=machine, coordinate=0))
CreateSpinCoupling(mbs, rotor, mMachine, stiffness=k, damping=d)
mbs.AddLoad(LoadCoordinate(markerNumber=mMachine, load=-loadTorque))   # resists the rotation
mbs.Assemble()

# 1. lateral modes at rest: the matrix path of the pedestal model is a subset of Exudyn's eigenvalues
lam = ExudynEigenvalues(mbs)
S = model.Matrices(0.0).Dense()
n = model.ndof
A = np.block([[np.zeros((n, n)), np.eye(n)], [-np.linalg.solve(S.M, S.K), -np.linalg.solve(S.M, S.C)]])
reference = [v for v in sl.eigvals(A) if v.imag > 1e-9 * abs(v)]
lateralError = max(float(np.min(np.abs(lam - v)) / abs(v)) for v in reference)
print(f"{len(reference)} matrix-path modes found among {len(lam)} Exudyn modes, max rel. error {lateralError:.2e}")
# the unbalance (0.2 g m) couples the free spin's inertia to the whirl (Sommerfeld terms in the mass
# matrix): 1.8e-8 on the first pair here, 1e-12 with the unbalance removed
assert lateralError < 1e-7

# 2. torsional mode vs the two-inertia chain with the motor slope as damping on J1
M2 = np.diag([J1, J2])
K2 = np.array([[k, -k], [-k, k]])
D2 = np.array([[d + slope, -d], [-d, d]])
A2 = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(M2, K2), -np.linalg.solve(M2, D2)]])
chain = [v for v in sl.eigvals(A2) if v.imag > 0][0]
torsional = lam[np.argmin(np.abs(lam - chain))]
print(f"torsional mode {torsional.imag / (2 * math.pi):.6f} Hz, damping ratio {-torsional.real / abs(torsional):.6f};"
      f" two-inertia chain {chain.imag / (2 * math.pi):.6f} Hz, {-chain.real / abs(chain):.6f}")
assert abs(torsional - chain) < 1e-6 * abs(chain)   # the unbalance couples torsion and whirl at ~m e^2/J

# 3. static sag under gravity, the housings weighed too, vs K^-1 M r g of the pedestal model
AddRotorGravity(mbs, rotor, g)
for housing in housings:
    mbs.AddLoad(LoadMassProportional(markerNumber=mbs.AddMarker(MarkerBodyMass(bodyNumber=housing.body)),
                                     loadVector=g))
mbs.Assemble()
qStatic = SolveStaticRotor(mbs).RotorCoordinates(rotor)
qRef = np.linalg.solve(Dense(model.Matrices(0.0).K), RotorGravityLoad(model, g))
iDisc = int(model.lateralDofs[model.discs[0].node][1])
print(f"static sag at the disc {qStatic[iDisc] * 1e6:.6f} um, pedestal matrix path {qRef[iDisc] * 1e6:.6f} um")
assert abs(qStatic[iDisc] - qRef[iDisc]) < 1e-8 * abs(qRef[iDisc])

# 4. run-up to the steady state (20 mechanical time constants; the torsional mode decays in 0.04 s),
#    still under gravity
SimulateTime(mbs, 1.0, stepSize=1e-4, solver="GeneralizedAlpha")
t, angle, speed = rotor.Spin()
omegaSteady = motor.NoLoadSpeed(loadTorque=loadTorque)
twist = float(angle[-1] - mbs.GetNodeOutput(machine, exu.OutputVariableType.Coordinates))
print(f"steady speed {speed[-1]:.6f} rad/s (closed form {omegaSteady:.6f}), "
      f"coupling twist {twist * 1e3:.6f} mrad (closed form {loadTorque / k * 1e3:.6f})")
assert abs(speed[-1] - omegaSteady) < 1e-5 * omegaSteady
assert abs(twist - loadTorque / k) < 1e-4 * loadTorque / k
