"""Instability regions of the averaged model and the cubic damping at which they vanish.

* ideal source: the region {dG/ds < 0} (:func:`IdealStabilityBoundary`, :func:`IdealInstabilityThreshold`)
  and, for a given q, the loss of the folds (:func:`BistabilityThreshold`);
* non-ideal source: two hypotheses (:func:`NonIdealInstabilityThreshold`): 'A' the Kononenko form of
  the paper (closed form :func:`KononenkoThresholdClosedForm`), 'B' the det condition of the implemented
  model (:func:`NonIdealStabilityFunction`).

Equation numbers are those of the Iskakov et al. 2022 paper (docs/centrifuge.md).
"""

import dataclasses
import math

import numpy as np

from ...checks import CheckChoice, CheckFinite, CheckPositive
from ...errors import ConvergenceError, InputError
from ._numerics import Brentq, MinimizeScalar
from .parameters import AveragedRotorParameters, CheckAveragedParameters  # noqa: F401  (AveragedRotorParameters: doctests)
from .response import FrequencyResponseCurve
from .stationary import FrequencyResponseDerivatives, CubicInS

__all__ = ["IdealStabilityBoundary", "NonIdealStabilityFunction", "IdealInstabilityThreshold",
           "NonIdealInstabilityThreshold", "KononenkoThresholdClosedForm", "BistabilityThreshold",
           "ThresholdSensitivityRow", "NonIdealThresholdSensitivity"]


def IdealStabilityBoundary(W, par):
    """Amplitudes a on the boundary dG/ds = 0 (49) at speed W: array of 0, 1 or 2 values.

    dG/ds = 3(K^2 + M3^2 W^6) s^2 + 4(K D + mu1 M3 W^4) s + D^2 + mu1^2 W^2; independent of q.

    Example:
        >>> p = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1)
        >>> len(IdealStabilityBoundary(1.2, p)), len(IdealStabilityBoundary(0.8, p))
        (2, 0)
    """
    par = CheckAveragedParameters(par, "IdealStabilityBoundary")
    W = CheckPositive("W", W, where="IdealStabilityBoundary")
    g3, g2, g1 = CubicInS(par.Detuning(W), W, par)
    # dG/ds = A s^2 + B s + C
    A, B, C = 3.0 * g3, 2.0 * g2, g1
    if A == 0.0:
        return np.array([])
    disc = B * B - 4.0 * A * C
    if disc < 0.0:
        return np.array([])
    r = np.array([(-B - math.sqrt(disc)) / (2 * A), (-B + math.sqrt(disc)) / (2 * A)])
    return np.sqrt(r[r > 0.0])


def _IdealMargin(W, par, lam=None, amplitudeMax=None):
    """-min_{0 < s <= sMax} (dG/ds) / (dG/ds at s = 0) for an array of W; > 0 where the region exists.

    dG/ds = 3 g3 s^2 + 2 g2 s + g1 is a quadratic in s; its minimum over the window is at the clipped
    vertex. lam = None: the form of the implemented model (damping at W, detuning D(W)). lam given:
    hypothesis A (Kononenko form, detuning 2 lam (lam - W), damping evaluated at lam).
    """
    W = np.asarray(W, float)
    if lam is None:
        D = par.Detuning(W)
        Wd = W
    else:
        D = 2.0 * lam * (lam - W)
        Wd = lam + 0.0 * W
    g3, g2, g1 = CubicInS(D, Wd, par)
    sMax = math.inf if amplitudeMax is None else amplitudeMax ** 2
    sv = np.clip(-g2 / (3.0 * g3), 0.0, sMax)
    return -(3.0 * g3 * sv ** 2 + 2.0 * g2 * sv + g1) / g1


def _MaxOver(fun, lo, hi, n=4000):
    """(max, argmax) of a vectorised fun on [lo, hi]: grid of n points, then bounded refinement."""
    x = np.linspace(lo, hi, n)
    y = fun(x)
    k = int(np.argmax(y))
    a, b = x[max(k - 1, 0)], x[min(k + 1, n - 1)]
    if b > a:
        res = MinimizeScalar(lambda t: -float(fun(np.array([t]))[0]), bounds=(a, b), method="bounded",
                              options={"xatol": 1e-12})
        if -res.fun > y[k]:
            return -res.fun, res.x
    return y[k], x[k]


def _Threshold(margin, par, lo=1e-6, hi=None):
    """mu3 at which margin(par with mu3) crosses 0 (brentq); 0 if there is no region at mu3 = lo."""
    def f(mu3):
        return margin(par.With(mu3=mu3))

    hi = hi or 1.0
    if f(lo) <= 0.0:
        return 0.0
    k = 0
    while f(hi) > 0.0:
        hi *= 2.0
        k += 1
        if k > 30:
            raise ConvergenceError("instability threshold: region does not vanish up to mu3 = 1e9")
    return Brentq(f, lo, hi, xtol=1e-10, rtol=1e-12)


def IdealInstabilityThreshold(par, speedRange=(0.05, 3.0), amplitudeMax=None):
    """mu3 at which the ideal-source instability (bistability) region {dG/ds < 0} vanishes.

    Exact properties: proportional to C3 (at fixed mu1 / C3 ratio scaling), independent of q and of
    kappa. Reconstruction: 0.03812 for mu1 = 0.01, C3 = 0.1, j = 0.021 (paper: 0.03788).

    Args:
        par: parameters (mu3 ignored).
        speedRange: W window searched.
        amplitudeMax: amplitude window (None: unbounded). A soft support (C3 < 0) always has a region
            at low W and large a (a^2 ~ w0^2/(3|K|)), where the restoring force has nearly vanished:
            give a window there (e.g. 2.0).

    Example:
        >>> p = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1)
        >>> round(IdealInstabilityThreshold(p), 5)
        0.03812
    """
    par = CheckAveragedParameters(par, "IdealInstabilityThreshold")
    if par.C3 == 0.0:
        return 0.0
    lo = CheckPositive("speedRange[0]", speedRange[0], where="IdealInstabilityThreshold")
    hi = CheckPositive("speedRange[1]", speedRange[1], where="IdealInstabilityThreshold")
    if amplitudeMax is not None:
        amplitudeMax = CheckPositive("amplitudeMax", amplitudeMax, where="IdealInstabilityThreshold")
    return _Threshold(lambda p: _MaxOver(lambda W: _IdealMargin(W, p, amplitudeMax=amplitudeMax), lo, hi)[0],
                      par)


def NonIdealStabilityFunction(s, W, par):
    """Phi(s, W) = G_s (chi + T_W) - T_s (G_W - 4 G / W) (44); Phi < 0 is the det-unstable region.

    Phi has the sign of (dG/ds)^2 * du1/dW along the response (q eliminated through G = q^2 W^4).

    Args:
        s: squared amplitude a^2 (-), array.
        W: spin speed (-), array broadcasting with ``s``.
        par: :class:`AveragedRotorParameters` with a finite chi.
    """
    par = CheckAveragedParameters(par, "NonIdealStabilityFunction")
    G, Gs, GW = FrequencyResponseDerivatives(s, W, par)
    Ts = W * (par.mu1 + 2.0 * par.M3 * W ** 2 * s)
    TW = s * (par.mu1 + 3.0 * par.M3 * W ** 2 * s)
    return Gs * (par.chi + TW) - Ts * (GW - 4.0 * G / W)


def _PhiPoly(W, par):
    """Coefficients of the quartic Phi(s) at fixed W, lowest power first (numpy.polynomial order)."""
    P = np.polynomial.polynomial
    b = 1.0 - par.j
    K, M3, mu1 = par.K, par.M3, par.mu1
    D = par.Detuning(W)
    DW = -2.0 * b * W
    g3, g2, g1 = CubicInS(D, W, par)
    g3W, g2W, g1W = 6 * M3 ** 2 * W ** 5, 2 * K * DW + 8 * mu1 * M3 * W ** 3, 2 * D * DW + 2 * mu1 ** 2 * W
    Gs = [g1, 2 * g2, 3 * g3]
    Gq = [0.0, g1W - 4 * g1 / W, g2W - 4 * g2 / W, g3W - 4 * g3 / W]
    Ts = [W * mu1, 2 * M3 * W ** 3]
    TW = [par.chi, mu1, 3 * M3 * W ** 2]
    c = P.polysub(P.polymul(Gs, TW), P.polymul(Ts, Gq))
    return c


def _NonIdealMargin(W, par):
    """-min_{s>0} Phi(s, W) / Phi(0, W) for an array of W (positive: det-unstable region exists)."""
    P = np.polynomial.polynomial
    out = np.empty(np.size(W))
    for i, w in enumerate(np.atleast_1d(W)):
        c = _PhiPoly(w, par)
        crit = P.polyroots(P.polyder(c))
        crit = crit.real[(np.abs(crit.imag) < 1e-9 * np.maximum(1, np.abs(crit))) & (crit.real > 0)]
        vals = P.polyval(crit, c) if len(crit) else np.array([c[0]])
        out[i] = -np.min(vals) / c[0]
    return out


def KononenkoThresholdClosedForm(C3, naturalFrequency=1.0):
    """Hypothesis A closed form mu3* = |C3| / (sqrt(3) lambda^3) (unbounded speed window).

    Example:
        >>> round(KononenkoThresholdClosedForm(0.1, 1.0), 5)
        0.05774
    """
    C3 = CheckFinite("C3", C3, where="KononenkoThresholdClosedForm")
    lam = CheckPositive("naturalFrequency", naturalFrequency, where="KononenkoThresholdClosedForm")
    return abs(C3) / (math.sqrt(3.0) * lam ** 3)


def NonIdealInstabilityThreshold(par, hypothesis="A", speedRange=(0.05, 1.5), naturalFrequency=1.0):
    """mu3 at which the non-ideal instability region vanishes, under one of two hypotheses.

    * ``'A'`` (used for the comparison with the paper's 0.0565): the paper's non-ideal averaged
      equations follow Kononenko (x' = -a lambda sin theta), damping and detuning evaluated at the
      natural frequency lambda: a^2{[2 lambda(lambda - W) + K a^2]^2 + lambda^2 (mu1 + M3 lambda^2 a^2)^2}
      = q^2 W^4. Its vertical-tangent region is unbounded in W and vanishes for all W at
      mu3* = C3/(sqrt(3) lambda^3) (:func:`KononenkoThresholdClosedForm`); judged inside the plotted
      window W <= speedRange[1] (default 1.5) it vanishes at 0.0564 (lambda = 1). Independent of chi,
      mu1 and q.
    * ``'B'`` (the det condition du1/dW = 0 of the implemented averaged model, (44)): depends on chi;
      tends to the ideal threshold as chi -> inf. 0.0565 needs chi = 11.17 (kappa = 3/4).

    Args:
        par: parameters (mu3 ignored; chi used by 'B').
        hypothesis: 'A' or 'B'.
        speedRange: W window searched.
        naturalFrequency: lambda for hypothesis 'A' (1, or 1/sqrt(1-j)).

    Example:
        >>> p = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1, chi=11.17)
        >>> round(NonIdealInstabilityThreshold(p, "A"), 4), round(NonIdealInstabilityThreshold(p, "B"), 4)
        (0.0564, 0.0565)
    """
    w = "NonIdealInstabilityThreshold"
    par = CheckAveragedParameters(par, w)
    CheckChoice("hypothesis", hypothesis, ("A", "B"), where=w)
    lo = CheckPositive("speedRange[0]", speedRange[0], where=w)
    hi = float(speedRange[1])
    if not hi > lo:
        raise InputError(f"{w}: speedRange = {speedRange!r}: needs 0 < Wmin < Wmax (Wmax may be inf for 'A')")
    if par.C3 == 0.0:
        return 0.0
    if hypothesis == "A":
        lam = CheckPositive("naturalFrequency", naturalFrequency, where=w)
        if math.isinf(hi):
            return KononenkoThresholdClosedForm(par.C3, lam)
        return _Threshold(lambda p: _MaxOver(lambda W: _IdealMargin(W, p, lam=lam), lo, hi)[0], par)
    if par.ideal:
        raise InputError(f"{w}: hypothesis 'B' needs a finite chi (got chi = inf)")
    if math.isinf(hi):
        raise InputError(f"{w}: speedRange[1] = inf: hypothesis 'B' needs a finite window")
    return _Threshold(lambda p: _MaxOver(lambda W: _NonIdealMargin(W, p), lo, hi, n=600)[0], par)


def BistabilityThreshold(par, speedRange=(0.5, 1.5), nPoints=1500):
    """mu3 at which the ideal-source response for the given q loses its folds (no jumps, no bistability).

    Unlike :func:`IdealInstabilityThreshold` this depends on q: the response curve must cross the
    region {dG/ds < 0}. Found as the zero of min over the curve of dG/ds / (D^2 + mu1^2 W^2).
    Reconstruction: 0.0363 (C3 = 0.1) and 0.0457 (C3 = -0.1) for q = 0.0346, kappa = 3/4.
    """
    par = CheckAveragedParameters(par, "BistabilityThreshold")
    if par.C3 == 0.0:
        return 0.0

    def f(mu3):
        p = par.With(mu3=mu3)
        frc = FrequencyResponseCurve(p, nPoints=nPoints, speedRange=speedRange)
        a, W = frc.amplitude, frc.speed
        D = p.Detuning(W)
        Gs = FrequencyResponseDerivatives(a ** 2, W, p)[1]
        return float(np.min(Gs / (D ** 2 + p.mu1 ** 2 * W ** 2)))

    lo, hi = 1e-4, 0.2
    if f(lo) >= 0.0:
        return 0.0
    k = 0
    while f(hi) < 0.0:
        hi *= 2.0
        k += 1
        if k > 20:
            raise ConvergenceError("BistabilityThreshold: folds persist up to mu3 = 2e5")
    return Brentq(f, lo, hi, xtol=1e-7)


@dataclasses.dataclass
class ThresholdSensitivityRow:
    """One hypothesis-A threshold of :func:`NonIdealThresholdSensitivity`.

    Attributes:
        speedWindow: upper end of the speed window W judged (-; ``math.inf`` = unbounded).
        naturalFrequency: lambda of the Kononenko form (-). lambdaLabel: how it was chosen.
        mu3Star: mu3 at which the region vanishes (-).
    """
    speedWindow: float
    naturalFrequency: float
    lambdaLabel: str
    mu3Star: float


def NonIdealThresholdSensitivity(par, speedWindows=(1.5, 2.0, math.inf), naturalFrequencies=None):
    """Hypothesis-A threshold over the plotted speed window and the choice of lambda.

    The Kononenko-form region is unbounded in W, so the value at which it "vanishes" depends on the
    window it is judged in, and it scales as 1/lambda^3: the paper's 0.0565 lies inside this band
    for any of these choices, so a match is a choice within it, not a prediction.

    Args:
        par: AveragedRotorParameters (C3 and j used).
        speedWindows: upper ends of the W window (lower end 0.05).
        naturalFrequencies: dict label -> lambda; default {'1': 1, 'omega_n': sqrt(w0^2 / (1 - j))}.

    Returns:
        list of ThresholdSensitivityRow (windows x lambdas).

    Example:
        >>> p = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1)
        >>> rows = NonIdealThresholdSensitivity(p, speedWindows=(math.inf,), naturalFrequencies={"1": 1.0})
        >>> round(rows[0].mu3Star, 5)
        0.05774
    """
    par = CheckAveragedParameters(par, "NonIdealThresholdSensitivity")
    lams = ({"1": 1.0, "omega_n": par.naturalFrequency} if naturalFrequencies is None else dict(naturalFrequencies))
    rows = []
    for W in speedWindows:
        for label, lam in lams.items():
            mu = NonIdealInstabilityThreshold(par, "A", speedRange=(0.05, W), naturalFrequency=lam)
            rows.append(ThresholdSensitivityRow(speedWindow=float(W), naturalFrequency=float(lam), lambdaLabel=label,
                                                mu3Star=float(mu)))
    return rows
