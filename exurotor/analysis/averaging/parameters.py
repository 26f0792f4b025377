"""Dimensionless parameters of the averaged rotor model (see :mod:`exurotor.analysis.averaging`)."""

import math
from dataclasses import dataclass, replace

from ...checks import CheckChoice, CheckFinite, CheckNonNegative, CheckPositive, CheckRange
from ...errors import InputError

__all__ = ["AveragedRotorParameters"]


@dataclass(frozen=True)
class AveragedRotorParameters:
    """Dimensionless parameters of the averaged model (docs/centrifuge.md §2-3).

    Attributes:
        q: e/r = m e L / J0 (-), > 0.
        j: JP1 = JP / J0 (-), in [0, 1).
        mu1: linear damping (-), >= 0.
        mu3: cubic damping (-), >= 0.
        C3: cubic stiffness (-), any sign (> 0 hard, < 0 soft).
        omega0Sq: w0^2 (-), > 0 (1 when the time scale is the natural frequency).
        chi: motor characteristic slope chi = c_m c_e / (R J0 p) (-), > 0; ``math.inf`` for an ideal source.
        je: m e^2 / J0 (-), >= 0, added to the inertia of the speed equation (paper: 0).
        kappa: first-harmonic factor of the cubic terms: 0.75 (per-axis) or 1.0 (radial).

    Example:
        >>> p = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1)
        >>> round(p.naturalFrequency, 4)
        1.0107
    """
    q: float
    j: float
    mu1: float
    mu3: float
    C3: float
    omega0Sq: float = 1.0
    chi: float = math.inf
    je: float = 0.0
    kappa: float = 0.75

    def __post_init__(self):
        w = "AveragedRotorParameters"
        set_ = object.__setattr__
        set_(self, "q", CheckPositive("q", self.q, where=w))
        set_(self, "j", CheckRange("j", self.j, 0.0, 1.0, highOpen=True, where=w))
        set_(self, "mu1", CheckNonNegative("mu1", self.mu1, where=w))
        set_(self, "mu3", CheckNonNegative("mu3", self.mu3, where=w))
        set_(self, "C3", CheckFinite("C3", self.C3, where=w))
        set_(self, "omega0Sq", CheckPositive("omega0Sq", self.omega0Sq, where=w))
        chi = float(self.chi) if self.chi is not None else math.inf
        if not (chi > 0.0):
            raise InputError(f"{w}: chi = {self.chi!r}: must be > 0 (allowed range (0, inf], inf = ideal)")
        set_(self, "chi", chi)
        set_(self, "je", CheckNonNegative("je", self.je, where=w))
        CheckChoice("kappa", float(self.kappa), (0.75, 1.0), where=w)
        set_(self, "kappa", float(self.kappa))
        if self.mu1 == 0.0 and self.mu3 == 0.0:
            raise InputError(f"{w}: mu1 = mu3 = 0: at least one damping must be > 0 (bounded response)")

    @property
    def K(self):
        """kappa * C3."""
        return self.kappa * self.C3

    @property
    def M3(self):
        """kappa * mu3."""
        return self.kappa * self.mu3

    @property
    def inertia(self):
        """I = j + je, inertia of the averaged speed equation."""
        return self.j + self.je

    @property
    def naturalFrequency(self):
        """Forward synchronous natural frequency sqrt(w0^2 / (1 - j))."""
        return math.sqrt(self.omega0Sq / (1.0 - self.j))

    @property
    def ideal(self):
        """True for an ideal source (chi = inf): the speed is prescribed."""
        return math.isinf(self.chi)

    def Detuning(self, W):
        """D(W) = w0^2 - (1 - j) W^2 (-), the linear detuning of the forward whirl at speed W (array)."""
        return self.omega0Sq - (1.0 - self.j) * W ** 2

    def With(self, **kw):
        """Copy with some fields replaced (validated again)."""
        return replace(self, **kw)


def CheckAveragedParameters(par, where):
    """``par`` if it is an :class:`AveragedRotorParameters`, else InputError naming ``where``."""
    if not isinstance(par, AveragedRotorParameters):
        raise InputError(f"{where}: par = {par!r}: must be an AveragedRotorParameters")
    return par
