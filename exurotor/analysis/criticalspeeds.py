"""Critical speeds: crossings of tracked Campbell branches with an excitation order.

Linear interpolation on the Campbell grid, optionally refined by a secant iteration on the
single-speed modal analysis (dense for small models, sparse Arnoldi for large ones: only the
modes of the diagram are computed).
"""

import math
from dataclasses import asdict, dataclass

import numpy as np

from ..checks import CheckPositive
from ..errors import InputError, NumericalError
from .campbell import CampbellResult
from .modalanalysis import ModalAnalysis, ModalAssuranceCriterion

__all__ = ["CriticalSpeed", "CriticalSpeeds"]


@dataclass(frozen=True)
class CriticalSpeed:
    """One critical speed: a damped-frequency branch crossing ``harmonic * speed``.

    Attributes:
        speed: spin speed (rad/s); rpm: the same in rpm.
        frequencyHz: the excitation (= damped) frequency there (Hz).
        mode: column index of the branch in the Campbell result.
        whirl: 'forward', 'backward' or 'mixed'.
    """
    speed: float
    rpm: float
    frequencyHz: float
    mode: int
    whirl: str

    def AsDict(self):
        """Plain dict with the attribute names (for JSON)."""
        return asdict(self)

_TWO_PI = 2.0 * math.pi


def CriticalSpeeds(campbellResult, harmonic=1.0, system=None, refine=False, tolerance=1e-10,
                   maxIterations=30):
    """Speeds where a tracked damped-frequency curve crosses ``harmonic * speed``.

    Between grid points the crossing is found by linear interpolation of
    ``g(speed) = dampedFrequency(speed) - harmonic*speed``. With ``refine=True`` and a
    ``system``, each crossing is refined by a secant iteration on the modal analysis,
    following the mode of largest MAC with the branch shape.

    Args:
        campbellResult: a :class:`CampbellResult` (ideally tracked).
        harmonic: excitation order (> 0), 1 for synchronous (unbalance) excitation.
        system: the LinearRotorSystem, needed for ``refine``.
        refine: refine each crossing (secant iteration, relative ``tolerance``).

    Returns:
        list of :class:`CriticalSpeed`, sorted by speed.

    Example:
        >>> from exurotor.analysis.campbell import Campbell
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> b = [LinearBearing(axialPosition=-0.2, kxx=1e6, kyy=1e6),
        ...      LinearBearing(axialPosition=0.2, kxx=1e6, kyy=1e6)]
        >>> r = RigidRotorModel(mass=10.0, polarInertia=0.0, diametralInertia=0.025, bearings=b)
        >>> cr = Campbell(r, np.linspace(0, 1000, 11), nModes=4)
        >>> round(CriticalSpeeds(cr)[0].speed, 3)  # sqrt(2e6/10)
        447.214
    """
    w = "CriticalSpeeds"
    if not isinstance(campbellResult, CampbellResult):
        raise InputError(f"{w}: campbellResult = {type(campbellResult).__name__}: "
                         f"must be a CampbellResult")
    harmonic = CheckPositive("harmonic", harmonic, where=w)
    if refine and system is None:
        raise InputError(f"{w}: refine = True needs system (the LinearRotorSystem), got None")
    s = campbellResult.speeds
    wd = campbellResult.dampedFrequencies
    out = []
    for j in range(wd.shape[1]):
        g = wd[:, j] - harmonic * s
        for i in range(len(s) - 1):
            g0, g1 = g[i], g[i + 1]
            if not (np.isfinite(g0) and np.isfinite(g1)):
                continue
            if g0 == 0.0 or (g0 > 0) != (g1 > 0):
                if g0 == g1:
                    continue
                if g1 == 0.0 and i + 1 < len(s) - 1:
                    continue            # counted at the next interval as its g0 == 0
                sc = s[i] - g0 * (s[i + 1] - s[i]) / (g1 - g0)
                near = i if abs(sc - s[i]) <= abs(sc - s[i + 1]) else i + 1
                whirl = campbellResult.whirl[near][j]
                if refine:
                    shape = (campbellResult.modeShapes[near, :, j]
                             if campbellResult.modeShapes is not None else None)
                    sc, whirl = _RefineCrossing(system, harmonic, s[i], s[i + 1], sc, shape,
                                                wd[near, j], tolerance, maxIterations,
                                                wd.shape[1] + 2)
                out.append(CriticalSpeed(speed=float(sc), rpm=float(sc * 60.0 / _TWO_PI),
                                         frequencyHz=float(harmonic * sc / _TWO_PI), mode=int(j), whirl=whirl))
    out.sort(key=lambda c: c.speed)
    return out


def _RefineCrossing(system, harmonic, sa, sb, s0, shape, wd0, tol, maxIt, nModes):
    """Secant iteration on g(s) = wd(s) - harmonic*s for the mode matching ``shape``.

    The lowest ``nModes`` modes are computed at each step (the diagram's columns and two more).
    """
    def G(s):
        res = ModalAnalysis(system, s, nModes=nModes)
        if res.nModes == 0:
            raise NumericalError(f"CriticalSpeeds: no oscillatory mode at {s:g} rad/s")
        if shape is not None:
            j = int(np.argmax(ModalAssuranceCriterion(shape, res.modeShapes)[0]))
        else:
            j = int(np.argmin(np.abs(res.dampedFrequencies - wd0)))
        return res.dampedFrequencies[j] - harmonic * s, res.whirl[j]

    x0, x1 = sa, sb
    g0, _ = G(x0)
    g1, wh = G(x1)
    for _ in range(maxIt):
        if g1 == g0:
            break
        x2 = x1 - g1 * (x1 - x0) / (g1 - g0)
        x0, g0 = x1, g1
        x1 = x2
        g1, wh = G(x1)
        if abs(x1 - x0) <= tol * max(abs(x1), 1.0):
            return x1, wh
    raise NumericalError(f"CriticalSpeeds: refinement near {s0:g} rad/s did not converge")
