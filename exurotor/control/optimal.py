"""Semi-active optimal control (Pontryagin) of a harmonically forced SDOF oscillator.

Dimensional problem (seed 000, §3): ``m q'' + c q' + k q = f cos(nu t) - u(t) q'`` with the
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

Solvers (for fixed w the system is linear, so every piece is an exact matrix exponential, and the
integrals of the energy and of the switching function lam2 x2 over a piece are exact Van Loan
integrals):

* :func:`PeriodicOCT` -- steady state, direct method: piecewise-constant w with N pieces per period,
  periodic state and periodic adjoint (exact gradient dE/dw_k = int_k (-2 lam2 x2 + 2 eps w) / T),
  L-BFGS-B with the bounds; then polished by :func:`PeriodicPMPShooting` (Newton on
  z(T) = z(0) for z = [x, lam], with switches located by root finding).
* :func:`FiniteHorizonOCT` -- x(0) = 0, lam(Tf) = 0, direct method (state forward, costate backward).
* :func:`FiniteHorizonBVP` -- scipy.integrate.solve_bvp on the TPBVP with the bang-bang law smoothed
  by tanh and a continuation in the smoothing width.
* :func:`SingleShootingOCT` -- the paper's algorithm: Newton on lam(0) so that lam(Tf) = 0. The costate
  is unstable forward (||d lam(Tf) / d lam(0)|| grows like exp((zeta + w) tau_f)), so this only
  converges on short horizons; otherwise it raises ConvergenceError with that diagnostic.
* :func:`NumericalOptimisationBaseline` -- a piecewise-constant periodic schedule optimised on the
  true energy with finite-difference gradients (no Pontryagin principle).
* :func:`PassiveEnergy` -- closed form for constant w. :class:`SdofOscillator` converts to and from
  dimensional quantities.
"""

import math
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg
import scipy.optimize

from ..checks import CheckFinite, CheckInteger, CheckNonNegative, CheckPositive
from ..errors import ConvergenceError, InputError, NumericalError

__all__ = ["PassiveEnergy", "PassiveAmplitude", "CostateGains", "OptimalControlLaw", "StateCostateRhs",
           "PeriodicEnergy", "PeriodicOCT", "PeriodicPMPShooting", "FiniteHorizonOCT", "FiniteHorizonBVP",
           "SingleShootingOCT", "NumericalOptimisationBaseline", "ReplayControl", "PeriodicResult",
           "FiniteHorizonResult", "SdofOscillator"]


# ------------------------------------------------------------------------------------------------
# checks and closed forms

def _CheckProblem(zeta, rho, wMax, epsilon=0.0, where=""):
    z = CheckNonNegative("zeta", zeta, where=where)
    r = CheckPositive("rho", rho, where=where)
    w = CheckNonNegative("wMax", wMax, where=where)
    e = CheckNonNegative("epsilon", epsilon, where=where)
    return z, r, w, e


def PassiveAmplitude(zeta, rho, w=0.0):
    """Complex amplitude X of the steady state x1 = Re(X e^{i rho tau}) for constant w.

    Example:
        >>> abs(PassiveAmplitude(0.05, 1.0))   # 1 / (2 zeta) at resonance
        10.0
    """
    z, r, _, _ = _CheckProblem(zeta, rho, 0.0, where="PassiveAmplitude")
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
    z, r, _, _ = _CheckProblem(zeta, rho, 0.0, where="CostateGains")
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


# ------------------------------------------------------------------------------------------------
# exact piece matrices

def _A4(w, zeta, rho):
    """(m, 4, 4) matrices of z = [x1, x2, c, s]' = A z (c = cos rho tau, s = sin rho tau)."""
    w = np.atleast_1d(w)
    A = np.zeros((w.size, 4, 4))
    A[:, 0, 1] = 1.0
    A[:, 1, 0] = -1.0
    A[:, 1, 1] = -2.0 * (zeta + w)
    A[:, 1, 2] = 1.0
    A[:, 2, 3] = -rho
    A[:, 3, 2] = rho
    return A


def _H6(w, zeta, rho):
    """(m, 6, 6) matrices of Y = [x1, x2, lam1, lam2, c, s]' = H Y for fixed w."""
    w = np.atleast_1d(w)
    H = np.zeros((w.size, 6, 6))
    b = 2.0 * (zeta + w)
    H[:, 0, 1] = 1.0
    H[:, 1, 0] = -1.0
    H[:, 1, 1] = -b
    H[:, 1, 4] = 1.0
    H[:, 2, 0] = -1.0
    H[:, 2, 3] = 1.0
    H[:, 3, 1] = -1.0
    H[:, 3, 2] = -1.0
    H[:, 3, 3] = b
    H[:, 4, 5] = -rho
    H[:, 5, 4] = rho
    return H


_Q4 = np.diag([0.5, 0.5, 0.0, 0.0])
_P6 = np.zeros((6, 6))
_P6[1, 3] = _P6[3, 1] = 0.5          # Y^T P Y = lam2 x2


def _VanLoan(A, Q, h):
    """Batched (Phi, int_0^h Phi(t)^T Q Phi(t) dt) for Y' = A Y (A: (m, n, n))."""
    m, n, _ = A.shape
    big = np.zeros((m, 2 * n, 2 * n))
    big[:, :n, :n] = -np.transpose(A, (0, 2, 1))
    big[:, :n, n:] = Q
    big[:, n:, n:] = A
    E = scipy.linalg.expm(big * h)
    Phi = E[:, n:, n:]
    integral = np.einsum("kji,kjl->kil", Phi, E[:, :n, n:])
    integral = 0.5 * (integral + np.transpose(integral, (0, 2, 1)))
    return Phi, integral


class _PieceCache:
    """Exact per-piece matrices for fixed (zeta, rho, h), cached by the value of w."""

    def __init__(self, zeta, rho, h):
        self.zeta, self.rho, self.h = zeta, rho, h
        self._state = {}
        self._costate = {}

    def State(self, w):
        """(Phi4 (N, 4, 4), Qd (N, 4, 4)) for the pieces w (N,)."""
        return self._Get(w, self._state, lambda u: _VanLoan(_A4(u, self.zeta, self.rho), _Q4, self.h))

    def Costate(self, w):
        """(Phi6 (N, 6, 6), Pd (N, 6, 6))."""
        return self._Get(w, self._costate, lambda u: _VanLoan(_H6(u, self.zeta, self.rho), _P6, self.h))

    @staticmethod
    def _Get(w, cache, make):
        w = np.asarray(w, dtype=float)
        uniq, inv = np.unique(w, return_inverse=True)
        missing = [u for u in uniq.tolist() if u not in cache]
        if missing:
            if len(cache) > 20000:
                cache.clear()
                missing = uniq.tolist()
            Phi, Q = make(np.array(missing))
            for i, u in enumerate(missing):
                cache[u] = (Phi[i], Q[i])
        Phi = np.array([cache[u][0] for u in uniq.tolist()])
        Q = np.array([cache[u][1] for u in uniq.tolist()])
        return Phi[inv], Q[inv]


def _Forcing(rho, tau):
    return np.stack([np.cos(rho * tau), np.sin(rho * tau)], axis=-1)


def _ForwardPass(P4, f, x0=None):
    """x_k at piece starts (N+1, 2) for x_{k+1} = Axx_k x_k + Axf_k f_k.

    With x0 None: periodic (x_N = x_0). Pure-Python 2x2 recurrence (fast for small sizes).
    """
    N = P4.shape[0]
    A = P4[:, :2, :2].reshape(N, 4).tolist()
    g = np.einsum("kij,kj->ki", P4[:, :2, 2:], f[:N]).tolist()
    # homogeneous part Pi_k (2x2) and particular part p_k
    p0, p1 = (0.0, 0.0) if x0 is None else (float(x0[0]), float(x0[1]))
    a, b, c, d = 1.0, 0.0, 0.0, 1.0
    ps = [(p0, p1)]
    pis = [(a, b, c, d)]
    for k in range(N):
        m00, m01, m10, m11 = A[k]
        gk0, gk1 = g[k]
        p0, p1 = m00 * p0 + m01 * p1 + gk0, m10 * p0 + m11 * p1 + gk1
        ps.append((p0, p1))
        if x0 is None:
            a, b, c, d = m00 * a + m01 * c, m00 * b + m01 * d, m10 * a + m11 * c, m10 * b + m11 * d
            pis.append((a, b, c, d))
    ps = np.array(ps)
    if x0 is not None:
        return ps
    Pi = np.array(pis).reshape(N + 1, 2, 2)
    xs0 = np.linalg.solve(np.eye(2) - Pi[-1], ps[-1])
    return ps + np.einsum("kij,j->ki", Pi, xs0)


def _BackwardPass(P4, P6, xs, f, periodic):
    """lam_k at piece starts (N+1, 2); periodic (lam_N = lam_0) or free end (lam_N = 0)."""
    N = P4.shape[0]
    # lam_{k+1} = Plx x_k + Pll lam_k + Plf f_k, Pll^-1 = Axx^T (block-triangular exponential)
    L = np.transpose(P4[:, :2, :2], (0, 2, 1))
    r = np.einsum("kij,kj->ki", P6[:, 2:4, 0:2], xs[:N]) + np.einsum("kij,kj->ki", P6[:, 2:4, 4:6], f[:N])
    m = -np.einsum("kij,kj->ki", L, r)
    Ll = L.reshape(N, 4).tolist()
    ml = m.tolist()
    # lam_k = Mk lam_N + n_k
    a, b, c, d = 1.0, 0.0, 0.0, 1.0
    n0, n1 = 0.0, 0.0
    Ms = [None] * (N + 1)
    ns = [None] * (N + 1)
    Ms[N] = (a, b, c, d)
    ns[N] = (n0, n1)
    for k in range(N - 1, -1, -1):
        l00, l01, l10, l11 = Ll[k]
        mk0, mk1 = ml[k]
        a, b, c, d = l00 * a + l01 * c, l00 * b + l01 * d, l10 * a + l11 * c, l10 * b + l11 * d
        n0, n1 = l00 * n0 + l01 * n1 + mk0, l10 * n0 + l11 * n1 + mk1
        Ms[k] = (a, b, c, d)
        ns[k] = (n0, n1)
    Ms = np.array(Ms).reshape(N + 1, 2, 2)
    ns = np.array(ns)
    if periodic:
        lamN = np.linalg.solve(np.eye(2) - Ms[0], ns[0])
    else:
        lamN = np.zeros(2)
    return ns + np.einsum("kij,j->ki", Ms, lamN)


def _Evaluate(cache, w, periodic, epsilon, gradient=True):
    """Energy integral, cost and gradient of a piecewise-constant schedule.

    Returns (energyIntegral, costIntegral, grad (N,) of costIntegral, xs, lams) where integrals are
    over the whole horizon (not means).
    """
    N = w.size
    h = cache.h
    tau = h * np.arange(N + 1)
    f = _Forcing(cache.rho, tau)
    P4, Q4 = cache.State(w)
    xs = _ForwardPass(P4, f, None if periodic else np.zeros(2))
    z = np.concatenate([xs[:N], f[:N]], axis=1)
    pieceE = np.einsum("ki,kij,kj->k", z, Q4, z)
    energy = float(pieceE.sum())
    cost = energy + epsilon * h * float(np.sum(w * w))
    if not gradient:
        return energy, cost, None, xs, None, pieceE
    P6, Pd = cache.Costate(w)
    lams = _BackwardPass(P4, P6, xs, f, periodic)
    Y = np.concatenate([xs[:N], lams[:N], f[:N]], axis=1)
    sw = np.einsum("ki,kij,kj->k", Y, Pd, Y)        # int_k lam2 x2 dtau
    grad = -2.0 * sw + 2.0 * epsilon * h * w
    return energy, cost, grad, xs, lams, pieceE


# ------------------------------------------------------------------------------------------------
# results

@dataclass
class PeriodicResult:
    """Steady-state (periodic) optimal control of the dimensionless oscillator.

    Attributes:
        zeta, rho, wMax, epsilon: the problem.
        nPieces: pieces per period; tau: (nPieces+1,) piece boundaries over one period T = 2 pi / rho.
        w: (nPieces,) optimal piecewise-constant control (direct method).
        energy: mean motion energy <1/2 (x1^2 + x2^2)> of the direct solution; cost: energy + eps <w^2>.
        energyPassive: PassiveEnergy(zeta, rho, wMax) (best constant damping); energyNone: w = 0.
        ratio: energy / energyPassive.
        duty: mean of w / wMax; switches: number of switches per period (pieces where w jumps by > wMax/2).
        x0, lam0: periodic state and costate at tau = 0 (direct solution).
        pmpAgreement: fraction of pieces whose w agrees with the PMP sign rule evaluated on the solution.
        iterations: L-BFGS-B iterations.
        shooting: dict of the shooting polish (converged, energy, switchTimes, z0, residual, newtonSteps,
            message), or None if not run.
    """
    zeta: float
    rho: float
    wMax: float
    epsilon: float
    nPieces: int
    tau: np.ndarray
    w: np.ndarray
    energy: float
    cost: float
    energyPassive: float
    energyNone: float
    ratio: float
    duty: float
    switches: int
    x0: np.ndarray
    lam0: np.ndarray
    pmpAgreement: float
    iterations: int
    shooting: dict = None

    @property
    def bestEnergy(self):
        """The shooting energy if the polish converged (it locates switches exactly), else the direct one."""
        if self.shooting and self.shooting.get("converged"):
            return self.shooting["energy"]
        return self.energy


@dataclass
class FiniteHorizonResult:
    """Finite-horizon optimal control from rest (x(0) = 0, lam(Tf) = 0).

    Attributes:
        zeta, rho, wMax, epsilon, nPeriods, nPieces (per period), method.
        tau: (nPeriods*nPieces+1,) grid; w: (nPeriods*nPieces,) control.
        cost: J = int_0^Tf L dtau; energyPerPeriod: (nPeriods,) mean energy in each period.
        middleEnergy: mean energy of the middle period (turnpike check).
        xs, lams: state and costate at the grid points.
        pmpAgreement: fraction of pieces whose w follows the PMP sign rule.
        info: solver details.
    """
    zeta: float
    rho: float
    wMax: float
    epsilon: float
    nPeriods: int
    nPieces: int
    method: str
    tau: np.ndarray
    w: np.ndarray
    cost: float
    energyPerPeriod: np.ndarray
    middleEnergy: float
    xs: np.ndarray
    lams: np.ndarray
    pmpAgreement: float
    info: dict = field(default_factory=dict)


def _Agreement(w, xs, lams, wMax, epsilon, cache):
    """Fraction of pieces consistent with the PMP rule, judged by the switching integral's sign."""
    if wMax == 0.0:
        return 1.0
    N = w.size
    P6, Pd = cache.Costate(w)
    f = _Forcing(cache.rho, cache.h * np.arange(N))
    Y = np.concatenate([xs[:N], lams[:N], f], axis=1)
    sw = np.einsum("ki,kij,kj->k", Y, Pd, Y) / cache.h
    target = OptimalControlLaw(sw, 1.0, wMax, epsilon)
    interior = (w > 1e-9 * wMax) & (w < wMax * (1 - 1e-9))
    ok = np.abs(w - target) <= 1e-6 * wMax
    if epsilon == 0.0:
        ok |= interior & (np.abs(sw) < 1e-3 * np.max(np.abs(sw)))   # a switch inside the piece
    return float(np.mean(ok))


# ------------------------------------------------------------------------------------------------
# periodic direct method

def PeriodicEnergy(zeta, rho, w, epsilon=0.0, gradient=False):
    """Mean energy (and cost gradient) of a periodic piecewise-constant schedule w (one period).

    Args:
        zeta, rho: problem; w: (N,) control values over one period 2 pi / rho, equal pieces.
        epsilon: weight of w^2; gradient: also return d cost / d w (N,) from the periodic adjoint.

    Returns:
        energy (mean <1/2 |x|^2>) or (energy, cost, gradient).

    Example:
        >>> round(PeriodicEnergy(0.05, 1.0, np.zeros(16)), 9)   # equals PassiveEnergy(0.05, 1.0)
        50.0
    """
    z, r, _, e = _CheckProblem(zeta, rho, 0.0, epsilon, where="PeriodicEnergy")
    w = np.asarray(w, dtype=float).reshape(-1)
    if w.size < 1 or np.any(w < 0) or not np.all(np.isfinite(w)):
        raise InputError("PeriodicEnergy: w must be a non-empty array of finite values >= 0")
    T = 2 * math.pi / r
    cache = _PieceCache(z, r, T / w.size)
    energy, cost, grad, *_ = _Evaluate(cache, w, True, e, gradient)
    if not gradient:
        return energy / T
    return energy / T, cost / T, grad / T


def _CheckPieces(nPieces, where):
    return CheckInteger("nPieces", nPieces, low=4, high=1 << 16, where=where)


def PeriodicOCT(zeta, rho, wMax, nPieces=256, epsilon=0.0, w0=None, polish=True, maxIter=3000,
                shootingSteps=None):
    """Periodic (steady-state) optimal semi-active control: direct method plus PMP-shooting polish.

    Args:
        zeta: passive damping ratio (>= 0).
        rho: forcing frequency / natural frequency (> 0).
        wMax: authority u_max / (2 m omega_n) (>= 0).
        nPieces: piecewise-constant pieces per period (>= 4).
        epsilon: weight of the control cost eps w^2 (>= 0).
        w0: start schedule (nPieces,), default wMax / 2 everywhere.
        polish: run :func:`PeriodicPMPShooting` from the direct solution (eps = 0 only; its failure
            is recorded in ``shooting``, not raised).
        maxIter: L-BFGS-B iteration limit.
        shootingSteps: grid steps per period of the shooting polish (default max(nPieces, 256)).

    Returns:
        PeriodicResult.

    Example:
        >>> r = PeriodicOCT(0.02, 1.0, 0.15, nPieces=64, polish=False)
        >>> round(r.duty, 6), abs(r.ratio - 1.0) < 1e-9
        (1.0, True)
    """
    where = "PeriodicOCT"
    z, r, wm, e = _CheckProblem(zeta, rho, wMax, epsilon, where)
    N = _CheckPieces(nPieces, where)
    T = 2 * math.pi / r
    cache = _PieceCache(z, r, T / N)
    Eref = PassiveEnergy(z, r, wm)
    if w0 is None:
        w0 = np.full(N, 0.5 * wm)
    w0 = np.clip(np.asarray(w0, dtype=float).reshape(-1), 0.0, wm)
    if w0.size != N:
        raise InputError(f"{where}: w0 has {w0.size} values: must have nPieces = {N}")
    scale = 1.0 / (T * Eref)

    def Fun(w):
        _, cost, grad, *_ = _Evaluate(cache, w, True, e, True)
        return cost * scale, grad * scale

    if wm == 0.0:
        wOpt, nit = np.zeros(N), 0
    else:
        res = scipy.optimize.minimize(Fun, w0, jac=True, method="L-BFGS-B", bounds=[(0.0, wm)] * N,
                                      options={"maxiter": maxIter, "ftol": 1e-15, "gtol": 1e-12,
                                               "maxcor": 30})
        wOpt, nit = np.clip(res.x, 0.0, wm), int(res.nit)
        # snap values within round-off of a bound onto it
        wOpt[wOpt < 1e-10 * wm] = 0.0
        wOpt[wOpt > wm * (1 - 1e-10)] = wm
    energy, cost, grad, xs, lams, _ = _Evaluate(cache, wOpt, True, e, True)
    if not np.isfinite(energy):
        raise NumericalError(f"{where}: energy is not finite (zeta={z}, rho={r}, wMax={wm})")
    jumps = np.abs(np.diff(np.concatenate([wOpt, wOpt[:1]])))
    out = PeriodicResult(zeta=z, rho=r, wMax=wm, epsilon=e, nPieces=N, tau=cache.h * np.arange(N + 1),
                         w=wOpt, energy=energy / T, cost=cost / T, energyPassive=Eref,
                         energyNone=PassiveEnergy(z, r, 0.0), ratio=(energy / T) / Eref,
                         duty=float(np.mean(wOpt) / wm) if wm > 0 else 0.0,
                         switches=int(np.sum(jumps > 0.5 * wm)) if wm > 0 else 0,
                         x0=xs[0].copy(), lam0=lams[0].copy(),
                         pmpAgreement=_Agreement(wOpt, xs, lams, wm, e, cache), iterations=nit)
    if polish and wm > 0.0 and e == 0.0:
        try:
            sh = PeriodicPMPShooting(z, r, wm, z0=np.concatenate([xs[0], lams[0]]),
                                     nSteps=shootingSteps or max(N, 256))
            out.shooting = sh
        except ConvergenceError as ex:
            out.shooting = {"converged": False, "message": str(ex)}
    return out


# ------------------------------------------------------------------------------------------------
# bang-bang flow (shooting methods)

class _BangBangFlow:
    """Exact propagation of Y = [x, lam, c, s] under w = wMax * step(lam2 x2), switches by root finding."""

    def __init__(self, zeta, rho, wMax, h):
        self.zeta, self.rho, self.wMax, self.h = zeta, rho, wMax, h
        self.H = {0: _H6(0.0, zeta, rho)[0], 1: _H6(wMax, zeta, rho)[0]}
        self.Phi = {k: scipy.linalg.expm(H * h) for k, H in self.H.items()}
        Phi4, Q4 = _VanLoan(_A4(np.array([0.0, wMax]), zeta, rho), _Q4, h)
        self.Q4 = {0: Q4[0], 1: Q4[1]}
        # eigen-decompositions for cheap sigma(t) inside a step (None if near-defective)
        self.eig = {}
        for k, H in self.H.items():
            mu, V = np.linalg.eig(H)
            self.eig[k] = (mu, V, np.linalg.inv(V)) if np.linalg.cond(V) < 1e8 else None

    def SigmaAt(self, mode, Y0, t):
        """lam2 x2 at time t inside a step started from Y0 with the given mode."""
        e = self.eig[mode]
        if e is None:
            return self.Sigma(scipy.linalg.expm(self.H[mode] * t) @ Y0)
        mu, V, Vi = e
        Y = (V @ (np.exp(mu * t) * (Vi @ Y0))).real
        return Y[3] * Y[1]

    @staticmethod
    def Sigma(Y):
        return Y[3] * Y[1]

    def Mode(self, Y):
        s = self.Sigma(Y)
        if s == 0.0:   # e.g. at rest: decide by the sign just after the start
            Yp = scipy.linalg.expm(self.H[0] * 1e-6 * self.h) @ Y
            s = self.Sigma(Yp)
        return 1 if s > 0.0 else 0

    def Energy(self, Y, mode, t):
        if t == self.h:
            Q = self.Q4[mode]
        else:
            _, Q = _VanLoan(_A4(np.array([self.wMax * mode]), self.zeta, self.rho), _Q4, t)
            Q = Q[0]
        z = Y[[0, 1, 4, 5]]
        return float(z @ Q @ z)

    def Propagate(self, Y0, nSteps, costateFlow=False):
        """Y after nSteps steps of h; returns (Y, energyIntegral, switchTimes, modes per step[, Mll]).

        With costateFlow, also the product Mll of the lam-lam blocks of the flow (2 x 2): the exact
        d lam(end) / d lam(start) for the switching pattern of this trajectory held fixed.
        """
        Y = np.array(Y0, dtype=float)
        energy = 0.0
        switches = []
        modes = []
        Mll = np.eye(2)
        for k in range(nSteps):
            mode = self.Mode(Y)
            modes.append(mode)
            Y1 = self.Phi[mode] @ Y
            s1 = self.Sigma(Y1)
            if (mode == 1 and s1 < 0.0) or (mode == 0 and s1 > 0.0):
                H = self.H[mode]
                Y0k = Y

                def S(t):
                    return self.SigmaAt(mode, Y0k, t)
                try:
                    ts = scipy.optimize.brentq(S, 0.0, self.h, xtol=1e-15 * max(1.0, self.h), rtol=1e-15)
                except ValueError:
                    ts = None
                if ts is not None and 0.0 < ts < self.h:
                    E1 = scipy.linalg.expm(H * ts)
                    Ym = E1 @ Y0k
                    energy += self.Energy(Y0k, mode, ts)
                    other = 1 - mode
                    energy += self.Energy(Ym, other, self.h - ts)
                    E2 = scipy.linalg.expm(self.H[other] * (self.h - ts))
                    Y1 = E2 @ Ym
                    if costateFlow:
                        Mll = E2[2:4, 2:4] @ E1[2:4, 2:4] @ Mll
                    switches.append(k * self.h + ts)
                    Y = Y1
                    continue
            energy += self.Energy(Y, mode, self.h)
            if costateFlow:
                Mll = self.Phi[mode][2:4, 2:4] @ Mll
            Y = Y1
        if costateFlow:
            return Y, energy, switches, modes, Mll
        return Y, energy, switches, modes


def PeriodicPMPShooting(zeta, rho, wMax, z0, nSteps=256, tol=1e-11, maxNewton=30):
    """Periodic Pontryagin shooting: Newton on z0 = [x1, x2, lam1, lam2](0) so that z(T) = z(0).

    The bang-bang law w = wMax step(lam2 x2) is applied with switches located exactly (root finding
    on lam2 x2 of the exact flow); eps = 0 only. Start from a direct solution (PeriodicOCT).

    Args:
        zeta, rho, wMax: problem; z0: (4,) start; nSteps: grid steps per period for switch detection;
        tol: relative residual ||z(T) - z0|| / ||z0||; maxNewton: Newton iterations.

    Returns:
        dict: converged (True), energy (mean), z0, residual, newtonSteps, switchTimes (tau in [0, T)),
        duty (fraction of the period with w = wMax), conditioning (norm of the monodromy Jacobian).

    Raises:
        ConvergenceError: Newton did not reach tol (typical for large authority at low rho).

    Example:
        >>> d = PeriodicOCT(0.02, 2.0, 0.15, nPieces=128, polish=False)
        >>> s = PeriodicPMPShooting(0.02, 2.0, 0.15, np.concatenate([d.x0, d.lam0]))
        >>> abs(s["energy"] / d.energy - 1) < 1e-3
        True
    """
    where = "PeriodicPMPShooting"
    z, r, wm, _ = _CheckProblem(zeta, rho, wMax, 0.0, where)
    n = CheckInteger("nSteps", nSteps, low=8, where=where)
    z0 = np.asarray(z0, dtype=float).reshape(-1)
    if z0.shape != (4,) or not np.all(np.isfinite(z0)):
        raise InputError(f"{where}: z0 = {z0!r}: must be 4 finite numbers [x1, x2, lam1, lam2]")
    T = 2 * math.pi / r
    flow = _BangBangFlow(z, r, wm, T / n)

    def Res(zz):
        Y, en, sw, modes = flow.Propagate(np.concatenate([zz, [1.0, 0.0]]), n)
        return Y[:4] - zz, en, sw, modes

    scaleZ = max(np.linalg.norm(z0), 1e-300)
    R, en, sw, modes = Res(z0)
    history = [np.linalg.norm(R) / scaleZ]
    J = None
    for it in range(maxNewton):
        if history[-1] < tol:
            break
        J = np.zeros((4, 4))
        for j in range(4):
            dz = np.zeros(4)
            dz[j] = 1e-7 * scaleZ
            J[:, j] = (Res(z0 + dz)[0] - R) / dz[j]
        try:
            step = -np.linalg.solve(J, R)
        except np.linalg.LinAlgError:
            break
        alpha = 1.0
        improved = False
        while alpha > 1e-4:
            zt = z0 + alpha * step
            Rt, ent, swt, mt = Res(zt)
            if np.linalg.norm(Rt) < np.linalg.norm(R):
                z0, R, en, sw, modes = zt, Rt, ent, swt, mt
                improved = True
                break
            alpha *= 0.5
        scaleZ = max(np.linalg.norm(z0), 1e-300)
        history.append(np.linalg.norm(R) / scaleZ)
        if not improved:
            break
    if history[-1] >= tol:
        raise ConvergenceError(f"{where}: periodic shooting did not converge (zeta={z}, rho={r}, wMax={wm}); "
                               "the bang-bang switching makes the map z(0) -> z(T) kinked; use the "
                               "periodic direct method (PeriodicOCT) result", history)
    # duty from switch times and the modes
    onTime = 0.0
    h = T / n
    for k, mode in enumerate(modes):
        onTime += h * mode
    # correct the steps with a switch inside
    for ts in sw:
        k = min(int(ts // h), n - 1)
        frac = ts - k * h
        onTime += (h - frac) if modes[k] == 0 else -(h - frac)
    return {"converged": True, "energy": en / T, "z0": z0, "residual": history[-1],
            "newtonSteps": len(history) - 1, "switchTimes": np.array(sw), "duty": onTime / T,
            "conditioning": float(np.linalg.norm(J + np.eye(4))) if J is not None else float("nan"),
            "history": history}


# ------------------------------------------------------------------------------------------------
# finite horizon

def _CheckPeriods(nPeriods, where, integer=True):
    if integer:
        return CheckInteger("nPeriods", nPeriods, low=1, where=where)
    v = CheckFinite("nPeriods", nPeriods, where=where)
    if v < 1.0:
        raise InputError(f"{where}: nPeriods = {nPeriods!r}: the horizon must be at least one forcing period "
                         "(allowed range [1, inf))")
    return v


def FiniteHorizonOCT(zeta, rho, wMax, nPeriods, nPieces=64, epsilon=0.0, w0=None, maxIter=5000):
    """Finite-horizon optimal control from rest, direct method (x(0) = 0, free end lam(Tf) = 0).

    Piecewise-constant w on nPieces per period; exact state forward and costate backward; gradient
    int_k (-2 lam2 x2 + 2 eps w); L-BFGS-B with the bounds. Always converges (no forward costate).

    Args:
        zeta, rho, wMax, epsilon: problem; nPeriods: horizon Tf = nPeriods * 2 pi / rho (integer >= 1);
        nPieces: pieces per period; w0: start (default wMax / 2); maxIter: L-BFGS-B iterations.

    Returns:
        FiniteHorizonResult (method 'direct').

    Example:
        >>> r = FiniteHorizonOCT(0.02, 0.5, 0.15, nPeriods=2, nPieces=32)
        >>> r.cost > 0 and r.energyPerPeriod.shape == (2,)
        True
    """
    where = "FiniteHorizonOCT"
    z, r, wm, e = _CheckProblem(zeta, rho, wMax, epsilon, where)
    P = _CheckPeriods(nPeriods, where)
    N = _CheckPieces(nPieces, where)
    T = 2 * math.pi / r
    cache = _PieceCache(z, r, T / N)
    n = P * N
    if w0 is None:
        w0 = np.full(n, 0.5 * wm)
    w0 = np.clip(np.asarray(w0, dtype=float).reshape(-1), 0.0, wm)
    if w0.size != n:
        raise InputError(f"{where}: w0 has {w0.size} values: must have nPeriods*nPieces = {n}")
    scale = 1.0 / (P * T * PassiveEnergy(z, r, wm))

    def Fun(w):
        _, cost, grad, *_ = _Evaluate(cache, w, False, e, True)
        return cost * scale, grad * scale

    if wm == 0.0:
        wOpt, nit = np.zeros(n), 0
    else:
        res = scipy.optimize.minimize(Fun, w0, jac=True, method="L-BFGS-B", bounds=[(0.0, wm)] * n,
                                      options={"maxiter": maxIter, "ftol": 1e-15, "gtol": 1e-12, "maxcor": 30})
        wOpt, nit = np.clip(res.x, 0.0, wm), int(res.nit)
    energy, cost, grad, xs, lams, pieceE = _Evaluate(cache, wOpt, False, e, True)
    perPeriod = pieceE.reshape(P, N).sum(axis=1) / T
    return FiniteHorizonResult(zeta=z, rho=r, wMax=wm, epsilon=e, nPeriods=P, nPieces=N, method="direct",
                               tau=cache.h * np.arange(n + 1), w=wOpt, cost=cost, energyPerPeriod=perPeriod,
                               middleEnergy=float(perPeriod[P // 2] if P > 1 else perPeriod[0]), xs=xs,
                               lams=lams, pmpAgreement=_Agreement(wOpt, xs, lams, wm, e, cache),
                               info={"iterations": nit})


def FiniteHorizonBVP(zeta, rho, wMax, nPeriods, smoothing=(0.1, 0.03, 0.01, 0.003, 0.001), guess=None,
                     nodesPerPeriod=64, tol=1e-6, maxNodes=200000):
    """Finite-horizon TPBVP with scipy.integrate.solve_bvp, tanh-smoothed bang-bang law, continuation.

    w = wMax (1 + tanh(lam2 x2 / (s * S0))) / 2, with the smoothing s taken through ``smoothing`` and
    S0 = max |lam2 x2| of the start guess (so s is relative to the size of the switching function,
    which scales with the forcing). BCs x(0) = 0, lam(Tf) = 0. eps = 0 only.

    Args:
        zeta, rho, wMax: problem; nPeriods: horizon in periods (>= 1, may be fractional).
        smoothing: decreasing relative widths; guess: a FiniteHorizonResult to start from (default:
            the direct solution with 32 pieces per period, integer horizons only); nodesPerPeriod:
            initial mesh; tol: solve_bvp tolerance; maxNodes: mesh limit.

    Returns:
        FiniteHorizonResult (method 'bvp'); w is the smoothed control on the final mesh midpoints,
        cost = int_0^Tf 1/2 |x|^2 by Simpson on the dense solution, info holds the steps.

    Raises:
        ConvergenceError: solve_bvp failed at some smoothing level.

    Example:
        >>> r = FiniteHorizonBVP(0.02, 0.5, 0.15, nPeriods=1, smoothing=(0.1, 0.01))
        >>> r.cost > 0
        True
    """
    import scipy.integrate
    where = "FiniteHorizonBVP"
    z, r, wm, _ = _CheckProblem(zeta, rho, wMax, 0.0, where)
    P = _CheckPeriods(nPeriods, where, integer=False)
    T = 2 * math.pi / r
    Tf = P * T
    if guess is None:
        if abs(P - round(P)) > 1e-12:
            raise InputError(f"{where}: nPeriods = {P!r}: give a guess for a fractional horizon")
        guess = FiniteHorizonOCT(z, r, wm, int(round(P)), nPieces=32)
    tg = guess.tau
    yg = np.vstack([guess.xs.T, guess.lams.T])
    if abs(tg[-1] - Tf) > 1e-9 * Tf:
        raise InputError(f"{where}: guess horizon {tg[-1]!r} differs from nPeriods*T = {Tf!r}")
    mesh = np.linspace(0.0, Tf, max(int(nodesPerPeriod * P), 16) + 1)
    y = np.array([np.interp(mesh, tg, row) for row in yg])
    S0 = max(np.max(np.abs(yg[3] * yg[1])), 1e-300)
    steps = []
    sol = None
    for s in smoothing:
        width = s * S0

        def Fun(t, Y):
            wv = wm * 0.5 * (1.0 + np.tanh(Y[3] * Y[1] / width))
            b = 2.0 * (z + wv)
            return np.vstack([Y[1], -Y[0] - b * Y[1] + np.cos(r * t), -Y[0] + Y[3], -Y[1] - Y[2] + b * Y[3]])

        def Bc(ya, yb):
            return np.array([ya[0], ya[1], yb[2], yb[3]])

        sol = scipy.integrate.solve_bvp(Fun, Bc, mesh, y, tol=tol, max_nodes=maxNodes)
        steps.append({"smoothing": s, "status": int(sol.status), "nodes": int(sol.x.size),
                      "message": sol.message})
        if sol.status != 0:
            raise ConvergenceError(f"{where}: solve_bvp failed at relative smoothing {s} ({sol.message}); "
                                   f"steps so far: {steps}")
        mesh, y = sol.x, sol.y
    tt = np.linspace(0.0, Tf, max(int(2048 * P), 2048) | 1)
    Y = sol.sol(tt)
    L = 0.5 * (Y[0] ** 2 + Y[1] ** 2)
    import scipy.integrate as si
    cost = float(si.simpson(L, x=tt))
    nP = int(math.floor(P + 1e-12))
    perPeriod = []
    for p in range(nP):
        tp = np.linspace(p * T, (p + 1) * T, 1025)
        Yp = sol.sol(tp)
        perPeriod.append(float(si.simpson(0.5 * (Yp[0] ** 2 + Yp[1] ** 2), x=tp)) / T)
    perPeriod = np.array(perPeriod)
    mid = 0.5 * (sol.x[1:] + sol.x[:-1])
    Ym = sol.sol(mid)
    wmid = wm * 0.5 * (1.0 + np.tanh(Ym[3] * Ym[1] / (smoothing[-1] * S0)))
    return FiniteHorizonResult(zeta=z, rho=r, wMax=wm, epsilon=0.0, nPeriods=P, nPieces=0, method="bvp",
                               tau=sol.x, w=wmid, cost=cost, energyPerPeriod=perPeriod,
                               middleEnergy=float(perPeriod[nP // 2]) if nP else float("nan"),
                               xs=sol.y[:2].T, lams=sol.y[2:].T, pmpAgreement=float("nan"),
                               info={"steps": steps, "sol": sol})


def SingleShootingOCT(zeta, rho, wMax, nPeriods, lam0=None, start="passive", seed=None, nStepsPerPeriod=256,
                      tol=1e-9, maxNewton=40):
    """The paper's algorithm: shoot on lam(0) (x(0) = 0) so that lam(Tf) = 0; Newton, FD Jacobian.

    The costate equations are stable only backward in time: for fixed w the lam-block of the flow
    grows like exp((zeta + w) tau). The conditioning diagnostic ``||d lam(Tf) / d lam(0)||`` (2-norm,
    exact product of the lam-lam flow blocks along the start trajectory with its switching pattern
    held fixed) measures this; once it is large (say > 1e8) the residual
    cannot be driven to zero in double precision, and the bang-bang switches make the map kinked, so
    Newton fails from any start not already at the answer.

    Args:
        zeta, rho, wMax: problem (eps = 0); nPeriods: horizon in periods (>= 1, may be fractional).
        lam0: explicit start (2,); otherwise ``start`` = 'passive' (periodic costate of constant
            wMax/2 at tau = 0) or 'random' (normal, scaled like the passive costate, ``seed``).
        nStepsPerPeriod: switch-detection grid; tol: |lam(Tf)| / |lam(0)|; maxNewton: iterations.

    Returns:
        dict: lam0, cost (int_0^Tf 1/2 |x|^2), residual, newtonSteps, switchTimes, conditioning.

    Raises:
        ConvergenceError: with the conditioning number and why; attribute ``conditioning``.

    Example:
        >>> s = SingleShootingOCT(0.02, 0.5, 0.15, nPeriods=1)
        >>> bool(s["residual"] < 1e-9)
        True
    """
    where = "SingleShootingOCT"
    z, r, wm, _ = _CheckProblem(zeta, rho, wMax, 0.0, where)
    P = _CheckPeriods(nPeriods, where, integer=False)
    T = 2 * math.pi / r
    nTot = max(int(round(nStepsPerPeriod * P)), 8)
    flow = _BangBangFlow(z, r, wm, P * T / nTot)
    if lam0 is None:
        cache = _PieceCache(z, r, T / 64)
        _, _, _, xs, lams, _ = _Evaluate(cache, np.full(64, 0.5 * wm), True, 0.0, True)
        lp = lams[0]
        if start == "random":
            rng = np.random.default_rng(seed)
            lam0 = rng.normal(size=2) * max(np.linalg.norm(lp), 1e-12)
        elif start == "passive":
            lam0 = lp
        else:
            raise InputError(f"{where}: start = {start!r}: must be one of ['passive', 'random']")
    lam = np.asarray(lam0, dtype=float).reshape(2)

    def Res(l):
        Y, en, sw, _ = flow.Propagate(np.array([0.0, 0.0, l[0], l[1], 1.0, 0.0]), nTot)
        return Y[2:4], en, sw

    R, en, sw = Res(lam)
    sc = max(np.linalg.norm(lam), 1e-300)
    # conditioning: exact d lam(Tf) / d lam(0) along the start trajectory, its switching held fixed
    cond = float(np.linalg.norm(flow.Propagate(np.array([0.0, 0.0, lam[0], lam[1], 1.0, 0.0]), nTot,
                                               costateFlow=True)[4], 2))
    Jc = np.zeros((2, 2))
    for j in range(2):
        d = np.zeros(2)
        d[j] = 1e-7 * sc
        Jc[:, j] = (Res(lam + d)[0] - R) / d[j]
    history = [np.linalg.norm(R) / sc]
    J = Jc
    for it in range(maxNewton):
        if history[-1] < tol:
            break
        if it > 0:
            for j in range(2):
                d = np.zeros(2)
                d[j] = 1e-7 * sc
                J[:, j] = (Res(lam + d)[0] - R) / d[j]
        try:
            step = -np.linalg.solve(J, R)
        except np.linalg.LinAlgError:
            break
        alpha, improved = 1.0, False
        while alpha > 1e-3:
            lt = lam + alpha * step
            Rt, et, st = Res(lt)
            if np.all(np.isfinite(Rt)) and np.linalg.norm(Rt) < np.linalg.norm(R):
                lam, R, en, sw, improved = lt, Rt, et, st, True
                break
            alpha *= 0.5
        sc = max(np.linalg.norm(lam), 1e-300)
        history.append(np.linalg.norm(R) / sc)
        if not improved:
            break
    if not history[-1] < tol:
        err = ConvergenceError(
            f"{where}: shooting on lam(0) did not converge over {P:g} periods (zeta={z}, rho={r}, wMax={wm}). "
            f"Conditioning ||d lam(Tf)/d lam(0)|| = {cond:.3e}: the costate is unstable forward in time "
            f"(grows like exp((zeta + w) tau)), so lam(Tf) is hypersensitive to lam(0)"
            + (" beyond what double precision can resolve" if cond > 1e8 else "")
            + ", and the bang-bang switches make the map kinked. Use PeriodicOCT for the steady state or "
            "FiniteHorizonOCT / FiniteHorizonBVP for a finite horizon", history)
        err.conditioning = cond
        raise err
    return {"lam0": lam, "cost": en, "residual": history[-1], "newtonSteps": len(history) - 1,
            "switchTimes": np.array(sw), "conditioning": cond, "history": history}


# ------------------------------------------------------------------------------------------------
# baseline without PMP, replay

def NumericalOptimisationBaseline(zeta, rho, wMax, nPieces=32, w0=None, maxIter=500):
    """Periodic piecewise-constant schedule optimised on the true mean energy, no Pontryagin principle.

    L-BFGS-B with finite-difference gradients of :func:`PeriodicEnergy` (the costate is not used).

    Returns:
        dict: w (nPieces,), energy (mean), ratio (energy / PassiveEnergy(wMax)), evaluations.

    Example:
        >>> b = NumericalOptimisationBaseline(0.02, 2.0, 0.15, nPieces=8)
        >>> b["ratio"] <= 1.0 + 1e-9
        True
    """
    where = "NumericalOptimisationBaseline"
    z, r, wm, _ = _CheckProblem(zeta, rho, wMax, 0.0, where)
    N = _CheckPieces(nPieces, where)
    Eref = PassiveEnergy(z, r, wm)
    T = 2 * math.pi / r
    cache = _PieceCache(z, r, T / N)
    count = [0]

    def Fun(w):
        count[0] += 1
        return _Evaluate(cache, np.clip(w, 0.0, wm), True, 0.0, False)[0] / (T * Eref)

    w0 = np.full(N, wm) if w0 is None else np.asarray(w0, dtype=float)
    if wm == 0.0:
        w = np.zeros(N)
    else:
        res = scipy.optimize.minimize(Fun, w0, method="L-BFGS-B", bounds=[(0.0, wm)] * N,
                                      options={"maxiter": maxIter, "ftol": 1e-13, "eps": 1e-7 * wm})
        w = np.clip(res.x, 0.0, wm)
    E = _Evaluate(cache, w, True, 0.0, False)[0] / T
    return {"w": w, "energy": E, "ratio": E / Eref, "evaluations": count[0]}


def ReplayControl(zeta, rho, w, nPeriods):
    """Apply a periodic schedule w (one period, equal pieces) open-loop from rest for nPeriods periods.

    Returns:
        (nPeriods,) mean energy in each period (the last tends to the periodic energy).

    Example:
        >>> e = ReplayControl(0.2, 1.0, np.zeros(16), 40)
        >>> bool(abs(e[-1] / PassiveEnergy(0.2, 1.0) - 1) < 1e-9)
        True
    """
    where = "ReplayControl"
    z, r, _, _ = _CheckProblem(zeta, rho, 0.0, 0.0, where)
    P = _CheckPeriods(nPeriods, where)
    w = np.asarray(w, dtype=float).reshape(-1)
    N = w.size
    T = 2 * math.pi / r
    cache = _PieceCache(z, r, T / N)
    P4, Q4 = cache.State(w)
    f = _Forcing(r, cache.h * np.arange(N))      # the forcing phase repeats every period
    zk = np.array([0.0, 0.0])
    out = np.empty(P)
    for p in range(P):
        Z = np.empty((N, 4))
        for k in range(N):
            Z[k, :2] = zk
            Z[k, 2:] = f[k]
            zk = P4[k, :2, :] @ Z[k]
        out[p] = np.einsum("ki,kij,kj->", Z, Q4, Z) / T
    return out


# ------------------------------------------------------------------------------------------------
# dimensional wrapper

@dataclass
class SdofOscillator:
    """Dimensional semi-active oscillator m q'' + c q' + k q = f cos(nu t) - u q', u in [0, uMax].

    Args:
        mass: m (kg) > 0; stiffness: k (N/m) > 0; damping: c (N s/m) >= 0.
        forceAmplitude: f (N) > 0; frequency: nu (rad/s) > 0; uMax: control bound (N s/m) >= 0.
        controlWeight: r of the r u^2 term ((J/s) / (N s/m)^2 ... i.e. W s^2/m^2), >= 0.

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
        return self.damping / (2.0 * math.sqrt(self.stiffness * self.mass))

    @property
    def rho(self):
        return self.frequency / self.omegaN

    @property
    def wMax(self):
        return self.uMax / (2.0 * self.mass * self.omegaN)

    @property
    def epsilon(self):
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
