"""A driven machine behind a flexible coupling: the FE rotor's spin coupled to other Exudyn bodies.

The 17-element benchmark rotor is driven by a DC motor (a connector on its spin coordinate) and
drives a second machine (an Exudyn ``ObjectRotationalMass1D``, J2) through a torsional
spring-damper coupling; the driven machine carries a constant load torque (a plain Exudyn
``LoadCoordinate``). Checked against closed forms:

* the torsional mode of the linearised system (Exudyn's eigen-solution of the whole mbs) against
  the two-inertia chain J1 - k, d - J2 with the motor's speed slope as damping on J1;
* the run-up's steady state from time integration: the speed where the motor torque equals the
  load, omega = (U - R T_L / c_m) / c_e, and the coupling twist T_L / k.

The rotor whose bearing sits in a moving housing body needs the bearing connectors between a
station and a body, which this example does not use; it shows the spin side of the same idea.
"""

import math

import numpy as np
import scipy.linalg as sl

import exudyn as exu
from exudyn.itemInterface import LoadCoordinate, MarkerNodeCoordinate, Node1D, ObjectRotationalMass1D

import exurotor
from exurotor.builders.drive import CreateSpinCoupling
from exurotor.builders.eigen import ExudynEigenvalues
from exurotor.builders.simulate import SimulateTime
from exurotor.laws.dcmotor import DCMotor
from exurotor.modelfiles import ModelFile

rotorModel = exurotor.LoadRotorModel(ModelFile("fe17_benchmark.toml"))
motor = DCMotor(torqueConstant=1.0, backEmfConstant=1.0, resistance=0.38, voltage=154.0)  # N m/A, V s, Ohm, V
J2, k, d, loadTorque = 0.05, 2000.0, 0.5, 10.0   # kg m^2, N m/rad, N m s/rad, N m

SC = exu.SystemContainer()
mbs = SC.AddSystem()
rotor = mbs.CreateFlexibleRotor(rotorModel, speed=0.0, drive=motor, sensorNodes=[6])
machine = mbs.AddNode(Node1D(referenceCoordinates=[0.0]))
mbs.AddObject(ObjectRotationalMass1D(nodeNumber=machine, inertia=J2))
mMachine = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=machine, coordinate=0))
CreateSpinCoupling(mbs, rotor, mMachine, stiffness=k, damping=d)
mbs.AddLoad(LoadCoordinate(markerNumber=mMachine, load=-loadTorque))   # resists the rotation
mbs.Assemble()

# torsional mode: Exudyn's eigen-solution vs the two-inertia chain with the motor slope on J1
J1 = rotor.state["spinInertia"]
slope = -motor.SpeedSlope(0.0, 0.0)
M = np.diag([J1, J2])
K = np.array([[k, -k], [-k, k]])
D = np.array([[d + slope, -d], [-d, d]])
A = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(M, K), -np.linalg.solve(M, D)]])
chain = [v for v in sl.eigvals(A) if v.imag > 0][0]
lam = ExudynEigenvalues(mbs)
torsional = lam[np.argmin(np.abs(lam - chain))]
print(f"torsional mode {torsional.imag / (2 * math.pi):.6f} Hz, damping ratio {-torsional.real / abs(torsional):.6f};"
      f" two-inertia chain {chain.imag / (2 * math.pi):.6f} Hz, {-chain.real / abs(chain):.6f}")
# the rotor's unbalance (0.2 g m at node 6) couples torsion and whirl only to ~m e^2 / J
assert abs(torsional - chain) < 1e-6 * abs(chain)

# run-up to the steady state (mechanical time constant (J1 + J2) / slope = 0.05 s; 20 of them leave a
# transient of ~1e-5 of the twist, which the torsional mode damps with its 5.6 % damping ratio)
SimulateTime(mbs, 1.0, stepSize=1e-4, solver="GeneralizedAlpha")
t, angle, speed = rotor.Spin()
omegaSteady = motor.NoLoadSpeed(loadTorque=loadTorque)
twist = angle[-1] - mbs.GetNodeOutput(machine, exu.OutputVariableType.Coordinates)
print(f"steady speed {speed[-1]:.6f} rad/s (closed form {omegaSteady:.6f}), "
      f"coupling twist {float(twist) * 1e3:.6f} mrad (closed form {loadTorque / k * 1e3:.6f})")
assert abs(speed[-1] - omegaSteady) < 1e-5 * omegaSteady
assert abs(float(twist) - loadTorque / k) < 1e-4 * loadTorque / k
