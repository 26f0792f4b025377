"""Magneto-rheological fluid (MRF) damper in a bearing housing: a current-controlled viscous law.

The Szolc et al. paper models the damper as linear in velocity, F = -u * v, with the control u equal
to the coil current I and I in [0, I_max]. The current-to-coefficient map is not given there; here
it is **reconstructed** as

    c_MR(I) = c0 + s * I                          (linear, default; c0 = 0 reproduces F = -u v)
    c_MR(I) = c0 + s * I_sat * tanh(I / I_sat)    (saturating, if ``saturationCurrent`` is given)

with c0 (``zeroCurrentCoefficient``, N s/m), s (``coefficientSlope``, N s/(m A)) and I_sat in the
model file (models/blower_R2.toml). The current is saturated to [0, maxCurrent] with ``ops.min`` and
``ops.max`` so that the same code records as an exudyn.symbolic expression. The current may change
instantly (the paper's assumption); the builders apply it by zero-order hold.
"""

import numpy as np

from ..checks import CheckFinite, CheckNonNegative, CheckPositive
from ..errors import InputError
from .base import FLOAT_OPS, LateralLaw

__all__ = ["MRFDamper", "DirectionalMRFDamper"]


class MRFDamper(LateralLaw):
    """Isotropic MRF damper: (fx, fy) = -c_MR(u) (vx, vy), u = coil current (A) in [0, maxCurrent].

    Args:
        maxCurrent: I_max (A), > 0.
        coefficientSlope: s (N s/(m A)), >= 0.
        zeroCurrentCoefficient: c0 (N s/m) at zero current, >= 0.
        saturationCurrent: I_sat (A) of the saturating map, or None for the linear map.

    Example:
        >>> d = MRFDamper(maxCurrent=2.0, coefficientSlope=1000.0)
        >>> d.Force(0.0, 0.0, 0.01, -0.02, u=1.5)
        (-15.0, 30.0)
        >>> d.Force(0.0, 0.0, 0.01, 0.0, u=5.0)[0]   # current saturated at 2 A
        -20.0
    """
    symbolic = True
    usesControl = True

    def __init__(self, maxCurrent, coefficientSlope, zeroCurrentCoefficient=0.0, saturationCurrent=None):
        w = "MRFDamper"
        self.maxCurrent = CheckPositive("maxCurrent", maxCurrent, where=w)
        self.coefficientSlope = CheckNonNegative("coefficientSlope", coefficientSlope, where=w)
        self.zeroCurrentCoefficient = CheckNonNegative("zeroCurrentCoefficient", zeroCurrentCoefficient, where=w)
        self.saturationCurrent = (None if saturationCurrent is None
                                  else CheckPositive("saturationCurrent", saturationCurrent, where=w))

    def SaturatedCurrent(self, u, ops=FLOAT_OPS):
        """u clipped to [0, maxCurrent] (A)."""
        return ops.min(ops.max(u, 0.0), self.maxCurrent)

    def Coefficient(self, u, ops=FLOAT_OPS):
        """c_MR (N s/m) at current u (A), after saturation."""
        i = self.SaturatedCurrent(u, ops)
        if self.saturationCurrent is None:
            return self.zeroCurrentCoefficient + self.coefficientSlope * i
        s = self.saturationCurrent
        return self.zeroCurrentCoefficient + self.coefficientSlope * s * ops.tanh(i / s)

    @property
    def maxCoefficient(self):
        """c_MR at maxCurrent (N s/m)."""
        return float(self.Coefficient(self.maxCurrent))

    @property
    def minCoefficient(self):
        """c_MR at zero current (N s/m)."""
        return float(self.zeroCurrentCoefficient)

    def CurrentForCoefficient(self, coefficient):
        """Inverse map: the current (A) that gives c_MR = coefficient (N s/m), within the range."""
        c = CheckFinite("coefficient", coefficient, where="MRFDamper.CurrentForCoefficient")
        lo, hi = self.minCoefficient, self.maxCoefficient
        if c < lo or c > hi:
            raise InputError(f"MRFDamper.CurrentForCoefficient: coefficient = {c!r}: allowed range [{lo:g}, {hi:g}]")
        if self.coefficientSlope == 0.0:
            return 0.0
        if self.saturationCurrent is None:
            return (c - lo) / self.coefficientSlope
        s = self.saturationCurrent
        # c <= hi keeps the argument below 1; the cap only guards round-off at c = hi
        return float(s * np.arctanh(min((c - lo) / (self.coefficientSlope * s), 1.0 - 1e-16)))

    def Force(self, x, y, vx, vy, speed=0.0, u=0.0, ops=FLOAT_OPS):
        """(fx, fy) = -c_MR(u) (vx, vy) in N on the rotor; x, y and speed do not enter."""
        c = self.Coefficient(u, ops)
        return -c * vx, -c * vy

    def Linearization(self, speed=0.0, u=0.0, x0=0.0, y0=0.0):
        """(K, C) = (0, c_MR(u) I) (closed form)."""
        c = float(self.Coefficient(float(u)))
        return np.zeros((2, 2)), np.array([[c, 0.0], [0.0, c]])


class DirectionalMRFDamper(MRFDamper):
    """MRF damper with one coil current per direction: fx = -c_MR(ux) vx, fy = -c_MR(uy) vy.

    The paper's force vector carries separate control forces U(t) (vertical) and V(t) (horizontal);
    this law gives each direction its own current ``u = (ux, uy)`` (A), both on the current-to-
    coefficient map of :class:`MRFDamper`. A scalar ``u`` drives both directions (the one-current
    damper). In a rigid-rotor builder it takes a pair of control names, ``(z, law, (nameX, nameY))``.

    Example:
        >>> d = DirectionalMRFDamper(maxCurrent=2.0, coefficientSlope=1000.0)
        >>> d.Force(0.0, 0.0, 0.01, -0.02, u=(1.5, 0.5))
        (-15.0, 10.0)
        >>> d.Force(0.0, 0.0, 0.01, -0.02, u=1.5)
        (-15.0, 30.0)
    """
    controlInputs = 2

    @classmethod
    def FromDamper(cls, damper):
        """The directional form of an :class:`MRFDamper` (same current-to-coefficient map)."""
        return cls(damper.maxCurrent, damper.coefficientSlope, damper.zeroCurrentCoefficient,
                   damper.saturationCurrent)

    def Force(self, x, y, vx, vy, speed=0.0, u=0.0, ops=FLOAT_OPS):
        """(fx, fy) = (-c_MR(ux) vx, -c_MR(uy) vy) in N on the rotor; ``u`` = (ux, uy) or one current."""
        ux, uy = u if isinstance(u, (tuple, list)) else (u, u)
        return -self.Coefficient(ux, ops) * vx, -self.Coefficient(uy, ops) * vy

    def Linearization(self, speed=0.0, u=0.0, x0=0.0, y0=0.0):
        """(K, C) = (0, diag(c_MR(ux), c_MR(uy))) (closed form)."""
        ux, uy = u if isinstance(u, (tuple, list)) else (u, u)
        return np.zeros((2, 2)), np.diag([float(self.Coefficient(float(ux))), float(self.Coefficient(float(uy)))])
