"""Sparse eigen-solutions and solves of the matrix path against the dense LAPACK references.

The models are small (<= 276 coordinates) so that the dense references run in the test; the
sparse paths are forced where the automatic choice would still pick dense. Tolerances: the
sparse solvers iterate to machine precision (ARPACK tol = 0), so the eigenvalues agree with the
dense ones to the round-off of either, ~1e-9 relative at these sizes (cond(K) ~ 1e9); 1e-7 leaves
a margin. The reduced Campbell is compared at its own tolerance.
"""

import numpy as np
import pytest
import scipy.linalg as sla
import scipy.sparse as sps

import exurotor.analysis.reducedbasis as reducedbasis
import exurotor.analysis.sparseeigen as sparseeigen
from exurotor.analysis.campbell import Campbell
from exurotor.analysis.criticalspeeds import CriticalSpeeds
from exurotor.analysis.modalanalysis import ModalAnalysis
from exurotor.analysis.response import HarmonicResponse, UnbalanceResponse
from exurotor.analysis.sparseeigen import SparseDampedEigenvalues, UndampedModes
from exurotor.analysis.sparselinalg import FactorSparse, SparseSolve
from exurotor.analysis.statespace import DampedEigenvalues, SelectOscillatory, ZeroLevel
from exurotor.errors import InputError, NumericalError
from exurotor.model.components import Disc, LinearBearing, Unbalance
from exurotor.model.material import STEEL
from exurotor.model.rotor import RotorModel
from exurotor.model.shaft import ShaftElement

SPEED = 2000.0   # rad/s, gyroscopic splitting well visible


def _Rotor(nElements=68, bearings=True):
    """1 m, 40 mm steel shaft, 8 kg disc at 35 %, anisotropic bearings, the second cross-coupled."""
    shaft = [ShaftElement(1.0 / nElements, 0.04, STEEL) for _ in range(nElements)]
    b = [LinearBearing(0, kxx=2e7, kyy=3e7, cxx=200.0, cyy=200.0),
         LinearBearing(nElements, kxx=1e6, kyy=1.5e6, kxy=1e5, kyx=-1e5, cxx=600.0, cyy=600.0)]
    d = nElements * 6 // 17
    return RotorModel(shaft, discs=[Disc(d, 8.0, 0.08, 0.045)], bearings=b if bearings else [],
                      unbalances=[Unbalance(d, 2e-4)])


def test_undamped_modes_match_dense_eigh():
    m = _Rotor().Matrices(0.0)
    d = m.Dense()
    w2, Phi = UndampedModes(m.M, m.K, 16)
    ref = sla.eigh(0.5 * (d.K + d.K.T), d.M, eigvals_only=True)[:16]
    np.testing.assert_allclose(w2, ref, rtol=1e-7)
    # M-orthonormal shapes
    np.testing.assert_allclose(Phi.T @ (m.M @ Phi), np.eye(16), atol=1e-8)


def test_undamped_modes_of_a_free_rotor():
    # no bearings: K is singular (4 rigid-body modes at 0); the negative shift keeps the
    # factorisation regular and the flexible modes match the dense solve
    m = _Rotor(34, bearings=False).Matrices(0.0)
    d = m.Dense()
    w2, _ = UndampedModes(m.M, m.K, 8)
    ref = sla.eigh(d.K, d.M, eigvals_only=True)[:8]
    assert np.all(np.abs(w2[:4]) < 1e-6 * ref[4])
    np.testing.assert_allclose(w2[4:], ref[4:], rtol=1e-7)


def test_sparse_damped_eigenvalues_match_dense_state_space():
    m = _Rotor().Matrices(0.0)
    d = m.Dense()
    zero = ZeroLevel(m)
    lam, Phi = SparseDampedEigenvalues(m.M, m.K, m.C + SPEED * m.G, 12, zero)
    ref = DampedEigenvalues(d.M, d.K, d.C + SPEED * d.G, vectors=False)
    i, j = SelectOscillatory(lam, zero)[:12], SelectOscillatory(ref, zero)[:12]
    np.testing.assert_allclose(lam[i], ref[j], rtol=1e-7)
    # the vectors solve the quadratic problem: ||Q(lambda) phi|| small against its terms, to the
    # round-off eps * cond(K) ~ 1e-7 (measured 2e-10 ... 1.4e-8 for these four modes)
    for k in i[:4]:
        terms = (lam[k] ** 2 * (m.M @ Phi[:, k]), lam[k] * ((m.C + SPEED * m.G) @ Phi[:, k]),
                 m.K @ Phi[:, k])
        scale = sum(np.linalg.norm(t) for t in terms)
        assert np.linalg.norm(sum(terms)) < 1e-7 * scale


def test_modal_analysis_sparse_equals_dense_with_whirl():
    rotor = _Rotor()
    sp = ModalAnalysis(rotor, SPEED, nModes=10, method="sparse")
    de = ModalAnalysis(rotor, SPEED, nModes=10, method="dense")
    np.testing.assert_allclose(sp.eigenvalues, de.eigenvalues, rtol=1e-7)
    np.testing.assert_allclose(sp.dampingRatios, de.dampingRatios, atol=1e-9)
    assert sp.whirl == de.whirl
    assert "forward" in sp.whirl and "backward" in sp.whirl
    # automatic choice: above the crossover the sparse path, same numbers
    assert rotor.ndof > sparseeigen.DENSE_MODAL_MAX_DOF
    au = ModalAnalysis(rotor, SPEED, nModes=10)
    np.testing.assert_allclose(au.eigenvalues, sp.eigenvalues, rtol=1e-8)   # random Arnoldi start


def test_modal_analysis_sparse_needs_nmodes():
    with pytest.raises(InputError, match="nModes"):
        ModalAnalysis(_Rotor(17), 0.0, method="sparse")


def test_campbell_with_sparse_basis_matches_dense(monkeypatch):
    rotor = _Rotor(34)   # 140 coordinates: above both crossovers once patched
    speeds = np.linspace(0.0, 3000.0, 5)
    monkeypatch.setattr(reducedbasis, "DENSE_BASIS_MAX_DOF", 100)
    red = Campbell(rotor, speeds, nModes=12, tolerance=1e-8, track=False)
    ref = Campbell(rotor, speeds, nModes=12, method="dense", track=False)
    assert red.method == "reduced" and red.info["fullFallbacks"] == 0
    err = np.max(np.abs(np.sort_complex(red.eigenvalues) - np.sort_complex(ref.eigenvalues))
                 / np.abs(np.sort_complex(ref.eigenvalues)))
    assert err < 1e-6
    # the per-mode estimate bounds the true error of the reduced path (it is second order)
    assert err <= max(3 * red.info["maxErrorEstimate"], 1e-9)


def test_sparse_basis_grows_and_enriches(monkeypatch):
    # a 4-mode starting basis for 10 modes: the error control must grow or enrich the sparse
    # basis (more Lanczos modes, correction vectors) and still meet the tolerance
    rotor = _Rotor(34)   # 140 coordinates: above both crossovers once patched
    speeds = [0.0, 1500.0, 3000.0]
    monkeypatch.setattr(reducedbasis, "DENSE_BASIS_MAX_DOF", 100)
    red = Campbell(rotor, speeds, nModes=10, basisSize=4, tolerance=1e-7, track=False)
    ref = Campbell(rotor, speeds, nModes=10, method="dense", track=False)
    assert red.info["basisRebuilds"] + red.info["enrichments"] > 0
    np.testing.assert_allclose(np.sort_complex(red.eigenvalues), np.sort_complex(ref.eigenvalues),
                               rtol=1e-6)


def test_campbell_fallback_on_sparse_full_model(monkeypatch):
    # an unreachable tolerance with no enrichment: every speed goes to the full-model solver,
    # which above DENSE_MODAL_MAX_DOF is sparse Arnoldi; it must equal the dense reference
    rotor = _Rotor(34)   # 140 coordinates: above both crossovers once patched
    speeds = [0.0, 2000.0]
    red = Campbell(rotor, speeds, nModes=6, tolerance=1e-15, maxEnrichments=0, track=False)
    ref = Campbell(rotor, speeds, nModes=6, method="dense", track=False)
    assert red.info["fullFallbacks"] == 2
    np.testing.assert_allclose(red.eigenvalues, ref.eigenvalues, rtol=1e-7)


def test_refined_critical_speeds_sparse_equal_dense(monkeypatch):
    rotor = _Rotor(34)   # 140 coordinates: above both crossovers once patched
    cr = Campbell(rotor, np.linspace(0.0, 2000.0, 9), nModes=4)
    sparse = CriticalSpeeds(cr, system=rotor, refine=True)
    monkeypatch.setattr(sparseeigen, "DENSE_MODAL_MAX_DOF", 10 ** 6)
    dense = CriticalSpeeds(cr, system=rotor, refine=True)
    assert len(sparse) == len(dense) > 0
    for a, b in zip(sparse, dense):
        assert a.speed == pytest.approx(b.speed, rel=1e-8)
        assert a.whirl == b.whirl


def test_harmonic_response_sparse_equals_dense_unbalance():
    rotor = _Rotor()
    assert rotor.ndof > 200                     # HarmonicResponse takes the sparse LU
    q = HarmonicResponse(rotor, 1500.0, rotor.UnbalanceForce(1500.0), 1500.0)
    ref = UnbalanceResponse(rotor, [1500.0], method="dense")
    ld = rotor.lateralDofs
    np.testing.assert_allclose(q[ld[:, 0]], ref.X[0], rtol=1e-9)
    np.testing.assert_allclose(q[ld[:, 1]], ref.Y[0], rtol=1e-9)


def test_sparse_solve_and_singular_matrix():
    K = sps.diags([[-1.0] * 4, [2.0] * 5, [-1.0] * 4], [-1, 0, 1], format="csr")
    b = np.arange(5.0) + 1j
    np.testing.assert_allclose(SparseSolve(K, b), np.linalg.solve(K.toarray(), b), rtol=1e-12)
    f = FactorSparse(K + sps.csr_matrix(([3.0], ([0], [4])), shape=(5, 5)))
    A = K.toarray()
    A[0, 4] = 3.0
    np.testing.assert_allclose(f.SolveTransposed(b), np.linalg.solve(A.T, b), rtol=1e-12)
    S = sps.csr_matrix(np.ones((3, 3)))
    with pytest.raises(NumericalError, match="singular"):
        SparseSolve(S, np.ones(3))
