"""Sparse direct solves of the matrix path: one factorisation, many right-hand sides.

A rotor model's matrices are banded after ordering (a shaft couples neighbouring nodes only), so a
sparse LU (SuperLU through ``scipy.sparse.linalg.splu``) costs O(n) in time and memory where a
dense LU costs O(n^3) and O(n^2). :func:`FactorSparse` returns a reusable factorisation with
checks (singular matrix, non-finite result) and :func:`SparseSolve` is the one-shot form, e.g. for
a static deflection ``K q = f``. Dense input is accepted and factored densely (small systems).

Example:
    >>> import scipy.sparse as sps
    >>> K = sps.diags([[-1.0] * 3, [2.0] * 4, [-1.0] * 3], [-1, 0, 1])
    >>> SparseSolve(K, np.ones(4)).round(6).tolist()
    [2.0, 3.0, 3.0, 2.0]
"""

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sps

from ..errors import InputError, NumericalError

__all__ = ["SparseFactor", "FactorSparse", "SparseSolve"]


class SparseFactor:
    """LU factorisation of a square matrix, sparse (SuperLU) or dense (LAPACK).

    Use :func:`FactorSparse` to make one. ``Solve(b)`` and ``SolveTransposed(b)`` accept a vector
    or a matrix of right-hand sides (real or complex) and raise :class:`NumericalError` if the
    solution is not finite.

    Attributes:
        n: size of the matrix.
        isSparse: True if factored by SuperLU.
        dtype: float or complex (the matrix's type).
    """

    def __init__(self, A, where):
        self.where = where
        self.n = A.shape[0]
        self.isSparse = sps.issparse(A)
        self.dtype = np.result_type(A.dtype, np.float64)
        if self.isSparse:
            import scipy.sparse.linalg as spla
            try:
                self._lu = spla.splu(sps.csc_matrix(A, dtype=self.dtype))
            except RuntimeError as e:          # SuperLU: "Factor is exactly singular"
                raise NumericalError(f"{where}: the {self.n} x {self.n} matrix is singular ({e})") from None
        else:
            A = np.asarray(A, dtype=self.dtype)
            if not np.all(np.isfinite(A)):
                raise NumericalError(f"{where}: the matrix has non-finite entries")
            self._lu = sla.lu_factor(A, check_finite=False)
            if np.any(np.diag(self._lu[0]) == 0.0):
                raise NumericalError(f"{where}: the {self.n} x {self.n} matrix is singular")

    def _Apply(self, b, transposed):
        b = np.asarray(b)
        if b.shape[0] != self.n:
            raise InputError(f"{self.where}: right-hand side has {b.shape[0]} rows: must be {self.n}")
        if np.iscomplexobj(b) and self.dtype != complex:
            return self._Apply(b.real, transposed) + 1j * self._Apply(b.imag, transposed)
        b = b.astype(self.dtype, copy=False)
        if self.isSparse:
            x = self._lu.solve(b, trans="T" if transposed else "N")
        else:
            x = sla.lu_solve(self._lu, b, trans=1 if transposed else 0, check_finite=False)
        if not np.all(np.isfinite(x)):
            raise NumericalError(f"{self.where}: the solution is not finite (matrix nearly singular)")
        return x

    def Solve(self, b):
        """x with A x = b."""
        return self._Apply(b, False)

    def SolveTransposed(self, b):
        """x with A^T x = b (plain transpose, also for a complex A)."""
        return self._Apply(b, True)


def FactorSparse(A, where="FactorSparse"):
    """Factor a square matrix once for many solves (sparse LU for a scipy.sparse matrix).

    Args:
        A: (n, n) ``scipy.sparse`` matrix or dense array, real or complex.
        where: name used in error messages.

    Returns:
        :class:`SparseFactor`.

    Raises:
        InputError: A is not square.
        NumericalError: A is singular.
    """
    if len(A.shape) != 2 or A.shape[0] != A.shape[1]:
        raise InputError(f"{where}: matrix has shape {A.shape}: must be square")
    return SparseFactor(A, where)


def SparseSolve(A, b, where="SparseSolve"):
    """Solve ``A x = b`` (sparse LU for a scipy.sparse A, dense LU otherwise).

    Args:
        A: (n, n) matrix, e.g. a stiffness matrix ``RotorModel.Matrices(speed).K`` (N/m).
        b: (n,) or (n, m) right-hand side(s), e.g. forces (N).
        where: name used in error messages.

    Returns:
        x with the shape of b.
    """
    return FactorSparse(A, where).Solve(b)
