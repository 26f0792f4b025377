"""CreateFlexibleRotor(reducedModes='auto'), the default: full model below AUTO_MIN_COORDINATES, the
Craig–Bampton rotor with N from the cut-off rule above it, checked against the full FE matrix path."""

import math

import numpy as np
import pytest
import scipy.linalg as sl

import exudyn as exu

from exurotor.builders.eigen import ExudynEigenvalues
from exurotor.builders.flexible import CreateFlexibleRotor
from exurotor.builders.reduced import AUTO_MIN_COORDINATES
from exurotor.errors import InputError
from exurotor.model.components import Disc, LinearBearing, Unbalance
from exurotor.model.material import STEEL
from exurotor.model.modelio import LoadRotorModel
from exurotor.model.reduction import AUTO_CUTOFF_FACTOR
from exurotor.model.rotor import RotorModel
from exurotor.model.shaft import ShaftElement
from exurotor.modelfiles import ModelFile

SPEED = 2 * math.pi * 100.0   # rad/s


def _Shaft(n):
    """The fe17 benchmark rotor (1 m, 40 mm shaft, disc at 6/17, anisotropic cross-coupled bearing) on n elements."""
    disc = int(round(6 * n / 17))
    return RotorModel([ShaftElement(1.0 / n, 0.04, STEEL)] * n, discs=[Disc(disc, 8.0, 0.08, 0.045)],
                      bearings=[LinearBearing(0, kxx=2e7, kyy=3e7, cxx=200.0, cyy=200.0),
                                LinearBearing(n, kxx=1e6, kyy=1.5e6, kxy=1e5, kyx=-1e5, cxx=600.0, cyy=600.0)],
                      unbalances=[Unbalance(disc, 2e-4)])


@pytest.fixture(scope="module")
def shaft34():
    return _Shaft(34)


def _ForwardModes(model, W, count):
    S = model.Matrices(W).Dense()
    n = model.ndof
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(S.M, S.K), -np.linalg.solve(S.M, S.C + W * S.G)]])
    lam = sl.eigvals(A)
    lam = lam[lam.imag > 0]
    return lam[np.argsort(lam.imag)][:count]


def _Built(model, **kwargs):
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, model, speed=SPEED, **kwargs)
    mbs.Assemble()
    return mbs, items


def test_small_model_stays_full_and_identical():
    # the 17-element rig (72 coordinates < AUTO_MIN_COORDINATES): the default builds the full model,
    # and Exudyn's eigenvalues are exactly those of reducedModes=None
    rotor = LoadRotorModel(ModelFile("fe17_benchmark.toml"))
    assert rotor.ndof < AUTO_MIN_COORDINATES
    mbsA, itemsA = _Built(rotor)
    mbsF, itemsF = _Built(rotor, reducedModes=None)
    assert itemsA.reduction is None and itemsA.rotorModel is itemsF.rotorModel
    assert np.array_equal(ExudynEigenvalues(mbsA), ExudynEigenvalues(mbsF))


@pytest.mark.parametrize("bandwidth", [None, 500.0])
def test_auto_reduced_eigenvalues_within_the_error_estimate(shaft34, bandwidth):
    # 34 elements (140 coordinates): reduced by default with N from the cut-off rule (15x the
    # frequency of interest: 100 Hz spin, or a 500 Hz law bandwidth)
    mbs, items = _Built(shaft34, reducedBandwidth=bandwidth)
    rep = items.reduction
    f = 100.0 if bandwidth is None else bandwidth
    assert rep is not None and rep.frequencyOfInterest == pytest.approx(f)
    modes = items.rotorModel.basis.modeFrequencies / (2 * math.pi)
    # the rule: the cut-off reaches 15 f with the fewest modes (one mode fewer stays below it)
    assert rep.cutoffFrequency >= AUTO_CUTOFF_FACTOR * f > modes[rep.nModes - 3]
    assert items.rotorModel.ndof == 12 + rep.nModes
    # undamped non-rotating modes: the true relative eigenvalue error (against the full model's
    # symmetric K, as the estimate uses) is below the rigorous bound and matches the quadratic
    # estimate to 5 % (measured 1e-3)
    S = shaft34.Matrices(0.0).Dense()
    lamFull = sl.eigh(0.5 * (S.K + S.K.T), S.M, eigvals_only=True)[:4]
    est = rep.errorEstimate
    err = ((2 * math.pi * est.frequencies) ** 2 - lamFull) / lamFull
    assert np.all(err > 0) and np.all(err <= est.relativeBound)
    assert np.allclose(err, est.relativeEstimate, rtol=5e-2)
    # Exudyn's eigenvalues of the reduced rotor at 100 Hz spin (damping, gyroscopic, cross-coupling)
    # against the full FE matrix path: within the estimate of lambda = omega^2 (first order:
    # |d omega / omega| = d lambda / (2 lambda); measured 0.5x the estimate)
    lam = ExudynEigenvalues(mbs)
    lam = lam[lam.imag > 0]
    lam = lam[np.argsort(lam.imag)][:4]
    full = _ForwardModes(shaft34, SPEED, 4)
    assert np.all(np.abs(lam - full) / np.abs(full) <= est.relativeEstimate)


def test_auto_keeps_the_full_model_for_a_varying_speed(shaft34):
    # a free spin: the speed range is not known when the rotor is built
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, shaft34, speed=SPEED, drive="none")
    assert items.reduction is None and items.rotorModel.ndof == shaft34.ndof


def test_reduced_modes_input_errors(shaft34):
    with pytest.raises(InputError, match="reducedModes"):
        CreateFlexibleRotor(exu.SystemContainer().AddSystem(), shaft34, speed=SPEED, reducedModes="fast")
    with pytest.raises(InputError, match="reducedBandwidth"):
        CreateFlexibleRotor(exu.SystemContainer().AddSystem(), shaft34, speed=SPEED, reducedBandwidth=-1.0)
