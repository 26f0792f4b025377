"""CreateFlexibleRotor(reducedModes=N): the Craig–Bampton rotor in Exudyn against the full FE model."""

import math

import numpy as np
import pytest
import scipy.linalg as sl
import scipy.sparse.linalg as spl

import exudyn as exu

from exurotor.builders.eigen import ExudynEigenvalues
from exurotor.builders.flexible import CreateFlexibleRotor
from exurotor.builders.simulate import HarmonicComponent, SimulateTime
from exurotor.errors import InputError
from exurotor.laws.cubic import CubicSupport
from exurotor.model.components import Unbalance
from exurotor.model.modelio import LoadRotorModel
from exurotor.model.rotor import RotorModel
from exurotor.modelfiles import ModelFile

SPEED = 2 * math.pi * 100.0   # rad/s
DISC = 6


@pytest.fixture(scope="module")
def rotor():
    return LoadRotorModel(ModelFile("fe17_benchmark.toml"))


def _Forward(model, W, count):
    S = model.Matrices(W).Dense()
    n = model.ndof
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(S.M, S.K), -np.linalg.solve(S.M, S.C + W * S.G)]])
    lam = sl.eigvals(A)
    lam = lam[lam.imag > 0]
    return lam[np.argsort(lam.imag)][:count]


def _Harmonic(model, W):
    S = model.Matrices(W)
    Z = (S.K - W ** 2 * S.M + 1j * W * (S.C + W * S.G)).tocsc()
    return spl.spsolve(Z, model.UnbalanceForce(W))


def test_exudyn_eigenvalues_of_the_reduced_rotor(rotor):
    # Exudyn's eigen-solver on the reduced rotor (N = 32, 44 + 1 coordinates) against the full FE
    # matrix path at 100 Hz spin: the lowest 4 modes within 1e-6 (reduction error, measured 3e-7)
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, rotor, speed=SPEED, reducedModes=32)
    mbs.Assemble()
    assert items.rotorModel.ndof == 12 + 32 and sorted(items.stations) == [0, 6, 17]
    lam = ExudynEigenvalues(mbs)
    lam = lam[np.argsort(lam.imag)][:4]
    full = _Forward(rotor, SPEED, 4)
    assert np.max(np.abs(lam - full) / np.abs(full)) < 1e-6
    # and the wiring is exact: Exudyn equals the reduced model's own matrix path to round-off
    red = _Forward(items.rotorModel, SPEED, 4)
    assert np.max(np.abs(lam - red) / np.abs(red)) < 1e-9


def test_unbalance_orbit_rk44_vs_harmonic(rotor):
    # N = 8: the station modes reach 8 kHz only (full model: 59 kHz), so RK44 runs at h = 4e-5
    # (omega_max h = 2.1 < 2.8). Started on the reduced harmonic solution, the disc orbit equals it
    # to the RK44 error (O((W h)^4); measured 1e-8) and the full model's to the reduction error
    # (measured 2.6e-5 at the disc).
    mbs = exu.SystemContainer().AddSystem()
    probe = CreateFlexibleRotor(exu.SystemContainer().AddSystem(), rotor, speed=SPEED, reducedModes=8)
    Xr = _Harmonic(probe.rotorModel, SPEED)
    X0 = probe.rotorModel.Expand(Xr)
    items = CreateFlexibleRotor(mbs, rotor, speed=SPEED, reducedModes=8, sensorNodes=[DISC],
                                initialDisplacement=X0.real, initialVelocity=(1j * SPEED * X0).real)
    mbs.Assemble()
    SimulateTime(mbs, 0.02, stepSize=4e-5, solver="RK44")
    t, x, y = items.Displacement(DISC)
    Xf = _Harmonic(rotor, SPEED)
    ix, iy = items.rotorModel.NodeDofs(DISC)[:2]
    for sig, i, j in ((x, ix, 0), (y, iy, 1)):
        c = HarmonicComponent(t, sig, SPEED, window=(0.01, 0.02))
        assert abs(c - Xr[i]) < 1e-7 * abs(Xr[i])
        assert abs(abs(c) / abs(Xf[4 * DISC + j]) - 1.0) < 5e-5


def test_cubic_support_history_reduced_vs_full(rotor):
    # the node-17 bearing replaced by a cubic support (connector on station 17), a large unbalance
    # (r ~ 1 mm at the support, cubic terms matter): the reduced rotor's history at the support and
    # the disc equals the full one within 5e-4 of the amplitude for N = 16 (same GA steps; measured
    # 1.3e-4 at the support, 7e-6 at the disc)
    model = RotorModel(rotor.shaft, discs=rotor.discs, bearings=[rotor.bearings[0]],
                       unbalances=[Unbalance(DISC, 2e-2)])
    law = CubicSupport(1e6, 1.5e6, cubicStiffness=5e11, damping=300.0, cubicDamping=1e3, form="radial")
    out = {}
    for N in (None, 16):
        mbs = exu.SystemContainer().AddSystem()
        items = CreateFlexibleRotor(mbs, model, speed=SPEED, stationLaws=[(17, law)], sensorNodes=[DISC, 17],
                                    reducedModes=N)
        mbs.Assemble()
        SimulateTime(mbs, 0.03, stepSize=5e-5, solver="GeneralizedAlpha")
        out[N] = [items.Displacement(k) for k in (DISC, 17)]
    for (t, x, y), (tr, xr, yr) in zip(out[16], out[None]):
        scale = np.max(np.hypot(xr, yr))
        assert scale > 5e-4
        assert np.max(np.hypot(x - xr, y - yr)) < 5e-4 * scale


def test_interior_node_and_bad_mode_count(rotor):
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, rotor, speed=SPEED, reducedModes=4)
    with pytest.raises(InputError, match="node = 3"):
        items.NodeCoordinates(3)
    with pytest.raises(InputError, match=r"reducedModes = 61: allowed range \[0, 60\]"):
        CreateFlexibleRotor(exu.SystemContainer().AddSystem(), rotor, reducedModes=61)
