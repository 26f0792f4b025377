"""Finite-horizon optimal semi-active control from rest: x(0) = 0, free end lam(Tf) = 0.

* :func:`FiniteHorizonOCT` -- direct method (state forward, costate backward, exact gradient).
* :func:`FiniteHorizonBVP` -- scipy.integrate.solve_bvp on the TPBVP with the bang-bang law smoothed
  by tanh and a continuation in the smoothing width.
* :func:`SingleShootingOCT` -- the paper's algorithm: Newton on lam(0) so that lam(Tf) = 0. The costate
  is unstable forward (||d lam(Tf) / d lam(0)|| grows like exp((zeta + w) tau_f)), so this only
  converges on short horizons; otherwise it raises ConvergenceError with that diagnostic.
"""

import math
from dataclasses import dataclass, field

import numpy as np

from ...errors import ConvergenceError, InputError
from .flow import BangBangFlow, DampedNewton
from .model import CheckPeriods, CheckPieces, CheckProblem, PassiveEnergy
from .pieces import EvaluateSchedule, MinimiseSchedule, PieceCache, PmpAgreement

__all__ = ["FiniteHorizonResult", "FiniteHorizonOCT", "FiniteHorizonBVP", "SingleShootingOCT"]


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
    z, r, wm, e = CheckProblem(zeta, rho, wMax, epsilon, where)
    P = CheckPeriods(nPeriods, where)
    N = CheckPieces(nPieces, where)
    T = 2 * math.pi / r
    cache = PieceCache(z, r, T / N)
    n = P * N
    if w0 is None:
        w0 = np.full(n, 0.5 * wm)
    w0 = np.clip(np.asarray(w0, dtype=float).reshape(-1), 0.0, wm)
    if w0.size != n:
        raise InputError(f"{where}: w0 has {w0.size} values: must have nPeriods*nPieces = {n}")
    scale = 1.0 / (P * T * PassiveEnergy(z, r, wm))     # cost relative to the best passive damping

    def Fun(w):
        ev = EvaluateSchedule(cache, w, False, e, True)
        return ev.cost * scale, ev.gradient * scale

    wOpt, nit = MinimiseSchedule(Fun, w0, wm, maxIter)
    ev = EvaluateSchedule(cache, wOpt, False, e, True)
    perPeriod = ev.pieceEnergy.reshape(P, N).sum(axis=1) / T
    return FiniteHorizonResult(zeta=z, rho=r, wMax=wm, epsilon=e, nPeriods=P, nPieces=N, method="direct",
                               tau=cache.h * np.arange(n + 1), w=wOpt, cost=ev.cost, energyPerPeriod=perPeriod,
                               middleEnergy=float(perPeriod[P // 2]), xs=ev.xs, lams=ev.lams,
                               pmpAgreement=PmpAgreement(wOpt, ev.xs, ev.lams, wm, e, cache),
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
    import scipy.integrate          # only this solver needs it; keeps the package import light
    where = "FiniteHorizonBVP"
    z, r, wm, _ = CheckProblem(zeta, rho, wMax, 0.0, where)
    P = CheckPeriods(nPeriods, where, integer=False)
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
    tt = np.linspace(0.0, Tf, max(int(2048 * P), 2048) | 1)    # odd count for Simpson
    Y = sol.sol(tt)
    cost = float(scipy.integrate.simpson(0.5 * (Y[0] ** 2 + Y[1] ** 2), x=tt))
    nP = int(math.floor(P + 1e-12))
    perPeriod = []
    for p in range(nP):
        tp = np.linspace(p * T, (p + 1) * T, 1025)
        Yp = sol.sol(tp)
        perPeriod.append(float(scipy.integrate.simpson(0.5 * (Yp[0] ** 2 + Yp[1] ** 2), x=tp)) / T)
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
    z, r, wm, _ = CheckProblem(zeta, rho, wMax, 0.0, where)
    P = CheckPeriods(nPeriods, where, integer=False)
    T = 2 * math.pi / r
    nTot = max(int(round(nStepsPerPeriod * P)), 8)
    flow = BangBangFlow(z, r, wm, P * T / nTot)
    if lam0 is None:
        if start not in ("passive", "random"):
            raise InputError(f"{where}: start = {start!r}: must be one of ['passive', 'random']")
        lp = EvaluateSchedule(PieceCache(z, r, T / 64), np.full(64, 0.5 * wm), True, 0.0, True).lams[0]
        if start == "random":
            rng = np.random.default_rng(seed)
            lam0 = rng.normal(size=2) * max(np.linalg.norm(lp), 1e-12)
        else:
            lam0 = lp
    lam = np.asarray(lam0, dtype=float).reshape(2)

    def Y0(l):
        return np.array([0.0, 0.0, l[0], l[1], 1.0, 0.0])

    def Residual(l):
        Y, en, sw, _ = flow.Propagate(Y0(l), nTot)
        return Y[2:4], (en, sw)

    # conditioning: exact d lam(Tf) / d lam(0) along the start trajectory, its switching held fixed
    cond = float(np.linalg.norm(flow.Propagate(Y0(lam), nTot, costateFlow=True)[4], 2))
    lam, _, (en, sw), history, _ = DampedNewton(Residual, lam, tol, maxNewton, minStep=1e-3)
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
