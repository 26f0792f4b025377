"""Nonlinear rubber support: anisotropic linear stiffness, cubic stiffness, linear and cubic damping.

Two forms of the nonlinear terms (x, y in m, vx, vy in m/s, forces in N on the rotor):

* ``form="perAxis"`` (each axis on its own, as in the paper's Appendix B)::

      fx = -kx x - k3 x^3 - c1 vx - c3 vx^3
      fy = -ky y - k3 y^3 - c1 vy - c3 vy^3

* ``form="radial"`` (axisymmetric: the cubic terms depend on the radius only)::

      fx = -kx x - k3 (x^2 + y^2) x - c1 vx - c3 (vx^2 + vy^2) vx
      fy = -ky y - k3 (x^2 + y^2) y - c1 vy - c3 (vx^2 + vy^2) vy

For a forward circular whirl of radius r the first harmonic of the cubic terms is
``kappa*k3*r^3`` with ``kappa = 3/4`` (per axis) or ``1`` (radial); the radial form keeps the circular
whirl an exact solution, the per-axis form couples forward and backward whirl at large amplitude
(see docs/centrifuge.md).

The force uses only ``+ - *`` on its arguments (no branches), so it can be recorded as an
``exudyn.symbolic`` expression.
"""

import numpy as np

from ..checks import CheckChoice, CheckFinite, CheckNonNegative, CheckPositive
from .base import FLOAT_OPS, LateralLaw

__all__ = ["CubicSupport", "SUPPORT_FORMS", "KappaOfForm"]

#: the two forms of the nonlinear terms
SUPPORT_FORMS = ("perAxis", "radial")


def KappaOfForm(form):
    """First-harmonic factor kappa of the cubic terms for a circular whirl: 3/4 (perAxis), 1 (radial).

    Example:
        >>> KappaOfForm("perAxis"), KappaOfForm("radial")
        (0.75, 1.0)
    """
    CheckChoice("form", form, SUPPORT_FORMS, where="KappaOfForm")
    return 0.75 if form == "perAxis" else 1.0


class CubicSupport(LateralLaw):
    """Rubber support with cubic stiffness and cubic damping (see the module docstring for the forms).

    Args:
        stiffnessX: linear stiffness kx (N/m), > 0.
        stiffnessY: linear stiffness ky (N/m), > 0; default: ``stiffnessX`` (isotropic).
        cubicStiffness: k3 (N/m^3), any sign (> 0 hardening, < 0 softening).
        damping: linear damping c1 (N s/m), >= 0.
        cubicDamping: cubic damping c3 (N s^3/m^3), >= 0.
        form: 'perAxis' or 'radial'.

    Example:
        >>> s = CubicSupport(stiffnessX=2e4, stiffnessY=2.4e4, cubicStiffness=1.8e4, damping=3.0,
        ...                  cubicDamping=0.0067)
        >>> fx, fy = s.Force(0.01, 0.0, 0.0, 0.0)
        >>> round(fx, 6)
        -200.018
    """
    symbolic = True
    usesControl = False

    def __init__(self, stiffnessX, stiffnessY=None, cubicStiffness=0.0, damping=0.0, cubicDamping=0.0,
                 form="perAxis"):
        w = "CubicSupport"
        self.stiffnessX = CheckPositive("stiffnessX", stiffnessX, where=w)
        self.stiffnessY = (self.stiffnessX if stiffnessY is None
                           else CheckPositive("stiffnessY", stiffnessY, where=w))
        self.cubicStiffness = CheckFinite("cubicStiffness", cubicStiffness, where=w)
        self.damping = CheckNonNegative("damping", damping, where=w)
        self.cubicDamping = CheckNonNegative("cubicDamping", cubicDamping, where=w)
        self.form = CheckChoice("form", form, SUPPORT_FORMS, where=w)

    @property
    def kappa(self):
        """First-harmonic factor of the cubic terms for a circular whirl (3/4 or 1)."""
        return KappaOfForm(self.form)

    def Force(self, x, y, vx, vy, speed=0.0, u=0.0, ops=FLOAT_OPS):
        """Return (fx, fy) in N on the rotor.

        Args:
            x, y: support-point displacement (m).
            vx, vy: support-point velocity (m/s).
            speed, u: unused (the law does not depend on spin speed or a control input).
            ops: math functions; unused (arithmetic only), kept for the common interface.
        """
        kx, ky, k3 = self.stiffnessX, self.stiffnessY, self.cubicStiffness
        c1, c3 = self.damping, self.cubicDamping
        if self.form == "perAxis":
            fx = -kx * x - k3 * x * x * x - c1 * vx - c3 * vx * vx * vx
            fy = -ky * y - k3 * y * y * y - c1 * vy - c3 * vy * vy * vy
        else:
            r2 = x * x + y * y
            v2 = vx * vx + vy * vy
            fx = -kx * x - k3 * r2 * x - c1 * vx - c3 * v2 * vx
            fy = -ky * y - k3 * r2 * y - c1 * vy - c3 * v2 * vy
        return fx, fy

    def Linearization(self, speed=0.0, u=0.0, x0=0.0, y0=0.0, vx0=0.0, vy0=0.0):
        """Closed-form tangent (K, C), 2x2 ndarrays with F ~ -K dq - C dq' about (x0, y0, vx0, vy0).

        Args:
            speed, u: unused.
            x0, y0: displacement of the operating point (m).
            vx0, vy0: velocity of the operating point (m/s); 0 for a static equilibrium.

        Returns:
            K (N/m) and C (N s/m). About the origin: K = diag(kx, ky), C = c1 I.

        Example:
            >>> K, C = CubicSupport(1e4, cubicStiffness=1e6, damping=2.0).Linearization(x0=0.01)
            >>> float(K[0, 0])
            10300.0
        """
        k3, c3 = self.cubicStiffness, self.cubicDamping
        x0, y0 = CheckFinite("x0", x0), CheckFinite("y0", y0)
        vx0, vy0 = CheckFinite("vx0", vx0), CheckFinite("vy0", vy0)
        K = np.diag([self.stiffnessX, self.stiffnessY]).astype(float)
        C = self.damping * np.eye(2)
        if self.form == "perAxis":
            K += np.diag([3.0 * k3 * x0 ** 2, 3.0 * k3 * y0 ** 2])
            C += np.diag([3.0 * c3 * vx0 ** 2, 3.0 * c3 * vy0 ** 2])
        else:
            K += k3 * np.array([[3.0 * x0 ** 2 + y0 ** 2, 2.0 * x0 * y0],
                                [2.0 * x0 * y0, x0 ** 2 + 3.0 * y0 ** 2]])
            C += c3 * np.array([[3.0 * vx0 ** 2 + vy0 ** 2, 2.0 * vx0 * vy0],
                                [2.0 * vx0 * vy0, vx0 ** 2 + 3.0 * vy0 ** 2]])
        return K, C

    def __repr__(self):
        return (f"CubicSupport(stiffnessX={self.stiffnessX!r}, stiffnessY={self.stiffnessY!r}, "
                f"cubicStiffness={self.cubicStiffness!r}, damping={self.damping!r}, "
                f"cubicDamping={self.cubicDamping!r}, form={self.form!r})")
