"""A flexible rotor whose two bearings sit on pedestals, in the matrix path and in Exudyn.

The model file (models/rotor_on_pedestals.toml) gives each pedestal as a ``[[support]]`` (a mass
on its own springs and dampers to ground) and ties each ``[[bearing]]`` to one. The matrix path
gets two coordinates per pedestal; in Exudyn each pedestal is a mass point (``MassPoint2D``) on
a ``CartesianSpringDamper`` to ground, and each bearing a connector from its shaft station to the
pedestal. Exudyn's own eigenvalues at 6000 rpm must equal the matrix path, and the unbalance
response integrated in Exudyn must reach the harmonic solution.
"""

import math
from pathlib import Path

import numpy as np
import scipy.sparse.linalg as spl

import exudyn as exu
from exudyn.itemInterface import SensorNode

from exurotor.analysis.modalanalysis import ModalAnalysis
from exurotor.builders.eigen import ExudynEigenvalues, SetRotorSpeed
from exurotor.builders.flexible import CreateFlexibleRotor
from exurotor.builders.simulate import HarmonicComponent, SimulateTime
from exurotor.model.modelio import LoadRotorModel

rotor = LoadRotorModel(Path(__file__).resolve().parents[1] / "models" / "rotor_on_pedestals.toml")
print(rotor, "; pedestal coordinates:", rotor.dofMap[-4:])

SC = exu.SystemContainer()
mbs = SC.AddSystem()
items = CreateFlexibleRotor(mbs, rotor, speed=0.0)
print("pedestal B:", items.supports["pedB"])   # NodePoint2D + MassPoint2D: any Exudyn item can attach
mbs.Assemble()

speed = 6000.0 * math.pi / 30
SetRotorSpeed(mbs, items, speed)
lamExudyn = ExudynEigenvalues(mbs)[:8]
lamMatrix = ModalAnalysis(rotor, speed).eigenvalues[:8]
err = np.max(np.abs(lamExudyn - lamMatrix) / np.abs(lamMatrix))
print("lowest whirl frequencies (Hz):", np.round(lamMatrix.imag / (2 * math.pi), 2))
print(f"Exudyn vs matrix path at 6000 rpm: max relative eigenvalue difference {err:.2e}")
assert err < 1e-8

# unbalance response at 6000 rpm: harmonic solution of the matrix path vs Exudyn time integration
S = rotor.Matrices(speed)
X = spl.spsolve((S.K - speed ** 2 * S.M + 1j * speed * (S.C + speed * S.G)).tocsc(), rotor.UnbalanceForce(speed))
# start on the harmonic solution (rotor and pedestal coordinates of the model): the run must hold it
SC = exu.SystemContainer()
mbs = SC.AddSystem()
items = CreateFlexibleRotor(mbs, rotor, speed=speed, sensorNodes=[4], initialDisplacement=X.real,
                            initialVelocity=(1j * speed * X).real)
pedSensor = mbs.AddSensor(SensorNode(nodeNumber=items.supports["pedB"].node, storeInternal=True,
                                     outputVariableType=exu.OutputVariableType.Coordinates))
mbs.Assemble()
SimulateTime(mbs, 0.1, stepSize=2.5e-5, solver="GeneralizedAlpha")
t, x, y = items.Displacement(4)
ax = abs(HarmonicComponent(t, x, speed, window=(0.05, 0.1)))
ped = mbs.GetSensorStoredData(pedSensor)
pedX = abs(HarmonicComponent(ped[:, 0], ped[:, 1], speed, window=(0.05, 0.1)))
ix = rotor.lateralDofs[4][0]
px = rotor.SupportDofs("pedB")[0]
print(f"disc |X|: Exudyn {ax:.4e} m, harmonic {abs(X[ix]):.4e} m; pedestal B |X|: Exudyn {pedX:.4e} m, "
      f"harmonic {abs(X[px]):.4e} m")
# generalized-alpha at W h = 0.016 holds the amplitude to about 1e-4 (error O((W h)^2))
assert abs(ax - abs(X[ix])) < 3e-4 * abs(X[ix])
assert abs(pedX - abs(X[px])) < 3e-4 * abs(X[px])
