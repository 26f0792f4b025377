"""Linear anisotropic, cross-coupled bearing law (a :class:`~exurotor.laws.base.LateralLaw`).

Force on the rotor (docs/conventions.md)::

    [fx, fy] = -K [x, y] - C [vx, vy],   K = [[kxx, kxy], [kyx, kyy]],  C likewise,

row = force direction, column = displacement direction. The same ``Force`` code runs on floats
(Python user function) and on ``exudyn.symbolic`` values (recorded user function).
"""

import numpy as np

from ..checks import CheckFinite, CheckNonNegative
from .base import FLOAT_OPS, LateralLaw

__all__ = ["LinearBearingLaw"]


class LinearBearingLaw(LateralLaw):
    """Constant linear bearing coefficients as a lateral force law.

    Args:
        kxx, kxy, kyx, kyy: stiffness coefficients (N/m).
        cxx, cxy, cyx, cyy: damping coefficients (N s/m); cxx, cyy >= 0.

    Example:
        >>> law = LinearBearingLaw(kxx=1e6, kyy=2e6, kxy=1e5, cxx=100.0)
        >>> law.Force(1e-3, 0.0, 0.0, 0.0)
        (-1000.0, -0.0)
        >>> law.Linearization()[0].tolist()
        [[1000000.0, 100000.0], [0.0, 2000000.0]]
    """
    symbolic = True
    usesControl = False
    isSpeedDependent = False

    def __init__(self, kxx=0.0, kxy=0.0, kyx=0.0, kyy=0.0, cxx=0.0, cxy=0.0, cyx=0.0, cyy=0.0):
        w = "LinearBearingLaw"
        self.kxx = CheckFinite("kxx", kxx, where=w)
        self.kxy = CheckFinite("kxy", kxy, where=w)
        self.kyx = CheckFinite("kyx", kyx, where=w)
        self.kyy = CheckFinite("kyy", kyy, where=w)
        self.cxx = CheckNonNegative("cxx", cxx, where=w)
        self.cxy = CheckFinite("cxy", cxy, where=w)
        self.cyx = CheckFinite("cyx", cyx, where=w)
        self.cyy = CheckNonNegative("cyy", cyy, where=w)

    @classmethod
    def FromBearing(cls, bearing, speed=0.0):
        """Law with the coefficients of a :class:`LinearBearing` evaluated at ``speed`` (rad/s).

        Example:
            >>> from exurotor.model.components import LinearBearing
            >>> b = LinearBearing(axialPosition=0.1, kxx=1e6, kyy=2e6)
            >>> LinearBearingLaw.FromBearing(b).kyy
            2000000.0
        """
        K, C = bearing.Coefficients(speed)
        return cls(kxx=K[0, 0], kxy=K[0, 1], kyx=K[1, 0], kyy=K[1, 1],
                   cxx=C[0, 0], cxy=C[0, 1], cyx=C[1, 0], cyy=C[1, 1])

    def Force(self, x, y, vx, vy, speed=0.0, u=0.0, ops=FLOAT_OPS):
        """Return (fx, fy) in N on the rotor for x, y (m) and vx, vy (m/s); see the module docstring.

        ``speed`` and ``u`` are unused (constant coefficients); ``ops`` is not needed by this
        polynomial law but kept for the LateralLaw signature.
        """
        fx = -(self.kxx * x + self.kxy * y + self.cxx * vx + self.cxy * vy)
        fy = -(self.kyx * x + self.kyy * y + self.cyx * vx + self.cyy * vy)
        return fx, fy

    def Linearization(self, speed=0.0, u=0.0, x0=0.0, y0=0.0):
        """Exact (K, C) as 2x2 ndarrays."""
        K = np.array([[self.kxx, self.kxy], [self.kyx, self.kyy]])
        C = np.array([[self.cxx, self.cxy], [self.cyx, self.cyy]])
        return K, C

    def __repr__(self):
        names = ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy")
        return "LinearBearingLaw(" + ", ".join(f"{n}={getattr(self, n)!r}" for n in names
                                                if getattr(self, n) != 0.0) + ")"
