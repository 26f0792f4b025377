"""Station nodes and markers of the FE rotor: ordinary Exudyn connectors on them reproduce a model
bearing (Exudyn eigenvalues vs the matrix path of the model that has the bearing built in)."""

import math
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg as sl

import exudyn as exu
from exudyn.itemInterface import (MarkerBodyPosition, ObjectConnectorCartesianSpringDamper,
                                  ObjectConnectorCoordinateSpringDamper, ObjectGround, MarkerNodeCoordinate)

from exurotor.builders.eigen import ExudynEigenvalues
from exurotor.builders.flexible import CreateFlexibleRotor
from exurotor.errors import InputError
from exurotor.model.modelio import LoadRotorModel
from exurotor.model.rotor import RotorModel

MODEL = Path(__file__).resolve().parents[2] / "models" / "fe17_benchmark.toml"
SPEED = 2 * math.pi * 100.0


@pytest.fixture(scope="module")
def rotor():
    return LoadRotorModel(MODEL)


def _Reference(model, W):
    S = model.Matrices(W).Dense()
    n = model.ndof
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(S.M, S.K), -np.linalg.solve(S.M, S.C + W * S.G)]])
    lam = sl.eigvals(A)
    lam = lam[lam.imag > 0]
    return lam[np.argsort(lam.imag)]


def _WithoutBearing(model, k):
    return RotorModel(model.shaft, discs=model.discs, bearings=[b for i, b in enumerate(model.bearings) if i != k],
                      unbalances=model.unbalances)


def test_default_stations_are_the_nodes_that_carry_something(rotor):
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, rotor, speed=0.0, sensorNodes=[3])
    assert sorted(items.stations) == [0, 3, 6, 17]
    st = items.Station(6)
    assert st.axialPosition == pytest.approx(6 / 17, rel=1e-14)
    nd, (i, j) = items.NodeCoordinates(6)
    assert (nd, i, j) == (st.positionNode, 0, 1)
    mbs2 = exu.SystemContainer().AddSystem()
    assert sorted(CreateFlexibleRotor(mbs2, rotor, speed=0.0, stations="all").stations) == list(range(18))
    with pytest.raises(InputError, match="not a station"):
        items.Station(5)


def test_coordinate_connectors_on_station_markers_replace_a_model_bearing(rotor):
    # node-17 bearing (diagonal part) as two CoordinateSpringDampers on the station markers; its
    # cross-coupling kxy = -kyx as a user-function CartesianSpringDamper on the station position
    b = rotor.bearings[1]
    model = _WithoutBearing(rotor, 1)
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, model, speed=SPEED, stations=[17])
    st = items.Station(17)
    ground = mbs.AddObject(ObjectGround())
    gx = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=mbs.AddNode(exu.itemInterface.NodePointGround()), coordinate=0))
    for marker, k, c in ((st.markerX, b.Value("kxx", 0), b.Value("cxx", 0)),
                         (st.markerY, b.Value("kyy", 0), b.Value("cyy", 0))):
        mbs.AddObject(ObjectConnectorCoordinateSpringDamper(markerNumbers=[gx, marker], stiffness=k, damping=c))
    kxy, kyx = b.Value("kxy", 0), b.Value("kyx", 0)

    def UFcross(mbs, t, itemNumber, displacement, velocity, stiffness, damping, offset):
        return [kxy * displacement[1], kyx * displacement[0], 0.0]
    mg = mbs.AddMarker(MarkerBodyPosition(bodyNumber=ground, localPosition=[0.0, 0.0, 0.0]))
    mbs.AddObject(ObjectConnectorCartesianSpringDamper(markerNumbers=[mg, st.markerPosition], stiffness=[0.0] * 3,
                                                       damping=[0.0] * 3, springForceUserFunction=UFcross))
    mbs.Assemble()
    lam = ExudynEigenvalues(mbs)
    ref = _Reference(rotor, SPEED)
    assert lam.shape == ref.shape
    # the cross terms come from Exudyn's numerical Jacobian of a linear force: 1e-8 holds
    assert np.max(np.abs(lam - ref) / np.abs(ref)) < 1e-8
