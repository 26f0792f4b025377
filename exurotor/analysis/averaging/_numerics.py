"""Numerical helpers of the averaging package: lazy scipy root finders and batched polynomial roots."""

import numpy as np

from ...errors import NumericalError

__all__ = []


def Brentq(*args, **kw):
    from scipy.optimize import brentq   # lazy: keep the module import cheap
    return brentq(*args, **kw)


def MinimizeScalar(*args, **kw):
    from scipy.optimize import minimize_scalar
    return minimize_scalar(*args, **kw)


def BatchRoots(coeffs):
    """Roots of polynomials, highest power first; coeffs (n, deg+1). Returns (n, deg) complex."""
    coeffs = np.asarray(coeffs, float)
    n, m = coeffs.shape
    deg = m - 1
    lead = coeffs[:, 0]
    if np.any(lead == 0.0):
        raise NumericalError("BatchRoots: zero leading coefficient")
    C = np.zeros((n, deg, deg))
    C[:, 0, :] = -coeffs[:, 1:] / lead[:, None]
    if deg > 1:
        idx = np.arange(deg - 1)
        C[:, idx + 1, idx] = 1.0
    return np.linalg.eigvals(C)


def PositiveRealRoots(roots, tolImag=1e-9):
    """Per row, the positive real roots sorted ascending, NaN-padded: (X (n, deg), count (n,))."""
    scale = np.maximum(1.0, np.abs(roots))
    keep = (np.abs(roots.imag) <= tolImag * scale) & (roots.real > 0.0)
    X = np.sort(np.where(keep, roots.real, np.nan), axis=1)
    return X, keep.sum(axis=1)
