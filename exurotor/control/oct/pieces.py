"""Exact evaluation of piecewise-constant schedules w(tau) and the direct method's optimiser step.

For fixed w the state/costate system is linear, so every piece is an exact matrix exponential, and
the integrals of the energy 1/2 |x|^2 and of the switching function lam2 x2 over a piece are exact
Van Loan integrals. The forcing cos(rho tau) is carried as the two extra states [c, s] =
[cos rho tau, sin rho tau]. The state runs forward (periodic, or from rest), the costate backward
(periodic, or free end lam(Tf) = 0); the gradient of the cost integral with respect to the value
w_k of piece k is int_k (-2 lam2 x2 + 2 eps w_k) dtau.
"""

from typing import NamedTuple

import numpy as np
import scipy.linalg
import scipy.optimize

from .model import OptimalControlLaw

__all__ = ["ForcedStateMatrices", "ForcedStateCostateMatrices", "ENERGY_WEIGHT", "SWITCH_WEIGHT", "VanLoan",
           "PieceCache", "Forcing", "ForwardPass", "BackwardPass", "ScheduleEvaluation", "EvaluateSchedule",
           "PmpAgreement", "MinimiseSchedule"]


def ForcedStateMatrices(w, zeta, rho):
    """(m, 4, 4) matrices A of z' = A z, z = [x1, x2, c, s], one per value of w (m,)."""
    w = np.atleast_1d(w)
    A = np.zeros((w.size, 4, 4))
    A[:, 0, 1] = 1.0
    A[:, 1, 0] = -1.0
    A[:, 1, 1] = -2.0 * (zeta + w)
    A[:, 1, 2] = 1.0
    A[:, 2, 3] = -rho
    A[:, 3, 2] = rho
    return A


def ForcedStateCostateMatrices(w, zeta, rho):
    """(m, 6, 6) matrices H of Y' = H Y, Y = [x1, x2, lam1, lam2, c, s], one per value of w (m,)."""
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


#: z^T ENERGY_WEIGHT z = 1/2 (x1^2 + x2^2) for z = [x1, x2, c, s]
ENERGY_WEIGHT = np.diag([0.5, 0.5, 0.0, 0.0])
#: Y^T SWITCH_WEIGHT Y = lam2 x2 for Y = [x1, x2, lam1, lam2, c, s]
SWITCH_WEIGHT = np.zeros((6, 6))
SWITCH_WEIGHT[1, 3] = SWITCH_WEIGHT[3, 1] = 0.5


def VanLoan(A, Q, h):
    """Batched (Phi, int_0^h Phi(t)^T Q Phi(t) dt) for Y' = A Y, A of shape (m, n, n), Q (n, n).

    One exponential of the block matrix [[-A^T, Q], [0, A]] h gives both (Van Loan, 1978).
    """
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


class PieceCache:
    """Exact per-piece matrices for fixed (zeta, rho, piece length h), cached by the value of w.

    The optimiser revisits the same few values (the bounds above all), so most calls are lookups.
    """

    def __init__(self, zeta, rho, h):
        self.zeta, self.rho, self.h = zeta, rho, h
        self._state = {}
        self._costate = {}

    def State(self, w):
        """(Phi4 (N, 4, 4), energy integrals Qd (N, 4, 4)) for the pieces w (N,)."""
        return self._Get(w, self._state,
                         lambda u: VanLoan(ForcedStateMatrices(u, self.zeta, self.rho), ENERGY_WEIGHT, self.h))

    def Costate(self, w):
        """(Phi6 (N, 6, 6), switching integrals Pd (N, 6, 6)) for the pieces w (N,)."""
        return self._Get(w, self._costate,
                         lambda u: VanLoan(ForcedStateCostateMatrices(u, self.zeta, self.rho), SWITCH_WEIGHT,
                                           self.h))

    @staticmethod
    def _Get(w, cache, make):
        w = np.asarray(w, dtype=float)
        uniq, inv = np.unique(w, return_inverse=True)
        missing = [u for u in uniq.tolist() if u not in cache]
        if missing:
            if len(cache) > 20000:       # bound the memory of long optimisations
                cache.clear()
                missing = uniq.tolist()
            Phi, Q = make(np.array(missing))
            for i, u in enumerate(missing):
                cache[u] = (Phi[i], Q[i])
        Phi = np.array([cache[u][0] for u in uniq.tolist()])
        Q = np.array([cache[u][1] for u in uniq.tolist()])
        return Phi[inv], Q[inv]


def Forcing(rho, tau):
    """[cos rho tau, sin rho tau] (..., 2) at the times tau."""
    return np.stack([np.cos(rho * tau), np.sin(rho * tau)], axis=-1)


def ForwardPass(P4, f, x0=None):
    """x_k at piece starts (N+1, 2) for x_{k+1} = Axx_k x_k + Axf_k f_k.

    With x0 None: periodic (x_N = x_0). Pure-Python 2x2 recurrence (faster than numpy at this size).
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


def BackwardPass(P4, P6, xs, f, periodic):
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


class ScheduleEvaluation(NamedTuple):
    """Result of :func:`EvaluateSchedule`; integrals are over the whole horizon (not means).

    Attributes:
        energy: int 1/2 |x|^2 dtau; cost: energy + eps int w^2 dtau.
        gradient: (N,) d cost / d w_k, or None; xs: (N+1, 2) states at piece starts;
        lams: (N+1, 2) costates at piece starts, or None; pieceEnergy: (N,) energy integral per piece.
    """
    energy: float
    cost: float
    gradient: np.ndarray
    xs: np.ndarray
    lams: np.ndarray
    pieceEnergy: np.ndarray


def EvaluateSchedule(cache, w, periodic, epsilon, gradient=True):
    """Energy, cost and (with ``gradient``) the adjoint gradient of a piecewise-constant schedule.

    Args:
        cache: :class:`PieceCache` (fixes zeta, rho and the piece length h).
        w: (N,) control values; periodic: periodic state and costate, else x(0) = 0 and lam(N h) = 0.
        epsilon: weight of w^2 (>= 0); gradient: also run the costate backward.

    Returns:
        :class:`ScheduleEvaluation`.
    """
    N = w.size
    h = cache.h
    tau = h * np.arange(N + 1)
    f = Forcing(cache.rho, tau)
    P4, Q4 = cache.State(w)
    xs = ForwardPass(P4, f, None if periodic else np.zeros(2))
    z = np.concatenate([xs[:N], f[:N]], axis=1)
    pieceE = np.einsum("ki,kij,kj->k", z, Q4, z)
    energy = float(pieceE.sum())
    cost = energy + epsilon * h * float(np.sum(w * w))
    if not gradient:
        return ScheduleEvaluation(energy, cost, None, xs, None, pieceE)
    P6, Pd = cache.Costate(w)
    lams = BackwardPass(P4, P6, xs, f, periodic)
    Y = np.concatenate([xs[:N], lams[:N], f[:N]], axis=1)
    sw = np.einsum("ki,kij,kj->k", Y, Pd, Y)        # int_k lam2 x2 dtau
    grad = -2.0 * sw + 2.0 * epsilon * h * w
    return ScheduleEvaluation(energy, cost, grad, xs, lams, pieceE)


def PmpAgreement(w, xs, lams, wMax, epsilon, cache):
    """Fraction of pieces consistent with the PMP rule, judged by the sign of the switching integral."""
    if wMax == 0.0:
        return 1.0
    N = w.size
    _, Pd = cache.Costate(w)
    f = Forcing(cache.rho, cache.h * np.arange(N))
    Y = np.concatenate([xs[:N], lams[:N], f], axis=1)
    sw = np.einsum("ki,kij,kj->k", Y, Pd, Y) / cache.h
    target = OptimalControlLaw(sw, 1.0, wMax, epsilon)
    interior = (w > 1e-9 * wMax) & (w < wMax * (1 - 1e-9))
    ok = np.abs(w - target) <= 1e-6 * wMax
    if epsilon == 0.0:
        ok |= interior & (np.abs(sw) < 1e-3 * np.max(np.abs(sw)))   # a switch inside the piece
    return float(np.mean(ok))


def MinimiseSchedule(fun, w0, wMax, maxIter):
    """L-BFGS-B on the box [0, wMax]^N with the exact gradient; returns (w clipped to the box, iterations).

    Args:
        fun: w -> (scaled cost, scaled gradient); w0: (N,) start in the box; wMax: bound (>= 0);
        maxIter: iteration limit. With wMax = 0 the box is a point and no optimiser runs.
    """
    if wMax == 0.0:
        return np.zeros(w0.size), 0
    # tolerances far below the energy's round-off: the optimiser stops on stationarity, not on ftol
    res = scipy.optimize.minimize(fun, w0, jac=True, method="L-BFGS-B", bounds=[(0.0, wMax)] * w0.size,
                                  options={"maxiter": maxIter, "ftol": 1e-15, "gtol": 1e-12, "maxcor": 30})
    return np.clip(res.x, 0.0, wMax), int(res.nit)
