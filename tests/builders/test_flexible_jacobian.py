"""The FE rotor object's Jacobian path and its stored matrices: Exudyn's eigenvalues (which use the
object's Jacobian) against the state space of the same model's own matrices (the matrix path)."""

import math
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg as sl

import exudyn as exu

from exurotor.builders.eigen import ExudynEigenvalues
from exurotor.builders.flexible import CreateFlexibleRotor
from exurotor.model.modelio import LoadRotorModel

MODEL = Path(__file__).resolve().parents[2] / "models" / "fe17_benchmark.toml"
SPEED = 2 * math.pi * 100.0


@pytest.fixture(scope="module")
def rotor():
    return LoadRotorModel(MODEL)


def _StateSpaceEigenvalues(model, W):
    S = model.Matrices(W)
    M, K, C, G = (np.asarray(A.toarray() if hasattr(A, "toarray") else A, dtype=float)
                  for A in (S.M, S.K, S.C, S.G))
    n = M.shape[0]
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(M, K), -np.linalg.solve(M, C + W * G)]])
    lam = sl.eigvals(A)
    lam = lam[lam.imag > 1e-9 * np.abs(lam)]
    return lam[np.argsort(lam.imag)]


def test_rotor_object_without_force_function_has_an_analytic_jacobian(rotor):
    # prescribed speed + symbolic unbalance: no force function, yet a Jacobian function, so that
    # Exudyn does not differentiate the object numerically (n residuals, a dense n x n block)
    mbs = exu.SystemContainer().AddSystem()
    items = CreateFlexibleRotor(mbs, rotor, speed=SPEED)
    obj = mbs.GetObject(items.object)
    assert obj["forceUserFunction"] == 0
    assert obj["jacobianUserFunction"] != 0
    mbs.Assemble()
    lam = ExudynEigenvalues(mbs)
    ref = _StateSpaceEigenvalues(rotor, SPEED)
    assert lam.shape == ref.shape == (rotor.ndof,)
    # the Jacobian is K and D themselves: the eigen-solver's round-off alone (measured 1.7e-11);
    # a missing gyroscopic term would move the tilt modes by ~1e-2
    assert np.max(np.abs(lam - ref) / np.abs(ref)) < 1e-8


def test_reduced_rotor_matrices_without_round_off_keep_its_eigenvalues(rotor):
    # the Craig-Bampton projections leave round-off (~1e-18..1e-13 of the largest entry) where the
    # exact value is zero; the builder drops it. Reference: the reduced model's own state space
    for W in (0.0, SPEED):
        mbs = exu.SystemContainer().AddSystem()
        items = CreateFlexibleRotor(mbs, rotor, speed=W, reducedModes=8)
        model = items.rotorModel
        K = model.Matrices(W).K
        nExact = np.count_nonzero(np.asarray(K.toarray() if hasattr(K, "toarray") else K))
        stored = mbs.GetObject(items.object)["stiffnessMatrix"].GetPythonObject()["triplets"]
        # the interface-mode stiffness is block-diagonal: most nonzeros of the projection are round-off
        assert len(stored) < nExact / 2
        mbs.Assemble()
        lam = ExudynEigenvalues(mbs)
        ref = _StateSpaceEigenvalues(model, W)
        assert lam.shape == ref.shape
        assert np.max(np.abs(lam - ref) / np.abs(ref)) < 1e-8
