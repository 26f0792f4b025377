"""The part of a RotorModel that stays inside the rotor's ObjectGenericODE2 when some bearings and
all supports are Exudyn connectors instead (``CreateFlexibleRotor(bearingForm=...)``).

:class:`RotorWithoutConnectors` is a linear rotor model (the protocol the builders use: ``ndof``,
``Matrices``, ``UnbalanceForce``, ``lateralDofs``, ``NodeDofs``, ``bearings``, ...) whose
coordinates are the model's without the supports' (x, y) and without the extra coordinates of the
bearings realised as connectors, and whose K and C hold only the bearings kept. The shaft
coordinates keep their indices (they come first), so station and node bookkeeping is unchanged.
"""

import numpy as np

from ..model.base import SystemMatrices
from .linearmodel import Csr

__all__ = ["RotorWithoutConnectors", "BEARING_FORMS"]

#: 'matrix': every bearing in K (supports as extra coordinates); 'connector': every LinearBearing
#: and gas bearing as a connector, supports as mass points; 'auto': connectors where a bearing
#: sits on a support, K elsewhere
BEARING_FORMS = ("auto", "matrix", "connector")


class RotorWithoutConnectors:
    """A RotorModel seen without its connector bearings and its supports (module docstring).

    Args:
        model: the :class:`~exurotor.model.rotor.RotorModel`.
        connectorBearings: the bearings of ``model`` that become connectors.

    Attributes:
        model: the full model.
        keep: model coordinate index of each coordinate of this view.
        connectorBearings: the bearings realised as connectors.
    """

    def __init__(self, model, connectorBearings):
        self.model = model
        ids = {id(b) for b in connectorBearings}
        self.connectorBearings = [b for b in model.bearings if id(b) in ids]
        self.bearings = [b for b in model.bearings if id(b) not in ids]
        drop = set()
        for sup in getattr(model, "supports", []):
            drop.update(int(i) for i in model.SupportDofs(sup.name))
        for b in self.connectorBearings:
            if callable(getattr(b, "ExtraCoordinates", None)):
                drop.update(int(i) for i in model.ExtraDofs(b))
        self.keep = np.array([i for i in range(model.ndof) if i not in drop], dtype=int)
        self.ndof = int(self.keep.size)
        self.nNodes = model.nNodes
        self.lateralDofs = model.lateralDofs
        self.nodePositions = model.nodePositions
        self.discs, self.pointMasses, self.unbalances = model.discs, model.pointMasses, model.unbalances
        self.dofMap = [model.dofMap[i] for i in self.keep]
        self.supports = []

    def NodeDofs(self, node):
        """The 4 coordinates of a shaft node (same indices as in the model)."""
        return self.model.NodeDofs(node)

    @property
    def isSpeedDependent(self):
        """True if a bearing kept in K depends on the speed."""
        return any(bool(getattr(b, "isSpeedDependent", False)) for b in self.bearings)

    def _Slice(self, A):
        return Csr(A)[self.keep][:, self.keep]

    def BearingMatrices(self, speed=0.0):
        """(K_b, C_b) of the bearings kept in K (sparse CSR, this view's coordinates)."""
        Kb, Cb = self.model.BearingMatrices(speed, bearings=self.bearings, supports=False)
        return self._Slice(Kb), self._Slice(Cb)

    def Matrices(self, speed=0.0):
        """SystemMatrices (sparse CSR) of shaft, discs, point masses and the kept bearings."""
        c = self.model.ConstantMatrices()
        Kb, Cb = self.BearingMatrices(speed)
        return SystemMatrices(self._Slice(c.M), (self._Slice(c.K) + Kb).tocsr(),
                              (self._Slice(c.C) + Cb).tocsr(), self._Slice(c.G))

    def UnbalanceForce(self, speed):
        """Complex unbalance force (this view's coordinates)."""
        return np.asarray(self.model.UnbalanceForce(speed))[self.keep]
