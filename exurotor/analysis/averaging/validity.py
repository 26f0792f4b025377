"""When a first-approximation averaged solution is trusted: :class:`ValidityCriterion`, :func:`CheckValidity`."""

from dataclasses import dataclass

import numpy as np

from .parameters import CheckAveragedParameters

__all__ = ["ValidityCriterion", "CheckValidity"]


@dataclass(frozen=True)
class ValidityCriterion:
    """When a first-approximation averaged solution is trusted (documented in docs/centrifuge.md).

    A point (a, W) is valid if all of

    * nonlinearity ``kappa |C3| a^2 / w0^2 <= maxNonlinearity`` -- only for the per-axis form
      (kappa = 3/4): there the neglected third harmonics and the forward/backward-whirl coupling grow
      with it (full equations: 2 % agreement at a = 0.65 with C3 = 0.1, i.e. 0.032; backward whirl grows
      for a >~ 0.85, i.e. 0.054). For the radial form the circular whirl is an exact stationary
      solution and this test is skipped.
    * detuning ``|W - wn| / wn <= maxDetuning``: the phase must be slow compared with the spin
      (first approximation near the main resonance; outside, the averaged transient equations, which
      drop the W' terms, lose their meaning).
    * damping ratio ``(mu1 + kappa mu3 W^2 a^2) / (2 W) <= maxDampingRatio`` (weak damping).

    Attributes:
        maxNonlinearity: default 0.05.
        maxDetuning: default 0.5.
        maxDampingRatio: default 0.2.
    """
    maxNonlinearity: float = 0.05
    maxDetuning: float = 0.5
    maxDampingRatio: float = 0.2


def CheckValidity(a, W, par, criterion=None):
    """Test stationary points (a, W) against a :class:`ValidityCriterion`.

    Args:
        a: whirl amplitudes (-), array.
        W: spin speeds (-), array broadcasting with ``a``.
        par: :class:`AveragedRotorParameters`.
        criterion: :class:`ValidityCriterion` (default thresholds if None).

    Returns:
        (valid, nonlinearity, detuning, dampingRatio) arrays.

    Example:
        >>> from exurotor.analysis.averaging import AveragedRotorParameters
        >>> p = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1)
        >>> CheckValidity([0.1, 0.9], [1.0, 1.0], p)[0].tolist()
        [True, False]
    """
    par = CheckAveragedParameters(par, "CheckValidity")
    c = criterion or ValidityCriterion()
    a = np.asarray(a, float)
    W = np.asarray(W, float)
    nl = abs(par.K) * a ** 2 / par.omega0Sq
    det = np.abs(W - par.naturalFrequency) / par.naturalFrequency
    with np.errstate(divide="ignore", invalid="ignore"):
        zeta = (par.mu1 + par.M3 * W ** 2 * a ** 2) / (2.0 * W)
    ok = (det <= c.maxDetuning) & (zeta <= c.maxDampingRatio)
    if par.kappa != 1.0:
        ok &= nl <= c.maxNonlinearity
    return ok, nl, det, zeta
