"""Calibration of the gas-bearing rig's unknowns to the data of Pierart & Santos that are not predictions.

Unknowns: the injector feed length l (it sets the film's stiffness relative to the actuator) and the
ball-bearing support stiffnesses kxx, kyy. Data (0 rpm, 8 bar, measured B, Kd = 0):

* case B (no control), Table 1: damping factors 0.029 (vertical), 0.051 (horizontal);
* the stable range of the proportional gain, Sec. 4.4 / Fig. 6: -2.4e5 ... 1.1e5 V/m (vertical),
  -2.5e5 ... 1.0e5 V/m (horizontal).

For each l the supports are solved exactly for case B (two equations, two unknowns); l minimises the
squared log-ratios of the four gain limits to the paper's. A gain limit of one direction is where the
loop closed on that axis only becomes unstable (at 0 rpm the axes do not couple). Cases A, C, D and
the 2000 / 4000 rpm rows are not used: they stay predictions.
"""

import math
from dataclasses import dataclass, field

import numpy as np
import scipy.optimize as so

from ..control.modefilter import ClosedLoopDamping
from ..control.pd import ClosedLoopModes, RotorStateSpace
from ..errors import ConvergenceError

__all__ = ["CASE_B_TARGET", "PAPER_GAIN_LIMITS", "CalibrateSupport", "GainLimits", "CalibrationPoint",
           "EvaluateFeedLength", "CalibrateFeedLength"]

#: Table 1, case B, 0 rpm (theory): damping factors (vertical, horizontal)
CASE_B_TARGET = {"vertical": 0.029, "horizontal": 0.051}
#: Sec. 4.4 / Fig. 6: stable range of Kp (V/m) at 0 rpm, 8 bar, per direction
PAPER_GAIN_LIMITS = {"vertical": (-2.4e5, 1.1e5), "horizontal": (-2.5e5, 1.0e5)}
_AXIS = {"horizontal": 0, "vertical": 1}


def CalibrateSupport(rig, target=None, initial=None, N=1e4):
    """(kxx, kyy) (N/m) giving the open-loop first-mode damping of case B at 0 rpm (root finding in log k).

    Raises:
        ConvergenceError: no support stiffness gives the target (e.g. a film with too little damping).
    """
    target = dict(CASE_B_TARGET if target is None else target)
    k0 = np.log(initial if initial is not None else rig.supportStiffness)

    def Residual(logk):
        m = ClosedLoopDamping(rig.WithSupport(*np.exp(logk)).rotor, 0.0, rig.InputMatrix(), rig.OutputMatrix(), None,
                              N=N)
        return [m.horizontal / target["horizontal"] - 1.0, m.vertical / target["vertical"] - 1.0]
    sol = so.root(Residual, k0, method="hybr", options={"xtol": 1e-9})
    res = np.max(np.abs(sol.fun))
    if not res < 1e-6:
        raise ConvergenceError(f"CalibrateSupport: case B not reached (relative residual {res:.3g}, "
                               f"feed length {rig.feedLength:g} m)", [float(res)])
    return tuple(float(v) for v in np.exp(sol.x))


def _StableOnAxis(A, B, C, axis, kp, N):
    lam, _ = ClosedLoopModes(A, B, C, kp, 0.0, N, axes=[axis])
    live = np.abs(lam) > 1e-9 * np.max(np.abs(lam))
    return bool(np.all(lam.real[live] < 0))


def GainLimits(rig, source="measured", N=1e4, span=1e8, relTol=1e-4):
    """Stable range (low, high) of Kp (V/m, Kd = 0) per direction at 0 rpm, loop closed on that axis only.

    Each end is bracketed by doubling from 1e4 V/m and refined by bisection to ``relTol``; an end not
    found below ``span`` V/m is reported as None.

    Returns:
        {'vertical': (low, high), 'horizontal': (low, high)}.
    """
    A, B, C = RotorStateSpace(rig.rotor, 0.0, rig.InputMatrix(source), rig.OutputMatrix())
    out = {}
    for d, ax in _AXIS.items():
        ends = []
        for sign in (-1.0, 1.0):
            lo, hi = 0.0, 1e4
            while _StableOnAxis(A, B, C, ax, sign * hi, N):
                lo, hi = hi, 2.0 * hi
                if hi > span:
                    break
            if hi > span:
                ends.append(None)
                continue
            while hi - lo > relTol * hi:
                mid = 0.5 * (lo + hi)
                if _StableOnAxis(A, B, C, ax, sign * mid, N):
                    lo = mid
                else:
                    hi = mid
            ends.append(sign * 0.5 * (lo + hi))
        out[d] = tuple(ends)
    return out


@dataclass
class CalibrationPoint:
    """One feed length with its case-B supports and gain limits.

    Attributes:
        feedLength: l (m). supportStiffness: (kxx, kyy) (N/m).
        gainLimits: {'vertical': (low, high), 'horizontal': (low, high)} (V/m).
        misfit: root-mean-square log-ratio of the four gain limits to the paper's (-).
        filmStiffness: (K_xx, K_yy) of the film at 0 Hz (N/m).
    """
    feedLength: float
    supportStiffness: tuple
    gainLimits: dict
    misfit: float
    filmStiffness: tuple = (math.nan, math.nan)
    rig: object = field(default=None, repr=False)


def _Misfit(limits):
    r = []
    for d, (lo, hi) in PAPER_GAIN_LIMITS.items():
        for got, ref in zip(limits[d], (lo, hi)):
            r.append(math.log(got / ref) if got is not None and got * ref > 0 else math.log(1e3))
    return float(np.sqrt(np.mean(np.square(r))))


def EvaluateFeedLength(load, feedLength, initialSupport=None, N=1e4, relTol=1e-4):
    """Rig at one feed length: supports calibrated to case B, then the gain limits and their misfit.

    Args:
        load: callable(overrides dict) -> GasBearingRig (e.g. a partial of LoadGasBearingRig).
        feedLength: l (m).
        initialSupport: start of the support root finding (N/m).
        relTol: relative tolerance of the gain limits (bisection).
    """
    rig = load({"feedLength": float(feedLength)})
    k = CalibrateSupport(rig, initial=initialSupport, N=N)
    rig = rig.WithSupport(*k)
    lim = GainLimits(rig, N=N, relTol=relTol)
    K = rig.table.stiffness[0, 0]
    return CalibrationPoint(feedLength=float(feedLength), supportStiffness=k, gainLimits=lim, misfit=_Misfit(lim),
                            filmStiffness=(float(K[0, 0]), float(K[1, 1])), rig=rig)


def CalibrateFeedLength(load, bracket, initialSupport=None, N=1e4, xtol=0.01, progress=None):
    """Feed length minimising the gain-limit misfit (bounded scalar search in log l).

    Args:
        load: callable(overrides) -> GasBearingRig.
        bracket: (l_low, l_high) (m).
        xtol: tolerance on log l (0.01: 1 % in l).
        progress: optional callable(CalibrationPoint) after each evaluation.

    Returns:
        (best CalibrationPoint, list of all evaluated points sorted by l).
    """
    seen = {}
    state = {"k": initialSupport}

    def F(logl):
        p = EvaluateFeedLength(load, math.exp(logl), state["k"], N)
        state["k"] = p.supportStiffness
        seen[p.feedLength] = p
        if progress:
            progress(p)
        return p.misfit
    so.minimize_scalar(F, bounds=(math.log(bracket[0]), math.log(bracket[1])), method="bounded",
                       options={"xatol": xtol})
    pts = [seen[k] for k in sorted(seen)]
    return min(pts, key=lambda p: p.misfit), pts
