"""First-order state space of a linear rotor and its damped eigen-solution (the one source).

``M q'' + (C + speed*G) q' + K q = f`` becomes ``s' = S s + b`` with ``s = [q; q']`` and

    S = [[0, I], [-M^-1 K, -M^-1 (C + speed G)]]   (2n x 2n).

:func:`StateMatrix` builds S; :func:`DampedEigenvalues` returns its eigenvalues (1/s) and the
displacement part of the right eigenvectors, and also copes with a mass matrix that is not
positive definite (massless coordinates) through the generalised problem. The modal analysis,
the complex modes and the validation suite all use these two functions.

Example:
    >>> import numpy as np
    >>> lam, _ = DampedEigenvalues(np.eye(1), 4.0 * np.eye(1), np.zeros((1, 1)))
    >>> sorted(lam.imag.round(6).tolist())
    [-2.0, 2.0]
"""

import math

import numpy as np
import scipy.linalg as sla

from ..errors import InputError, NumericalError
from ..model.size import CheckModelSize

__all__ = ["StateMatrix", "DampedEigenvalues"]

#: an eigenvalue with |Im| below this fraction of |lambda| counts as real (overdamped / rigid)
_REAL_TOLERANCE = 1e-9
#: eigenvalues below this fraction of sqrt(||K||/||M||) are rigid-body zeros
_ZERO_FRACTION = 1e-6


def DenseArray(A):
    """``A`` (ndarray or scipy.sparse matrix) as a dense float ndarray."""
    return np.asarray(A.toarray() if hasattr(A, "toarray") else A, dtype=float)


def _Rows(A):
    """Number of rows of a matrix given in any form (before converting it to a dense array)."""
    shape = A.shape if hasattr(A, "shape") else np.shape(A)
    return max(int(shape[0]) if len(shape) else 1, 1)


def _CheckSquare(M, K, D):
    n = M.shape[0]
    for name, A in (("M", M), ("K", K), ("D", D)):
        if A.ndim != 2 or A.shape != (n, n):
            raise InputError(f"state space: {name} has shape {A.shape}: must be ({n}, {n}) like M")
    return n


def _Assemble(MiK, MiD):
    n = MiK.shape[0]
    S = np.zeros((2 * n, 2 * n))
    S[:n, n:] = np.eye(n)
    S[n:, :n] = -MiK
    S[n:, n:] = -MiD
    return S


def _CholeskyState(M, K, D):
    """S via a Cholesky factor of M; None if M is not symmetric positive definite."""
    if not np.array_equal(M, M.T):
        return None             # cho_factor would silently read one triangle only
    try:
        cf = sla.cho_factor(M)
    except np.linalg.LinAlgError:
        return None
    return _Assemble(sla.cho_solve(cf, K), sla.cho_solve(cf, D))


def StateMatrix(M, K, C, G=None, speed=0.0):
    """First-order state matrix S = [[0, I], [-M^-1 K, -M^-1 (C + speed G)]] (2n x 2n).

    Args:
        M, K, C: mass (kg), stiffness (N/m) and damping (N s/m) matrices (n x n), dense or sparse.
        G: gyroscopic matrix (kg m^2 per rad/s of speed), or None.
        speed: spin speed (rad/s) multiplying G.

    Returns:
        (2n, 2n) float array. M^-1 comes from a Cholesky factor, or from an LU solve if M is
        symmetric but not positive definite (or not symmetric).

    Raises:
        InputError: matrices of different shapes.
        NumericalError: M is singular.

    Example:
        >>> S = StateMatrix(np.eye(1), 4.0 * np.eye(1), np.zeros((1, 1)))
        >>> sorted(np.linalg.eigvals(S).imag.round(6).tolist())
        [-2.0, 2.0]
    """
    CheckModelSize(_Rows(M), "modal", where="StateMatrix", nModes=None)
    M, K, C = DenseArray(M), DenseArray(K), DenseArray(C)
    D = C if G is None else C + speed * DenseArray(G)
    _CheckSquare(M, K, D)
    S = _CholeskyState(M, K, D)
    if S is None:
        try:
            MiKD = np.linalg.solve(M, np.hstack([K, D]))
        except np.linalg.LinAlgError:
            raise NumericalError("StateMatrix: the mass matrix M is singular") from None
        n = M.shape[0]
        S = _Assemble(MiKD[:, :n], MiKD[:, n:])
    return S


def DampedEigenvalues(M, K, D, vectors=True):
    """All eigenvalues of ``lambda^2 M + lambda D + K`` (first-order state space, dense).

    Args:
        M, K: mass (kg) and stiffness (N/m) matrices (n x n).
        D: velocity matrix C + speed*G (N s/m) (n x n).
        vectors: also return the displacement parts of the right eigenvectors.

    Returns:
        lam (complex, 1/s) of length 2n, or fewer if M is singular (the infinite eigenvalues
        of massless coordinates are dropped); with ``vectors``, ``(lam, Phi)`` where Phi is
        (n, len(lam)), column j the displacement part of eigenvector j (unnormalised).

    Raises:
        NumericalError: the eigen-solver returned non-finite eigenvalues.
        ModelSizeError: the 2n x 2n state space would not fit in memory (use the sparse path,
            :func:`exurotor.analysis.sparseeigen.SparseDampedEigenvalues`).

    Example:
        >>> lam = DampedEigenvalues(np.eye(1), 4.0 * np.eye(1), np.zeros((1, 1)), vectors=False)
        >>> sorted(lam.imag.round(6).tolist())
        [-2.0, 2.0]
    """
    CheckModelSize(_Rows(M), "modal", where="DampedEigenvalues", nModes=None)
    M, K, D = DenseArray(M), DenseArray(K), DenseArray(D)
    n = _CheckSquare(M, K, D)
    A = _CholeskyState(M, K, D)
    if A is not None:
        out = sla.eig(A, check_finite=False, right=vectors)
        lam, Z = out if vectors else (out, None)
    else:
        # M not positive definite (massless coordinates): generalised problem, drop infinities
        A = _Assemble(K, D)
        B = np.zeros((2 * n, 2 * n))
        B[:n, :n] = np.eye(n)
        B[n:, n:] = M
        out = sla.eig(A, B, check_finite=False, right=vectors)
        lam, Z = out if vectors else (out, None)
        ok = np.isfinite(lam)
        lam = lam[ok]
        Z = Z[:, ok] if vectors else None
    if not np.all(np.isfinite(lam)):
        raise NumericalError("state-space eigen-analysis returned non-finite eigenvalues")
    return (lam, Z[:n]) if vectors else lam


def ZeroLevel(mats):
    """|lambda| below which an eigenvalue is a rigid-body zero (1e-6 of sqrt(||K|| / ||M||)).

    Free rotors have defective zero eigenvalues that the eigen-solver returns as small complex
    pairs of size ~sqrt(eps) times the frequency scale; they are not modes.
    """
    def Norm(A):
        A = abs(A)
        return float(np.max(np.asarray(A.sum(axis=0)))) if A.shape[0] else 0.0
    k, m = Norm(mats.K), Norm(mats.M)
    return _ZERO_FRACTION * math.sqrt(k / m) if m > 0 and k > 0 else 0.0


def SelectOscillatory(lam, zero=0.0):
    """Indices of eigenvalues with Im > 0 (not real, not a rigid-body zero), sorted by Im."""
    mag = np.abs(lam)
    osc = (lam.imag > _REAL_TOLERANCE * np.maximum(mag, 1e-300)) & (mag > zero)
    idx = np.nonzero(osc)[0]
    return idx[np.argsort(lam.imag[idx], kind="stable")]
