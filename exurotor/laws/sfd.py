"""Squeeze-film damper (short length, open ends) as a lateral force law.

Geometry and sign convention (docs/conventions.md): the damper journal (the non-rotating outer race
of a rolling bearing, held by an anti-rotation pin) sits at (x, y) relative to the housing centre
and moves with (vx, vy). With theta measured from +x towards +y the film thickness and its rate are

    h(theta) = c - x cos(theta) - y sin(theta),      dh/dt = -(vx cos(theta) + vy sin(theta)).

The journal does not spin, so the Reynolds equation has only the squeeze term. For a short damper
(L/D small, pressure zero at both open ends z = +-L/2)

    d/dz (h^3 dp/dz) = 12 mu dh/dt   ->   p = 6 mu (dh/dt) / h^3 * (z^2 - L^2/4),
    int p dz = -mu L^3 (dh/dt) / h^3,

and the force on the journal, F = -int int p (cos, sin) R dtheta dz, is

    [Fx, Fy] = mu R L^3 * int  g(dh/dt) / h^3 * [cos(theta), sin(theta)] dtheta,

with g(s) = s over the whole circle for the uncavitated **2pi film**, and g(s) = min(s, 0) for the
cavitated **pi film** (Guembel condition: sub-ambient pressure set to zero; the positive-pressure
film is the half circle where the film is being squeezed, dh/dt < 0).

Closed forms used as references (same short-bearing model; San Andres, *Squeeze film dampers:
operation, models and technical issues*, Modern Lubrication notes, Texas A&M, and Vance,
*Rotordynamics of Turbomachinery*, Wiley 1988, ch. 5). Centred circular orbit of radius
e = eps c at whirl frequency w (forward), radial force Fr (positive outwards) and tangential Ft
(positive along the whirl):

    2pi film:  Fr = 0,                                  Ft = -pi   mu R L^3 w eps / (c^2 (1-eps^2)^1.5)
    pi film:   Fr = -2 mu R L^3 w eps^2 / (c^2 (1-eps^2)^2),  Ft = -pi/2 mu R L^3 w eps / (c^2 (1-eps^2)^1.5)

and the linear damping at the centre (eps -> 0), the law's closed-form :meth:`Linearization`:

    C = pi mu R L^3 / c^3   (2pi film),      C = pi mu R L^3 / (2 c^3)   (pi film),   K = 0.

(The factor 12 of the Reynolds equation cancels in the short-damper integral; 12 pi mu R^3 L / c^3
is the *long*, sealed-end damper.) The pi-film force is not differentiable in the velocity at rest;
its central-difference linearisation is exactly half the 2pi-film one, the usual equivalent linear
value.

The integral is evaluated by quadrature: the trapezoidal rule on the full circle (2pi film; the
integrand is smooth and periodic, so the error falls like exp(-N acosh(1/eps))) and Gauss-Legendre
on the squeezed half circle (pi film; the integrand is smooth there). Plain float arithmetic, so the
same :meth:`Force` serves as an Exudyn Python user function; ``symbolic = False`` (branches on the
state).
"""

import math

import numpy as np

from ..checks import CheckChoice, CheckInteger, CheckNonNegative, CheckPositive
from ..errors import NumericalError
from .base import FLOAT_OPS, LateralLaw

__all__ = ["SqueezeFilmDamper", "CircularOrbitForces", "FILMS"]

#: film models
FILMS = ("2pi", "pi")


class SqueezeFilmDamper(LateralLaw):
    """Short open-ended squeeze-film damper, pi (cavitated) or 2pi (full) film, nonlinear.

    Args:
        radius: journal radius R (m), > 0.
        length: axial film length L (m), > 0.
        clearance: radial clearance c (m), > 0.
        viscosity: dynamic viscosity mu (Pa s), > 0.
        film: '2pi' (uncavitated, default) or 'pi' (cavitated, Guembel).
        centeringStiffness: stiffness k (N/m) of a centring spring (squirrel cage) in parallel, >= 0.
        nPoints: quadrature points (2pi: on the circle; pi: on the half circle), >= 8.

    The force on the rotor is ``F_film(x, y, vx, vy) - k [x, y]``; an eccentricity ratio >= 1
    (journal touching the housing) raises NumericalError.

    Example:
        >>> d = SqueezeFilmDamper(radius=0.05, length=0.02, clearance=2e-4, viscosity=0.01)
        >>> round(d.CentredDamping(), 3)  # pi mu R L^3 / c^3 (N s/m)
        1570.796
        >>> fx, fy = d.Force(0.0, 0.0, 0.01, 0.0)
        >>> round(fx, 3), abs(fy) < 1e-12
        (-15.708, True)
    """
    symbolic = False

    def __init__(self, radius, length, clearance, viscosity, film="2pi", centeringStiffness=0.0, nPoints=64):
        w = "SqueezeFilmDamper"
        self.radius = CheckPositive("radius", radius, where=w)
        self.length = CheckPositive("length", length, where=w)
        self.clearance = CheckPositive("clearance", clearance, where=w)
        self.viscosity = CheckPositive("viscosity", viscosity, where=w)
        self.film = CheckChoice("film", film, FILMS, where=w)
        self.centeringStiffness = CheckNonNegative("centeringStiffness", centeringStiffness, where=w)
        self.nPoints = CheckInteger("nPoints", nPoints, low=8, high=100000, where=w)
        self._factor = self.viscosity * self.radius * self.length ** 3
        if self.film == "2pi":
            th = 2.0 * math.pi * np.arange(self.nPoints) / self.nPoints
            self._cos = [float(v) for v in np.cos(th)]
            self._sin = [float(v) for v in np.sin(th)]
            self._w = [2.0 * math.pi / self.nPoints] * self.nPoints
        else:
            t, wt = np.polynomial.legendre.leggauss(self.nPoints)
            self._t = [float(v) * 0.5 * math.pi for v in t]  # half circle about the squeeze direction
            self._w = [float(v) * 0.5 * math.pi for v in wt]

    def CentredDamping(self):
        """Linear damping coefficient at the centre (N s/m): pi mu R L^3 / c^3, halved for a pi film."""
        c = math.pi * self._factor / self.clearance ** 3
        return c if self.film == "2pi" else 0.5 * c

    def _Thickness(self, h, x, y):
        if h <= 0.0:
            e = math.sqrt(x * x + y * y)
            raise NumericalError(f"SqueezeFilmDamper: eccentricity ratio {e / self.clearance:.4f} >= 1 "
                                 f"(journal at ({x:.3e}, {y:.3e}) m touches the housing, clearance "
                                 f"{self.clearance:.3e} m)")
        return h

    def FilmForce(self, x, y, vx, vy):
        """Film force (fx, fy) in N on the journal, without the centring spring."""
        c = self.clearance
        if x * x + y * y >= c * c:
            self._Thickness(0.0, x, y)
        fx = 0.0
        fy = 0.0
        if self.film == "2pi":
            for ct, st, wk in zip(self._cos, self._sin, self._w):
                h = c - x * ct - y * st
                g = -(vx * ct + vy * st) * wk / (h * h * h)
                fx += g * ct
                fy += g * st
        else:
            v = math.sqrt(vx * vx + vy * vy)
            if v == 0.0:
                return 0.0, 0.0
            beta = math.atan2(vy, vx)  # the film is squeezed on the half circle centred at beta
            for tk, wk in zip(self._t, self._w):
                th = beta + tk
                ct = math.cos(th)
                st = math.sin(th)
                h = c - x * ct - y * st
                g = -(vx * ct + vy * st) * wk / (h * h * h)
                if g < 0.0:  # round-off at the ends of the half circle: keep the squeeze part only
                    fx += g * ct
                    fy += g * st
        return self._factor * fx, self._factor * fy

    def Force(self, x, y, vx, vy, speed=0.0, u=0.0, ops=FLOAT_OPS):
        """Return (fx, fy) in N on the rotor: film force minus the centring spring force."""
        fx, fy = self.FilmForce(x, y, vx, vy)
        k = self.centeringStiffness
        return fx - k * x, fy - k * y

    def Linearization(self, speed=0.0, u=0.0, x0=0.0, y0=0.0):
        """(K, C) with F ~ -K dq - C dq'. At the centre: closed form K = k I, C = CentredDamping() I;
        off-centre: central differences of :meth:`Force` (the base class)."""
        if x0 == 0.0 and y0 == 0.0:
            return self.centeringStiffness * np.eye(2), self.CentredDamping() * np.eye(2)
        return LateralLaw.Linearization(self, speed=speed, u=u, x0=x0, y0=y0)


def CircularOrbitForces(radius, length, clearance, viscosity, eccentricityRatio, whirlSpeed, film="2pi"):
    """Closed-form (Fr, Ft) in N of a centred circular orbit (see the module docstring).

    Args:
        radius, length, clearance, viscosity: as :class:`SqueezeFilmDamper` (SI).
        eccentricityRatio: eps = e / c in [0, 1).
        whirlSpeed: w (rad/s), positive for forward whirl.
        film: '2pi' or 'pi'.

    Returns:
        (Fr, Ft): radial (positive outwards) and tangential (positive along the whirl) force.

    Example:
        >>> fr, ft = CircularOrbitForces(0.05, 0.02, 2e-4, 0.01, 0.0, 100.0)
        >>> fr, ft
        (0.0, -0.0)
    """
    w = "CircularOrbitForces"
    CheckPositive("radius", radius, where=w)
    CheckPositive("length", length, where=w)
    CheckPositive("clearance", clearance, where=w)
    CheckPositive("viscosity", viscosity, where=w)
    eps = CheckNonNegative("eccentricityRatio", eccentricityRatio, where=w)
    if eps >= 1.0:
        raise NumericalError(f"{w}: eccentricityRatio = {eps!r}: must be < 1 (journal touches the housing)")
    CheckChoice("film", film, FILMS, where=w)
    a = viscosity * radius * length ** 3 * whirlSpeed / clearance ** 2
    ft = -math.pi * a * eps / (1.0 - eps * eps) ** 1.5
    if film == "2pi":
        return 0.0, ft
    return -2.0 * a * eps * eps / (1.0 - eps * eps) ** 2, 0.5 * ft
