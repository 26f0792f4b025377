"""Exact bang-bang flow of the state/costate system and the damped Newton of the shooting methods.

With eps = 0 the Pontryagin law is w = wMax * step(lam2 x2). Between switches the system is linear,
so each grid step is one exact matrix exponential; a step in which lam2 x2 changes sign is split at
the switch, located by root finding on lam2 x2 of the exact flow.
"""

import numpy as np
import scipy.linalg
import scipy.optimize

from .pieces import ENERGY_WEIGHT, ForcedStateCostateMatrices, ForcedStateMatrices, VanLoan

__all__ = ["BangBangFlow", "DampedNewton"]


class BangBangFlow:
    """Exact propagation of Y = [x1, x2, lam1, lam2, c, s] under w = wMax * step(lam2 x2).

    Args:
        zeta, rho, wMax: the problem (checked by the caller); h: grid step (dimensionless time).
    """

    def __init__(self, zeta, rho, wMax, h):
        self.zeta, self.rho, self.wMax, self.h = zeta, rho, wMax, h
        # mode 0: w = 0, mode 1: w = wMax
        self.H = {0: ForcedStateCostateMatrices(0.0, zeta, rho)[0], 1: ForcedStateCostateMatrices(wMax, zeta, rho)[0]}
        self.Phi = {k: scipy.linalg.expm(H * h) for k, H in self.H.items()}
        _, Q4 = VanLoan(ForcedStateMatrices(np.array([0.0, wMax]), zeta, rho), ENERGY_WEIGHT, h)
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
        """Switching function lam2 x2."""
        return Y[3] * Y[1]

    def Mode(self, Y):
        """Mode (0 or 1) the law chooses at Y."""
        s = self.Sigma(Y)
        if s == 0.0:   # e.g. at rest: decide by the sign just after the start
            Yp = scipy.linalg.expm(self.H[0] * 1e-6 * self.h) @ Y
            s = self.Sigma(Yp)
        return 1 if s > 0.0 else 0

    def Energy(self, Y, mode, t):
        """int_0^t 1/2 |x|^2 over a piece of length t <= h started from Y with the given mode."""
        if t == self.h:
            Q = self.Q4[mode]
        else:
            _, Q = VanLoan(ForcedStateMatrices(np.array([self.wMax * mode]), self.zeta, self.rho), ENERGY_WEIGHT, t)
            Q = Q[0]
        z = Y[[0, 1, 4, 5]]
        return float(z @ Q @ z)

    def Propagate(self, Y0, nSteps, costateFlow=False):
        """Y after nSteps steps of h; returns (Y, energyIntegral, switchTimes, modes per step[, Mll]).

        At most one switch per step is resolved (the grid is chosen fine enough for that). With
        costateFlow, also the product Mll of the lam-lam blocks of the flow (2 x 2): the exact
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
                Y0k = Y

                def S(t):
                    return self.SigmaAt(mode, Y0k, t)
                try:
                    ts = scipy.optimize.brentq(S, 0.0, self.h, xtol=1e-15 * max(1.0, self.h), rtol=1e-15)
                except ValueError:
                    ts = None
                if ts is not None and 0.0 < ts < self.h:
                    E1 = scipy.linalg.expm(self.H[mode] * ts)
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


def DampedNewton(residual, z0, tol, maxNewton, minStep):
    """Newton with a forward-difference Jacobian and step halving on ||R|| (for kinked shooting maps).

    Args:
        residual: z -> (R, payload), R of the size of z; payload is handed back for the accepted z.
        z0: start; tol: relative residual ||R|| / ||z||; maxNewton: iterations;
        minStep: smallest step fraction tried before giving up.

    Returns:
        (z, R, payload, history of relative residuals, last Jacobian or None). The caller decides
        whether ``history[-1] < tol`` is met (it stops early when a step does not reduce ||R||).
    """
    z = np.asarray(z0, dtype=float)
    n = z.size
    R, payload = residual(z)
    scale = max(np.linalg.norm(z), 1e-300)
    history = [np.linalg.norm(R) / scale]
    J = None
    for _ in range(maxNewton):
        if history[-1] < tol:
            break
        J = np.zeros((n, n))
        for j in range(n):
            dz = np.zeros(n)
            dz[j] = 1e-7 * scale
            J[:, j] = (residual(z + dz)[0] - R) / dz[j]
        try:
            step = -np.linalg.solve(J, R)
        except np.linalg.LinAlgError:
            break
        alpha, improved = 1.0, False
        while alpha > minStep:
            zt = z + alpha * step
            Rt, pt = residual(zt)
            if np.linalg.norm(Rt) < np.linalg.norm(R):      # False for NaN: a non-finite trial is refused
                z, R, payload, improved = zt, Rt, pt, True
                break
            alpha *= 0.5
        scale = max(np.linalg.norm(z), 1e-300)
        history.append(np.linalg.norm(R) / scale)
        if not improved:
            break
    return z, R, payload, history, J
