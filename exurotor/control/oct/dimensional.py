"""Dimensional wrapper of the semi-active OCT problem (SI units in, SI units out)."""

import math
from dataclasses import dataclass

import numpy as np

from ...checks import CheckNonNegative, CheckPositive
from ...errors import InputError
from .finite import FiniteHorizonOCT
from .model import PassiveEnergy
from .periodic import PeriodicOCT

__all__ = ["SdofOscillator"]


@dataclass
class SdofOscillator:
    """Dimensional semi-active oscillator m q'' + c q' + k q = f cos(nu t) - u q', u in [0, uMax].

    Args:
        mass: m (kg) > 0; stiffness: k (N/m) > 0; damping: c (N s/m) >= 0.
        forceAmplitude: f (N) > 0; frequency: nu (rad/s) > 0; uMax: control bound (N s/m) >= 0.
        controlWeight: r of the r u^2 term (J/(N s/m)^2 = m^2/kg, so that r u^2 is an energy like
            1/2 (k q^2 + m q'^2)), >= 0.

    Example:
        >>> o = SdofOscillator(mass=1.0, stiffness=100.0, damping=2.0, forceAmplitude=1.0, frequency=10.0, uMax=4.0)
        >>> o.zeta, o.rho, o.wMax
        (0.1, 1.0, 0.2)
    """
    mass: float
    stiffness: float
    damping: float
    forceAmplitude: float
    frequency: float
    uMax: float
    controlWeight: float = 0.0

    def __post_init__(self):
        w = "SdofOscillator"
        self.mass = CheckPositive("mass", self.mass, where=w)
        self.stiffness = CheckPositive("stiffness", self.stiffness, where=w)
        self.damping = CheckNonNegative("damping", self.damping, where=w)
        self.forceAmplitude = CheckPositive("forceAmplitude", self.forceAmplitude, where=w)
        self.frequency = CheckPositive("frequency", self.frequency, where=w)
        self.uMax = CheckNonNegative("uMax", self.uMax, where=w)
        self.controlWeight = CheckNonNegative("controlWeight", self.controlWeight, where=w)

    @property
    def omegaN(self):
        """sqrt(k/m) (rad/s)."""
        return math.sqrt(self.stiffness / self.mass)

    @property
    def zeta(self):
        """Damping ratio c / (2 sqrt(k m)) (-)."""
        return self.damping / (2.0 * math.sqrt(self.stiffness * self.mass))

    @property
    def rho(self):
        """Frequency ratio nu / omega_n (-)."""
        return self.frequency / self.omegaN

    @property
    def wMax(self):
        """Dimensionless authority uMax / (2 m omega_n) (-)."""
        return self.uMax / (2.0 * self.mass * self.omegaN)

    @property
    def epsilon(self):
        """Dimensionless control weight r (2 m omega_n)^2 k / f^2 (-)."""
        return self.controlWeight * (2.0 * self.mass * self.omegaN) ** 2 / self.energyScale

    @property
    def energyScale(self):
        """f^2 / k (J): dimensional energy = energyScale * dimensionless energy."""
        return self.forceAmplitude ** 2 / self.stiffness

    @property
    def period(self):
        """Forcing period 2 pi / nu (s)."""
        return 2.0 * math.pi / self.frequency

    def ControlFromW(self, w):
        """u = 2 m omega_n w (N s/m)."""
        return 2.0 * self.mass * self.omegaN * np.asarray(w)

    def PassiveEnergy(self, u=0.0):
        """Mean energy <1/2 (k q^2 + m q'^2)> (J) for constant added damping u (N s/m)."""
        uu = CheckNonNegative("u", u, where="SdofOscillator.PassiveEnergy")
        return self.energyScale * PassiveEnergy(self.zeta, self.rho, uu / (2.0 * self.mass * self.omegaN))

    def PeriodicOCT(self, nPieces=256, polish=True):
        """Periodic optimal control; returns (PeriodicResult, dict of dimensional numbers).

        The dict has energy, energyPassive, energyNone (J), time (s, piece boundaries), u (N s/m).
        """
        res = PeriodicOCT(self.zeta, self.rho, self.wMax, nPieces=nPieces, epsilon=self.epsilon, polish=polish)
        s = self.energyScale
        return res, {"energy": s * res.bestEnergy, "energyPassive": s * res.energyPassive,
                     "energyNone": s * res.energyNone, "time": res.tau / self.omegaN,
                     "u": self.ControlFromW(res.w)}

    def FiniteHorizonOCT(self, horizon, nPieces=64):
        """Finite-horizon optimal control from rest over ``horizon`` seconds (rounded to whole periods).

        Returns (FiniteHorizonResult, dict with cost (J s), energyPerPeriod (J), time (s), u (N s/m)).
        """
        H = CheckPositive("horizon", horizon, where="SdofOscillator.FiniteHorizonOCT")
        periods = H / self.period
        if periods < 1.0:
            raise InputError(f"SdofOscillator.FiniteHorizonOCT: horizon = {H!r} s: must be at least one forcing "
                             f"period ({self.period:g} s) (allowed range [{self.period:g}, inf))")
        res = FiniteHorizonOCT(self.zeta, self.rho, self.wMax, int(round(periods)), nPieces=nPieces,
                               epsilon=self.epsilon)
        s = self.energyScale
        return res, {"cost": s * res.cost / self.omegaN, "energyPerPeriod": s * res.energyPerPeriod,
                     "time": res.tau / self.omegaN, "u": self.ControlFromW(res.w)}
