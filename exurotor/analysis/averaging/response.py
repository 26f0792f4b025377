"""Stationary frequency response traced through its folds: :func:`FrequencyResponseCurve`."""

from dataclasses import dataclass, field

import numpy as np

from ...checks import CheckInteger, CheckNonNegative, CheckPositive
from ...errors import InputError
from .parameters import AveragedRotorParameters, CheckAveragedParameters
from .stability import RouthHurwitzBatch
from .stationary import (ControlParameter, FrequencyResponseDerivatives, LoadTorque, PeakAmplitude, Phase,
                         HalfSpeeds)
from .validity import CheckValidity

__all__ = ["FrequencyResponse", "FrequencyResponseCurve"]


@dataclass
class FrequencyResponse:
    """A stationary frequency response traced through its folds, ordered along the curve.

    Attributes (arrays of equal length n unless stated):
        speed: W (-).
        amplitude: a (-).
        phase: psi (rad).
        controlParameter: u1 = W + T/chi (equals W for an ideal source).
        loadTorque: T = a^2 W (mu1 + M3 W^2 a^2).
        dampingPower: W T.
        half: 0 on the part from the origin to the peak, 1 after the peak.
        stableIdeal: dG/ds > 0 (ideal source).
        stableNonIdeal: Routh-Hurwitz of the 3x3 Jacobian (all False for an ideal source).
        valid: inside the :class:`ValidityCriterion`.
        nonlinearity, detuning, dampingRatio: the quantities tested for ``valid``.
        peak: (aMax, WAtMax) exact.
        params: the parameters.
        extra: points of the cubic not on the two halves (isolas), (m, 2) array of (W, a); normally empty.
    """
    speed: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray
    controlParameter: np.ndarray
    loadTorque: np.ndarray
    dampingPower: np.ndarray
    half: np.ndarray
    stableIdeal: np.ndarray
    stableNonIdeal: np.ndarray
    valid: np.ndarray
    nonlinearity: np.ndarray
    detuning: np.ndarray
    dampingRatio: np.ndarray
    peak: tuple
    params: AveragedRotorParameters
    extra: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))

    @property
    def allValid(self):
        """True if every point is inside the validity criterion."""
        return bool(np.all(self.valid))


def FrequencyResponseCurve(par, nPoints=500, speedRange=(0.5, 1.5), criterion=None):
    """Stationary frequency response a(W) (and u1(W)), traced by amplitude through the folds.

    The curve is parametrised by the amplitude on its two halves (origin -> peak, peak -> W = inf); for
    each amplitude (26) is a cubic in W^2. Points are then redistributed uniformly in arc length
    inside ``speedRange`` and recomputed exactly on the curve.

    Args:
        par: :class:`AveragedRotorParameters`.
        nPoints: number of points, >= 20.
        speedRange: (Wmin, Wmax), 0 <= Wmin < Wmax.
        criterion: :class:`ValidityCriterion` (default thresholds if None).

    Returns:
        :class:`FrequencyResponse`.

    Example:
        >>> p = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1, chi=1.0)
        >>> frc = FrequencyResponseCurve(p, nPoints=200)
        >>> len(frc.speed), round(frc.peak[0], 3)
        (200, 1.389)
    """
    w = "FrequencyResponseCurve"
    par = CheckAveragedParameters(par, w)
    n = CheckInteger("nPoints", nPoints, low=20, where=w)
    Wmin = CheckNonNegative("speedRange[0]", speedRange[0], where=w)
    Wmax = CheckPositive("speedRange[1]", speedRange[1], where=w)
    if Wmax <= Wmin:
        raise InputError(f"{w}: speedRange = {speedRange!r}: needs Wmin < Wmax")
    aM, WM = PeakAmplitude(par)
    # coarse parameter grid: dense near the peak (sine) and near a = 0 (geometric)
    m = max(2 * n, 400)
    th = np.linspace(0.0, 0.5 * np.pi, m)[1:-1]
    grid = np.unique(np.concatenate([aM * np.sin(th), aM * np.geomspace(1e-5, 1.0, m // 2)[:-1]]))
    grid = grid[grid < aM * (1.0 - 1e-12)]
    W0, W1, extra = HalfSpeeds(grid, par)
    # ordered curve: half 0 ascending in a, the peak, half 1 descending in a
    A = np.concatenate([grid, [aM], grid[::-1]])
    Wc = np.concatenate([W0, [WM], W1[::-1]])
    H = np.concatenate([np.zeros(len(grid)), [0.0], np.ones(len(grid))])
    ok = np.isfinite(Wc) & (Wc >= Wmin) & (Wc <= Wmax)
    if ok.sum() < 4:
        raise InputError(f"{w}: speedRange = {speedRange!r} contains (almost) no point of the response "
                         f"(peak at W = {WM:.4g})")
    orig = np.nonzero(ok)[0]
    A, Wc, H = A[ok], Wc[ok], H[ok]
    # arc length in scaled coordinates; where the window cuts the curve the gap gets zero length
    sa = max(aM, 1e-12)
    sw = Wmax - Wmin
    ds = np.hypot(np.diff(Wc) / sw, np.diff(A) / sa)
    ds[np.diff(orig) > 1] = 0.0
    L = np.concatenate([[0.0], np.cumsum(ds)])
    target = np.linspace(0.0, L[-1], n)
    # parameter along the curve: signed amplitude coordinate t in [0, 2 aM]
    tpar = np.where(H == 0, A, 2.0 * aM - A)
    tt = np.interp(target, L, tpar)
    aN = np.where(tt <= aM, tt, 2.0 * aM - tt)
    hN = (tt > aM).astype(float)
    aN = np.clip(aN, 1e-300, aM)
    W0n, W1n, _ = HalfSpeeds(aN, par)
    Wn = np.where(hN == 0, W0n, W1n)
    inside = (Wn >= Wmin) & (Wn <= Wmax)
    if not np.all(inside[np.isfinite(Wn)]):  # a target fell into a cut: snap it to the coarse point
        k = np.searchsorted(L, target[~inside], side="left").clip(0, len(A) - 1)
        aN[~inside], hN[~inside], Wn[~inside] = A[k], H[k], Wc[k]
    atPeak = aN >= aM * (1.0 - 1e-12)
    Wn[atPeak] = WM
    bad = ~np.isfinite(Wn)
    if np.any(bad):  # numerically lost double root right at the peak: fall back to the coarse curve
        Wn[bad] = np.interp(target[bad], L, Wc)
    if Wmin <= WM <= Wmax:  # the exact peak replaces its nearest point, so the maximum is on the curve
        kp = int(np.argmin(np.abs(tt - aM)))
        aN[kp], Wn[kp] = aM, WM
    return _Decorate(aN, Wn, hN, par, (aM, WM), np.array(extra).reshape(-1, 2), criterion)


def _Decorate(a, W, half, par, peak, extra, criterion):
    """The :class:`FrequencyResponse` of the curve points (a, W): phase, torque, stability and validity."""
    psi = Phase(a, W, par)
    T = LoadTorque(a, W, par)
    _, Gs, _ = FrequencyResponseDerivatives(a ** 2, W, par)
    if par.ideal:
        stN = np.zeros(len(a), bool)
    else:
        stN = RouthHurwitzBatch(a, W, par)[3]
    ok, nl, det, zeta = CheckValidity(a, W, par, criterion)
    return FrequencyResponse(speed=W, amplitude=a, phase=psi, controlParameter=ControlParameter(a, W, par),
                             loadTorque=T, dampingPower=W * T, half=half.astype(int), stableIdeal=Gs > 0,
                             stableNonIdeal=stN, valid=ok, nonlinearity=nl, detuning=det, dampingRatio=zeta,
                             peak=peak, params=par, extra=extra)
