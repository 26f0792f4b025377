"""Jumps of the stationary response in a slow passage (first approximation): :func:`JumpPoints`."""

import math
from dataclasses import dataclass

import numpy as np

from ...checks import CheckChoice
from ...errors import InputError
from ._numerics import Brentq
from .parameters import CheckAveragedParameters
from .response import FrequencyResponseCurve
from .stationary import AmplitudesAtSpeed, ControlParameter, FrequencyResponseDerivatives, HalfSpeeds
from .thresholds import NonIdealStabilityFunction

__all__ = ["JumpPoint", "JumpPoints"]


@dataclass
class JumpPoint:
    """A jump of the stationary response in a slow passage.

    Attributes:
        direction: 'up' (increasing speed or u1) or 'down'.
        speed: W at the fold (before the jump).
        amplitude: a at the fold (before the jump).
        controlParameter: u1 at the fold (W for an ideal source).
        landingSpeed, landingAmplitude: the stable stationary point reached (same W for an ideal
            source, same u1 for a non-ideal one); NaN if none found.
    """
    direction: str
    speed: float
    amplitude: float
    controlParameter: float
    landingSpeed: float
    landingAmplitude: float


def JumpPoints(par, source="ideal", speedRange=(0.5, 1.5), nPoints=2000):
    """Jump points of a slow passage from the stationary response (first approximation).

    * ideal source: the vertical tangents of the response (dG/ds = 0 and G = q^2 W^4); increasing speed
      jumps at the fold with the larger W, decreasing at the smaller one.
    * non-ideal source: the extrema of u1 along the ordered response (Phi = 0); increasing u1 jumps at a
      local maximum of u1 (capture ends), decreasing at a local minimum.

    Returns:
        list of :class:`JumpPoint` (empty if the response has no fold in ``speedRange``).
    """
    w = "JumpPoints"
    par = CheckAveragedParameters(par, w)
    CheckChoice("source", source, ("ideal", "nonIdeal"), where=w)
    if source == "nonIdeal" and par.ideal:
        raise InputError(f"{w}: source = 'nonIdeal' needs a finite chi")
    frc = FrequencyResponseCurve(par, nPoints=nPoints, speedRange=speedRange)
    a, W, h = frc.amplitude, frc.speed, frc.half
    if source == "ideal":
        f = FrequencyResponseDerivatives(a ** 2, W, par)[1]          # G_s changes sign at W folds
    else:
        f = NonIdealStabilityFunction(a ** 2, W, par)
    out = []
    idx = np.nonzero(np.sign(f[:-1]) * np.sign(f[1:]) < 0)[0]
    for k in idx:
        if h[k] != h[k + 1]:
            continue
        half = h[k]

        def Fa(aa, half=half):
            W0, W1, _ = HalfSpeeds(np.array([aa]), par)
            ww = W0[0] if half == 0 else W1[0]
            if source == "ideal":
                return FrequencyResponseDerivatives(aa * aa, ww, par)[1]
            return NonIdealStabilityFunction(aa * aa, ww, par)

        try:
            af = Brentq(Fa, min(a[k], a[k + 1]), max(a[k], a[k + 1]), xtol=1e-13)
        except ValueError:
            af = 0.5 * (a[k] + a[k + 1])
        W0, W1, _ = HalfSpeeds(np.array([af]), par)
        Wf = float(W0[0] if half == 0 else W1[0])
        u1f = float(ControlParameter(af, Wf, par))
        out.append((af, Wf, u1f))
    if len(out) == 0:
        return []
    jumps = []
    if source == "ideal":
        out.sort(key=lambda t: t[1])
        folds = [(out[-1], "up"), (out[0], "down")] if len(out) >= 2 else [(out[0], "up")]
        for (af, Wf, u1f), d in folds:
            amps = AmplitudesAtSpeed(Wf, par)
            _, Gs, _ = FrequencyResponseDerivatives(amps ** 2, Wf, par)
            cand = [x for x, g in zip(amps, Gs) if g > 0 and abs(x - af) > 1e-6 * max(af, 1e-12)]
            land = min(cand, key=lambda x: abs(x - af)) if cand else math.nan
            jumps.append(JumpPoint(d, float(Wf), float(af), float(Wf), float(Wf), float(land)))
        return jumps
    out.sort(key=lambda t: t[2])
    folds = [(out[-1], "up"), (out[0], "down")] if len(out) >= 2 else [(out[0], "up")]
    u1c = frc.controlParameter
    for (af, Wf, u1f), d in folds:
        # landing: another stable point of the curve with the same u1, beyond the fold in W
        g = u1c - u1f
        cross = np.nonzero(np.sign(g[:-1]) * np.sign(g[1:]) < 0)[0]
        best = (math.nan, math.nan)
        for c in cross:
            t = g[c] / (g[c] - g[c + 1])
            Wl = W[c] + t * (W[c + 1] - W[c])
            al = a[c] + t * (a[c + 1] - a[c])
            if not (frc.stableNonIdeal[c] and frc.stableNonIdeal[c + 1]):
                continue
            if (d == "up" and Wl > Wf) or (d == "down" and Wl < Wf):
                if math.isnan(best[0]) or abs(Wl - Wf) < abs(best[0] - Wf):
                    best = (Wl, al)
        jumps.append(JumpPoint(d, float(Wf), float(af), float(u1f), float(best[0]), float(best[1])))
    return jumps
