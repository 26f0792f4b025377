"""The interface every linear rotor model offers to the analyses (matrix path).

A *linear rotor system* is anything with the attributes below; :class:`exurotor.model.RotorModel`
(FE rotor) and :class:`exurotor.model.RigidRotorModel` (4-DOF rigid rotor) both are. The analyses
in :mod:`exurotor.analysis` accept any such object, so a user's own model works with them too.

Required members::

    ndof : int                              number of coordinates n
    Matrices(speed) -> SystemMatrices       M, K(speed), C(speed), G (G NOT multiplied by speed)
    UnbalanceForce(speed) -> complex (n,)   amplitude F with f(t) = Re(F e^{i speed t}), Omega^2 included
    lateralDofs : int array (nStations, 2)  indices of the (x, y) coordinates of each station,
                                            used for forward/backward whirl classification
"""

from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

import numpy as np

__all__ = ["SystemMatrices", "LinearRotorSystem"]


@dataclass
class SystemMatrices:
    """Matrices of ``M q'' + (C + speed*G) q' + K q = f`` at one speed.

    Attributes:
        M: mass matrix (n x n), kg / kg m^2.
        K: stiffness matrix at this speed (n x n), N/m ...; may be non-symmetric (cross-coupled bearings).
        C: damping matrix at this speed (n x n), N s/m ...
        G: gyroscopic matrix (n x n, skew-symmetric), to be multiplied by the speed in rad/s.
    Each is a dense ``numpy.ndarray`` or a ``scipy.sparse`` matrix.
    """
    M: Any
    K: Any
    C: Any
    G: Any

    def Dense(self):
        """Return a copy with all four matrices as dense float ndarrays."""
        def d(A):
            return np.asarray(A.toarray() if hasattr(A, "toarray") else A, dtype=float)
        return SystemMatrices(d(self.M), d(self.K), d(self.C), d(self.G))


@runtime_checkable
class LinearRotorSystem(Protocol):
    """What the matrix-path analyses need of a rotor model (a structural protocol: no base class).

    ``M q'' + (C(speed) + speed G) q' + K(speed) q = f(t)`` with ``q`` of length ``ndof``.

    Attributes:
        ndof: number of coordinates n.
        lateralDofs: int array (nStations, 2), the indices of the (x, y) displacement of each station;
            the whirl direction (forward/backward) is read from these coordinates.

    Methods:
        Matrices(speed): :class:`SystemMatrices` at spin speed ``speed`` (rad/s): M, K(speed),
            C(speed) and G, with G *not* multiplied by the speed.
        UnbalanceForce(speed): complex (n,) amplitude F of the synchronous unbalance force,
            ``f(t) = Re(F e^{i speed t})`` in N (N m on rotations), the factor speed^2 included.

    Example:
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> from exurotor.model.components import LinearBearing
        >>> b = [LinearBearing(axialPosition=z, kxx=1e6, kyy=1e6) for z in (-0.2, 0.2)]
        >>> isinstance(RigidRotorModel(10.0, 0.05, 0.025, b), LinearRotorSystem)
        True
    """
    ndof: int
    lateralDofs: Any

    def Matrices(self, speed: float) -> SystemMatrices: ...

    def UnbalanceForce(self, speed: float) -> np.ndarray: ...
