"""Rigid rotor with 4 lateral coordinates on linear bearings (matrix path).

Coordinates q = [x, y, thetaX, thetaY] of the centre of mass (docs/conventions.md). A point of the
rotor axis at axial position z (a = z - zCOM from the centre of mass) moves by

    x(z) = x + a*thetaY,      y(z) = y - a*thetaX,     i.e.  [x(z), y(z)] = T(a) q,
    T(a) = [[1, 0, 0, a], [0, 1, -a, 0]].

A bearing at z adds T^T K_b T to K and T^T C_b T to C; the gyroscopic matrix is Jp on the tilt pair.
A bearing on a :class:`~exurotor.model.components.Support` (pedestal) acts on the displacement
relative to the support's (x, y), which follow the 4 rotor coordinates (2 per support, in order).
"""

import numpy as np

from ..checks import CheckFinite, CheckNonNegative, CheckPositive
from ..errors import InputError
from .base import SystemMatrices
from .components import CheckBearingSupports, LinearBearing, SupportCoordinates

__all__ = ["RigidRotorModel", "StationMatrix"]


def StationMatrix(a):
    """T(a) (2x4): lateral displacement of the axis point at distance a (m) from the centre of mass."""
    return np.array([[1.0, 0.0, 0.0, a], [0.0, 1.0, -a, 0.0]])


class RigidRotorModel:
    """Rigid rotor (4 DOF) on linear bearings; a :class:`~exurotor.model.base.LinearRotorSystem`.

    Args:
        mass: rotor mass m (kg), > 0.
        polarInertia: Jp about the spin axis (kg m^2), >= 0.
        diametralInertia: Jd about a transverse axis through the centre of mass (kg m^2), > 0.
        bearings: list of :class:`LinearBearing`, each with ``axialPosition`` (m, global z).
        centerOfMass: z of the centre of mass (m).
        unbalanceMagnitude: static unbalance U = m*e (kg m), >= 0.
        unbalancePhase: its angle at t = 0 (rad).
        unbalancePosition: z (m) at which the unbalance force acts; default: the centre of mass.
        name: label.
        supports: :class:`~exurotor.model.components.Support` objects; a bearing with
            ``support = name`` ties the rotor to that pedestal instead of to ground.

    Example:
        >>> b = [LinearBearing(axialPosition=-0.2, kxx=1e6, kyy=1e6),
        ...      LinearBearing(axialPosition=0.2, kxx=1e6, kyy=1e6)]
        >>> r = RigidRotorModel(mass=10.0, polarInertia=0.05, diametralInertia=0.025, bearings=b)
        >>> float(r.Matrices(0.0).K[0, 0])
        2000000.0
    """

    def __init__(self, mass, polarInertia, diametralInertia, bearings, centerOfMass=0.0,
                 unbalanceMagnitude=0.0, unbalancePhase=0.0, unbalancePosition=None, name="rigid rotor",
                 supports=()):
        w = "RigidRotorModel"
        self.mass = CheckPositive("mass", mass, where=w)
        self.polarInertia = CheckNonNegative("polarInertia", polarInertia, where=w)
        self.diametralInertia = CheckPositive("diametralInertia", diametralInertia, where=w)
        self.centerOfMass = CheckFinite("centerOfMass", centerOfMass, where=w)
        self.unbalanceMagnitude = CheckNonNegative("unbalanceMagnitude", unbalanceMagnitude, where=w)
        self.unbalancePhase = CheckFinite("unbalancePhase", unbalancePhase, where=w)
        self.unbalancePosition = (self.centerOfMass if unbalancePosition is None
                                  else CheckFinite("unbalancePosition", unbalancePosition, where=w))
        self.bearings = list(bearings)
        if not self.bearings:
            raise InputError(f"{w}: bearings is empty: a rigid rotor needs at least one bearing")
        for i, b in enumerate(self.bearings):
            if not isinstance(b, LinearBearing):
                raise InputError(f"{w}: bearings[{i}] = {b!r}: must be a LinearBearing")
            if b.axialPosition is None:
                raise InputError(f"{w}: bearings[{i}].axialPosition is None: give the bearing's z (m)")
        self.name = name
        self.supports = list(supports)
        self.dofMap = [("com", "x"), ("com", "y"), ("com", "thetaX"), ("com", "thetaY")]
        self._supportDofs, rows = SupportCoordinates(self.supports, len(self.dofMap), w)
        self.dofMap += rows
        CheckBearingSupports(self.bearings, self._supportDofs, w)
        self.ndof = len(self.dofMap)
        self.lateralDofs = np.array([[0, 1]])

    def SupportDofs(self, name):
        """Indices of (x, y) of the support ``name``."""
        if name not in self._supportDofs:
            raise InputError(f"RigidRotorModel.SupportDofs: name = {name!r}: unknown support")
        return np.array(self._supportDofs[name])

    def Arm(self, z):
        """a = z - zCOM (m)."""
        return float(z) - self.centerOfMass

    def Matrices(self, speed=0.0):
        """M, K(speed), C(speed), G as dense ndof x ndof arrays (see module docstring)."""
        m, Jp, Jd = self.mass, self.polarInertia, self.diametralInertia
        n = self.ndof
        M = np.zeros((n, n))
        M[:4, :4] = np.diag([m, m, Jd, Jd])
        K = np.zeros((n, n))
        C = np.zeros((n, n))
        for b in self.bearings:
            T = np.zeros((2, n))
            T[:, :4] = StationMatrix(self.Arm(b.axialPosition))
            if b.support is not None:
                T[:, self._supportDofs[b.support]] = -np.eye(2)
            Kb, Cb = b.Coefficients(speed)
            K += T.T @ Kb @ T
            C += T.T @ Cb @ T
        for sup in self.supports:
            d = self._supportDofs[sup.name]
            Ks, Cs = sup.Coefficients()
            M[d, d] = sup.mass
            K[np.ix_(d, d)] += Ks
            C[np.ix_(d, d)] += Cs
        G = np.zeros((n, n))
        G[2, 3] = Jp
        G[3, 2] = -Jp
        return SystemMatrices(M, K, C, G)

    def UnbalanceForce(self, speed):
        """Generalised force amplitude (4,) complex of the unbalance at ``unbalancePosition``."""
        a = self.unbalanceMagnitude * speed ** 2 * np.exp(1j * self.unbalancePhase)
        T = StationMatrix(self.Arm(self.unbalancePosition))
        f = np.zeros(self.ndof, dtype=complex)
        f[:4] = T.T @ np.array([a, -1j * a])
        return f
