"""Speed-dependent bearing terms of a free-spinning GenericODE2 rotor.

The C++ matrices of :func:`~exurotor.builders.flexible.CreateFlexibleRotor` hold the bearings at
the reference speed Omega_r; when the spin speed s differs (free spin, speed schedule) the force
function adds -(K_b(s) - K_b(Omega_r)) q - (C_b(s) - C_b(Omega_r)) q_t. Tabulated
:class:`~exurotor.model.components.LinearBearing`\\ s are evaluated here from their PCHIP
coefficients with plain float arithmetic (no scipy call per step); any other speed-dependent
bearing goes through the model's ``BearingMatrices(speed)``.
"""

from bisect import bisect_right

import numpy as np

from ..errors import InputError
from ..laws.base import FLOAT_OPS, LateralLaw
from .linearmodel import BearingStations, BearingTable, Dense

__all__ = ["SpeedBearingCorrection", "TabulatedBearingLaw"]


class SpeedBearingCorrection:
    """Differences of the speed-dependent bearing matrices from those at the reference speed.

    Args:
        model: the linear rotor model (``ndof``, ``bearings``; ``BearingMatrices(speed)`` if a
            speed-dependent bearing is not a LinearBearing).
        state: the rotor's state dict; ``state['speedRef']`` is the reference speed (rad/s) and
            ``state['bearingCache']`` the cache (reset it, ``{}``, when the reference changes).
        where: function name for error messages.

    Attributes:
        stations: per tabulated LinearBearing (knots, PCHIP coefficients, T (2 x ndof), sparse rows of T).
        generic: True if some speed-dependent bearing is not a LinearBearing (then everything goes
            through ``model.BearingMatrices``).
    """

    def __init__(self, model, state, where="SpeedBearingCorrection"):
        from ..model.components import LinearBearing
        self.model = model
        self.state = state
        self.n = int(model.ndof)
        self.stations = []
        self.generic = False
        for b, T in BearingStations(model):
            if not getattr(b, "isSpeedDependent", False):
                continue
            if isinstance(b, LinearBearing):
                pp = BearingTable(b)
                rows = [[(int(j), float(T[r, j])) for j in np.flatnonzero(T[r])] for r in (0, 1)]
                self.stations.append((list(pp.x), pp.c, T, rows))
            else:
                self.generic = True
        if self.generic and not hasattr(model, "BearingMatrices"):
            raise InputError(f"{where}: a speed-dependent bearing is not a LinearBearing and the model has "
                             "no BearingMatrices(speed): cannot follow a free spin")

    @property
    def active(self):
        """True if any bearing depends on the speed."""
        return bool(self.stations) or self.generic

    @staticmethod
    def Coefficients8(x, c, s):
        """The 8 bearing coefficients at speed s (clamped to the table), piecewise cubic (PCHIP)."""
        s = min(max(s, x[0]), x[-1])
        i = min(max(bisect_right(x, s) - 1, 0), len(x) - 2)
        d = s - x[i]
        return ((c[0, i] * d + c[1, i]) * d + c[2, i]) * d + c[3, i]

    def _Cache(self, kind):
        """Cache dict of one kind ('stations' or 'matrices'), emptied when the reference speed changed."""
        cache = self.state["bearingCache"]
        if cache.get("ref") != self.state["speedRef"]:
            cache.clear()
            cache["ref"] = self.state["speedRef"]
        return cache.setdefault(kind, {})

    def StationCorrections(self, s):
        """Per tabulated station (rows of T, dK (4 values), dC (4 values)) at speed s (rad/s)."""
        cache = self._Cache("stations")
        if cache.get("speed") == s:
            return cache["value"]
        if "v0" not in cache:
            cache["v0"] = [self.Coefficients8(x, c, self.state["speedRef"]) for x, c, _, _ in self.stations]
        out = [(rows, (self.Coefficients8(x, c, s) - v0).tolist())
               for (x, c, _, rows), v0 in zip(self.stations, cache["v0"])]
        cache.update(speed=s, value=out)
        return out

    def _BearingKC(self, s):
        """sum_b T^T K_b T and T^T C_b T (dense) of the speed-dependent bearings at speed s."""
        if self.generic:
            Kb, Cb = self.model.BearingMatrices(s)
            return Dense(Kb), Dense(Cb)
        Ks = np.zeros((self.n, self.n))
        Cs = np.zeros((self.n, self.n))
        for x, c, T, _ in self.stations:
            v = self.Coefficients8(x, c, s)
            Ks += T.T @ np.array([[v[0], v[1]], [v[2], v[3]]]) @ T
            Cs += T.T @ np.array([[v[4], v[5]], [v[6], v[7]]]) @ T
        return Ks, Cs

    def Matrices(self, s):
        """(K_b(s) - K_b(ref), C_b(s) - C_b(ref)), dense ndof x ndof, cached for the last speed."""
        cache = self._Cache("matrices")
        if cache.get("speed") == s:
            return cache["dK"], cache["dC"]
        if "K0" not in cache:
            cache["K0"], cache["C0"] = self._BearingKC(self.state["speedRef"])
        Ks, Cs = self._BearingKC(s)
        dK, dC = Ks - cache["K0"], Cs - cache["C0"]
        cache.update(speed=s, dK=dK, dC=dC)
        return dK, dC


class TabulatedBearingLaw(LateralLaw):
    """A speed-tabulated LinearBearing as a law of the current spin speed (Python form only).

    The coefficients are the bearing's PCHIP at the speed, clamped to the table (as LinearBearing).

    Example:
        >>> from exurotor.model.components import LinearBearing
        >>> b = LinearBearing(0, speeds=[0.0, 100.0], kxx=[1e6, 2e6], kyy=[1e6, 1e6])
        >>> float(TabulatedBearingLaw(b).Force(1e-3, 0.0, 0.0, 0.0, speed=100.0)[0])
        -2000.0
    """
    symbolic = False
    usesControl = False
    isSpeedDependent = True

    def __init__(self, bearing):
        self._x = [float(s) for s in bearing.speeds]
        self._c = BearingTable(bearing).c
        self.bearing = bearing

    def Force(self, x, y, vx, vy, speed=0.0, u=0.0, ops=FLOAT_OPS):
        """(fx, fy) (N) on the rotor at the tabulated coefficients of ``speed`` (rad/s)."""
        v = SpeedBearingCorrection.Coefficients8(self._x, self._c, float(speed))
        return (-(v[0] * x + v[1] * y + v[4] * vx + v[5] * vy),
                -(v[2] * x + v[3] * y + v[6] * vx + v[7] * vy))

    def Linearization(self, speed=0.0, u=0.0, x0=0.0, y0=0.0):
        """Exact (K, C) (2x2) at ``speed`` (rad/s), clamped to the table."""
        s = min(max(float(speed), self._x[0]), self._x[-1])
        return self.bearing.Coefficients(s)
