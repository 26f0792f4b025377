"""The dimensionless semi-active OCT problem: argument checks, closed forms and the control law.

Dimensional problem (Szolc et al., §3): ``m q'' + c q' + k q = f cos(nu t) - u(t) q'`` with the
semi-active control ``u in [0, uMax]`` (an MRF damper coefficient), minimising
``J = int (1/2 (k q^2 + m q'^2) + r u^2) dt``.

Dimensionless form used by all solvers (tau = omega_n t, x = q / (f/k), omega_n = sqrt(k/m)):

    x1' = x2,    x2' = -x1 - 2 (zeta + w) x2 + cos(rho tau),        w = u / (2 m omega_n) in [0, wMax]
    L   = 1/2 (x1^2 + x2^2) + eps w^2,   H = L + lam1 x2 + lam2 (-x1 - 2 (zeta + w) x2 + cos rho tau)
    lam1' = -dH/dx1 = -x1 + lam2
    lam2' = -dH/dx2 = -x2 - lam1 + 2 (zeta + w) lam2
    w*  = wMax * step(lam2 x2)  (eps = 0),     w* = clip(lam2 x2 / eps, 0, wMax)  (eps > 0)

with zeta = c / (2 sqrt(k m)), rho = nu / omega_n, eps = r (2 m omega_n)^2 k / f^2. Energies are
means over one forcing period of 1/2 (x1^2 + x2^2); the dimensional energy is (f^2 / k) times that.
"""

import numpy as np

from ...checks import CheckFinite, CheckInteger, CheckNonNegative, CheckPositive
from ...errors import InputError

__all__ = ["CheckProblem", "CheckPieces", "CheckPeriods", "PassiveAmplitude", "PassiveEnergy", "CostateGains",
           "OptimalControlLaw", "StateCostateRhs"]


def CheckProblem(zeta, rho, wMax, epsilon=0.0, where=""):
    """Checked (zeta >= 0, rho > 0, wMax >= 0, epsilon >= 0) as floats."""
    z = CheckNonNegative("zeta", zeta, where=where)
    r = CheckPositive("rho", rho, where=where)
    w = CheckNonNegative("wMax", wMax, where=where)
    e = CheckNonNegative("epsilon", epsilon, where=where)
    return z, r, w, e


def CheckPieces(nPieces, where):
    """Checked number of pieces per forcing period, 4 .. 65536."""
    return CheckInteger("nPieces", nPieces, low=4, high=1 << 16, where=where)


def CheckPeriods(nPeriods, where, integer=True):
    """Checked horizon in forcing periods: an integer >= 1, or (integer False) a real number >= 1."""
    if integer:
        return CheckInteger("nPeriods", nPeriods, low=1, where=where)
    v = CheckFinite("nPeriods", nPeriods, where=where)
    if v < 1.0:
        raise InputError(f"{where}: nPeriods = {nPeriods!r}: the horizon must be at least one forcing period "
                         "(allowed range [1, inf))")
    return v


def PassiveAmplitude(zeta, rho, w=0.0):
    """Complex amplitude X of the steady state x1 = Re(X e^{i rho tau}) for constant w.

    Args:
        zeta: damping ratio (>= 0); rho: forcing / natural frequency (> 0); w: added damping (>= 0).

    Example:
        >>> abs(PassiveAmplitude(0.05, 1.0))   # 1 / (2 zeta) at resonance
        10.0
    """
    z, r, _, _ = CheckProblem(zeta, rho, 0.0, where="PassiveAmplitude")
    wv = CheckNonNegative("w", w, where="PassiveAmplitude")
    return 1.0 / (1.0 - r * r + 2j * r * (z + wv))


def PassiveEnergy(zeta, rho, w=0.0):
    """Mean energy <1/2 (x1^2 + x2^2)> of the steady state for constant w (closed form).

    E = (1 + rho^2) / (4 |1 - rho^2 + 2 i rho (zeta + w)|^2); it decreases with w for every rho.
    Dimensionally <1/2 (k q^2 + m q'^2)> = (f^2 / k) E.

    Args:
        zeta: damping ratio (>= 0); rho: forcing / natural frequency (> 0); w: added damping w = u/(2 m omega_n).

    Example:
        >>> round(PassiveEnergy(0.05, 1.0), 6)   # (1 + 1) / (4 * 0.1^2)
        50.0
    """
    X = PassiveAmplitude(zeta, rho, w)
    r = float(rho)
    return 0.25 * abs(X) ** 2 * (1.0 + r * r)


def CostateGains(zeta, rho, w=0.0):
    """Gains (a, b) of the periodic costate for constant w: lam2 = a x1 + b x2 exactly.

    a = (1 + rho^2)(1 - rho^2) / |D|^2, b = 2 (1 + rho^2)(zeta + w) / |D|^2, D = 1 - rho^2 + 2 i rho (zeta + w).
    At resonance a = 0, so lam2 x2 = b x2^2 >= 0 and w = wMax is the Pontryagin solution.

    Example:
        >>> a, b = CostateGains(0.02, 1.0, 0.1)
        >>> a, round(b, 6)
        (0.0, 8.333333)
    """
    z, r, _, _ = CheckProblem(zeta, rho, 0.0, where="CostateGains")
    beta = z + CheckNonNegative("w", w, where="CostateGains")
    D2 = (1.0 - r * r) ** 2 + 4.0 * r * r * beta * beta
    return (1.0 + r * r) * (1.0 - r * r) / D2, 2.0 * (1.0 + r * r) * beta / D2


def OptimalControlLaw(lam2, x2, wMax, epsilon=0.0):
    """Minimiser of H over w in [0, wMax]: wMax * step(lam2 x2) (eps = 0) or clip(lam2 x2 / eps, 0, wMax).

    Works on floats and arrays. On lam2 x2 == 0 with eps = 0 the value is wMax / 2 (H does not depend on w).

    Example:
        >>> OptimalControlLaw(1.0, -2.0, 0.5), OptimalControlLaw(1.0, 2.0, 0.5)
        (0.0, 0.5)
    """
    s = np.asarray(lam2) * np.asarray(x2)
    if epsilon > 0.0:
        out = np.clip(s / epsilon, 0.0, wMax)
    else:
        out = wMax * (0.5 * (1.0 + np.sign(s)))
    return float(out) if np.ndim(out) == 0 else out


def StateCostateRhs(tau, y, zeta, rho, w):
    """Right-hand side of the state/costate equations for given w (y = [x1, x2, lam1, lam2]).

    Example:
        >>> StateCostateRhs(0.0, [0.0, 0.0, 0.0, 1.0], 0.0, 1.0, 0.0).tolist()
        [0.0, 1.0, 1.0, 0.0]
    """
    x1, x2, l1, l2 = y
    beta = 2.0 * (zeta + w)
    return np.array([x2, -x1 - beta * x2 + np.cos(rho * tau), -x1 + l2, -x2 - l1 + beta * l2])
