"""Periodic semi-active optimal control of a rigid rotor with one or several switched dampers.

The 4-DOF rotor ``M q'' + (C + sum_j c_j(t) D_j + Omega G) q' + K q = Re(F e^{i Omega t})`` with damper
inputs D_j = B_j^T B_j (one current acting in both directions: B = both station rows; a current per
direction: one row each) and c_j(t) in [0, cMax]. The cost is the paper's energy functional on the
rotor, the mean mechanical energy J = <1/2 (q^T K q + q'^T M q')> over one revolution in the
periodic steady state.

Pontryagin: with x = [q, q'], S(c) the state matrix and H = 1/2 x^T Q x + lam^T (S(c) x + b(t)),
the costate obeys lam' = -Q x - S^T lam and each input has its own switching function
sigma_j = lam^T dS/dc_j x = -(lam_v^T M^-1 B_j^T)(B_j q'): c_j = cMax where sigma_j < 0, else 0.
So each direction switches on its own costate, and for a whirl the two schedules come out
phase-shifted.

Solved by the direct method on N equal pieces per revolution (L-BFGS-B): for fixed coefficients the
state/costate system is linear, so each piece is one exact exponential of the 18 x 18 matrix of
Y = [x, lam, cos, sin]; the periodic Y(0) solves one linear system; cost and gradient
dJ/dc_jk = (1/T) int_k sigma_j dt are exact Van Loan integrals. The converged pieces are checked
against the sign rule (:attr:`RotorOctResult.pmpAgreement`).
"""

import dataclasses
import math

import numpy as np
import scipy.linalg
import scipy.optimize

from ...analysis.statespace import StateMatrix
from ...checks import CheckInteger, CheckNonNegative, CheckPositive
from ...errors import ConvergenceError, InputError

__all__ = ["RotorOctResult", "RotorOctProblem", "PeriodicRotorOCT", "SchedulePhaseShift"]


@dataclasses.dataclass
class RotorOctResult:
    """Periodic optimal schedule of :func:`PeriodicRotorOCT`.

    Attributes:
        coefficients: (nInputs, N) damper coefficients c_j per piece (N s/m).
        meanEnergy: mean mechanical energy with the schedule (J).
        passiveEnergy: with every input at cMax (J); noneEnergy: with every input at 0 (J).
        ratioVsPassive, ratioVsNone: meanEnergy over those (-).
        duty: mean c_j / cMax per input (-).
        pmpAgreement: fraction of pieces on the PMP sign rule (bound pieces) or with a switch inside (-).
        iterations: L-BFGS-B iterations of the best start.
        speed: spin speed (rad/s); cMax: bound (N s/m).
    """
    coefficients: np.ndarray
    meanEnergy: float
    passiveEnergy: float
    noneEnergy: float
    ratioVsPassive: float
    ratioVsNone: float
    duty: list
    pmpAgreement: float
    iterations: int
    speed: float
    cMax: float


class RotorOctProblem:
    """Exact periodic cost and gradient of piecewise-constant damper schedules (one revolution).

    Args:
        rotor: RigidRotorModel.
        speed: spin speed Omega (rad/s), > 0 (the forcing frequency and the period).
        damperInputs: list of (r_j, 4) station rows B_j.
        nPieces: pieces per revolution N.
        force: complex generalised force (4,) at Omega (default the rotor's unbalance).
    """

    def __init__(self, rotor, speed, damperInputs, nPieces, force=None):
        w = "RotorOctProblem"
        self.speed = CheckPositive("speed", speed, where=w)
        self.nPieces = CheckInteger("nPieces", nPieces, low=2, where=w)
        self.inputs = [np.atleast_2d(np.asarray(B, dtype=float)) for B in damperInputs]
        if not self.inputs or any(B.shape[1] != 4 for B in self.inputs):
            raise InputError(f"{w}: damperInputs: must be a non-empty list of (r, 4) station rows")
        mats = rotor.Matrices(self.speed).Dense()
        self.mats = mats
        F = rotor.UnbalanceForce(self.speed) if force is None else np.asarray(force, dtype=complex).reshape(4)
        self.Minv = np.linalg.inv(mats.M)
        self.period = 2 * math.pi / self.speed
        self.h = self.period / self.nPieces
        n = 18
        Q = np.zeros((8, 8))
        Q[:4, :4] = 0.5 * (mats.K + mats.K.T)
        Q[4:, 4:] = mats.M
        self.Q = Q
        base = np.zeros((n, n))
        base[8:16, 0:8] = -Q
        base[0:4, 4:8] = np.eye(4)
        base[4:8, 16] = self.Minv @ F.real
        base[4:8, 17] = -self.Minv @ F.imag
        base[16, 17] = -self.speed
        base[17, 16] = self.speed
        self._base = base
        self._Snone = StateMatrix(mats.M, mats.K, mats.C, mats.G, self.speed)
        self._dS = []
        self.switchWeights = []
        for B in self.inputs:
            dS = np.zeros((8, 8))
            dS[4:, 4:] = -self.Minv @ (B.T @ B)
            self._dS.append(dS)
            E = np.zeros((n, n))
            E[8:16, 0:8] = dS                       # Y^T E Y = lam^T dS x
            self.switchWeights.append(0.5 * (E + E.T))
        We = np.zeros((n, n))
        We[:8, :8] = 0.5 * Q
        # balanced coordinates Yb = Y / d keep the exponentials cheap and accurate (K ~ 1e6 N/m
        # next to M ~ 60 kg would otherwise force many squarings)
        _, (d, _) = scipy.linalg.matrix_balance(self.Hamiltonian(np.zeros(self.nInputs)), permute=False,
                                                separate=True)
        self._d = d
        self.energyWeight = We * np.outer(d, d)
        self.switchWeights = [W * np.outer(d, d) for W in self.switchWeights]

    @property
    def nInputs(self):
        return len(self.inputs)

    def Hamiltonian(self, values):
        """(18, 18) matrix of Y' = H Y for the coefficients ``values`` (nInputs,) on one piece."""
        S = self._Snone + sum(v * d for v, d in zip(values, self._dS))
        H = self._base.copy()
        H[:8, :8] = S
        H[8:16, 8:16] = -S.T
        return H

    def Evaluate(self, coefficients, gradient=True):
        """(J in J, dJ/dc (nInputs, N) in J per N s/m, Y at the piece starts (N, 18)) of a schedule."""
        c = np.asarray(coefficients, dtype=float).reshape(self.nInputs, self.nPieces)
        N, h = self.nPieces, self.h
        d = self._d
        Hs = np.stack([self.Hamiltonian(c[:, k]) for k in range(N)]) * (d[None, :] / d[:, None])[None]
        Phis = _StackExpm(Hs * h)
        P = np.eye(18)
        for k in range(N):
            P = Phis[k] @ P
        f0 = np.array([1.0, 0.0]) / d[16:]
        u0 = np.linalg.solve(P[:16, :16] - np.eye(16), -P[:16, 16:] @ f0)
        Y = np.empty((N, 18))
        y = np.concatenate([u0, f0])
        for k in range(N):
            Y[k] = y
            y = Phis[k] @ y
        # second moments int_k y y^T dt (Van Loan: [[-H, y y^T], [0, H^T]])
        # (the y y^T block is normalised: Z is linear in it, and a small block keeps the exponential cheap)
        sc = np.max(np.abs(Y), axis=1) ** 2
        big = np.zeros((N, 36, 36))
        big[:, :18, :18] = -Hs
        big[:, :18, 18:] = np.einsum("ki,kj->kij", Y, Y) / sc[:, None, None]
        big[:, 18:, 18:] = np.transpose(Hs, (0, 2, 1))
        E = _StackExpm(big * h)
        Z = np.einsum("kji,kjl->kil", E[:, 18:, 18:], E[:, :18, 18:]) * sc[:, None, None]
        J = float(np.einsum("ij,kji->", self.energyWeight, Z)) / self.period
        if not gradient:
            return J, None, Y * d
        g = np.array([np.einsum("ij,kji->k", W, Z) for W in self.switchWeights]) / self.period
        return J, g, Y * d


def _StackExpm(A):
    """exp of a stack (m, n, n) of matrices: Taylor to degree 16 after scaling to norm <= 1/2, then squaring.

    scipy.linalg.expm takes stacks but loops in Python per matrix (~0.5 ms each); the pieces here
    are many small, well-balanced matrices with h |H| ~ 0.1, where a batched Taylor sum is exact to
    round-off (truncation 0.5^17 / 17! ~ 1e-20) and an order of magnitude faster.
    """
    norm = float(np.max(np.sum(np.abs(A), axis=1)))
    squarings = max(0, int(math.ceil(math.log2(norm / 0.5)))) if norm > 0.5 else 0
    X = A / 2.0 ** squarings
    E = np.broadcast_to(np.eye(A.shape[1]), A.shape).copy()
    term = E.copy()
    for k in range(1, 17):
        term = term @ X / k
        E += term
    for _ in range(squarings):
        E = E @ E
    return E


def SchedulePhaseShift(first, second):
    """Rotor angle (deg, in [0, 360)) by which schedule ``second`` lags ``first`` (circular cross-correlation)."""
    a = np.asarray(first, dtype=float) - np.mean(first)
    b = np.asarray(second, dtype=float) - np.mean(second)
    if not np.any(a) or not np.any(b):
        return float("nan")
    xc = np.real(np.fft.ifft(np.conj(np.fft.fft(a)) * np.fft.fft(b)))
    return float(360.0 * int(np.argmax(xc)) / a.size)


def _PmpAgreement(c, g, cMax):
    if cMax == 0.0:
        return 1.0
    gs = np.max(np.abs(g)) or 1.0
    atTop = c >= cMax * (1 - 1e-6)
    atBottom = c <= cMax * 1e-6
    ok = (atTop & (g <= 1e-6 * gs)) | (atBottom & (g >= -1e-6 * gs))
    ok |= ~(atTop | atBottom)                 # an interior value: a switch inside the piece
    return float(np.mean(ok))


def PeriodicRotorOCT(rotor, speed, damperInputs, cMax, nPieces=64, force=None, starts=None, maxIter=2000):
    """Periodic optimal damper schedules of the rotor (direct method with the exact costate gradient).

    Args:
        rotor: RigidRotorModel.
        speed: spin speed (rad/s), > 0.
        damperInputs: list of (r_j, 4) station rows, one per current (see module docstring).
        cMax: upper bound of every c_j (N s/m), >= 0.
        nPieces: pieces per revolution, >= 2.
        force: complex force (4,) at the spin frequency (default the unbalance).
        starts: list of (nInputs, N) fractions in [0, 1] to start from (default: passive, half, and a
            sign-rule start from the passive costate); the best result is kept.
        maxIter: L-BFGS-B iteration limit per start.

    Returns:
        RotorOctResult.

    Raises:
        ConvergenceError: the optimiser ends above the passive energy (cannot happen for a converged
            run, since passive is a feasible schedule).

    Example:
        >>> from exurotor.machines.blower import LoadBlowerModel
        >>> b = LoadBlowerModel("R2")
        >>> r = PeriodicRotorOCT(b.rotor, 691.15, [b.mrfStation], 2000.0, nPieces=16)
        >>> r.ratioVsPassive <= 1.0 + 1e-12
        True
    """
    w = "PeriodicRotorOCT"
    cm = CheckNonNegative("cMax", cMax, where=w)
    prob = RotorOctProblem(rotor, speed, damperInputs, nPieces, force=force)
    n, N = prob.nInputs, prob.nPieces
    Jp = prob.Evaluate(np.full((n, N), cm), gradient=False)[0]
    J0 = prob.Evaluate(np.zeros((n, N)), gradient=False)[0]
    if cm == 0.0:
        return RotorOctResult(np.zeros((n, N)), J0, Jp, J0, 1.0, 1.0, [0.0] * n, 1.0, 0, prob.speed, cm)
    scale = Jp

    def Fun(x):
        J, g, _ = prob.Evaluate(x.reshape(n, N) * cm)
        return J / scale, (g * cm / scale).ravel()

    if starts is None:
        _, gP, _ = prob.Evaluate(np.full((n, N), cm))
        starts = [np.ones((n, N)), np.full((n, N), 0.5), (gP < 0).astype(float)]
    best = None
    for s0 in starts:
        x0 = np.clip(np.asarray(s0, dtype=float).reshape(n * N), 0.0, 1.0)
        res = scipy.optimize.minimize(Fun, x0, jac=True, method="L-BFGS-B", bounds=[(0.0, 1.0)] * (n * N),
                                      options={"maxiter": int(maxIter), "ftol": 1e-14, "gtol": 1e-10, "maxcor": 30})
        if best is None or res.fun < best.fun:
            best = res
    c = np.clip(best.x, 0.0, 1.0).reshape(n, N) * cm
    J, g, _ = prob.Evaluate(c)
    if J > Jp * (1 + 1e-9):
        raise ConvergenceError(f"{w}: optimiser ended above the passive energy ({J:.6e} > {Jp:.6e} J; "
                               f"{best.message})")
    return RotorOctResult(coefficients=c, meanEnergy=J, passiveEnergy=Jp, noneEnergy=J0, ratioVsPassive=J / Jp,
                          ratioVsNone=J / J0, duty=[float(v) for v in c.mean(axis=1) / cm],
                          pmpAgreement=_PmpAgreement(c, g, cm), iterations=int(best.nit), speed=prob.speed, cMax=cm)
