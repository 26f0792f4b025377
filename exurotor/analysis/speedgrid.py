"""Speed sweeps of a linear rotor system: argument checks and the system matrices at each speed.

Shared by :func:`exurotor.analysis.modalanalysis.ModalAnalysis`,
:func:`exurotor.analysis.campbell.Campbell` and :func:`exurotor.analysis.response.UnbalanceResponse`.
"""

import numpy as np
import scipy.sparse as sps

from ..checks import CheckFinite, CheckInteger
from ..errors import InputError
from ..model.base import SystemMatrices

__all__ = ["CheckSystem", "CheckSpeeds", "CheckShapes", "MatrixFeed"]


def CheckSystem(system, where, needForce=False):
    """system.ndof after checking that the system has the LinearRotorSystem attributes."""
    names = ("ndof", "lateralDofs", "Matrices") + (("UnbalanceForce",) if needForce else ())
    for name in names:
        if not hasattr(system, name):
            raise InputError(f"{where}: system = {system!r}: has no attribute '{name}' "
                             f"(must be a LinearRotorSystem, see exurotor/model/base.py)")
    return CheckInteger("system.ndof", system.ndof, low=1, where=where)


def CheckSpeeds(speeds, where):
    """The speeds (rad/s) as a float array, after checking: a non-empty 1-D sequence, finite."""
    try:
        arr = np.atleast_1d(np.asarray(speeds, dtype=object))
    except TypeError:
        raise InputError(f"{where}: speeds = {speeds!r}: must be a sequence of speeds (rad/s)") from None
    if arr.ndim != 1 or arr.size == 0:
        raise InputError(f"{where}: speeds = {speeds!r}: must be a non-empty sequence (rad/s)")
    return np.array([CheckFinite(f"speeds[{i}]", s, where=where) for i, s in enumerate(arr)], dtype=float)


def CheckShapes(mats, speed, n, where):
    """The SystemMatrices ``mats`` (at ``speed``), after checking that all are (n, n)."""
    for name in ("M", "K", "C", "G"):
        A = getattr(mats, name)
        if A.shape != (n, n):
            raise InputError(f"{where}: system.Matrices({speed:g}).{name} has shape {A.shape}: "
                             f"must be ({n}, {n}) (system.ndof)")
    return mats


class MatrixFeed:
    """The system matrices at each speed, asking the model as little as needed.

    * not speed dependent: ``Matrices`` is called once;
    * a model with the constant/bearing split of :class:`exurotor.model.rotor.RotorModel`
      (``ConstantMatrices()`` and ``BearingMatrices(speed) -> (K_b, C_b)``, whose sum is
      ``Matrices(speed)``): the constant part once, only the bearing part per speed;
    * otherwise ``Matrices(speed)`` at every speed (M and G are speed independent by the
      LinearRotorSystem protocol).
    """

    def __init__(self, system, speedDependent, speed0):
        self.system = system
        self.varies = bool(speedDependent)
        self.split = (self.varies and callable(getattr(system, "ConstantMatrices", None))
                      and callable(getattr(system, "BearingMatrices", None)))
        first = system.Matrices(speed0)
        self.first = first
        self.sparse = all(sps.issparse(getattr(first, k)) for k in ("M", "K", "C", "G"))
        n = first.M.shape[0]
        if not self.varies:
            self.const = [first.M, first.K, first.C, first.G]
        elif self.split:
            c = system.ConstantMatrices()
            self.const = [c.M, c.K, c.C, c.G]
        else:
            zero = sps.csr_matrix((n, n))
            self.const = [first.M, zero, zero, first.G]

    def VariableParts(self, speed):
        """(K, C) parts at this speed that add to the constant ones."""
        if self.split:
            return self.system.BearingMatrices(speed)
        m = self.system.Matrices(speed)
        return m.K, m.C

    def PatternMatrices(self, speed):
        """Matrices whose union pattern holds every non-zero at this speed."""
        return list(self.const) + (list(self.VariableParts(speed)) if self.varies else [])

    def Full(self, speed):
        """SystemMatrices at this speed, straight from ``system.Matrices``."""
        return self.system.Matrices(speed) if self.varies else self.first

    def At(self, speed):
        """SystemMatrices at this speed, summed from the split parts when the model has them."""
        if not self.varies:
            return self.first
        if self.split:
            Kb, Cb = self.VariableParts(speed)
            M, K, C, G = self.const
            return SystemMatrices(M, K + Kb, C + Cb, G)
        return self.system.Matrices(speed)
