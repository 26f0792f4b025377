"""Craig–Bampton reduction: eigenvalues and unbalance response against the full FE model."""

import math

import numpy as np
import pytest
import scipy.linalg as sl

from exurotor.errors import InputError
from exurotor.model import reduction
from exurotor.model.components import Disc, LinearBearing, Unbalance
from exurotor.model.material import STEEL
from exurotor.model.modelio import LoadRotorModel
from exurotor.model.reduction import CraigBampton, ReducedRotorModel
from exurotor.model.rotor import RotorModel
from exurotor.model.shaft import ShaftElement
from exurotor.modelfiles import ModelFile

SPEED = 2 * math.pi * 100.0          # rad/s
STATIONS = [0, 6, 17]                # bearings and disc of the 17-element rig


@pytest.fixture(scope="module")
def fe17():
    return LoadRotorModel(ModelFile("fe17_benchmark.toml"))


def _Forward(S, speed, count):
    """Lowest ``count`` eigenvalues (positive imaginary part) of M q'' + (C + speed G) q' + K q = 0."""
    M, K, C, G = (np.asarray(A.toarray()) for A in (S.M, S.K, S.C, S.G))
    n = M.shape[0]
    Mi = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Mi @ K, -Mi @ (C + speed * G)]])
    ev = sl.eig(A, right=False)
    ev = ev[ev.imag > 0]
    return ev[np.argsort(ev.imag)][:count]


def _Harmonic(model, speed):
    S = model.Matrices(speed)
    Z = (S.K - speed ** 2 * S.M + 1j * speed * (S.C + speed * S.G)).toarray()
    return np.linalg.solve(Z, model.UnbalanceForce(speed))


def test_rotating_eigenvalues_match_the_full_model(fe17):
    # N = 32 modes (44 of 72 coordinates): the lowest 4 modes at 100 Hz spin within 1e-6 relative;
    # measured 3e-7 (the x/y pair of the first bending mode: 1e-8). The gyroscopic split of the
    # pairs (~2 Hz of 45 Hz at 100 Hz spin) is 2e-2 relative, so a wrong sign of G_r fails.
    red = ReducedRotorModel(fe17, STATIONS, 32)
    full = _Forward(fe17.Matrices(SPEED), SPEED, 4)
    red4 = _Forward(red.Matrices(SPEED), SPEED, 4)
    assert np.max(np.abs(red4 - full) / np.abs(full)) < 1e-6
    flipped = red.Matrices(SPEED)
    flipped.G = -flipped.G
    assert np.max(np.abs(_Forward(flipped, SPEED, 4) - full) / np.abs(full)) > 1e-3


def test_error_estimate_tracks_the_true_error(fe17):
    # undamped, non-rotating modes of the full model (symmetric part of K) as the reference: the
    # first-order bound holds, and the quadratic estimate is the error to within a factor 2
    S = fe17.Matrices(0.0)
    K = S.K.toarray()
    lamFull = sl.eigh(0.5 * (K + K.T), S.M.toarray(), eigvals_only=True)[:6]
    for N in (8, 16):
        red = ReducedRotorModel(fe17, STATIONS, N)
        est = red.ErrorEstimate(6)
        lam = (2 * np.pi * est.frequencies) ** 2
        err = np.abs(lam - lamFull) / lamFull
        assert np.all(err <= est.relativeBound)
        assert np.all(err <= 2.0 * est.relativeEstimate) and np.all(est.relativeEstimate <= 2.0 * err)
        assert red.cutoffFrequency < red.firstNeglectedFrequency


def test_unbalance_response_at_the_stations(fe17):
    # harmonic response at 100 Hz: stations identity-mapped, so compare coordinates directly;
    # N = 16 gives 2e-5 relative amplitude (the static modes are exact, the dynamic rest is not)
    red = ReducedRotorModel(fe17, STATIONS, 16)
    Xf = _Harmonic(fe17, SPEED)
    Xr = _Harmonic(red, SPEED)
    for k in STATIONS:
        full = Xf[fe17.NodeDofs(k)[:2]]
        assert np.allclose(Xr[red.NodeDofs(k)[:2]], full, rtol=5e-5, atol=0)
    # the expanded response elsewhere (node 10, interior) is close too
    assert np.allclose(red.Expand(Xr)[fe17.NodeDofs(10)[:2]], Xf[fe17.NodeDofs(10)[:2]], rtol=2e-4, atol=0)


def test_basis_keeps_the_stations_and_round_trips(fe17):
    red = ReducedRotorModel(fe17, [17, 0, 6], 4)
    assert red.stationNodes == STATIONS and red.ndof == 12 + 4
    T = red.basis.T.toarray()
    for k in STATIONS:
        np.testing.assert_array_equal(T[fe17.NodeDofs(k)][:, red.NodeDofs(k)], np.eye(4))
    qr = np.random.default_rng(1).normal(size=red.ndof)
    np.testing.assert_allclose(red.Project(red.Expand(qr)), qr, rtol=1e-9, atol=1e-12)
    np.testing.assert_array_equal(red.lateralDofs[1], red.NodeDofs(6)[:2])
    with pytest.raises(InputError, match="not a station node"):
        red.NodeDofs(3)


def test_shift_invert_path_matches_the_dense_one(monkeypatch):
    # a 150-element shaft (596 interior coordinates): the sparse shift-invert modes equal the dense ones
    model = RotorModel([ShaftElement(0.01, 0.03, STEEL)] * 150, discs=[Disc(75, 2.0, 0.002, 0.001)],
                       bearings=[LinearBearing(0, kxx=1e7, kyy=1e7), LinearBearing(150, kxx=1e7, kyy=1e7)],
                       unbalances=[Unbalance(75, 1e-4)])
    S = model.Matrices(0.0)
    b = [int(i) for k in (0, 75, 150) for i in model.NodeDofs(k)]
    sparse = CraigBampton(S.M, S.K, b, 6)
    monkeypatch.setattr(reduction, "DENSE_LIMIT", 10 ** 6)
    dense = CraigBampton(S.M, S.K, b, 6)
    np.testing.assert_allclose(sparse.modeFrequencies, dense.modeFrequencies, rtol=1e-9)
    assert sparse.firstNeglectedFrequency == pytest.approx(dense.firstNeglectedFrequency, rel=1e-9)


def test_bad_arguments(fe17):
    with pytest.raises(InputError, match="nModes = 61"):
        ReducedRotorModel(fe17, STATIONS, 61)
    with pytest.raises(InputError, match="stationNodes"):
        ReducedRotorModel(fe17, [], 4)
    with pytest.raises(InputError, match=r"stationNodes\[\] = 18"):
        ReducedRotorModel(fe17, [18], 4)
