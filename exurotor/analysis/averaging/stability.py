"""Stability of averaged solutions: analytic Jacobian of (a', psi', W') and the Routh-Hurwitz test."""

import numpy as np

from ...checks import CheckChoice
from ...errors import InputError
from .parameters import CheckAveragedParameters
from .stationary import Phase

__all__ = ["AveragedJacobian", "RouthHurwitz"]


def _JacobianEntries(a, psi, W, par, withSpeed):
    """Entries (j00, ..., j12[, j20, j21, j22]) of d(a', psi', W')/d(a, psi, W), arrays broadcast.

    The speed row (j20, j21, j22) only when ``withSpeed``: it needs a finite chi.
    """
    q, b, K, M3, mu1 = par.q, 1.0 - par.j, par.K, par.M3, par.mu1
    sp, cp = np.sin(psi), np.cos(psi)
    rows = (-0.5 * (mu1 + 3.0 * M3 * W ** 2 * a ** 2),
            -0.5 * q * W * cp,
            -M3 * W * a ** 3 - 0.5 * q * sp,
            K * a / W + q * W * cp / (2.0 * a * a),
            q * W * sp / (2.0 * a),
            -(par.omega0Sq + K * a * a) / (2.0 * W * W) - 0.5 * b - q * cp / (2.0 * a))
    if not withSpeed:
        return rows
    I = par.inertia
    return rows + (q * W ** 2 * sp / I,
                   q * a * W ** 2 * cp / I,
                   (-par.chi + 2.0 * q * a * W * sp) / I)


def AveragedJacobian(a, psi, W, par, source="nonIdeal"):
    """Analytic Jacobian of (a', psi', W') w.r.t. (a, psi, W) at any state.

    Args:
        a: whirl amplitude (-), > 0.
        psi: phase (rad).
        W: spin speed (-), > 0.
        par: :class:`AveragedRotorParameters`.
        source: 'nonIdeal' (3x3) or 'ideal' (2x2 in a, psi; W fixed).

    At a stationary point it reduces to the stationary Jacobian in h = a mu_e / 2 and g = (D + K a^2)/(2W)
    (docs/centrifuge.md §3).

    Example:
        >>> from exurotor.analysis.averaging import AveragedRotorParameters
        >>> p = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1, chi=1.0)
        >>> AveragedJacobian(0.5, -1.0, 1.0, p).shape, AveragedJacobian(0.5, -1.0, 1.0, p, "ideal").shape
        ((3, 3), (2, 2))
    """
    CheckChoice("source", source, ("ideal", "nonIdeal"), where="AveragedJacobian")
    par = CheckAveragedParameters(par, "AveragedJacobian")
    if source == "ideal":
        return np.array(_JacobianEntries(a, psi, W, par, False), float).reshape(2, 3)[:, :2].copy()
    if par.ideal:
        raise InputError("AveragedJacobian: source = 'nonIdeal' needs a finite chi")
    return np.array(_JacobianEntries(a, psi, W, par, True), float).reshape(3, 3)


def RouthHurwitz(J):
    """Characteristic coefficients of J and the Routh-Hurwitz verdict.

    For 2x2: lambda^2 + c1 lambda + c2, stable iff c1 > 0 and c2 > 0. For 3x3:
    lambda^3 + c1 lambda^2 + c2 lambda + c3, stable iff c1 > 0, c3 > 0 and c1 c2 > c3.

    Returns:
        (coefficients tuple, stable bool).

    Example:
        >>> (c1, c2), stable = RouthHurwitz([[-1.0, 2.0], [-2.0, -1.0]])
        >>> round(float(c1), 9), round(float(c2), 9), stable
        (2.0, 5.0, True)
    """
    J = np.asarray(J, float)
    if J.shape == (2, 2):
        c1 = -np.trace(J)
        c2 = np.linalg.det(J)
        return (c1, c2), bool(c1 > 0 and c2 > 0)
    if J.shape == (3, 3):
        c1 = -np.trace(J)
        c2 = (J[0, 0] * J[1, 1] - J[0, 1] * J[1, 0] + J[0, 0] * J[2, 2] - J[0, 2] * J[2, 0]
              + J[1, 1] * J[2, 2] - J[1, 2] * J[2, 1])
        c3 = -np.linalg.det(J)
        return (c1, c2, c3), bool(c1 > 0 and c3 > 0 and c1 * c2 > c3)
    raise InputError(f"RouthHurwitz: J has shape {J.shape}: must be 2x2 or 3x3")


def RouthHurwitzBatch(a, W, par):
    """Vectorised 3x3 Routh-Hurwitz at stationary points; returns (c1, c2, c3, stable)."""
    j00, j01, j02, j10, j11, j12, j20, j21, j22 = _JacobianEntries(a, Phase(a, W, par), W, par, True)
    c1 = -(j00 + j11 + j22)
    c2 = j00 * j11 - j01 * j10 + j00 * j22 - j02 * j20 + j11 * j22 - j12 * j21
    det = (j00 * (j11 * j22 - j12 * j21) - j01 * (j10 * j22 - j12 * j20) + j02 * (j10 * j21 - j11 * j20))
    c3 = -det
    return c1, c2, c3, (c1 > 0) & (c3 > 0) & (c1 * c2 > c3)
