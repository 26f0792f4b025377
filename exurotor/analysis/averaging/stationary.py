"""Stationary whirl of the averaged model: the response function G(s, W) = q^2 W^4 and its roots,
the peak and backbone, and the phase, load torque and control parameter of a stationary point.

Equation numbers (25)-(27), (50)-(53) are those of the Iskakov et al. 2022 paper (docs/centrifuge.md).
"""

import math

import numpy as np

from ...checks import CheckPositive
from ...errors import ConvergenceError, NumericalError
from ._numerics import BatchRoots, Brentq, PositiveRealRoots
from .parameters import AveragedRotorParameters, CheckAveragedParameters  # noqa: F401  (AveragedRotorParameters: doctests)

__all__ = ["FrequencyResponseFunction", "FrequencyResponseDerivatives", "SpeedsAtAmplitude", "AmplitudesAtSpeed",
           "PeakAmplitude", "BackbonePeak", "Backbone", "Phase", "LoadTorque", "ControlParameter", "DampingPower"]


def FrequencyResponseFunction(s, W, par):
    """G(s, W) = s [(D + K s)^2 + W^2 (mu1 + M3 W^2 s)^2]; the stationary response is G = q^2 W^4.

    Args:
        s: squared amplitude a^2 (-), array.
        W: spin speed (-), array broadcasting with ``s``.
        par: :class:`AveragedRotorParameters`.

    Example:
        >>> p = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1)
        >>> round(float(FrequencyResponseFunction(0.25, 1.0, p)), 6)
        0.00043
    """
    par = CheckAveragedParameters(par, "FrequencyResponseFunction")
    D = par.Detuning(W)
    return s * ((D + par.K * s) ** 2 + W ** 2 * (par.mu1 + par.M3 * W ** 2 * s) ** 2)


def FrequencyResponseDerivatives(s, W, par):
    """Return (G, dG/ds, dG/dW) at (s = a^2, W) (arrays broadcast); see :func:`FrequencyResponseFunction`."""
    par = CheckAveragedParameters(par, "FrequencyResponseDerivatives")
    b = 1.0 - par.j
    K, M3, mu1 = par.K, par.M3, par.mu1
    D = par.Detuning(W)
    E = D + K * s
    F = mu1 + M3 * W ** 2 * s
    G = s * (E ** 2 + W ** 2 * F ** 2)
    Gs = 3.0 * (K ** 2 + M3 ** 2 * W ** 6) * s ** 2 + 4.0 * (K * D + mu1 * M3 * W ** 4) * s + D ** 2 \
        + mu1 ** 2 * W ** 2
    GW = s * (-4.0 * b * W * E + 2.0 * W * F ** 2 + 4.0 * M3 * W ** 3 * s * F)
    return G, Gs, GW


def CubicInS(D, W, par):
    """Coefficients (g3, g2, g1) of G = g3 s^3 + g2 s^2 + g1 s at speed W with detuning D."""
    g3 = par.K ** 2 + par.M3 ** 2 * W ** 6
    g2 = 2.0 * D * par.K + 2.0 * par.mu1 * par.M3 * W ** 4
    g1 = D ** 2 + par.mu1 ** 2 * W ** 2
    return g3, g2, g1


def _CubicInX(a, par):
    """Coefficients (c3, c2, c1, c0) of the cubic in X = W^2 at amplitudes a (arrays)."""
    s = np.asarray(a, float) ** 2
    b = 1.0 - par.j
    A0 = par.omega0Sq + par.K * s
    c3 = s ** 3 * par.M3 ** 2
    c2 = s * (b ** 2 + 2.0 * par.mu1 * par.M3 * s) - par.q ** 2
    c1 = s * (par.mu1 ** 2 - 2.0 * A0 * b)
    c0 = s * A0 ** 2
    return c3, c2, c1, c0


def _SpeedsSquared(a, par):
    """Positive roots X = W^2 of (26) at amplitudes a: (X (n, 3) ascending NaN-padded, count (n,))."""
    a = np.atleast_1d(np.asarray(a, float))
    c3, c2, c1, c0 = _CubicInX(a, par)
    if par.M3 > 0.0:
        roots = BatchRoots(np.stack([c3, c2, c1, c0], axis=1))
    else:
        # mu3 = 0: c3 = 0 and the companion matrix would be singular, so solve the quadratic in X
        lead = np.where(c2 == 0.0, 1e-300, c2)
        disc = (c1 ** 2 - 4.0 * lead * c0).astype(complex)
        sq = np.sqrt(disc)
        roots = np.stack([(-c1 + sq) / (2.0 * lead), (-c1 - sq) / (2.0 * lead)], axis=1)
    return PositiveRealRoots(roots)


def SpeedsAtAmplitude(a, par):
    """All speeds W > 0 at which the stationary amplitude is ``a`` (sorted ascending array).

    Solves (26) as a cubic in X = W^2 (quadratic if mu3 = 0).

    Example:
        >>> p = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1)
        >>> W = SpeedsAtAmplitude(0.5, p)
        >>> len(W), bool(np.allclose(FrequencyResponseFunction(0.25, W, p), p.q**2 * W**4))
        (2, True)
    """
    par = CheckAveragedParameters(par, "SpeedsAtAmplitude")
    a = CheckPositive("a", a, where="SpeedsAtAmplitude")
    X, n = _SpeedsSquared([a], par)
    return np.sqrt(X[0, :n[0]])


def AmplitudesAtSpeed(W, par):
    """All stationary amplitudes a > 0 at speed W (sorted ascending array); cubic in s = a^2.

    Example:
        >>> p = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1)
        >>> [round(float(a), 3) for a in AmplitudesAtSpeed(1.06, p)]
        [0.455, 0.899, 1.257]
    """
    par = CheckAveragedParameters(par, "AmplitudesAtSpeed")
    W = CheckPositive("W", W, where="AmplitudesAtSpeed")
    c = [*CubicInS(par.Detuning(W), W, par), -par.q ** 2 * W ** 4]
    while c and c[0] == 0.0:
        c = c[1:]
    s, n = PositiveRealRoots(np.roots(c)[None, :])
    return np.sqrt(s[0, :n[0]])


def _NumPositive(a, par):
    return int(_SpeedsSquared([a], par)[1][0])


def PeakAmplitude(par, tol=1e-12):
    """Exact maximum amplitude of the stationary response and its speed: (aMax, WAtMax).

    The peak is where the two halves of the response curve meet (a double root of the cubic in W^2),
    refined by Newton on G = q^2 W^4, dG/dW = 4 q^2 W^3.

    Args:
        par: :class:`AveragedRotorParameters`.
        tol: relative step tolerance of the Newton refinement.

    Raises:
        NumericalError: if no peak exists up to a = 1e8.
        ConvergenceError: if the refinement does not converge.

    Example:
        >>> p = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1)
        >>> [round(v, 3) for v in PeakAmplitude(p)]
        [1.389, 1.081]
    """
    par = CheckAveragedParameters(par, "PeakAmplitude")
    lo = 1e-6 * par.q
    hi = max(2.0 * par.q / max(par.mu1, 1e-12), 1.0)
    hi = min(hi, 1e3)
    while _NumPositive(hi, par) >= 2:
        hi *= 2.0
        if hi > 1e8:
            raise NumericalError("PeakAmplitude: response unbounded (no peak found up to a = 1e8)")
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if _NumPositive(mid, par) >= 2:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-10 * hi:
            break
    X, cnt = _SpeedsSquared([lo], par)
    Ws = np.sqrt(X[0, :cnt[0]])
    W = float(np.mean(Ws[[0, -1]])) if len(Ws) else BackbonePeak(par)[1]
    s = lo ** 2
    q2 = par.q ** 2
    for _ in range(50):
        G, Gs, GW = FrequencyResponseDerivatives(s, W, par)
        r = np.array([G - q2 * W ** 4, GW - 4.0 * q2 * W ** 3])
        # numerical Jacobian of the 2x2 system (smooth, cheap)
        h = 1e-7
        Jm = np.empty((2, 2))
        for k, (ds, dW) in enumerate([(h * max(s, 1e-3), 0.0), (0.0, h * W)]):
            Gp, _, GWp = FrequencyResponseDerivatives(s + ds, W + dW, par)
            rp = np.array([Gp - q2 * (W + dW) ** 4, GWp - 4.0 * q2 * (W + dW) ** 3])
            Jm[:, k] = (rp - r) / (ds + dW)
        step = np.linalg.solve(Jm, -r)
        s += step[0]
        W += step[1]
        if abs(step[0]) < tol * max(s, 1e-12) and abs(step[1]) < tol * W:
            return math.sqrt(s), float(W)
    raise ConvergenceError("PeakAmplitude: Newton refinement of the peak did not converge")


def BackbonePeak(par):
    """Peak estimate of the paper's (50)/(51): backbone (1-j)W^2 = w0^2 + K a^2 with a(mu1 + M3 W^2 a^2) = q W.

    Returns (a, W). Not the exact maximum (see :func:`PeakAmplitude`), but within O(damping^2).

    Raises:
        NumericalError: if the backbone ends (soft support, w0^2 + K a^2 <= 0) or no peak is found up to
            a = 1e6.
    """
    par = CheckAveragedParameters(par, "BackbonePeak")

    def Res(a):
        W = Backbone(a, par)
        return a * (par.mu1 + par.M3 * W ** 2 * a ** 2) - par.q * W

    hi = 1.0
    while Res(hi) < 0.0:
        hi *= 2.0
        if hi > 1e6:
            raise NumericalError("BackbonePeak: no backbone peak found")
    if math.isnan(Res(hi)):
        raise NumericalError(f"BackbonePeak: the backbone ends before the peak (w0^2 + K a^2 <= 0 at a = {hi:.4g})")
    a = Brentq(Res, 1e-12, hi, xtol=1e-14)
    return a, Backbone(a, par)


def Backbone(a, par):
    """Backbone speed W(a) = sqrt((w0^2 + K a^2) / (1 - j)) (NaN where w0^2 + K a^2 <= 0).

    Example:
        >>> p = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1)
        >>> round(Backbone(1.0, p), 4)
        1.0479
    """
    par = CheckAveragedParameters(par, "Backbone")
    a = np.asarray(a, float)
    v = (par.omega0Sq + par.K * a ** 2) / (1.0 - par.j)
    with np.errstate(invalid="ignore"):
        return np.where(v > 0.0, np.sqrt(np.abs(v)), np.nan) if np.ndim(v) else (
            math.sqrt(v) if v > 0 else math.nan)


def Phase(a, W, par):
    """Stationary phase psi (rad) of the whirl behind the unbalance, in (-pi, 0]: (27).

    sin psi = -a (mu1 + M3 W^2 a^2) / (q W),  cos psi = (D + K a^2) a / (q W^2).
    """
    par = CheckAveragedParameters(par, "Phase")
    a = np.asarray(a, float)
    W = np.asarray(W, float)
    D = par.Detuning(W)
    sn = -a * (par.mu1 + par.M3 * W ** 2 * a ** 2) / (par.q * W)
    cs = (D + par.K * a ** 2) * a / (par.q * W ** 2)
    return np.arctan2(sn, cs)


def LoadTorque(a, W, par):
    """Averaged load torque of the whirl on the drive, T = a^2 W (mu1 + M3 W^2 a^2) = -q a W^2 sin psi (-)."""
    par = CheckAveragedParameters(par, "LoadTorque")
    a = np.asarray(a, float)
    return a ** 2 * W * (par.mu1 + par.M3 * W ** 2 * a ** 2)


def ControlParameter(a, W, par):
    """u1 = W + T / chi from the torque balance chi (u1 - W) = T (25); inf chi gives W."""
    par = CheckAveragedParameters(par, "ControlParameter")
    if par.ideal:
        return np.asarray(W, float) + 0.0 * np.asarray(a, float)
    return np.asarray(W, float) + LoadTorque(a, W, par) / par.chi


def DampingPower(a, W, par):
    """Power dissipated by the support damping, N = W T (53) (-)."""
    return np.asarray(W, float) * LoadTorque(a, W, par)


def HalfSpeeds(aArr, par):
    """W on half 0 (smallest root) and half 1 (largest root) for each amplitude; extras (isola points)."""
    X, cnt = _SpeedsSquared(aArr, par)
    W0 = np.sqrt(X[:, 0])
    last = np.clip(cnt - 1, 0, X.shape[1] - 1)
    W1 = np.sqrt(X[np.arange(len(cnt)), last])
    W1[cnt == 0] = np.nan
    extra = []
    for i in np.nonzero(cnt >= 3)[0]:
        for x in X[i, 1:cnt[i] - 1]:
            extra.append((math.sqrt(x), aArr[i]))
    return W0, W1, extra
