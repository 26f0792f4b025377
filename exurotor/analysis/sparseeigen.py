"""Sparse shift-invert eigen-solvers of the matrix path (ARPACK through scipy).

Two problems, both solved for the few modes nearest a shift ``sigma`` with one sparse LU of an
n x n matrix (a rotor's matrices are banded, so time and memory grow like n):

* :func:`UndampedModes`: lowest modes of ``K phi = w^2 M phi`` (symmetric part of K), implicitly
  restarted Lanczos (``eigsh``) on ``(K - sigma M)^-1 M``;
* :func:`SparseDampedEigenvalues`: eigenvalues of ``lambda^2 M + lambda D + K`` nearest sigma,
  implicitly restarted Arnoldi (``eigs``) on ``(A - sigma B)^-1 B`` of the first-order pencil
  ``A = [[0, I], [-K, -D]]``, ``B = [[I, 0], [0, M]]``. Applying it takes one solve with the
  quadratic pencil ``Q(sigma) = sigma^2 M + sigma D + K`` (n x n), never the 2n x 2n matrix. A
  singular M (massless coordinates) is fine: its infinite eigenvalues map to 0 and are not found.

The shift is a small negative number, ``sigma = -mu`` with ``mu = 1e-6 sqrt(||K|| / ||M||)``
(the rigid-body zero level of :mod:`exurotor.analysis.statespace`) for the quadratic problem and
``mu^2`` for the undamped one: far below the lowest flexible mode, so the convergence is that
of a zero shift, yet ``K - sigma M`` stays non-singular for a free rotor. Where rigid-body modes
are found (a free rotor, K singular) that matrix is nearly singular and the flexible modes lose
digits (~1e-6 relative); the solve is then repeated once with the shift at half the lowest
flexible eigenvalue found, which keeps the factorisation as well conditioned as for a supported
rotor.

ARPACK was chosen over LOBPCG (needs a preconditioner and a block size; slow on the clustered
gyroscopic pairs) and over a dense solver on a reduced model (that is what
:mod:`exurotor.analysis.reducedbasis` does with these modes). The dense solvers of
:mod:`exurotor.analysis.statespace` remain the reference.
"""


import numpy as np
import scipy.sparse as sps

from ..errors import NumericalError
from .sparselinalg import FactorSparse
from ..model.size import CheckModelSize
from ..model.base import SystemMatrices
from .statespace import DampedEigenvalues, SelectOscillatory, ZeroLevel

__all__ = ["DENSE_MODAL_MAX_DOF", "UndampedModes", "SparseDampedEigenvalues", "FullDampedModes"]

#: up to this many coordinates the damped modes of the full model come from the dense state
#: space (all 2n eigenvalues), above it from sparse Arnoldi (crossover measured by
#: benchmarks/bench_scaling.py: about 70-140 coordinates on the project's machine)
DENSE_MODAL_MAX_DOF = 96

#: Arnoldi/Lanczos restarts allowed (scipy's default is 10 n, far more than ever needed here)
_MAX_ITERATIONS = 2000


def _StartVector(size):
    """ARPACK's start vector: pseudo-random but fixed, so that a result is reproducible.

    (ARPACK's own is random per call: two runs, or a serial and a parallel sweep, would differ
    in the last digits.) Random rather than constant, so that it is not orthogonal to a mode.
    """
    return np.random.default_rng(20261216).standard_normal(size)


def _Shift(K, M):
    """mu > 0: sigma = -mu is the shift of the quadratic problem (see module docstring)."""
    mu = ZeroLevel(SystemMatrices(M, K, None, None))        # reads K and M only
    return mu if mu > 0 else 1.0


def _Csr(A):
    return A.tocsr() if sps.issparse(A) else sps.csr_matrix(np.asarray(A, dtype=float))


def _Lanczos(Ks, M, nModes, mu, where):
    """eigsh in shift-invert mode about -mu with one sparse LU of Ks + mu M."""
    import scipy.sparse.linalg as spla
    n = M.shape[0]
    fact = FactorSparse((Ks + mu * M).tocsc(), where)
    op = spla.LinearOperator((n, n), matvec=fact.Solve, dtype=float)
    try:
        return spla.eigsh(Ks, k=nModes, M=M, sigma=-mu, which="LM", OPinv=op, maxiter=_MAX_ITERATIONS,
                          v0=_StartVector(n))
    except spla.ArpackNoConvergence as e:
        raise NumericalError(f"{where}: sparse Lanczos did not converge for {nModes} undamped modes "
                             f"of the {n}-coordinate model ({len(e.eigenvalues)} converged)") from None
    except spla.ArpackError as e:
        raise NumericalError(f"{where}: sparse Lanczos failed ({e}); is M positive definite?") from None


def UndampedModes(M, K, nModes, where="UndampedModes"):
    """Lowest ``nModes`` undamped modes of ``(K + K^T)/2 phi = w^2 M phi`` (sparse Lanczos).

    Args:
        M: mass matrix (n x n, symmetric positive definite), sparse or dense.
        K: stiffness matrix (n x n); its symmetric part is used.
        nModes: number of modes (1 <= nModes < n).
        where: name used in error messages.

    Returns:
        (w2, Phi): squared circular frequencies (rad^2/s^2), ascending, and M-orthonormal mode
        shapes (n x nModes).

    Raises:
        NumericalError: ARPACK did not converge, or M is not positive definite.
    """
    M, K = _Csr(M), _Csr(K)
    Ks = ((K + K.T) * 0.5).tocsr()
    mu = _Shift(Ks, M) ** 2
    w2, Phi = _Lanczos(Ks, M, nModes, mu, where)
    rigid = w2 < 1e3 * mu
    if np.any(rigid) and not np.all(rigid):
        w2, Phi = _Lanczos(Ks, M, nModes, 0.5 * float(np.min(w2[~rigid])), where)
    o = np.argsort(w2)
    w2, Phi = w2[o], Phi[:, o]
    # ARPACK returns M-orthonormal vectors; renormalise against round-off
    mm = np.einsum("ij,ij->j", Phi, np.asarray(M @ Phi))
    if np.any(mm <= 0.0):
        raise NumericalError(f"{where}: M is not positive definite (phi^T M phi <= 0)")
    return w2, Phi / np.sqrt(mm)


def SparseDampedEigenvalues(M, K, D, nModes, zero=0.0, where="damped modes"):
    """The lowest ``nModes`` oscillatory eigenvalues of ``lambda^2 M + lambda D + K`` (sparse).

    Shift-invert Arnoldi (module docstring) for the eigenvalues nearest 0; the number of
    eigenvalues asked for grows until ``nModes`` oscillatory ones (Im lambda > 0, above the
    rigid-body ``zero`` level) are found *and* the disc searched, of radius R about the shift,
    reaches 1.5 times the highest damped frequency kept. Every eigenvalue inside the disc is found,
    so a mode below the highest kept damped frequency can be missed only if it lies outside the
    disc, i.e. has a damping ratio above 0.74 (sqrt(1 - 1/1.5^2)).

    Args:
        M, K: mass (kg) and stiffness (N/m) matrices (n x n), sparse or dense.
        D: velocity matrix C + speed*G (N s/m).
        nModes: number of oscillatory modes wanted (>= 1).
        zero: rigid-body zero level |lambda| (1/s), see ``statespace.ZeroLevel``.
        where: name used in error messages.

    Returns:
        (lam, Phi): all eigenvalues found inside the disc (complex, 1/s; both halves of each
        conjugate pair and real ones) and the displacement parts of their eigenvectors (n x len).
        Select the oscillatory modes with ``statespace.SelectOscillatory``.

    Raises:
        NumericalError: ARPACK did not converge, or Q(sigma) is singular.
    """
    M, K, D = _Csr(M), _Csr(K), _Csr(D)
    lam, Z = _Arnoldi(M, K, D, nModes, zero, -_Shift(K, M), where)
    rigid = np.abs(lam) <= zero
    if np.any(rigid) and not np.all(rigid):
        lam, Z = _Arnoldi(M, K, D, nModes, zero, -0.5 * float(np.min(np.abs(lam[~rigid]))), where)
    return lam, Z


def _Arnoldi(M, K, D, nModes, zero, sigma, where):
    """eigs on (A - sigma B)^-1 B about the real shift sigma; the disc of found eigenvalues."""
    import scipy.sparse.linalg as spla
    n = M.shape[0]
    Q = (K + sigma * D + (sigma * sigma) * M).tocsc()
    fact = FactorSparse(Q, where)
    Ds = (D + sigma * M).tocsr()

    def Apply(x):
        # (A - sigma B)^-1 B x for x = [x1; x2]: B x = [x1; M x2]
        x = np.asarray(x).ravel()
        a, b = x[:n], M @ x[n:]
        y1 = fact.Solve(-(b + Ds @ a))
        return np.concatenate([y1, a + sigma * y1])

    op = spla.LinearOperator((2 * n, 2 * n), matvec=Apply, dtype=float)
    k = min(2 * nModes + 6, 2 * n - 2)
    while True:
        try:
            theta, Z = spla.eigs(op, k=k, which="LM", maxiter=_MAX_ITERATIONS, v0=_StartVector(2 * n))
        except spla.ArpackNoConvergence as e:
            # repeated eigenvalues (isotropic rotor at rest: double conjugate pairs) can leave one
            # Ritz value short of k; the converged ones are exact, the disc test below decides
            theta, Z = e.eigenvalues, e.eigenvectors
            if len(theta) < min(k, 2 * nModes):
                raise NumericalError(f"{where}: sparse Arnoldi did not converge for {k} eigenvalues "
                                     f"of the {n}-coordinate model ({len(theta)} converged)") from None
        ok = theta != 0
        lam = sigma + 1.0 / theta[ok]
        Z = Z[:, ok]
        wd = lam.imag[SelectOscillatory(lam, zero)]
        radius = float(np.max(np.abs(lam - sigma))) if len(lam) else 0.0
        enough = len(wd) >= nModes and radius >= 1.5 * wd[nModes - 1]
        if enough or k >= 2 * n - 2:
            break
        k = min(2 * k, 2 * n - 2)
    if not np.all(np.isfinite(lam)):
        raise NumericalError(f"{where}: sparse Arnoldi returned non-finite eigenvalues")
    # keep the disc of eigenvalues all of whose members are certainly found
    inside = np.abs(lam - sigma) <= radius
    return lam[inside], Z[:n, inside]

def FullDampedModes(mats, speed, nModes, zero, where, method="auto"):
    """Damped eigenvalues of the full model at one speed: dense state space or sparse Arnoldi.

    Args:
        mats: SystemMatrices at this speed.
        speed: spin speed (rad/s) multiplying G.
        nModes: oscillatory modes wanted (int), or None for all (dense only).
        zero: rigid-body zero level (1/s).
        where: name used in error messages.
        method: "auto" (dense up to :data:`DENSE_MODAL_MAX_DOF` coordinates or for all modes,
            else sparse), "dense" or "sparse".

    Returns:
        (lam, Phi) as :func:`exurotor.analysis.statespace.DampedEigenvalues` (dense: all
        eigenvalues; sparse: those of the searched disc, see :func:`SparseDampedEigenvalues`).

    Raises:
        ModelSizeError: the dense path would not fit in memory (give nModes for the sparse one).
    """
    n = mats.M.shape[0]
    if method == "auto":
        method = "dense" if nModes is None or n <= DENSE_MODAL_MAX_DOF or 2 * nModes + 8 >= 2 * n else "sparse"
    if method == "sparse" and nModes is not None and 2 * nModes + 8 < 2 * n:
        return SparseDampedEigenvalues(mats.M, mats.K, mats.C + speed * mats.G, nModes, zero, where)
    CheckModelSize(n, "modal", where=where, nModes=nModes, dense=True)
    d = mats.Dense()
    return DampedEigenvalues(d.M, d.K, d.C + speed * d.G)
