"""CreateFlexibleRotor(reducedModes=N, reducedSlopes='discs'): stations that take lateral forces only
keep (x, y); the disc station keeps its slopes. Checked against the full FE model."""

import math

import numpy as np
import pytest
import scipy.sparse.linalg as spl

import exudyn as exu

from exurotor.builders.flexible import CreateFlexibleRotor
from exurotor.builders.simulate import HarmonicComponent, SimulateTime
from exurotor.errors import InputError
from exurotor.model.modelio import LoadRotorModel
from exurotor.modelfiles import ModelFile

SPEED = 2 * math.pi * 100.0   # rad/s
DISC = 6


@pytest.fixture(scope="module")
def rotor():
    return LoadRotorModel(ModelFile("fe17_benchmark.toml"))


def _Harmonic(model):
    S = model.Matrices(SPEED)
    return spl.spsolve((S.K - SPEED ** 2 * S.M + 1j * SPEED * (S.C + SPEED * S.G)).tocsc(),
                       model.UnbalanceForce(SPEED))


def test_stations_without_slopes_and_a_large_explicit_step(rotor):
    # bearing stations 0 and 17 keep (x, y) only, the disc station 6 all four: 2 + 4 + 2 + N = 16
    # coordinates at N = 8; the highest frequency of the reduced model drops from 8.2 kHz to 2.4 kHz,
    # so RK44 is stable at h = 160 us (omega_max h = 2.4 < 2.8). Started on the reduced harmonic
    # solution, the disc orbit matches the full model's harmonic solution to the reduction error
    # (3.5e-5 from the matrix path) plus the RK44 error (O((W h)^4) ~ 1e-6): tolerance 6e-5
    probe = CreateFlexibleRotor(exu.SystemContainer().AddSystem(), rotor, speed=SPEED, reducedModes=8,
                                reducedSlopes="discs")
    red = probe.rotorModel
    assert red.ndof == 16 and red.slopeNodes == [DISC]
    assert len(red.NodeDofs(0)) == 2 and len(red.NodeDofs(DISC)) == 4
    assert probe.stations[0].slopeNode is None and probe.stations[DISC].slopeNode is not None
    # the reported highest frequency (2371 Hz from the matrix path) sets the explicit step limit
    assert 2.0e3 < probe.reduction.highestFrequency < 2.6e3
    assert 2 * math.pi * probe.reduction.highestFrequency * 1.6e-4 < 2.8
    X0 = red.Expand(_Harmonic(red))
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, rotor, speed=SPEED, reducedModes=8, reducedSlopes="discs", sensorNodes=[DISC],
                                useSparse=False, initialDisplacement=X0.real, initialVelocity=(1j * SPEED * X0).real)
    mbs.Assemble()
    SimulateTime(mbs, 0.04, stepSize=1.6e-4, solver="RK44", progress=False)
    t, x, y = items.Displacement(DISC)
    Xf = _Harmonic(rotor)
    for k, sig in enumerate((x, y)):
        c = HarmonicComponent(t, sig, SPEED, window=(0.02, 0.04))
        assert abs(c - Xf[4 * DISC + k]) / abs(Xf[4 * DISC + k]) < 6e-5


def test_reduced_slopes_input_error(rotor):
    with pytest.raises(InputError, match="reducedSlopes"):
        CreateFlexibleRotor(exu.SystemContainer().AddSystem(), rotor, speed=SPEED, reducedModes=8, reducedSlopes="none")
