"""Exact periodic steady state of a rigid rotor whose damper coefficients switch with the rotor angle.

The linear time-periodic (LTP) reference for scheduled semi-active dampers: the damping added by
input j is c_j(t) B_j^T B_j (B_j the damper's station rows, e.g. both rows of the station matrix for
one current acting in both directions, one row per current for a current per direction); each c_j
is piecewise constant on N equal steps of one revolution. The harmonic force Re(F e^{i Omega t}) is
carried as two extra states (cos, sin), so each step is one exact matrix exponential; the periodic
state solves (I - Phi_T) s0 = forced part, and the mean squares and the mean mechanical energy are
exact Van Loan integrals.
"""

import dataclasses
import math

import numpy as np

from ..checks import CheckPositive
from ..errors import InputError, NumericalError
from ..model.rigidrotor import StationMatrix
from .statespace import StateMatrix

__all__ = ["PeriodicResponse", "PeriodicScheduleResponse", "VanLoanIntegral"]


@dataclasses.dataclass
class PeriodicResponse:
    """Periodic steady state of :func:`PeriodicScheduleResponse`.

    Attributes:
        initialState: (8,) [q, q'] at t = 0 (m, rad, m/s, rad/s).
        rms: radial RMS sqrt(<x^2 + y^2>) per station (m).
        rmsX, rmsY: RMS of each direction per station (m).
        meanEnergy: mean mechanical energy <1/2 (q^T K q + q'^T M q')> over one revolution (J).
        stations: axial positions of the RMS stations (m).
        stepSize: schedule step T / N (s).
        period: revolution T (s).
        closure: relative mismatch of the orbit after one revolution (-).
    """
    initialState: np.ndarray
    rms: list
    rmsX: list
    rmsY: list
    meanEnergy: float
    stations: list
    stepSize: float
    period: float
    closure: float


def VanLoanIntegral(A, Q, h):
    """(Phi, int_0^h Phi(t)^T Q Phi(t) dt) for y' = A y (one exponential of [[-A^T, Q], [0, A]] h; Van Loan 1978)."""
    import scipy.linalg
    n = A.shape[0]
    big = np.zeros((2 * n, 2 * n))
    big[:n, :n] = -A.T
    big[:n, n:] = Q
    big[n:, n:] = A
    E = scipy.linalg.expm(big * h)
    Phi = E[n:, n:]
    W = Phi.T @ E[:n, n:]
    return Phi, 0.5 * (W + W.T)


def _Schedules(schedules, nInputs, where):
    c = np.asarray(schedules, dtype=float)
    if c.ndim == 0:
        c = np.full((nInputs, 1), float(c))
    elif c.ndim == 1:
        c = np.tile(c, (nInputs, 1)) if nInputs > 1 else c[None, :]
    if c.shape[0] != nInputs or c.shape[1] == 0 or not np.all(np.isfinite(c)) or np.any(c < 0):
        raise InputError(f"{where}: schedules of shape {c.shape}: must be ({nInputs}, N) finite values in "
                         "[0, inf) (N s/m), one row per damper input")
    return c


def PeriodicScheduleResponse(rotor, speed, damperInputs, schedules, stations=None, force=None):
    """Exact periodic steady state with piecewise-constant damper coefficients per revolution.

    Args:
        rotor: RigidRotorModel (its bearings and, by default, its unbalance force).
        speed: spin speed Omega (rad/s), > 0; the schedule period is one revolution.
        damperInputs: list of (r_j, 4) arrays B_j; input j adds c_j(t) B_j^T B_j to the damping.
        schedules: (nInputs, N) coefficients c_j (N s/m) per step; a 1-D array is used for every input,
            a scalar means constant.
        stations: axial positions z (m) for the RMS (default: the bearings).
        force: complex generalised force amplitude (4,) at frequency ``speed`` (default the unbalance).

    Returns:
        PeriodicResponse.

    Example:
        >>> from exurotor.machines.blower import LoadBlowerModel
        >>> b = LoadBlowerModel("R2")
        >>> r = PeriodicScheduleResponse(b.rotor, 691.15, [b.mrfStation], 2000.0)
        >>> 1e-6 < r.rms[0] < 1e-4
        True
    """
    where = "PeriodicScheduleResponse"
    Om = CheckPositive("speed", speed, where=where)
    inputs = [np.atleast_2d(np.asarray(B, dtype=float)) for B in damperInputs]
    if not inputs or any(B.shape[1] != 4 for B in inputs):
        raise InputError(f"{where}: damperInputs: must be a non-empty list of (r, 4) station rows")
    c = _Schedules(schedules, len(inputs), where)
    N = c.shape[1]
    T = 2 * math.pi / Om
    h = T / N
    mats = rotor.Matrices(Om).Dense()
    F = rotor.UnbalanceForce(Om) if force is None else np.asarray(force, dtype=complex).reshape(4)
    Minv = np.linalg.inv(mats.M)
    D = [B.T @ B for B in inputs]
    zs = [be.axialPosition for be in rotor.bearings] if stations is None else [float(z) for z in stations]
    Ts = [StationMatrix(rotor.Arm(z)) for z in zs]
    nq = 10

    def Augmented(values):
        A = np.zeros((nq, nq))
        Cv = mats.C + sum(v * Dj for v, Dj in zip(values, D))
        A[:8, :8] = StateMatrix(mats.M, mats.K, Cv, mats.G, Om)
        A[4:8, 8] = Minv @ F.real
        A[4:8, 9] = -Minv @ F.imag
        A[8, 9] = -Om
        A[9, 8] = Om
        return A

    # weights: x and y at each station, then the mechanical energy; one Van Loan each per distinct step
    Qs = []
    for Tm in Ts:
        for row in range(2):
            Q = np.zeros((nq, nq))
            Q[:4, :4] = np.outer(Tm[row], Tm[row])
            Qs.append(Q)
    Qe = np.zeros((nq, nq))
    Qe[:4, :4] = 0.5 * (mats.K + mats.K.T) / 2.0
    Qe[4:8, 4:8] = 0.5 * mats.M
    Qs.append(Qe)
    cache = {}
    for k in range(N):
        key = tuple(c[:, k])
        if key not in cache:
            A = Augmented(key)
            pieces = [VanLoanIntegral(A, Q, h) for Q in Qs]
            cache[key] = (pieces[0][0], [W for _, W in pieces])
    P = np.eye(nq)
    for k in range(N):
        P = cache[tuple(c[:, k])][0] @ P
    f0 = np.array([1.0, 0.0])
    s0 = np.linalg.solve(np.eye(8) - P[:8, :8], P[:8, 8:] @ f0)
    z = np.concatenate([s0, f0])
    acc = np.zeros(len(Qs))
    for k in range(N):
        Phi, Ws = cache[tuple(c[:, k])]
        acc += np.array([z @ W @ z for W in Ws])
        z = Phi @ z
    closure = float(np.linalg.norm(z[:8] - s0) / max(np.linalg.norm(s0), 1e-300))
    if not np.all(np.isfinite(acc)) or closure > 1e-6:
        raise NumericalError(f"{where}: periodic orbit not closed (relative mismatch {closure:.2e})")
    ms = acc[:-1] / T
    return PeriodicResponse(initialState=s0, rms=np.sqrt(ms[0::2] + ms[1::2]).tolist(),
                            rmsX=np.sqrt(ms[0::2]).tolist(), rmsY=np.sqrt(ms[1::2]).tolist(),
                            meanEnergy=float(acc[-1] / T), stations=zs, stepSize=h, period=T, closure=closure)
