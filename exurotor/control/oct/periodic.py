"""Periodic (steady-state) optimal semi-active control: direct method, PMP-shooting polish, replay.

* :func:`PeriodicOCT` -- piecewise-constant w with N pieces per period, periodic state and periodic
  adjoint (exact gradient), L-BFGS-B with the bounds; then polished by :func:`PeriodicPMPShooting`
  (Newton on z(T) = z(0) for z = [x, lam], switches located by root finding).
* :func:`PeriodicEnergy` -- mean energy (and gradient) of a given periodic schedule.
* :func:`ReplayControl` -- a periodic schedule applied open-loop from rest, period by period.
"""

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

from ...checks import CheckInteger
from ...errors import ConvergenceError, InputError, NumericalError
from .flow import BangBangFlow, DampedNewton
from .model import CheckPeriods, CheckPieces, CheckProblem, PassiveEnergy
from .pieces import EvaluateSchedule, Forcing, MinimiseSchedule, PieceCache, PmpAgreement

__all__ = ["PeriodicResult", "PeriodicEnergy", "PeriodicOCT", "PeriodicPMPShooting", "ReplayControl"]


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
    shooting: Optional[dict] = None

    @property
    def bestEnergy(self):
        """The shooting energy if the polish converged (it locates switches exactly), else the direct one."""
        if self.shooting and self.shooting.get("converged"):
            return self.shooting["energy"]
        return self.energy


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
    z, r, _, e = CheckProblem(zeta, rho, 0.0, epsilon, where="PeriodicEnergy")
    w = np.asarray(w, dtype=float).reshape(-1)
    if w.size < 1 or np.any(w < 0) or not np.all(np.isfinite(w)):
        raise InputError("PeriodicEnergy: w must be a non-empty array of finite values >= 0")
    T = 2 * math.pi / r
    ev = EvaluateSchedule(PieceCache(z, r, T / w.size), w, True, e, gradient)
    if not gradient:
        return ev.energy / T
    return ev.energy / T, ev.cost / T, ev.gradient / T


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
    z, r, wm, e = CheckProblem(zeta, rho, wMax, epsilon, where)
    N = CheckPieces(nPieces, where)
    T = 2 * math.pi / r
    cache = PieceCache(z, r, T / N)
    Eref = PassiveEnergy(z, r, wm)
    if w0 is None:
        w0 = np.full(N, 0.5 * wm)
    w0 = np.clip(np.asarray(w0, dtype=float).reshape(-1), 0.0, wm)
    if w0.size != N:
        raise InputError(f"{where}: w0 has {w0.size} values: must have nPieces = {N}")
    scale = 1.0 / (T * Eref)          # the optimiser sees the ratio to the best passive energy

    def Fun(w):
        ev = EvaluateSchedule(cache, w, True, e, True)
        return ev.cost * scale, ev.gradient * scale

    wOpt, nit = MinimiseSchedule(Fun, w0, wm, maxIter)
    if wm > 0.0:
        # snap values within round-off of a bound onto it
        wOpt[wOpt < 1e-10 * wm] = 0.0
        wOpt[wOpt > wm * (1 - 1e-10)] = wm
    ev = EvaluateSchedule(cache, wOpt, True, e, True)
    if not np.isfinite(ev.energy):
        raise NumericalError(f"{where}: energy is not finite (zeta={z}, rho={r}, wMax={wm})")
    xs, lams = ev.xs, ev.lams
    jumps = np.abs(np.diff(np.concatenate([wOpt, wOpt[:1]])))
    out = PeriodicResult(zeta=z, rho=r, wMax=wm, epsilon=e, nPieces=N, tau=cache.h * np.arange(N + 1),
                         w=wOpt, energy=ev.energy / T, cost=ev.cost / T, energyPassive=Eref,
                         energyNone=PassiveEnergy(z, r, 0.0), ratio=(ev.energy / T) / Eref,
                         duty=float(np.mean(wOpt) / wm) if wm > 0 else 0.0,
                         switches=int(np.sum(jumps > 0.5 * wm)) if wm > 0 else 0,
                         x0=xs[0].copy(), lam0=lams[0].copy(),
                         pmpAgreement=PmpAgreement(wOpt, xs, lams, wm, e, cache), iterations=nit)
    if polish and wm > 0.0 and e == 0.0:
        try:
            out.shooting = PeriodicPMPShooting(z, r, wm, z0=np.concatenate([xs[0], lams[0]]),
                                               nSteps=shootingSteps or max(N, 256))
        except ConvergenceError as ex:
            out.shooting = {"converged": False, "message": str(ex)}
    return out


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
    z, r, wm, _ = CheckProblem(zeta, rho, wMax, 0.0, where)
    n = CheckInteger("nSteps", nSteps, low=8, where=where)
    z0 = np.asarray(z0, dtype=float).reshape(-1)
    if z0.shape != (4,) or not np.all(np.isfinite(z0)):
        raise InputError(f"{where}: z0 = {z0!r}: must be 4 finite numbers [x1, x2, lam1, lam2]")
    T = 2 * math.pi / r
    h = T / n
    flow = BangBangFlow(z, r, wm, h)

    def Residual(zz):
        Y, en, sw, modes = flow.Propagate(np.concatenate([zz, [1.0, 0.0]]), n)
        return Y[:4] - zz, (en, sw, modes)

    z0, _, (en, sw, modes), history, J = DampedNewton(Residual, z0, tol, maxNewton, minStep=1e-4)
    if not history[-1] < tol:
        raise ConvergenceError(f"{where}: periodic shooting did not converge (zeta={z}, rho={r}, wMax={wm}); "
                               "the bang-bang switching makes the map z(0) -> z(T) kinked; use the "
                               "periodic direct method (PeriodicOCT) result", history)
    # time with w = wMax: whole steps by their starting mode, corrected by the part after a switch
    onTime = h * sum(modes)
    for ts in sw:
        k = min(int(ts // h), n - 1)
        frac = ts - k * h
        onTime += (h - frac) if modes[k] == 0 else -(h - frac)
    return {"converged": True, "energy": en / T, "z0": z0, "residual": history[-1],
            "newtonSteps": len(history) - 1, "switchTimes": np.array(sw), "duty": onTime / T,
            "conditioning": float(np.linalg.norm(J + np.eye(4))) if J is not None else float("nan"),
            "history": history}


def ReplayControl(zeta, rho, w, nPeriods):
    """Apply a periodic schedule w (one period, equal pieces) open-loop from rest for nPeriods periods.

    Args:
        zeta, rho: problem; w: (N,) control values over one period (>= 0); nPeriods: integer >= 1.

    Returns:
        (nPeriods,) mean energy in each period (the last tends to the periodic energy).

    Example:
        >>> e = ReplayControl(0.2, 1.0, np.zeros(16), 40)
        >>> bool(abs(e[-1] / PassiveEnergy(0.2, 1.0) - 1) < 1e-9)
        True
    """
    where = "ReplayControl"
    z, r, _, _ = CheckProblem(zeta, rho, 0.0, 0.0, where)
    P = CheckPeriods(nPeriods, where)
    w = np.asarray(w, dtype=float).reshape(-1)
    if w.size < 1 or np.any(w < 0) or not np.all(np.isfinite(w)):
        raise InputError(f"{where}: w must be a non-empty array of finite values >= 0")
    N = w.size
    T = 2 * math.pi / r
    cache = PieceCache(z, r, T / N)
    P4, Q4 = cache.State(w)
    f = Forcing(r, cache.h * np.arange(N))      # the forcing phase repeats every period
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
