"""A constant station force in Exudyn: static deflection = K^-1 F of the matrix path."""

from pathlib import Path

import numpy as np
import pytest

from exurotor.builders.flexible import CreateFlexibleRotor
from exurotor.builders.stationload import CreateStationForce
from exurotor.builders.static import SolveStaticRotor
from exurotor.builders.system import NewSystem
from exurotor.errors import InputError
from exurotor.model.modelio import LoadRotorModel

MODEL = Path(__file__).resolve().parents[2] / "models" / "fe17_benchmark.toml"


def test_station_force_gives_the_matrix_path_deflection():
    rotor = LoadRotorModel(MODEL)
    node = 5
    F = np.array([3.0, -40.0])
    SC, mbs = NewSystem()
    items = CreateFlexibleRotor(mbs, rotor, speed=0.0, stations=[node], bearingForm="matrix")
    CreateStationForce(mbs, items.stations[node], F)
    mbs.Assemble()
    q = SolveStaticRotor(mbs).RotorCoordinates(items)
    K = rotor.Matrices(0.0).K.toarray()
    P = np.zeros(rotor.ndof)
    d = rotor.NodeDofs(node)
    P[d[0]], P[d[1]] = F
    ref = np.linalg.solve(K, P)
    # the whole deflection line, not only the loaded node (static solver tolerance, well below 1e-8)
    assert np.allclose(q[:rotor.ndof], ref, rtol=0.0, atol=1e-8 * np.abs(ref).max())
    assert abs(q[d[1]]) > 0.0


def test_bad_force_is_refused():
    SC, mbs = NewSystem()
    with pytest.raises(InputError, match="station"):
        CreateStationForce(mbs, 3, (0.0, 1.0))
    rotor = LoadRotorModel(MODEL)
    items = CreateFlexibleRotor(mbs, rotor, speed=0.0, stations=[5], bearingForm="matrix")
    with pytest.raises(InputError, match="force"):
        CreateStationForce(mbs, items.stations[5], (0.0, float("nan")))
