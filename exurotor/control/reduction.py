"""Pseudo-modal reduction of a first-order linear system with complex-term separation (real result).

For ``x' = A x + B u, y = C x`` the kept modes (right eigenvectors ``v``, left eigenvectors ``l``
with ``l^H v = 1``) give the complex modal coordinates ``eta = l^H x``. Complex-term separation
(Christensen & Santos) writes each conjugate pair with the real coordinates ``a = 2 Re eta``,
``b = -2 Im eta``, so that the pair's part of the state is ``x = Re(v) a + Im(v) b``. The reduced
model ``z = W^T x``, ``x ~ T z`` with ``T = [Re v, Im v, ...]`` and ``W^T = [2 Re l^H; -2 Im l^H; ...]``
is real, ``A_r = W^T A T`` is block diagonal with blocks ``[[sigma, omega], [-omega, sigma]]`` and
holds the kept eigenvalues exactly; the neglected modes are truncated (their static contribution
is not kept).
"""

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from ..checks import CheckInteger, CheckNonNegative
from ..errors import InputError, NumericalError

__all__ = ["ReducedModel", "PseudoModalReduction"]


@dataclass
class ReducedModel:
    """Real reduced model ``z' = A z + B u, y = C z`` (2 states per kept mode).

    Attributes:
        A, B, C: real matrices (2m x 2m), (2m x nu), (ny x 2m).
        eigenvalues: kept eigenvalues (Im > 0), (m,).
        T: real right basis (n x 2m), x ~ T z; W: real left basis (2m x n), z = W x.
        modeIndices: indices of the kept modes among the full model's eigenvalues.
    """
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    eigenvalues: np.ndarray
    T: np.ndarray
    W: np.ndarray
    modeIndices: np.ndarray

    @property
    def nModes(self):
        """Number of kept modes (conjugate pairs)."""
        return len(self.eigenvalues)

    def StateSpace(self):
        """The reduced model as a python-control StateSpace."""
        import control
        return control.ss(self.A, self.B, self.C, np.zeros((self.C.shape[0], self.B.shape[1])))


def PseudoModalReduction(A, B, C, nModes=4, modes=None, minFrequency=None):
    """Keep ``nModes`` oscillatory modes of ``(A, B, C)`` as a real reduced model.

    Args:
        A: state matrix (n x n), real. B: input matrix (n x nu). C: output matrix (ny x n).
        nModes: number of modes (conjugate pairs) kept, the lowest by damped frequency (>= 1).
        modes: explicit indices into the lowest-frequency-ordered oscillatory modes instead.
        minFrequency: ignore eigenvalues with Im below this (rad/s), >= 0; default 1e-6 times the
            largest |eigenvalue| (eigenvalues with a smaller Im count as real: not modes).

    Returns:
        :class:`ReducedModel`.

    Example:
        >>> A = np.array([[0, 1.0], [-100.0, -0.2]]); B = np.array([[0.0], [1.0]]); C = np.array([[1.0, 0.0]])
        >>> r = PseudoModalReduction(A, B, C, nModes=1)
        >>> bool(np.allclose(np.linalg.eigvals(r.A), np.linalg.eigvals(A)))
        True
    """
    w = "PseudoModalReduction"
    A = np.asarray(A, float)
    B = np.asarray(B, float)
    C = np.asarray(C, float)
    n = A.shape[0]
    if A.shape != (n, n) or B.ndim != 2 or B.shape[0] != n or C.ndim != 2 or C.shape[1] != n:
        raise InputError(f"{w}: shapes A {A.shape}, B {B.shape}, C {C.shape}: need A (n, n), B (n, nu), C (ny, n)")
    nModes = CheckInteger("nModes", nModes, low=1, where=w)
    lam, VL, VR = sla.eig(A, left=True, right=True)
    if not np.all(np.isfinite(lam)):
        raise NumericalError(f"{w}: non-finite eigenvalues")
    scale = np.max(np.abs(lam)) if lam.size else 1.0
    fmin = 1e-6 * scale if minFrequency is None else CheckNonNegative("minFrequency", minFrequency, where=w)
    osc = np.nonzero(lam.imag > fmin)[0]
    osc = osc[np.argsort(lam.imag[osc], kind="stable")]
    if modes is None:
        if nModes > osc.size:
            raise InputError(f"{w}: nModes = {nModes}: the system has only {osc.size} oscillatory modes")
        keep = osc[:nModes]
    else:
        idx = [CheckInteger(f"modes[{i}]", m, low=0, high=osc.size - 1, where=w) for i, m in enumerate(modes)]
        keep = osc[idx]
    Tc, Wc = [], []
    for k in keep:
        v = VR[:, k]
        l = VL[:, k]
        s = np.vdot(l, v)                      # l^H v
        if abs(s) < 1e-14 * np.linalg.norm(l) * np.linalg.norm(v):
            raise NumericalError(f"{w}: mode {k} is defective (l^H v ~ 0)")
        l = l / np.conj(s)                     # now l^H v = 1
        lh = l.conj()
        Tc += [v.real, v.imag]
        Wc += [2.0 * lh.real, -2.0 * lh.imag]
    T = np.column_stack(Tc)
    W = np.vstack(Wc)
    Ar = W @ A @ T
    return ReducedModel(A=Ar, B=W @ B, C=C @ T, eigenvalues=lam[keep], T=T, W=W, modeIndices=keep)
