"""Base classes of force laws.

A law is one small object with the physics written once. Its ``Force``/``Torque`` method uses plain
float arithmetic (``+ - * / **``) and the functions of its ``ops`` argument only, so that the *same*
code runs

* as a Python user function (``ops=FLOAT_OPS``, plain floats: fast, no numpy on tiny vectors), and
* recorded as an ``exudyn.symbolic`` expression (the builders pass symbolic ops and symbolic
  arguments), evaluated in C++.

Laws never import exudyn. ``Linearization`` gives the stiffness and damping for eigen-analyses.
"""

import math

import numpy as np

__all__ = ["FloatOps", "FLOAT_OPS", "LateralLaw", "TorqueLaw"]


class FloatOps:
    """Math functions for plain floats (the Python user-function path)."""
    sqrt = staticmethod(math.sqrt)
    tanh = staticmethod(math.tanh)
    exp = staticmethod(math.exp)
    sin = staticmethod(math.sin)
    cos = staticmethod(math.cos)
    abs = staticmethod(abs)

    @staticmethod
    def min(a, b):
        return a if a < b else b

    @staticmethod
    def max(a, b):
        return a if a > b else b

    @staticmethod
    def sign(a):
        return (a > 0.0) - (a < 0.0)


FLOAT_OPS = FloatOps()


class LateralLaw:
    """Lateral force at one rotor station from its displacement and velocity relative to the support.

    Subclasses implement :meth:`Force`. Coordinates and forces follow docs/conventions.md: x, y in m,
    velocities in m/s, the returned (fx, fy) in N acting **on the rotor**.

    Attributes:
        symbolic: True if :meth:`Force` can be recorded with exudyn.symbolic (only arithmetic and
            ``ops`` functions, no branches on the arguments).
        usesControl: True if the force depends on a control input ``u`` (set per step by a
            pre-step user function; zero-order hold).
    """
    symbolic = True
    usesControl = False

    def Force(self, x, y, vx, vy, speed=0.0, u=0.0, ops=FLOAT_OPS):
        """Return (fx, fy) in N on the rotor.

        Args:
            x, y: station displacement relative to the support (m).
            vx, vy: station velocity relative to the support (m/s).
            speed: rotor spin speed (rad/s), for speed-dependent laws.
            u: control input (law-specific unit), for controlled laws.
            ops: math functions (FLOAT_OPS for floats, symbolic ops inside Exudyn).
        """
        raise NotImplementedError

    def Linearization(self, speed=0.0, u=0.0, x0=0.0, y0=0.0):
        """Return (K, C), 2x2 ndarrays with F ~ -K dq - C dq' about (x0, y0) at rest.

        The default is central finite differences of :meth:`Force`; laws with a closed form
        override it.
        """
        K = np.zeros((2, 2))
        C = np.zeros((2, 2))
        h = 1e-7 * max(1.0, abs(x0), abs(y0)) if (x0 or y0) else 1e-9
        hv = 1e-6
        base = [x0, y0, 0.0, 0.0]
        for j in range(4):
            step = h if j < 2 else hv
            p = list(base)
            m = list(base)
            p[j] += step
            m[j] -= step
            fp = self.Force(*p, speed=speed, u=u)
            fm = self.Force(*m, speed=speed, u=u)
            col = [-(fp[i] - fm[i]) / (2.0 * step) for i in range(2)]
            if j < 2:
                K[:, j] = col
            else:
                C[:, j - 2] = col
        return K, C


class TorqueLaw:
    """Drive torque on the rotor about +z from its spin angle and speed (a non-ideal source).

    Subclasses implement :meth:`Torque`.
    """
    symbolic = True

    def Torque(self, t, angle, speed, ops=FLOAT_OPS):
        """Return the torque (N m) on the rotor about +z at time t (s), angle (rad), speed (rad/s)."""
        raise NotImplementedError

    def SpeedSlope(self, t, speed):
        """d(Torque)/d(speed) (N m s) at (t, speed), by central differences by default."""
        h = 1e-6 * max(1.0, abs(speed))
        return (self.Torque(t, 0.0, speed + h) - self.Torque(t, 0.0, speed - h)) / (2.0 * h)
