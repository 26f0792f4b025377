"""First-approximation (Bogolyubov / Kononenko) averaged equations of a gyroscopic rotor with cubic
stiffness and cubic damping, driven by an ideal or a non-ideal (rectilinear DC motor) source.

Dimensionless model (docs/centrifuge.md; time tau = p t, primes d/dtau, W = spin speed)::

    x'' + j W y' + w0^2 x + mu1 x' + mu3 x'^3 + C3 x^3 = q (W^2 cos phi + W' sin phi)
    y'' - j W x' + w0^2 y + mu1 y' + mu3 y'^3 + C3 y^3 = q (W^2 sin phi - W' cos phi)
    (j + je) W' = chi (u1 - W) + q (x'' sin phi - y'' cos phi)

(per-axis cubic terms; the radial form uses C3 (x^2+y^2) x and mu3 (x'^2+y'^2) x'). With the forward
whirl x = a cos(phi + psi), y = a sin(phi + psi) and K = kappa C3, M3 = kappa mu3 (kappa = 3/4 per
axis, 1 radial), the averaged equations are::

    a'   = -(a/2)(mu1 + M3 W^2 a^2) - (q W/2) sin psi
    psi' = [D(W) a + K a^3 - q W^2 cos psi] / (2 W a),        D(W) = w0^2 - (1 - j) W^2
    I W' = chi (u1 - W) + q a W^2 sin psi,                     I = j + je

Stationary regimes (s = a^2): ``G(s, W) = s[(D + K s)^2 + W^2 (mu1 + M3 W^2 s)^2] = q^2 W^4``; for
fixed s this is a cubic in X = W^2, so the frequency response is traced by amplitude, through the
folds. Stability: Jacobian of (a, psi, W) and Routh-Hurwitz; the ideal source is stable iff dG/ds > 0,
the non-ideal one (det condition) iff dG/ds * du1/dW > 0 along the curve.

Validity: the first approximation assumes weak nonlinearity, weak damping and a near-resonant,
slowly varying phase. Every returned point carries ``valid`` (see :class:`ValidityCriterion`);
points outside are flagged, not dropped.
"""

import math
from dataclasses import dataclass, field, replace

import numpy as np

from ..checks import CheckChoice, CheckFinite, CheckInteger, CheckNonNegative, CheckPositive, CheckRange
from ..errors import ConvergenceError, InputError, NumericalError

__all__ = [
    "AveragedRotorParameters", "ValidityCriterion", "FrequencyResponse", "JumpPoint",
    "FrequencyResponseFunction", "FrequencyResponseDerivatives", "SpeedsAtAmplitude",
    "AmplitudesAtSpeed", "PeakAmplitude", "BackbonePeak", "Backbone", "Phase", "LoadTorque",
    "ControlParameter", "DampingPower", "FrequencyResponseCurve", "AveragedRates",
    "AveragedCartesianRates", "AveragedJacobian", "RouthHurwitz", "IdealStabilityBoundary",
    "NonIdealStabilityFunction", "IdealInstabilityThreshold", "NonIdealInstabilityThreshold",
    "KononenkoThresholdClosedForm", "BistabilityThreshold", "JumpPoints", "CheckValidity",
]


@dataclass(frozen=True)
class AveragedRotorParameters:
    """Dimensionless parameters of the averaged model (seed001.md §2-3).

    Attributes:
        q: e/r = m e L / J0 (-), > 0.
        j: JP1 = JP / J0 (-), in [0, 1).
        mu1: linear damping (-), >= 0.
        mu3: cubic damping (-), >= 0.
        C3: cubic stiffness (-), any sign (> 0 hard, < 0 soft).
        omega0Sq: w0^2 (-), > 0 (1 when the time scale is the natural frequency).
        chi: motor characteristic slope chi = c_m c_e / (R J0 p) (-), > 0; ``math.inf`` for an ideal source.
        je: m e^2 / J0 (-), >= 0, added to the inertia of the speed equation (paper: 0).
        kappa: first-harmonic factor of the cubic terms: 0.75 (per-axis) or 1.0 (radial).

    Example:
        >>> p = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1)
        >>> round(p.naturalFrequency, 4)
        1.0107
    """
    q: float
    j: float
    mu1: float
    mu3: float
    C3: float
    omega0Sq: float = 1.0
    chi: float = math.inf
    je: float = 0.0
    kappa: float = 0.75

    def __post_init__(self):
        w = "AveragedRotorParameters"
        set_ = object.__setattr__
        set_(self, "q", CheckPositive("q", self.q, where=w))
        set_(self, "j", CheckRange("j", self.j, 0.0, 1.0, highOpen=True, where=w))
        set_(self, "mu1", CheckNonNegative("mu1", self.mu1, where=w))
        set_(self, "mu3", CheckNonNegative("mu3", self.mu3, where=w))
        set_(self, "C3", CheckFinite("C3", self.C3, where=w))
        set_(self, "omega0Sq", CheckPositive("omega0Sq", self.omega0Sq, where=w))
        chi = float(self.chi) if self.chi is not None else math.inf
        if not (chi > 0.0):
            raise InputError(f"{w}: chi = {self.chi!r}: must be > 0 (allowed range (0, inf], inf = ideal)")
        set_(self, "chi", chi)
        set_(self, "je", CheckNonNegative("je", self.je, where=w))
        CheckChoice("kappa", float(self.kappa), (0.75, 1.0), where=w)
        set_(self, "kappa", float(self.kappa))
        if self.mu1 == 0.0 and self.mu3 == 0.0:
            raise InputError(f"{w}: mu1 = mu3 = 0: at least one damping must be > 0 (bounded response)")

    @property
    def K(self):
        """kappa * C3."""
        return self.kappa * self.C3

    @property
    def M3(self):
        """kappa * mu3."""
        return self.kappa * self.mu3

    @property
    def inertia(self):
        """I = j + je, inertia of the averaged speed equation."""
        return self.j + self.je

    @property
    def naturalFrequency(self):
        """Forward synchronous natural frequency sqrt(w0^2 / (1 - j))."""
        return math.sqrt(self.omega0Sq / (1.0 - self.j))

    @property
    def ideal(self):
        return math.isinf(self.chi)

    def With(self, **kw):
        """Copy with some fields replaced (validated again)."""
        return replace(self, **kw)


@dataclass(frozen=True)
class ValidityCriterion:
    """When a first-approximation averaged solution is trusted (documented in docs/centrifuge.md).

    A point (a, W) is valid if all of

    * nonlinearity ``kappa |C3| a^2 / w0^2 <= maxNonlinearity`` -- only for the per-axis form
      (kappa = 3/4): there the neglected third harmonics and the forward/backward-whirl coupling grow
      with it (full equations: 2 % agreement at a = 0.65 with C3 = 0.1, i.e. 0.032; backward whirl grows
      for a >~ 0.85, i.e. 0.054). For the radial form the circular whirl is an exact stationary
      solution and this test is skipped.
    * detuning ``|W - wn| / wn <= maxDetuning``: the phase must be slow compared with the spin
      (first approximation near the main resonance; outside, the averaged transient equations, which
      drop the W' terms, lose their meaning).
    * damping ratio ``(mu1 + kappa mu3 W^2 a^2) / (2 W) <= maxDampingRatio`` (weak damping).

    Attributes:
        maxNonlinearity: default 0.05.
        maxDetuning: default 0.5.
        maxDampingRatio: default 0.2.
    """
    maxNonlinearity: float = 0.05
    maxDetuning: float = 0.5
    maxDampingRatio: float = 0.2


def _Brentq(*args, **kw):
    from scipy.optimize import brentq as _b   # lazy: keep the module import cheap
    return _b(*args, **kw)


def _MinimizeScalar(*args, **kw):
    from scipy.optimize import minimize_scalar as _m
    return _m(*args, **kw)


def _Par(par, where):
    if not isinstance(par, AveragedRotorParameters):
        raise InputError(f"{where}: par = {par!r}: must be an AveragedRotorParameters")
    return par


def CheckValidity(a, W, par, criterion=None):
    """Return (valid, nonlinearity, detuning, dampingRatio) arrays for points (a, W)."""
    par = _Par(par, "CheckValidity")
    c = criterion or ValidityCriterion()
    a = np.asarray(a, float)
    W = np.asarray(W, float)
    nl = abs(par.K) * a ** 2 / par.omega0Sq
    det = np.abs(W - par.naturalFrequency) / par.naturalFrequency
    with np.errstate(divide="ignore", invalid="ignore"):
        zeta = (par.mu1 + par.M3 * W ** 2 * a ** 2) / (2.0 * W)
    ok = (det <= c.maxDetuning) & (zeta <= c.maxDampingRatio)
    if par.kappa != 1.0:
        ok &= nl <= c.maxNonlinearity
    return ok, nl, det, zeta


# --------------------------------------------------------------------------- stationary response

def FrequencyResponseFunction(s, W, par):
    """G(s, W) = s [(D + K s)^2 + W^2 (mu1 + M3 W^2 s)^2]; the response is G = q^2 W^4."""
    D = par.omega0Sq - (1.0 - par.j) * W ** 2
    return s * ((D + par.K * s) ** 2 + W ** 2 * (par.mu1 + par.M3 * W ** 2 * s) ** 2)


def FrequencyResponseDerivatives(s, W, par):
    """Return (G, dG/ds, dG/dW) at (s = a^2, W) (arrays broadcast)."""
    b = 1.0 - par.j
    K, M3, mu1 = par.K, par.M3, par.mu1
    D = par.omega0Sq - b * W ** 2
    E = D + K * s
    F = mu1 + M3 * W ** 2 * s
    G = s * (E ** 2 + W ** 2 * F ** 2)
    Gs = 3.0 * (K ** 2 + M3 ** 2 * W ** 6) * s ** 2 + 4.0 * (K * D + mu1 * M3 * W ** 4) * s + D ** 2 \
        + mu1 ** 2 * W ** 2
    GW = s * (-4.0 * b * W * E + 2.0 * W * F ** 2 + 4.0 * M3 * W ** 3 * s * F)
    return G, Gs, GW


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


def _BatchRoots(coeffs):
    """Roots of polynomials, highest power first; coeffs (n, deg+1). Returns (n, deg) complex."""
    coeffs = np.asarray(coeffs, float)
    n, m = coeffs.shape
    deg = m - 1
    lead = coeffs[:, 0]
    if np.any(lead == 0.0):
        raise NumericalError("_BatchRoots: zero leading coefficient")
    C = np.zeros((n, deg, deg))
    C[:, 0, :] = -coeffs[:, 1:] / lead[:, None]
    if deg > 1:
        idx = np.arange(deg - 1)
        C[:, idx + 1, idx] = 1.0
    return np.linalg.eigvals(C)


def _PositiveRealRoots(roots, tolImag=1e-9):
    """Per row, the positive real roots sorted ascending, NaN-padded: (X (n, deg), count (n,))."""
    scale = np.maximum(1.0, np.abs(roots))
    keep = (np.abs(roots.imag) <= tolImag * scale) & (roots.real > 0.0)
    X = np.sort(np.where(keep, roots.real, np.nan), axis=1)
    return X, keep.sum(axis=1)


def _SpeedsSquared(a, par):
    """Positive roots X = W^2 of (26) at amplitudes a: (X (n, 3) ascending NaN-padded, count (n,))."""
    a = np.atleast_1d(np.asarray(a, float))
    c3, c2, c1, c0 = _CubicInX(a, par)
    if par.M3 > 0.0:
        roots = _BatchRoots(np.stack([c3, c2, c1, c0], axis=1))
    else:
        # mu3 = 0: quadratic in X (c3 = 0)
        lead = np.where(c2 == 0.0, 1e-300, c2)
        disc = (c1 ** 2 - 4.0 * lead * c0).astype(complex)
        sq = np.sqrt(disc)
        roots = np.stack([(-c1 + sq) / (2.0 * lead), (-c1 - sq) / (2.0 * lead)], axis=1)
    return _PositiveRealRoots(roots)


def SpeedsAtAmplitude(a, par):
    """All speeds W > 0 at which the stationary amplitude is ``a`` (sorted ascending array).

    Solves (26) as a cubic in X = W^2 (quadratic if mu3 = 0).

    Example:
        >>> p = AveragedRotorParameters(q=0.0346, j=0.021, mu1=0.01, mu3=0.01, C3=0.1)
        >>> W = SpeedsAtAmplitude(0.5, p)
        >>> len(W), bool(np.allclose(FrequencyResponseFunction(0.25, W, p), p.q**2 * W**4))
        (2, True)
    """
    par = _Par(par, "SpeedsAtAmplitude")
    a = CheckPositive("a", a, where="SpeedsAtAmplitude")
    X, n = _SpeedsSquared([a], par)
    return np.sqrt(X[0, :n[0]])


def AmplitudesAtSpeed(W, par):
    """All stationary amplitudes a > 0 at speed W (sorted ascending array); cubic in s = a^2."""
    par = _Par(par, "AmplitudesAtSpeed")
    W = CheckPositive("W", W, where="AmplitudesAtSpeed")
    D = par.omega0Sq - (1.0 - par.j) * W ** 2
    g3 = par.K ** 2 + par.M3 ** 2 * W ** 6
    g2 = 2.0 * D * par.K + 2.0 * par.mu1 * par.M3 * W ** 4
    g1 = D ** 2 + par.mu1 ** 2 * W ** 2
    c = [g3, g2, g1, -par.q ** 2 * W ** 4]
    while c and c[0] == 0.0:
        c = c[1:]
    r = np.roots(c)
    keep = (np.abs(r.imag) <= 1e-9 * np.maximum(1.0, np.abs(r))) & (r.real > 0)
    return np.sqrt(np.sort(r.real[keep]))


def _NumPositive(a, par):
    return int(_SpeedsSquared([a], par)[1][0])


def PeakAmplitude(par, tol=1e-12):
    """Exact maximum amplitude of the stationary response and its speed: (aMax, WAtMax).

    The peak is where the two halves of the response curve meet (a double root of the cubic in W^2),
    refined by Newton on G = q^2 W^4, dG/dW = 4 q^2 W^3.

    Raises:
        ConvergenceError: if the refinement does not converge.
    """
    par = _Par(par, "PeakAmplitude")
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
    for it in range(50):
        G, Gs, GW = FrequencyResponseDerivatives(s, W, par)
        r = np.array([G - q2 * W ** 4, GW - 4.0 * q2 * W ** 3])
        # numerical Jacobian of the 2x2 system (smooth, cheap)
        h = 1e-7
        Jm = np.empty((2, 2))
        for k, (ds, dW) in enumerate([(h * max(s, 1e-3), 0.0), (0.0, h * W)]):
            Gp, Gsp, GWp = FrequencyResponseDerivatives(s + ds, W + dW, par)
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
    """
    par = _Par(par, "BackbonePeak")

    def Res(a):
        W = Backbone(a, par)
        return a * (par.mu1 + par.M3 * W ** 2 * a ** 2) - par.q * W

    hi = 1.0
    while Res(hi) < 0.0:
        hi *= 2.0
        if hi > 1e6:
            raise NumericalError("BackbonePeak: no backbone peak found")
    a = _Brentq(Res, 1e-12, hi, xtol=1e-14)
    return a, Backbone(a, par)


def Backbone(a, par):
    """Backbone speed W(a) = sqrt((w0^2 + K a^2) / (1 - j)) (NaN where w0^2 + K a^2 <= 0)."""
    a = np.asarray(a, float)
    v = (par.omega0Sq + par.K * a ** 2) / (1.0 - par.j)
    with np.errstate(invalid="ignore"):
        return np.where(v > 0.0, np.sqrt(np.abs(v)), np.nan) if np.ndim(v) else (
            math.sqrt(v) if v > 0 else math.nan)


def Phase(a, W, par):
    """Stationary phase psi (rad) of the whirl behind the unbalance, in (-pi, 0]: (27).

    sin psi = -a (mu1 + M3 W^2 a^2) / (q W),  cos psi = (D + K a^2) a / (q W^2).
    """
    a = np.asarray(a, float)
    W = np.asarray(W, float)
    D = par.omega0Sq - (1.0 - par.j) * W ** 2
    sn = -a * (par.mu1 + par.M3 * W ** 2 * a ** 2) / (par.q * W)
    cs = (D + par.K * a ** 2) * a / (par.q * W ** 2)
    return np.arctan2(sn, cs)


def LoadTorque(a, W, par):
    """Averaged load torque of the whirl on the drive, T = a^2 W (mu1 + M3 W^2 a^2) = -q a W^2 sin psi."""
    a = np.asarray(a, float)
    return a ** 2 * W * (par.mu1 + par.M3 * W ** 2 * a ** 2)


def ControlParameter(a, W, par):
    """u1 = W + T / chi from the torque balance chi (u1 - W) = T (25); inf chi gives W."""
    if par.ideal:
        return np.asarray(W, float) + 0.0 * np.asarray(a, float)
    return np.asarray(W, float) + LoadTorque(a, W, par) / par.chi


def DampingPower(a, W, par):
    """Power dissipated by the support damping, N = W T (53)."""
    return np.asarray(W, float) * LoadTorque(a, W, par)


# --------------------------------------------------------------------------- dynamics and stability

def AveragedRates(a, psi, W, par, u1=None):
    """(a', psi', W') of the averaged equations; W' = 0 for an ideal source or u1 = None."""
    D = par.omega0Sq - (1.0 - par.j) * W ** 2
    da = -0.5 * a * (par.mu1 + par.M3 * W ** 2 * a ** 2) - 0.5 * par.q * W * math.sin(psi)
    dpsi = (D * a + par.K * a ** 3 - par.q * W ** 2 * math.cos(psi)) / (2.0 * W * a)
    dW = 0.0
    if u1 is not None and not par.ideal:
        dW = (par.chi * (u1 - W) + par.q * a * W ** 2 * math.sin(psi)) / par.inertia
    return da, dpsi, dW


def AveragedCartesianRates(u, v, W, par, u1=None):
    """The averaged equations in u = a cos psi, v = a sin psi (no singularity at a = 0).

    u' = -(mu_e/2) u - k_e v / (2W),  v' = -(mu_e/2) v + k_e u / (2W) - q W / 2,
    I W' = chi (u1 - W) + q W^2 v,  with mu_e = mu1 + M3 W^2 a^2, k_e = D(W) + K a^2.
    """
    s = u * u + v * v
    me = par.mu1 + par.M3 * W * W * s
    ke = par.omega0Sq - (1.0 - par.j) * W * W + par.K * s
    du = -0.5 * me * u - ke * v / (2.0 * W)
    dv = -0.5 * me * v + ke * u / (2.0 * W) - 0.5 * par.q * W
    dW = 0.0
    if u1 is not None and not par.ideal:
        dW = (par.chi * (u1 - W) + par.q * W * W * v) / par.inertia
    return du, dv, dW


def AveragedJacobian(a, psi, W, par, source="nonIdeal"):
    """Analytic Jacobian of (a', psi', W') w.r.t. (a, psi, W) at any state.

    Args:
        source: 'nonIdeal' (3x3) or 'ideal' (2x2 in a, psi; W fixed).

    At a stationary point this equals seed001.md §3.3 (h = a mu_e / 2, g = (D + K a^2)/(2W)).
    """
    CheckChoice("source", source, ("ideal", "nonIdeal"), where="AveragedJacobian")
    q, b, K, M3, mu1 = par.q, 1.0 - par.j, par.K, par.M3, par.mu1
    sp, cp = np.sin(psi), np.cos(psi)
    J = np.zeros((3, 3))
    J[0, 0] = -0.5 * (mu1 + 3.0 * M3 * W ** 2 * a ** 2)
    J[0, 1] = -0.5 * q * W * cp
    J[0, 2] = -M3 * W * a ** 3 - 0.5 * q * sp
    J[1, 0] = K * a / W + q * W * cp / (2.0 * a * a)
    J[1, 1] = q * W * sp / (2.0 * a)
    J[1, 2] = -(par.omega0Sq + K * a * a) / (2.0 * W * W) - 0.5 * b - q * cp / (2.0 * a)
    if source == "ideal":
        return J[:2, :2].copy()
    if par.ideal:
        raise InputError("AveragedJacobian: source = 'nonIdeal' needs a finite chi")
    I = par.inertia
    J[2, 0] = q * W ** 2 * sp / I
    J[2, 1] = q * a * W ** 2 * cp / I
    J[2, 2] = (-par.chi + 2.0 * q * a * W * sp) / I
    return J


def RouthHurwitz(J):
    """Characteristic coefficients of J and the Routh-Hurwitz verdict.

    For 2x2: lambda^2 + c1 lambda + c2, stable iff c1 > 0 and c2 > 0. For 3x3:
    lambda^3 + c1 lambda^2 + c2 lambda + c3, stable iff c1 > 0, c3 > 0 and c1 c2 > c3.

    Returns:
        (coefficients tuple, stable bool).
    """
    J = np.asarray(J, float)
    if J.shape == (2, 2):
        c1 = -np.trace(J)
        c2 = np.linalg.det(J)
        return (c1, c2), bool(c1 > 0 and c2 > 0)
    if J.shape == (3, 3):
        c1 = -np.trace(J)
        c2 = (J[0, 0] * J[1, 1] - J[0, 1] * J[1, 0] + J[0, 0] * J[2, 2] - J[0, 2] * J[2, 0]
              + J[1, 1] * J[2, 2] - J[1, 2] * J[2, 1])
        c3 = -np.linalg.det(J)
        return (c1, c2, c3), bool(c1 > 0 and c3 > 0 and c1 * c2 > c3)
    raise InputError(f"RouthHurwitz: J has shape {J.shape}: must be 2x2 or 3x3")


def _RouthHurwitzBatch(a, W, par):
    """Vectorised 3x3 Routh-Hurwitz at stationary points; returns (c1, c2, c3, stable)."""
    psi = Phase(a, W, par)
    q, b, K, M3, mu1, I = par.q, 1.0 - par.j, par.K, par.M3, par.mu1, par.inertia
    sp, cp = np.sin(psi), np.cos(psi)
    j00 = -0.5 * (mu1 + 3.0 * M3 * W ** 2 * a ** 2)
    j01 = -0.5 * q * W * cp
    j02 = -M3 * W * a ** 3 - 0.5 * q * sp
    j10 = K * a / W + q * W * cp / (2.0 * a * a)
    j11 = q * W * sp / (2.0 * a)
    j12 = -(par.omega0Sq + K * a * a) / (2.0 * W * W) - 0.5 * b - q * cp / (2.0 * a)
    j20 = q * W ** 2 * sp / I
    j21 = q * a * W ** 2 * cp / I
    j22 = (-par.chi + 2.0 * q * a * W * sp) / I
    c1 = -(j00 + j11 + j22)
    c2 = j00 * j11 - j01 * j10 + j00 * j22 - j02 * j20 + j11 * j22 - j12 * j21
    det = (j00 * (j11 * j22 - j12 * j21) - j01 * (j10 * j22 - j12 * j20) + j02 * (j10 * j21 - j11 * j20))
    c3 = -det
    return c1, c2, c3, (c1 > 0) & (c3 > 0) & (c1 * c2 > c3)


# --------------------------------------------------------------------------- frequency response curve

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
        return bool(np.all(self.valid))


def _HalfSpeeds(aArr, par):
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
    par = _Par(par, w)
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
    W0, W1, extra = _HalfSpeeds(grid, par)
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
    W0n, W1n, _ = _HalfSpeeds(aN, par)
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
    psi = Phase(a, W, par)
    T = LoadTorque(a, W, par)
    _, Gs, _ = FrequencyResponseDerivatives(a ** 2, W, par)
    if par.ideal:
        stN = np.zeros(len(a), bool)
    else:
        stN = _RouthHurwitzBatch(a, W, par)[3]
    ok, nl, det, zeta = CheckValidity(a, W, par, criterion)
    return FrequencyResponse(speed=W, amplitude=a, phase=psi, controlParameter=ControlParameter(a, W, par),
                             loadTorque=T, dampingPower=W * T, half=half.astype(int), stableIdeal=Gs > 0,
                             stableNonIdeal=stN, valid=ok, nonlinearity=nl, detuning=det, dampingRatio=zeta,
                             peak=peak, params=par, extra=extra)


# --------------------------------------------------------------------------- instability regions

def IdealStabilityBoundary(W, par):
    """Amplitudes a on the boundary dG/ds = 0 (49) at speed W: array of 0, 1 or 2 values.

    dG/ds = 3(K^2 + M3^2 W^6) s^2 + 4(K D + mu1 M3 W^4) s + D^2 + mu1^2 W^2; independent of q.
    """
    D = par.omega0Sq - (1.0 - par.j) * W ** 2
    A = 3.0 * (par.K ** 2 + par.M3 ** 2 * W ** 6)
    B = 4.0 * (par.K * D + par.mu1 * par.M3 * W ** 4)
    C = D ** 2 + par.mu1 ** 2 * W ** 2
    if A == 0.0:
        return np.array([])
    disc = B * B - 4.0 * A * C
    if disc < 0.0:
        return np.array([])
    r = np.array([(-B - math.sqrt(disc)) / (2 * A), (-B + math.sqrt(disc)) / (2 * A)])
    return np.sqrt(r[r > 0.0])


def _IdealMargin(W, par, lam=None, amplitudeMax=None):
    """-min_{0 < s <= sMax} (dG/ds) / (dG/ds at s = 0) for an array of W; > 0 where the region exists.

    dG/ds = 3 A s^2 + 4 B s + C is a quadratic in s; its minimum over the window is at the clipped
    vertex. lam = None: the HB form (damping at W, detuning D(W)). lam given: hypothesis A (Kononenko
    form, detuning 2 lam (lam - W), damping evaluated at lam).
    """
    W = np.asarray(W, float)
    if lam is None:
        D = par.omega0Sq - (1.0 - par.j) * W ** 2
        Wd = W
    else:
        D = 2.0 * lam * (lam - W)
        Wd = lam + 0.0 * W
    A = par.K ** 2 + par.M3 ** 2 * Wd ** 6
    B = par.K * D + par.mu1 * par.M3 * Wd ** 4
    C = D ** 2 + par.mu1 ** 2 * Wd ** 2
    sMax = math.inf if amplitudeMax is None else amplitudeMax ** 2
    sv = np.clip(-2.0 * B / (3.0 * A), 0.0, sMax)
    return -(3.0 * A * sv ** 2 + 4.0 * B * sv + C) / C


def _MaxOver(fun, lo, hi, n=4000):
    x = np.linspace(lo, hi, n)
    y = fun(x)
    k = int(np.argmax(y))
    a, b = x[max(k - 1, 0)], x[min(k + 1, n - 1)]
    if b > a:
        res = _MinimizeScalar(lambda t: -float(fun(np.array([t]))[0]), bounds=(a, b), method="bounded",
                              options={"xatol": 1e-12})
        if -res.fun > y[k]:
            return -res.fun, res.x
    return y[k], x[k]


def _Threshold(margin, par, lo=1e-6, hi=None):
    """mu3 at which max margin(mu3) crosses 0 (brentq)."""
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
    return _Brentq(f, lo, hi, xtol=1e-10, rtol=1e-12)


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
    par = _Par(par, "IdealInstabilityThreshold")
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
    """
    G, Gs, GW = FrequencyResponseDerivatives(s, W, par)
    Ts = W * (par.mu1 + 2.0 * par.M3 * W ** 2 * s)
    TW = s * (par.mu1 + 3.0 * par.M3 * W ** 2 * s)
    return Gs * (par.chi + TW) - Ts * (GW - 4.0 * G / W)


def _PhiPoly(W, par):
    """Coefficients of Phi(s) at fixed W, highest power first (quartic)."""
    P = np.polynomial.polynomial
    b = 1.0 - par.j
    K, M3, mu1 = par.K, par.M3, par.mu1
    D = par.omega0Sq - b * W ** 2
    DW = -2.0 * b * W
    g3, g2, g1 = K ** 2 + M3 ** 2 * W ** 6, 2 * D * K + 2 * mu1 * M3 * W ** 4, D ** 2 + mu1 ** 2 * W ** 2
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
    par = _Par(par, w)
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
    par = _Par(par, "BistabilityThreshold")
    if par.C3 == 0.0:
        return 0.0

    def f(mu3):
        p = par.With(mu3=mu3)
        frc = FrequencyResponseCurve(p, nPoints=nPoints, speedRange=speedRange)
        a, W = frc.amplitude, frc.speed
        D = p.omega0Sq - (1.0 - p.j) * W ** 2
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
    return _Brentq(f, lo, hi, xtol=1e-7)


# --------------------------------------------------------------------------- jumps in a slow passage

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
    par = _Par(par, w)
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
            W0, W1, _ = _HalfSpeeds(np.array([aa]), par)
            ww = W0[0] if half == 0 else W1[0]
            if source == "ideal":
                return FrequencyResponseDerivatives(aa * aa, ww, par)[1]
            return NonIdealStabilityFunction(aa * aa, ww, par)

        try:
            af = _Brentq(Fa, min(a[k], a[k + 1]), max(a[k], a[k + 1]), xtol=1e-13)
        except ValueError:
            af = 0.5 * (a[k] + a[k + 1])
        W0, W1, _ = _HalfSpeeds(np.array([af]), par)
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
