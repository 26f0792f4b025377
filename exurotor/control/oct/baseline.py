"""Numerical-optimisation baseline without the Pontryagin principle (the comparison of Szolc et al.)."""

import math

import numpy as np
import scipy.optimize

from .model import CheckPieces, CheckProblem, PassiveEnergy
from .pieces import EvaluateSchedule, PieceCache

__all__ = ["NumericalOptimisationBaseline"]


def NumericalOptimisationBaseline(zeta, rho, wMax, nPieces=32, w0=None, maxIter=500):
    """Periodic piecewise-constant schedule optimised on the true mean energy, no Pontryagin principle.

    L-BFGS-B with finite-difference gradients of the exact periodic energy (the costate is not used).

    Args:
        zeta, rho, wMax: problem (eps = 0); nPieces: pieces per period (>= 4);
        w0: start (nPieces,), default wMax everywhere; maxIter: L-BFGS-B iterations.

    Returns:
        dict: w (nPieces,), energy (mean), ratio (energy / PassiveEnergy(wMax)), evaluations.

    Example:
        >>> b = NumericalOptimisationBaseline(0.02, 2.0, 0.15, nPieces=8)
        >>> b["ratio"] <= 1.0 + 1e-9
        True
    """
    where = "NumericalOptimisationBaseline"
    z, r, wm, _ = CheckProblem(zeta, rho, wMax, 0.0, where)
    N = CheckPieces(nPieces, where)
    Eref = PassiveEnergy(z, r, wm)
    T = 2 * math.pi / r
    cache = PieceCache(z, r, T / N)
    count = [0]

    def Fun(w):
        count[0] += 1
        return EvaluateSchedule(cache, np.clip(w, 0.0, wm), True, 0.0, False).energy / (T * Eref)

    w0 = np.full(N, wm) if w0 is None else np.asarray(w0, dtype=float)
    if wm == 0.0:
        w = np.zeros(N)
    else:
        res = scipy.optimize.minimize(Fun, w0, method="L-BFGS-B", bounds=[(0.0, wm)] * N,
                                      options={"maxiter": maxIter, "ftol": 1e-13, "eps": 1e-7 * wm})
        w = np.clip(res.x, 0.0, wm)
    E = EvaluateSchedule(cache, w, True, 0.0, False).energy / T
    return {"w": w, "energy": E, "ratio": E / Eref, "evaluations": count[0]}
