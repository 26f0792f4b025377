"""Right-hand sides of the averaged (first-approximation) equations, polar and Cartesian."""

import math

from .parameters import CheckAveragedParameters

__all__ = ["AveragedRates", "AveragedCartesianRates"]


def AveragedRates(a, psi, W, par, u1=None):
    """(a', psi', W') of the averaged equations in polar form; W' = 0 for an ideal source or u1 = None.

    Singular at a = 0 (psi undefined): integrate :func:`AveragedCartesianRates` instead.

    Args:
        a: whirl amplitude (-), > 0.
        psi: phase of the whirl behind the unbalance (rad).
        W: spin speed (-), > 0.
        par: :class:`AveragedRotorParameters`.
        u1: motor control parameter (-) for the non-ideal source.

    Example:
        >>> from exurotor.analysis.averaging import AveragedRotorParameters
        >>> p = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1)
        >>> [round(v, 6) for v in AveragedRates(0.5, -1.0, 1.0, p)]
        [0.011589, 0.001181, 0.0]
    """
    par = CheckAveragedParameters(par, "AveragedRates")
    D = par.Detuning(W)
    da = -0.5 * a * (par.mu1 + par.M3 * W ** 2 * a ** 2) - 0.5 * par.q * W * math.sin(psi)
    dpsi = (D * a + par.K * a ** 3 - par.q * W ** 2 * math.cos(psi)) / (2.0 * W * a)
    dW = 0.0
    if u1 is not None and not par.ideal:
        dW = (par.chi * (u1 - W) + par.q * a * W ** 2 * math.sin(psi)) / par.inertia
    return da, dpsi, dW


def AveragedCartesianRates(u, v, W, par, u1=None):
    """The averaged equations in u = a cos psi, v = a sin psi (no singularity at a = 0).

    u' = -(mu_e/2) u - k_e v / (2W),  v' = -(mu_e/2) v + k_e u / (2W) - q W / 2,
    I W' = chi (u1 - W) + q W^2 v,  with mu_e = mu1 + M3 W^2 a^2, k_e = D(W) + K a^2.

    Returns (u', v', W'); W' = 0 for an ideal source or u1 = None.
    """
    par = CheckAveragedParameters(par, "AveragedCartesianRates")
    s = u * u + v * v
    me = par.mu1 + par.M3 * W * W * s
    ke = par.omega0Sq - (1.0 - par.j) * W * W + par.K * s
    du = -0.5 * me * u - ke * v / (2.0 * W)
    dv = -0.5 * me * v + ke * u / (2.0 * W) - 0.5 * par.q * W
    dW = 0.0
    if u1 is not None and not par.ideal:
        dW = (par.chi * (u1 - W) + par.q * W * W * v) / par.inertia
    return du, dv, dW
