"""Stability: API 617 level I screening (aerodynamic cross-coupling swept to the onset of
instability) and the flags for modes with negative damping.

Level I (API 617, 7th ed., 2.6.5): at the maximum continuous speed a destabilising cross-coupled
stiffness Q is put at chosen stations (the impellers), ``kxy = +Q w_i``, ``kyx = -Q w_i`` with
weights w_i summing to 1, so that ``F = -K q`` pushes a forward-whirling orbit forward. Q is
swept and the log decrement of the first forward mode (the lowest mode that does not whirl
backward, as ROSS's ``run_level1``) is followed to zero: Q0. The anticipated cross-coupling of
the machine is

    QA = sum_i  Bc T_i / (Dc_i Hc_i) (rho_d / rho_s)_i,     T_i = P_i / Omega   (Wachel's formula)

with Bc = 3 for centrifugal stages, P_i the power of stage i (W), Dc its impeller diameter (m),
Hc the minimum of diffuser and impeller-exit width (m), rho_d/rho_s the discharge/suction density
ratio; this is the API 617 formula ``qA = Bc C P / (Dc Hc N) (rho_d/rho_s)`` written in
consistent SI units (C = 60/2pi turns P/N with N in rpm into torque). API 617 asks for a level II
analysis if ``Q0/QA < 2`` or the log decrement at QA is below 0.1 (the critical-speed-ratio region
test of the standard is not evaluated here).

Example:
    >>> round(AnticipatedCrossCoupling([1.0e6], 1000.0, [0.5], [0.02]), 1)
    300000.0
"""

import math
import warnings
from dataclasses import dataclass, field

import numpy as np

from ..checks import CheckFinite, CheckInteger, CheckPositive
from ..errors import InputError
from .modalanalysis import ModalAnalysis

__all__ = ["AnticipatedCrossCoupling", "LevelOneResult", "LevelOneStability", "UnstableModes",
           "UnstableWarning", "WarnIfUnstable", "IsUnstable", "UNSTABLE_TOLERANCE"]

#: a mode is flagged unstable when its log decrement is below -UNSTABLE_TOLERANCE: an undamped
#: rotor's eigenvalues have real parts of rounding size (log dec ~1e-15..1e-10), not instability
UNSTABLE_TOLERANCE = 1e-7

#: API 617 level I acceptance: log decrement at QA and the ratio Q0/QA
LEVEL_ONE_MIN_LOG_DEC = 0.1
LEVEL_ONE_MIN_RATIO = 2.0


class UnstableWarning(UserWarning):
    """A mode has negative damping (log decrement < 0) at a requested speed."""


def AnticipatedCrossCoupling(powers, speed, diameters, heights, densityRatios=None, factor=3.0):
    """Anticipated aerodynamic cross-coupling QA (N/m) of API 617 level I (Wachel's formula).

    Args:
        powers: power of each stage P_i (W), > 0.
        speed: maximum continuous speed (rad/s), > 0.
        diameters: impeller diameters Dc_i (m), > 0.
        heights: Hc_i, the smaller of diffuser and impeller-exit width (m), > 0.
        densityRatios: discharge/suction density ratios (-), default 1.
        factor: Bc, 3 for centrifugal compressors (1.5 for axial-flow rotors).

    Returns:
        QA = sum_i Bc (P_i / speed) / (Dc_i Hc_i) (rho_d/rho_s)_i in N/m; ``StageCrossCouplings``
        per stage are ``AnticipatedCrossCoupling([P_i], ...)``.

    Example:
        >>> round(AnticipatedCrossCoupling([5e5, 5e5], 1000.0, [0.4, 0.4], [0.02, 0.02]) / 1e3, 3)
        375.0
    """
    w = "AnticipatedCrossCoupling"
    P = np.atleast_1d(np.asarray(powers, dtype=float))
    D = np.atleast_1d(np.asarray(diameters, dtype=float))
    H = np.atleast_1d(np.asarray(heights, dtype=float))
    R = np.ones_like(P) if densityRatios is None else np.atleast_1d(np.asarray(densityRatios, dtype=float))
    if not (P.shape == D.shape == H.shape == R.shape) or P.size == 0:
        raise InputError(f"{w}: powers, diameters, heights (and densityRatios) must have one value "
                         f"per stage; got {P.size}, {D.size}, {H.size}, {R.size}")
    for name, a in (("powers", P), ("diameters", D), ("heights", H), ("densityRatios", R)):
        if not np.all(np.isfinite(a)) or np.any(a <= 0.0):
            raise InputError(f"{w}: {name} = {a.tolist()}: allowed range (0, inf)")
    speed = CheckPositive("speed", speed, where=w)
    factor = CheckPositive("factor", factor, where=w)
    return float(np.sum(factor * (P / speed) / (D * H) * R))


class _WithCrossCoupling:
    """The model's matrices at one speed, dense, plus Q times a fixed cross-coupling pattern."""

    def __init__(self, model, speed, stations, weights):
        self.ndof = model.ndof
        self.lateralDofs = model.lateralDofs
        self.dofMap = getattr(model, "dofMap", None)
        self.base = model.Matrices(speed).Dense()
        self.pattern = np.zeros((self.ndof, self.ndof))
        for (ix, iy), wgt in zip(np.asarray(model.lateralDofs)[stations], weights):
            self.pattern[ix, iy] += wgt
            self.pattern[iy, ix] -= wgt
        self.q = 0.0

    def Matrices(self, speed):
        from ..model.base import SystemMatrices
        b = self.base
        return SystemMatrices(b.M, b.K + self.q * self.pattern, b.C, b.G)

    def UnbalanceForce(self, speed):
        return np.zeros(self.ndof, dtype=complex)


def _FirstForward(system, speed, q, nModes):
    """(log dec, damped frequency, eigenvalue, shape) of the lowest non-backward mode (dense)."""
    system.q = q
    res = ModalAnalysis(system, speed, nModes=nModes)
    for j, wh in enumerate(res.whirl):
        if wh != "backward":
            return res.eigenvalues[j], res.modeShapes[:, j]
    raise InputError(f"LevelOneStability: no forward mode among the lowest {nModes} modes at "
                     f"{speed:g} rad/s: increase nModes")


class _ModeTracker:
    """One eigenvalue of ``(lam^2 M + lam D + K0 + Q P) v = 0`` followed in Q by Newton's method.

    Newton on (v, lam) with the normalisation c^H v = 1 (bordered system of size n + 1); each step
    is one complex LU of that size, far cheaper than a full eigen-solution. It converges
    quadratically from the solution at a nearby Q; if it does not, the dense path decides.
    """

    def __init__(self, system, speed, nModes):
        self.system = system
        self.speed = speed
        self.nModes = nModes
        b = system.base
        self.M, self.D, self.K0, self.P = b.M, b.C + speed * b.G, b.K, system.pattern

    def Newton(self, q, lam, v, tol=1e-12, maxIter=12):
        n = len(v)
        c = v.conj() / np.vdot(v, v)
        K = self.K0 + q * self.P
        A = np.zeros((n + 1, n + 1), dtype=complex)
        for _ in range(maxIter):
            T = lam * lam * self.M + lam * self.D + K
            A[:n, :n] = T
            A[:n, n] = (2.0 * lam * self.M + self.D) @ v
            A[n, :n] = c
            rhs = -np.concatenate([T @ v, [c @ v - 1.0]])
            try:
                d = np.linalg.solve(A, rhs)
            except np.linalg.LinAlgError:
                return None
            v = v + d[:n]
            lam = lam + d[n]
            if abs(d[n]) <= tol * abs(lam):
                return lam, v
        return None

    def At(self, q, lam, v):
        """(lam, v) at q starting from (lam, v) at a nearby Q; dense fallback by MAC."""
        out = self.Newton(q, lam, v)
        if out is not None:
            return out
        from .modalanalysis import ModalAssuranceCriterion
        self.system.q = q
        res = ModalAnalysis(self.system, self.speed, nModes=self.nModes)
        j = int(np.argmax(ModalAssuranceCriterion(v, res.modeShapes)[0]))
        return res.eigenvalues[j], res.modeShapes[:, j]


def _LogDec(lam):
    zeta = -lam.real / abs(lam)
    return float(2.0 * math.pi * zeta / math.sqrt(max(1.0 - zeta * zeta, 1e-300)))


@dataclass
class LevelOneResult:
    """API 617 level I screening.

    Attributes:
        speed: speed of the analysis (rad/s), normally the maximum continuous speed.
        stations, weights: where Q acts and its share per station.
        crossCouplings: (nQ,) swept Q (N/m).
        logDecrements: (nQ,) log decrement of the first forward mode.
        frequencies: (nQ,) its damped natural frequency (rad/s).
        q0: Q at zero log decrement (N/m), None if the sweep does not reach it.
        qA: anticipated cross-coupling (N/m) or None.
        logDecAtQA: log decrement at QA (None without qA).
        ratio: Q0/QA (None if either is missing).
        levelTwoRequired: API 617: Q0/QA < 2 or log dec at QA < 0.1 (None without qA).
    """
    speed: float
    stations: list
    weights: list
    crossCouplings: np.ndarray
    logDecrements: np.ndarray
    frequencies: np.ndarray
    q0: float = None
    qA: float = None
    logDecAtQA: float = None
    ratio: float = None
    levelTwoRequired: bool = None
    notes: list = field(default_factory=list)

    def ToDict(self):
        """Plain-data form for JSON."""
        return {"speed_rpm": self.speed * 30.0 / math.pi, "stations": list(self.stations),
                "weights": list(self.weights), "crossCouplings_N_m": self.crossCouplings.tolist(),
                "logDecrements": self.logDecrements.tolist(),
                "frequencies_Hz": (self.frequencies / (2.0 * math.pi)).tolist(),
                "Q0_N_m": self.q0, "QA_N_m": self.qA, "logDecAtQA": self.logDecAtQA,
                "Q0_over_QA": self.ratio, "levelTwoRequired": self.levelTwoRequired,
                "notes": list(self.notes)}


def LevelOneStability(model, speed, stations, crossCouplings=None, qA=None, weights=None, nModes=12,
                      nQ=30):
    """API 617 level I: log decrement of the first forward mode against cross-coupling Q.

    Args:
        model: a LinearRotorSystem with ``lateralDofs`` (a RotorModel: stations are nodes).
        speed: speed (rad/s), the maximum continuous speed.
        stations: station indices (nodes) where Q acts, e.g. the impellers (or the rotor's mid-span).
        crossCouplings: Q values (N/m), >= 0, increasing; default ``nQ`` values from 0 to 10 QA
            (or, without qA, to the largest direct bearing stiffness at ``speed``), extended by
            doubling (at most 4 times) until the log decrement crosses zero.
        qA: anticipated cross-coupling (N/m), e.g. from :func:`AnticipatedCrossCoupling`.
        weights: share of Q per station (>= 0, normalised to sum 1); default equal.
        nModes: modes computed per Q (int >= 1).
        nQ: number of Q values of the default sweep (int >= 2).

    Returns:
        :class:`LevelOneResult`; Q0 is refined between the two sweep values that bracket zero by
        secant steps (to 1e-9 in log decrement). The first forward mode is found by a dense
        eigen-solution at the first Q and followed in Q by Newton's method on the quadratic
        eigenproblem (exact, one LU per step); a dense solution at Q0 checks that it is still the
        lowest forward mode (a note says otherwise).
    """
    w = "LevelOneStability"
    speed = CheckFinite("speed", speed, where=w)
    nModes = CheckInteger("nModes", nModes, low=1, where=w)
    nQ = CheckInteger("nQ", nQ, low=2, high=10000, where=w)
    nSt = len(np.asarray(model.lateralDofs).reshape(-1, 2))
    stations = [CheckInteger(f"stations[{i}]", s, low=0, high=nSt - 1, where=w)
                for i, s in enumerate(np.atleast_1d(stations).tolist())]
    if not stations:
        raise InputError(f"{w}: stations is empty: give the nodes where the cross-coupling acts")
    wt = np.ones(len(stations)) if weights is None else np.asarray(weights, dtype=float)
    if wt.shape != (len(stations),) or np.any(wt < 0.0) or not np.isfinite(wt).all() or wt.sum() <= 0.0:
        raise InputError(f"{w}: weights = {weights!r}: one value >= 0 per station, not all 0")
    wt = wt / wt.sum()
    if qA is not None:
        qA = CheckPositive("qA", qA, where=w)
    sysQ = _WithCrossCoupling(model, speed, stations, wt)
    notes = []
    if crossCouplings is None:
        if qA is not None:
            qMax = 10.0 * qA
        else:
            d = np.abs(np.diag(sysQ.base.K))
            qMax = float(np.max(d[np.asarray(model.lateralDofs).ravel()]))
        Q = np.linspace(0.0, qMax, nQ)
    else:
        Q = np.asarray(crossCouplings, dtype=float).ravel()
        if Q.size < 2 or np.any(Q < 0.0) or np.any(np.diff(Q) <= 0.0) or not np.isfinite(Q).all():
            raise InputError(f"{w}: crossCouplings: must be at least 2 increasing values >= 0 N/m")
    tracker = _ModeTracker(sysQ, speed, nModes)
    # pick the mode where Q > 0 has split forward and backward whirl (at Q = 0 an isotropic
    # rotor's pair can be degenerate), then follow it to every Q of the sweep
    seed = 1 if Q[0] == 0.0 else 0
    lam0, v0 = _FirstForward(sysQ, speed, Q[seed], nModes)
    lams, vecs = [], []
    if seed:
        lam, v = tracker.At(Q[0], lam0, v0)
        lams.append(lam)
        vecs.append(v)
    lam, v = lam0, v0
    for q in Q[seed:]:
        lam, v = tracker.At(q, lam, v)
        lams.append(lam)
        vecs.append(v)
    extend = 0
    while crossCouplings is None and _LogDec(lams[-1]) > 0.0 and extend < 4:
        for q in np.linspace(Q[-1], 2.0 * Q[-1], nQ)[1:]:
            lam, v = tracker.At(q, lam, v)
            lams.append(lam)
            vecs.append(v)
        Q = np.concatenate([Q, np.linspace(Q[-1], 2.0 * Q[-1], nQ)[1:]])
        extend += 1
    ld = np.array([_LogDec(l) for l in lams])
    fr = np.array([l.imag for l in lams])
    q0 = _ZeroCrossing(tracker, Q, ld, lams, vecs)
    if q0 is None:
        notes.append(f"the log decrement stays positive up to Q = {Q[-1]:.4g} N/m")
    # the tracked mode must still be the lowest non-backward one where it matters
    qCheck = q0 if q0 is not None else Q[-1]
    lamC = _FirstForward(sysQ, speed, qCheck, nModes)[0]
    k = int(np.argmin(np.abs(Q - qCheck)))
    if abs(lamC.imag - lams[k].imag) > 0.05 * abs(lams[k]) and q0 is not None:
        notes.append(f"at Q = {qCheck:.4g} N/m the lowest forward mode ({lamC.imag:.4g} rad/s) is not "
                     f"the one followed from Q = 0 ({lams[k].imag:.4g} rad/s)")
    res = LevelOneResult(speed, stations, wt.tolist(), Q, ld, fr, q0=q0, qA=qA, notes=notes)
    if ld[0] < 0.0:
        notes.append("the rotor is unstable without cross-coupling (log dec < 0 at Q = 0)")
    if qA is not None:
        j = int(np.argmin(np.abs(Q - qA)))
        res.logDecAtQA = _LogDec(tracker.At(qA, lams[j], vecs[j])[0])
        res.ratio = None if q0 is None else q0 / qA
        ratioOk = q0 is None or q0 / qA >= LEVEL_ONE_MIN_RATIO
        res.levelTwoRequired = bool(res.logDecAtQA < LEVEL_ONE_MIN_LOG_DEC or not ratioOk)
    return res


def _ZeroCrossing(tracker, Q, ld, lams, vecs):
    """Q where the log decrement crosses zero: bracket from the sweep, then secant/bisection."""
    idx = np.nonzero((ld[:-1] > 0.0) & (ld[1:] <= 0.0))[0]
    if len(idx) == 0:
        return None if ld[0] > 0.0 else float(Q[0])
    i = int(idx[0])
    a, b, fa, fb = Q[i], Q[i + 1], ld[i], ld[i + 1]
    lam, v = lams[i], vecs[i]
    for _ in range(30):
        c = b - fb * (b - a) / (fb - fa) if fb != fa else 0.5 * (a + b)
        if not a < c < b:
            c = 0.5 * (a + b)
        lam, v = tracker.At(c, lam, v)
        fc = _LogDec(lam)
        if abs(fc) < 1e-9 or (b - a) < 1e-12 * b:
            return float(c)
        if fc > 0.0:
            a, fa = c, fc
        else:
            b, fb = c, fc
    return float(c)


def IsUnstable(logDecrement):
    """True where a log decrement is negative beyond rounding (< -UNSTABLE_TOLERANCE); NaN is False."""
    ld = np.asarray(logDecrement, dtype=float)
    with np.errstate(invalid="ignore"):
        return np.isfinite(ld) & (ld < -UNSTABLE_TOLERANCE)


def UnstableModes(campbellResult):
    """Modes with negative damping in a Campbell result: list of (speed rad/s, frequency rad/s, log dec)."""
    cr = campbellResult
    out = []
    bad = np.argwhere(IsUnstable(cr.logDecrements))
    for i, j in bad:
        out.append((float(cr.speeds[i]), float(cr.dampedFrequencies[i, j]), float(cr.logDecrements[i, j])))
    return out


def WarnIfUnstable(model, speeds, nModes=12, what="analysis"):
    """Warn (:class:`UnstableWarning`) if any of the lowest nModes modes is unstable at a speed.

    Returns the list of :func:`UnstableModes`; one warning line names the speed range and the
    least stable mode.
    """
    from .campbell import Campbell
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    nModes = min(int(nModes), max(1, int(model.ndof) // 2))
    cr = Campbell(model, speeds, nModes=nModes, method="dense", track=False, keepShapes=False)
    bad = UnstableModes(cr)
    if bad:
        s = [b[0] for b in bad]
        worst = min(bad, key=lambda b: b[2])
        warnings.warn(f"UNSTABLE: a mode has negative damping at {len(set(s))} of {len(speeds)} speeds "
                      f"({min(s) * 30 / math.pi:.0f}-{max(s) * 30 / math.pi:.0f} rpm); least stable "
                      f"{worst[1] / (2 * math.pi):.2f} Hz, log dec {worst[2]:.4f} at "
                      f"{worst[0] * 30 / math.pi:.0f} rpm: the {what} there describes a state the "
                      f"rotor does not reach (a steady state does not exist)", UnstableWarning,
                      stacklevel=2)
    return bad
