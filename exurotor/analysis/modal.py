"""Complex modal analysis, Campbell diagram and critical speeds of a linear rotor (matrix path).

The equation is ``M q'' + (C + speed*G) q' + K q = 0`` (docs/conventions.md). Two solvers:

* ``dense``: the first-order state space ``A = [[0, I], [-M^-1 K, -M^-1 D]]`` and
  ``scipy.linalg.eig`` at every speed (the reference).
* ``reduced``: a Galerkin basis ``V`` of the lowest undamped modes of the non-rotating system,
  projected at every speed, and a small dense eigen-problem. Every mode is checked against the
  full matrices: with the right and left Ritz vectors ``phi = V y``, ``psi = V u`` and their
  residuals ``rR = Q(lambda) phi``, ``rL = Q(lambda)^H psi`` (``Q(s) = s^2 M + s D + K``), the
  Galerkin eigenvalue error is second order,
  ``dLambda ~ rL^H F rR / (psi^H Q'(lambda) phi)``, with ``F = (K + sigma M)^-1`` standing in for
  ``Q^-1`` on the modes left out (the lowest left-out undamped mode is kept at least 1.25 times
  above the highest requested frequency, and the estimate is scaled by the resulting bound
  ``(wc^2 + sigma)/(wc^2 - |lambda|^2)``). The basis starts as the lowest ``nModes + 4``
  undamped modes plus residual vectors, the static response ``F [C V, speedMax G V]`` to the
  damping and gyroscopic loads of those modes. Where the estimate exceeds ``tolerance``
  the basis is enriched with the correction vectors ``F rR`` (and ``F^H rL``) and the speed is
  solved again; after ``maxEnrichments`` rounds the speed falls back to the dense solver. So the
  fast path is never silently inaccurate.
"""

import math
import time
import warnings
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sps

from ..checks import CheckChoice, CheckFinite, CheckInteger, CheckPositive
from ..errors import InputError, NumericalError
from ..model.base import SystemMatrices

__all__ = ["ModalResult", "ModalAnalysis", "CampbellResult", "Campbell", "CriticalSpeeds",
           "WhirlDirection", "ModalAssuranceCriterion", "TiltDofs"]

#: an eigenvalue with |Im| below this fraction of |lambda| counts as real (overdamped / rigid)
_REAL_TOLERANCE = 1e-9
#: eigenvalues below this fraction of sqrt(||K||/||M||) are rigid-body zeros
_ZERO_FRACTION = 1e-6
#: stations whose amplitude is below this fraction of the largest are ignored for whirl
_WHIRL_THRESHOLD = 1e-3

_TWO_PI = 2.0 * math.pi


# ---------------------------------------------------------------------------------------------
# small helpers
# ---------------------------------------------------------------------------------------------

def _ToDense(A):
    return np.asarray(A.toarray() if sps.issparse(A) else A, dtype=float)


def _CheckSystem(system, where):
    for name in ("ndof", "lateralDofs", "Matrices"):
        if not hasattr(system, name):
            raise InputError(f"{where}: system = {system!r}: has no attribute '{name}' "
                             f"(must be a LinearRotorSystem, see exurotor/model/base.py)")
    n = CheckInteger("system.ndof", system.ndof, low=1, where=where)
    return n


def _GetMatrices(system, speed, n, where):
    mats = system.Matrices(speed)
    for name in ("M", "K", "C", "G"):
        A = getattr(mats, name)
        if A.shape != (n, n):
            raise InputError(f"{where}: system.Matrices({speed:g}).{name} has shape {A.shape}: "
                             f"must be ({n}, {n}) (system.ndof)")
    return mats


def WhirlDirection(shape, lateralDofs, threshold=_WHIRL_THRESHOLD):
    """Whirl direction of one complex mode shape: "forward", "backward" or "mixed".

    At each station with coordinates (x, y) the motion ``x + i y = a_f e^{i w t} + a_b e^{-i w t}``
    has forward and backward circular components ``|a_f| = |X + iY|/2`` and ``|a_b| = |X - iY|/2``
    (w > 0, spin about +z). A mode is forward if the forward component dominates at every station
    whose amplitude exceeds ``threshold`` of the largest, backward if the backward one does
    everywhere, otherwise mixed (docs/conventions.md).

    Args:
        shape: complex displacement vector (ndof,).
        lateralDofs: int array (nStations, 2) of (x, y) coordinate indices.
        threshold: relative amplitude below which a station is ignored.

    Example:
        >>> WhirlDirection(np.array([1.0, -1j]), np.array([[0, 1]]))
        'forward'
    """
    ld = np.asarray(lateralDofs, dtype=int).reshape(-1, 2)
    X = shape[ld[:, 0]]
    Y = shape[ld[:, 1]]
    fw = np.abs(X + 1j * Y)
    bw = np.abs(X - 1j * Y)
    size = np.maximum(fw, bw)
    big = size > threshold * size.max() if size.max() > 0 else np.zeros(len(size), bool)
    if not np.any(big):
        return "mixed"
    if np.all(fw[big] > bw[big]):
        return "forward"
    if np.all(bw[big] > fw[big]):
        return "backward"
    return "mixed"


def TiltDofs(system):
    """(thetaY, -thetaX) coordinate pairs of the stations, from ``system.dofMap`` if it has one.

    Returned as an int array (nStations, 2) of (thetaY, thetaX) indices (or None): a station's
    tilt whirls like its displacement with x -> thetaY, y -> -thetaX (docs/conventions.md).
    Used for the whirl direction of modes without translation at any station (a pure tilt mode
    of a rigid rotor).
    """
    dm = getattr(system, "dofMap", None)
    if not dm:
        return None
    where = {tuple(e): i for i, e in enumerate(dm) if isinstance(e, (tuple, list)) and len(e) == 2}
    out = []
    for ix, _ in np.asarray(system.lateralDofs, dtype=int).reshape(-1, 2):
        if ix >= len(dm) or not isinstance(dm[ix], (tuple, list)):
            return None
        st = dm[ix][0]
        a, b = where.get((st, "thetaY")), where.get((st, "thetaX"))
        if a is None or b is None:
            return None
        out.append((a, b))
    return np.array(out, dtype=int)


def _WhirlLabels(Phi, lateralDofs, threshold=_WHIRL_THRESHOLD, tiltDofs=None):
    """WhirlDirection of every column of Phi (vectorised); see :func:`WhirlDirection`."""
    if Phi.shape[1] == 0:
        return []
    ld = np.asarray(lateralDofs, dtype=int).reshape(-1, 2)
    X = Phi[ld[:, 0]]
    Y = Phi[ld[:, 1]]
    if tiltDofs is not None:
        # no translation at any station (to rounding): classify by the tilt of the stations
        still = np.abs(np.concatenate([X, Y])).max(axis=0) <= 1e-8 * np.abs(Phi).max(axis=0)
        if np.any(still):
            X = np.where(still, Phi[tiltDofs[:, 0]], X)
            Y = np.where(still, -Phi[tiltDofs[:, 1]], Y)
    fw = np.abs(X + 1j * Y)
    bw = np.abs(X - 1j * Y)
    size = np.maximum(fw, bw)
    big = size > threshold * size.max(axis=0)
    anyBig = big.any(axis=0)
    allF = np.all(~big | (fw > bw), axis=0) & anyBig
    allB = np.all(~big | (bw > fw), axis=0) & anyBig
    return ["forward" if f else "backward" if b else "mixed" for f, b in zip(allF, allB)]


def ModalAssuranceCriterion(shapesA, shapesB):
    """MAC matrix ``|a_i^H b_j|^2 / (|a_i|^2 |b_j|^2)`` of two sets of complex shapes (columns).

    Example:
        >>> ModalAssuranceCriterion(np.eye(2), np.eye(2)).tolist()
        [[1.0, 0.0], [0.0, 1.0]]
    """
    A = np.asarray(shapesA)
    B = np.asarray(shapesB)
    if A.ndim == 1:
        A = A[:, None]
    if B.ndim == 1:
        B = B[:, None]
    na = np.einsum("ij,ij->j", A.conj(), A).real
    nb = np.einsum("ij,ij->j", B.conj(), B).real
    P = A.conj().T @ B
    with np.errstate(invalid="ignore", divide="ignore"):
        mac = np.abs(P) ** 2 / np.outer(na, nb)
    return np.nan_to_num(mac.real, nan=0.0)


def _NormaliseShapes(Phi):
    """Scale each column so that its largest-magnitude entry is exactly 1 (unit max amplitude)."""
    if Phi.shape[1] == 0:
        return Phi
    idx = np.argmax(np.abs(Phi), axis=0)
    piv = Phi[idx, np.arange(Phi.shape[1])]
    piv = np.where(piv == 0, 1.0, piv)
    return Phi / piv


def _ModalQuantities(lam):
    wn = np.abs(lam)
    wd = lam.imag
    with np.errstate(invalid="ignore", divide="ignore"):
        zeta = np.where(wn > 0, -lam.real / np.where(wn > 0, wn, 1.0), 0.0)
        logdec = _TWO_PI * zeta / np.sqrt(np.maximum(1.0 - zeta ** 2, 1e-300))
    return wn, wd, zeta, logdec


def _ZeroLevel(mats):
    """|lambda| below which an eigenvalue is a rigid-body zero (1e-6 of sqrt(||K|| / ||M||)).

    Free rotors have defective zero eigenvalues that the eigen-solver returns as small complex
    pairs of size ~sqrt(eps) times the frequency scale; they are not modes.
    """
    def Norm(A):
        A = abs(A)
        return float(np.max(np.asarray(A.sum(axis=0)))) if A.shape[0] else 0.0
    k, m = Norm(mats.K), Norm(mats.M)
    return _ZERO_FRACTION * math.sqrt(k / m) if m > 0 and k > 0 else 0.0


def _SelectOscillatory(lam, zero=0.0):
    """Indices of eigenvalues with Im > 0 (not real, not a rigid-body zero), sorted by Im."""
    mag = np.abs(lam)
    osc = (lam.imag > _REAL_TOLERANCE * np.maximum(mag, 1e-300)) & (mag > zero)
    idx = np.nonzero(osc)[0]
    return idx[np.argsort(lam.imag[idx], kind="stable")]


# ---------------------------------------------------------------------------------------------
# single-speed modal analysis (dense reference)
# ---------------------------------------------------------------------------------------------

@dataclass
class ModalResult:
    """Damped complex modes at one speed.

    Attributes:
        speed: spin speed (rad/s).
        eigenvalues: complex lambda (nModes,), Im > 0 only, sorted by damped frequency (1/s).
        naturalFrequencies: |lambda| (rad/s).
        dampedFrequencies: Im lambda (rad/s).
        dampingRatios: -Re lambda / |lambda| (-).
        logDecrements: 2 pi zeta / sqrt(1 - zeta^2) (-).
        whirl: "forward" / "backward" / "mixed" per mode.
        modeShapes: complex displacement shapes (ndof x nModes), unit max amplitude.
        nReal: number of real eigenvalues (overdamped or rigid-body) left out.
    """
    speed: float
    eigenvalues: np.ndarray
    naturalFrequencies: np.ndarray
    dampedFrequencies: np.ndarray
    dampingRatios: np.ndarray
    logDecrements: np.ndarray
    whirl: list
    modeShapes: np.ndarray
    nReal: int = 0

    @property
    def nModes(self):
        """Number of oscillatory modes kept."""
        return len(self.eigenvalues)

    @property
    def naturalFrequenciesHz(self):
        """|lambda| / 2 pi (Hz)."""
        return self.naturalFrequencies / _TWO_PI

    @property
    def dampedFrequenciesHz(self):
        """Im lambda / 2 pi (Hz)."""
        return self.dampedFrequencies / _TWO_PI

    @property
    def speedRpm(self):
        """Speed in rpm."""
        return self.speed * 60.0 / _TWO_PI


def _StateSpaceEig(M, K, D):
    """All eigenvalues and displacement parts of the eigenvectors of the QEP (dense)."""
    n = M.shape[0]
    try:
        cf = sla.cho_factor(M)
        MiK = sla.cho_solve(cf, K)
        MiD = sla.cho_solve(cf, D)
        A = np.zeros((2 * n, 2 * n))
        A[:n, n:] = np.eye(n)
        A[n:, :n] = -MiK
        A[n:, n:] = -MiD
        lam, Z = sla.eig(A, check_finite=False)
    except np.linalg.LinAlgError:
        # M not positive definite (massless coordinates): generalised problem, drop infinities
        A = np.zeros((2 * n, 2 * n))
        B = np.zeros((2 * n, 2 * n))
        A[:n, n:] = np.eye(n)
        A[n:, :n] = -K
        A[n:, n:] = -D
        B[:n, :n] = np.eye(n)
        B[n:, n:] = M
        lam, Z = sla.eig(A, B, check_finite=False)
        ok = np.isfinite(lam)
        lam, Z = lam[ok], Z[:, ok]
    if not np.all(np.isfinite(lam)):
        raise NumericalError("state-space eigen-analysis returned non-finite eigenvalues")
    return lam, Z[:n]


def _BuildModal(speed, lam, Phi, lateralDofs, nModes, tiltDofs=None, zero=0.0):
    idx = _SelectOscillatory(lam, zero)
    nReal = len(lam) - 2 * len(idx)
    if nModes is not None:
        idx = idx[:nModes]
    lam = lam[idx]
    Phi = _NormaliseShapes(Phi[:, idx])
    wn, wd, zeta, logdec = _ModalQuantities(lam)
    whirl = _WhirlLabels(Phi, lateralDofs, tiltDofs=tiltDofs)
    return ModalResult(float(speed), lam, wn, wd, zeta, logdec, whirl, Phi, max(nReal, 0))


def ModalAnalysis(system, speed, nModes=None):
    """Damped complex eigen-analysis at one speed (dense state space, the reference path).

    Args:
        system: a LinearRotorSystem (exurotor/model/base.py).
        speed: spin speed (rad/s), finite.
        nModes: keep the lowest nModes oscillatory modes (int >= 1), or None for all.

    Returns:
        :class:`ModalResult`. Real eigenvalues (overdamped modes, rigid-body zeros) are not in the
        mode list; their number is ``nReal``.

    Example:
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> b = [LinearBearing(axialPosition=-0.2, kxx=1e6, kyy=1e6),
        ...      LinearBearing(axialPosition=0.2, kxx=1e6, kyy=1e6)]
        >>> r = RigidRotorModel(mass=10.0, polarInertia=0.05, diametralInertia=0.025, bearings=b)
        >>> res = ModalAnalysis(r, 0.0)
        >>> round(float(res.naturalFrequencies[0]), 3)  # sqrt(2e6 / 10)
        447.214
    """
    w = "ModalAnalysis"
    n = _CheckSystem(system, w)
    speed = CheckFinite("speed", speed, where=w)
    if nModes is not None:
        nModes = CheckInteger("nModes", nModes, low=1, where=w)
    mats = _GetMatrices(system, speed, n, w).Dense()
    lam, Phi = _StateSpaceEig(mats.M, mats.K, mats.C + speed * mats.G)
    return _BuildModal(speed, lam, Phi, system.lateralDofs, nModes, TiltDofs(system),
                       _ZeroLevel(mats))


# ---------------------------------------------------------------------------------------------
# Campbell diagram
# ---------------------------------------------------------------------------------------------

@dataclass
class CampbellResult:
    """Modal quantities over a speed grid.

    Columns are mode *branches*: with tracking, column j follows one physical mode across the
    speeds (MAC of consecutive shapes); a mode that enters the lowest-nModes set on the way gets
    a new column, so there can be more columns than nModes. Without tracking, column j is the
    j-th lowest damped frequency. Missing entries are NaN (whirl ""); at every speed at most
    nModes columns are filled.

    Attributes:
        speeds: (nSpeeds,) rad/s.
        eigenvalues: (nSpeeds, nModes) complex.
        naturalFrequencies, dampedFrequencies: (nSpeeds, nModes) rad/s.
        dampingRatios, logDecrements: (nSpeeds, nModes).
        whirl: nSpeeds lists of nModes labels.
        modeShapes: (nSpeeds, ndof, nModes) complex, or None if not kept.
        trackingMac: (nSpeeds, nColumns) MAC of each branch with its predecessor (1 at the first
            speed, 0 where a branch starts, NaN where absent or untracked).
        method: "reduced" or "dense".
        info: solver statistics (basis size, enrichments, dense fallbacks, max error estimate, time).
    """
    speeds: np.ndarray
    eigenvalues: np.ndarray
    naturalFrequencies: np.ndarray
    dampedFrequencies: np.ndarray
    dampingRatios: np.ndarray
    logDecrements: np.ndarray
    whirl: list
    modeShapes: np.ndarray = None
    trackingMac: np.ndarray = None
    method: str = "dense"
    info: dict = field(default_factory=dict)

    @property
    def nSpeeds(self):
        return len(self.speeds)

    @property
    def nModes(self):
        """Number of columns (branches)."""
        return self.eigenvalues.shape[1]

    @property
    def speedsRpm(self):
        """Speeds in rpm."""
        return self.speeds * 60.0 / _TWO_PI

    @property
    def naturalFrequenciesHz(self):
        return self.naturalFrequencies / _TWO_PI

    @property
    def dampedFrequenciesHz(self):
        return self.dampedFrequencies / _TWO_PI

    def SortedOrder(self, speedIndex):
        """Column indices at one speed sorted by damped frequency (missing modes left out)."""
        wd = self.dampedFrequencies[speedIndex]
        idx = np.nonzero(np.isfinite(wd))[0]
        return idx[np.argsort(wd[idx], kind="stable")]

    def ToDict(self):
        """Plain-data form for JSON (per speed, modes sorted by damped frequency).

        Layout::

            {"speeds_rpm": [...],
             "naturalFrequencies_Hz": [[...], ...],   # nSpeeds lists
             "dampedFrequencies_Hz": [[...], ...],
             "dampingRatios": [[...], ...],
             "whirl": [["forward"|"backward"|"mixed", ...], ...]}
        """
        out = {"speeds_rpm": [float(v) for v in self.speedsRpm],
               "naturalFrequencies_Hz": [], "dampedFrequencies_Hz": [], "dampingRatios": [],
               "whirl": []}
        for i in range(self.nSpeeds):
            o = self.SortedOrder(i)
            out["naturalFrequencies_Hz"].append([float(v) for v in self.naturalFrequenciesHz[i, o]])
            out["dampedFrequencies_Hz"].append([float(v) for v in self.dampedFrequenciesHz[i, o]])
            out["dampingRatios"].append([float(v) for v in self.dampingRatios[i, o]])
            out["whirl"].append([str(self.whirl[i][j]) for j in o])
        return out


class _ReducedSolver:
    """Modal (Galerkin) reduction with per-mode a-posteriori error control (see module docstring)."""

    def __init__(self, system, speeds, nModes, tolerance, basisSize, maxEnrichments, mats):
        self.system = system
        self.n = system.ndof
        self.nModes = nModes
        self.tolerance = tolerance
        self.maxEnrichments = maxEnrichments
        self.residualRank = 1e-4
        self.separation = 1.25   # lowest left-out mode at least this factor above the highest kept
        self.maxResidual = nModes // 2 + 2
        self.stats = {"basisSize": 0, "enrichments": 0, "denseFallbacks": 0,
                      "maxErrorEstimate": 0.0, "basisRebuilds": 0}
        self._prev = {}
        self._fact = None
        self.zero = _ZeroLevel(mats)
        M = _ToDense(mats.M)
        Ks = _ToDense(mats.K)
        Ks = 0.5 * (Ks + Ks.T)
        try:
            w2, Phi = sla.eigh(Ks, M, check_finite=False)
        except np.linalg.LinAlgError:
            raise _NotReducible("M is not positive definite") from None
        self.allW2 = w2
        self.allPhi = Phi
        nb = basisSize if basisSize is not None else nModes + 4
        self.nb = min(self.n, nb)
        self.V = Phi[:, :self.nb].copy()
        self.Vcorr = np.zeros((self.n, 0))
        self.maxSpeed = float(np.max(np.abs(speeds)))
        self._mats0 = mats
        self.nResidual = self._AddResidualVectors(mats)

    def _AddResidualVectors(self, mats):
        """Static correction of the velocity-proportional loads: span of F [C V, maxSpeed G V].

        The gyroscopic and damping forces of the kept modes excite the left-out modes mostly
        quasi-statically; the static flexibility F = (K + sigma M)^-1 applied to those loads is
        the classic residual-vector enrichment. Only directions outside the basis that carry a
        significant part of that response are kept (rank-revealing SVD in the M inner product).
        """
        M = mats.M
        D = np.hstack([np.asarray(mats.C @ self.V), self.maxSpeed * np.asarray(mats.G @ self.V)])
        if not np.any(D):
            return 0
        sigma = 0.1 * self._TopFrequency2() if self._TopFrequency2() > 0 else 1.0
        Ks = _ToDense(mats.K)
        Ks = 0.5 * (Ks + Ks.T) + sigma * _ToDense(M)
        R = sla.solve(Ks, D, assume_a="sym", check_finite=False)
        V = self.V
        for _ in range(2):
            R = R - V @ (V.T @ np.asarray(M @ R))
        # M-orthonormal basis of the complement part, ordered by significance
        Mr = R.T @ np.asarray(M @ R)
        Mr = 0.5 * (Mr + Mr.T)
        s2, Q = sla.eigh(Mr)
        s2, Q = s2[::-1], Q[:, ::-1]
        keep = s2 > (self.residualRank ** 2) * max(s2[0], 1e-300)
        keep &= np.arange(len(s2)) < self.maxResidual
        if not np.any(keep):
            return 0
        W = R @ (Q[:, keep] / np.sqrt(s2[keep]))
        self.Vcorr = np.zeros((self.n, 0))
        return self._AddCorrections(W, M)

    # --- basis ------------------------------------------------------------------------------
    def _Basis(self):
        return np.hstack([self.V, self.Vcorr]) if self.Vcorr.shape[1] else self.V

    def _TopFrequency2(self):
        return self.allW2[self.nb - 1]

    def _FirstLeftOut2(self):
        """Squared frequency of the lowest undamped mode not in the basis (inf if none)."""
        return self.allW2[self.nb] if self.nb < self.n else np.inf

    def _GrowModal(self, wantedW2):
        """Take more undamped modes until the basis reaches wantedW2 (or all modes)."""
        nb = self.nb
        while nb < self.n and self.allW2[nb - 1] < wantedW2:
            nb = min(self.n, nb + max(4, nb // 4))
        if nb != self.nb:
            self.nb = nb
            self.V = self.allPhi[:, :nb].copy()
            self.Vcorr = np.zeros((self.n, 0))
            self._prev = {}
            self._fact = None
            self.nResidual = self._AddResidualVectors(self._mats0)
            self.stats["basisRebuilds"] += 1

    def _AddCorrections(self, vecs, M):
        """M-orthonormalise new vectors against the basis and append them."""
        B = self._Basis()
        new = []
        for v in vecs.T:
            for _ in range(2):
                v = v - B @ (B.T @ (M @ v))
                for u in new:
                    v = v - u * (u @ (M @ v))
            nrm = math.sqrt(max(float(v @ (M @ v)), 0.0))
            if nrm > 1e-10:
                new.append(v / nrm)
        if new:
            self.Vcorr = np.hstack([self.Vcorr, np.array(new).T])
            self._prev = {}
        return len(new)

    # --- one speed --------------------------------------------------------------------------
    def _Same(self, key, A):
        """True if matrix A equals the one seen under key at the previous speed (reuse)."""
        old = self._prev.get(key)
        if old is None:
            return False
        if sps.issparse(A) != sps.issparse(old) or A.shape != old.shape:
            return False
        if sps.issparse(A):
            if A.format != old.format or A.format not in ("csr", "csc"):
                return A.nnz == old.nnz and (A != old).nnz == 0
            return (np.array_equal(A.indptr, old.indptr) and np.array_equal(A.indices, old.indices)
                    and np.array_equal(A.data, old.data))
        return np.array_equal(A, old)

    def Solve(self, speed, mats):
        M, K, C, G = mats.M, mats.K, mats.C, mats.G
        for attempt in range(self.maxEnrichments + 2):
            out = self._SolveWithBasis(speed, M, K, C, G)
            if out is None:               # basis needed to grow; solve again
                continue
            lam, Phi, est, corr = out
            emax = float(np.max(est)) if len(est) else 0.0
            if emax <= self.tolerance:
                self.stats["maxErrorEstimate"] = max(self.stats["maxErrorEstimate"], emax)
                return lam, Phi
            if attempt >= self.maxEnrichments:
                break
            added = self._AddCorrections(corr, M)
            self.stats["enrichments"] += 1
            if added == 0:
                break
        self.stats["denseFallbacks"] += 1
        d = mats.Dense()
        lam, Phi = _StateSpaceEig(d.M, d.K, d.C + speed * d.G)
        idx = _SelectOscillatory(lam, self.zero)[:self.nModes]
        return lam[idx], Phi[:, idx]

    def _Project(self, key, A, B):
        """B^T A B, reused when A did not change since the previous speed."""
        if self._Same(key, A) and key + "r" in self._prev:
            return self._prev[key + "r"], self._prev[key + "B"], self._prev[key + "T"]
        AB = np.asarray(A @ B)
        ATB = np.asarray(A.T @ B)
        Ar = B.T @ AB
        self._prev[key] = A.copy()
        self._prev[key + "r"] = Ar
        self._prev[key + "B"] = AB
        self._prev[key + "T"] = ATB
        return Ar, AB, ATB

    def _Factor(self, K, M, sigma):
        """LU of K + sigma M (the flexibility standing in for the left-out modes), reused."""
        if self._fact is not None and self._Same("Kf", K) and self._fact[1] == sigma:
            return self._fact[0]
        Ks = K + sigma * M
        if sps.issparse(Ks) and self.n > 400:
            import scipy.sparse.linalg as spla
            lu = spla.splu(sps.csc_matrix(Ks))
            solve = (lambda b, lu=lu: lu.solve(b), lambda b, lu=lu: lu.solve(b, trans="T"))
        else:
            f = sla.lu_factor(_ToDense(Ks), check_finite=False)
            solve = (lambda b, f=f: sla.lu_solve(f, b, check_finite=False),
                     lambda b, f=f: sla.lu_solve(f, b, trans=1, check_finite=False))
        self._prev["Kf"] = K.copy()
        self._fact = (solve, sigma)
        return solve

    def _SolveWithBasis(self, speed, M, K, C, G):
        V = self._Basis()
        N = V.shape[1]
        Mr, MV, MtV = self._Project("M", M, V)
        Kr, KV, KtV = self._Project("K", K, V)
        Cr, CV, CtV = self._Project("C", C, V)
        Gr, GV, GtV = self._Project("G", G, V)
        Dr = Cr + speed * Gr
        try:
            cf = sla.cho_factor(Mr, check_finite=False)
        except np.linalg.LinAlgError:
            raise _NotReducible("projected mass matrix is not positive definite") from None
        A = np.zeros((2 * N, 2 * N))
        A[:N, N:] = np.eye(N)
        A[N:, :] = -sla.cho_solve(cf, np.hstack([Kr, Dr]), check_finite=False)
        lam, Z = sla.eig(A, check_finite=False, overwrite_a=True)
        if not np.all(np.isfinite(lam)):
            raise NumericalError(f"Campbell: reduced eigen-problem at speed {speed:g} rad/s "
                                 f"returned non-finite eigenvalues")
        idx = _SelectOscillatory(lam, self.zero)[:self.nModes]
        lam = lam[idx]
        m = len(idx)
        # the basis must reach well above the highest requested mode (the left-out modes are
        # then represented by the static flexibility F in the error estimate)
        if m:
            wanted = self.separation ** 2 * float(np.max(np.abs(lam))) ** 2
            if self.nb < self.n and self._FirstLeftOut2() < wanted:
                self._GrowModal(wanted)
                return None
        Y = Z[:N, idx]
        # left eigenvectors of A are the rows of Z^-1; their lower half times Mr^-1 is the
        # left vector of the reduced quadratic problem
        E = np.zeros((2 * N, m), dtype=complex)
        E[idx, np.arange(m)] = 1.0
        L2 = sla.lu_solve(sla.lu_factor(Z, check_finite=False), E, trans=1,
                          check_finite=False)[N:].T            # rows l2 of Z^-1 (m, N)
        U = sla.cho_solve(cf, L2.T, check_finite=False).conj()  # columns u with u^H = l2 Mr^-1
        Phi = V @ Y
        lam2 = lam ** 2
        rR = KV @ Y + (CV + speed * GV) @ Y * lam + MV @ Y * lam2
        # Q(lambda)^H psi with psi = V u: K^T V u + conj(lambda) D^T V u + conj(lambda)^2 M V u
        rL = KtV @ U + (CtV + speed * GtV) @ U * lam.conj() + MtV @ U * lam2.conj()
        den = np.einsum("ij,ij->j", U.conj(), (2.0 * Mr) @ Y * lam + Dr @ Y)
        sigma = 0.1 * self._TopFrequency2() if self._TopFrequency2() > 0 else 1.0
        solve, solveT = self._Factor(K, M, sigma)
        zz = solve(np.hstack([rR.real, rR.imag]))
        zR = zz[:, :m] + 1j * zz[:, m:]
        zz = solveT(np.hstack([rL.real, rL.imag]))
        corrL = zz[:, :m] + 1j * zz[:, m:]                  # (K + sigma M)^-H rL (real factor)
        a = np.einsum("ij,ij->j", rL.conj(), zR)
        with np.errstate(invalid="ignore", divide="ignore"):
            est = np.abs(a) / (np.abs(den) * np.maximum(np.abs(lam), 1e-300))
        # F = (K + sigma M)^-1 underestimates Q(lambda)^-1 on a left-out mode of frequency wc by
        # (wc^2 + sigma) / (wc^2 - |lambda|^2); bound that factor with the lowest left-out mode
        wc2 = self._FirstLeftOut2()
        if np.isfinite(wc2):
            est = est * (wc2 + sigma) / np.maximum(wc2 - np.abs(lam) ** 2, 1e-300 * wc2)
        est = np.where(np.isfinite(est), est, np.inf)
        bad = est > self.tolerance
        # correction vectors (right and left) of the modes that failed the check
        corr = np.hstack([zR.real[:, bad], zR.imag[:, bad], corrL.real[:, bad], corrL.imag[:, bad]])
        self.stats["basisSize"] = max(self.stats["basisSize"], N)
        return lam, Phi, est, corr


class _NotReducible(Exception):
    pass


def _Track(lams, shapes):
    """Order the modes of each speed into branches (columns) that follow one mode each.

    Consecutive speeds are matched by an assignment maximising the MAC of the mode shapes, with
    the damped-frequency difference as a tie-break (degenerate pairs at zero speed). A mode with
    no partner (it entered the lowest-nModes set, or became oscillatory) starts a new column; a
    branch that leaves the set ends (-1 from there on).

    Returns:
        order: per speed, an int array (one entry per column, -1 where absent) into that
            speed's modes; macs: per speed, the MAC of each column with its predecessor.
    """
    from scipy.optimize import linear_sum_assignment
    order = [np.arange(len(lams[0]))]
    macs = [np.ones(len(lams[0]))]
    for i in range(1, len(lams)):
        prev = order[-1]
        live = np.nonzero(prev >= 0)[0]
        lb = lams[i]
        newIdx = -np.ones(len(prev), dtype=int)
        newMac = np.full(len(prev), np.nan)
        used = np.zeros(len(lb), dtype=bool)
        if len(live) and len(lb):
            Pa = shapes[i - 1][:, prev[live]]
            la = lams[i - 1][prev[live]]
            mac = ModalAssuranceCriterion(Pa, shapes[i])
            df = np.abs(la.imag[:, None] - lb.imag[None, :]) / np.maximum(np.abs(la)[:, None], 1e-300)
            r, c = linear_sum_assignment((1.0 - mac) + 0.5 * np.minimum(df, 1.0))
            newIdx[live[r]] = c
            newMac[live[r]] = mac[r, c]
            used[c] = True
        fresh = np.nonzero(~used)[0]
        if len(fresh):
            newIdx = np.concatenate([newIdx, fresh])
            newMac = np.concatenate([newMac, np.zeros(len(fresh))])
            for k in range(len(order)):          # earlier speeds: the new columns are absent
                order[k] = np.concatenate([order[k], -np.ones(len(fresh), dtype=int)])
                macs[k] = np.concatenate([macs[k], np.full(len(fresh), np.nan)])
        order.append(newIdx)
        macs.append(newMac)
    return order, macs


def Campbell(system, speeds, nModes=12, method="reduced", track=True, tolerance=1e-5,
             basisSize=None, maxEnrichments=3, keepShapes=True, speedDependent=None):
    """Campbell diagram: damped modes at each speed of a grid, optionally tracked by MAC.

    Args:
        system: a LinearRotorSystem.
        speeds: spin speeds (rad/s), finite, at least one.
        nModes: lowest oscillatory modes kept per speed (int >= 1).
        method: "reduced" (modal basis with per-mode error control, fast) or "dense" (reference).
        track: order columns so that each follows one mode (MAC of consecutive mode shapes,
            frequency as tie-break); else column j is the j-th lowest at each speed.
        tolerance: largest accepted estimated relative eigenvalue error of the reduced path.
        basisSize: starting number of undamped modes in the basis (default 2*nModes + 8); the
            basis grows by itself when needed.
        maxEnrichments: enrichment rounds per speed before the dense fallback.
        keepShapes: keep the mode shapes (nSpeeds x ndof x nModes) in the result.
        speedDependent: False if ``system.Matrices`` does not depend on the speed (called once);
            default: ``system.isSpeedDependent`` if the system has it, else True.

    Returns:
        :class:`CampbellResult`; ``info`` holds solver statistics.

    Example:
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> b = [LinearBearing(axialPosition=-0.2, kxx=1e6, kyy=1e6),
        ...      LinearBearing(axialPosition=0.2, kxx=1e6, kyy=1e6)]
        >>> r = RigidRotorModel(mass=10.0, polarInertia=0.05, diametralInertia=0.025, bearings=b)
        >>> cr = Campbell(r, [0.0, 500.0], nModes=4, method="dense")
        >>> cr.dampedFrequencies.shape
        (2, 4)
    """
    w = "Campbell"
    n = _CheckSystem(system, w)
    try:
        speeds = np.array([CheckFinite(f"speeds[{i}]", s, where=w) for i, s in
                           enumerate(np.atleast_1d(np.asarray(speeds, dtype=object)))], dtype=float)
    except TypeError:
        raise InputError(f"{w}: speeds = {speeds!r}: must be a sequence of speeds (rad/s)") from None
    if speeds.size == 0:
        raise InputError(f"{w}: speeds is empty: give at least one speed (rad/s)")
    nModes = CheckInteger("nModes", nModes, low=1, where=w)
    method = CheckChoice("method", method, ("reduced", "dense"), where=w)
    tolerance = CheckPositive("tolerance", tolerance, where=w)
    if basisSize is not None:
        basisSize = CheckInteger("basisSize", basisSize, low=1, where=w)
    maxEnrichments = CheckInteger("maxEnrichments", maxEnrichments, low=0, where=w)
    if speedDependent is None:
        speedDependent = bool(getattr(system, "isSpeedDependent", True))

    t0 = time.perf_counter()
    lams, shapes = [], []
    info = {"method": method, "tolerance": tolerance}
    solver = None
    mats = None
    if method == "reduced":
        mats = _GetMatrices(system, speeds[0], n, w)
        try:
            solver = _ReducedSolver(system, speeds, nModes, tolerance, basisSize, maxEnrichments,
                                    mats)
        except _NotReducible as e:
            warnings.warn(f"Campbell: reduced method not applicable ({e}); using dense", stacklevel=2)
            method = "dense"
    split = (speedDependent and callable(getattr(system, "ConstantMatrices", None))
             and callable(getattr(system, "BearingMatrices", None)))
    const = None
    zero = None
    for i, s in enumerate(speeds):
        if mats is None or (speedDependent and i > 0):
            if split and i > 0:
                # RotorModel-style split: constant part once, only the bearings per speed
                if const is None:
                    const = system.ConstantMatrices()
                Kb, Cb = system.BearingMatrices(s)
                mats = SystemMatrices(const.M, const.K + Kb, const.C + Cb, const.G)
            else:
                mats = _GetMatrices(system, s, n, w)
        if zero is None:
            zero = _ZeroLevel(mats)
        if solver is not None:
            try:
                lam, Phi = solver.Solve(s, mats)
            except _NotReducible as e:
                warnings.warn(f"Campbell: reduced method failed at {s:g} rad/s ({e}); dense",
                              stacklevel=2)
                solver = None
        if solver is None:
            d = mats.Dense()
            lamAll, PhiAll = _StateSpaceEig(d.M, d.K, d.C + s * d.G)
            idx = _SelectOscillatory(lamAll, zero)[:nModes]
            lam, Phi = lamAll[idx], PhiAll[:, idx]
        lams.append(lam)
        shapes.append(_NormaliseShapes(Phi))
    if solver is not None:
        info.update(solver.stats)
    if track and len(speeds) > 1:
        order, macs = _Track(lams, shapes)
    else:
        nMax = max(len(l) for l in lams)
        order = [np.concatenate([np.arange(len(l)), -np.ones(nMax - len(l), dtype=int)]) for l in lams]
        macs = [np.full(nMax, np.nan) for _ in lams]
    nCols = max(len(order[0]), 1)
    nS = len(speeds)
    E = np.full((nS, nCols), np.nan + 1j * np.nan)
    S = np.full((nS, n, nCols), np.nan + 1j * np.nan) if keepShapes else None
    W = [[""] * nCols for _ in range(nS)]
    TM = np.full((nS, nCols), np.nan)
    ld = system.lateralDofs
    td = TiltDofs(system)
    for i in range(nS):
        labels = _WhirlLabels(shapes[i], ld, tiltDofs=td)
        for col, j in enumerate(order[i]):
            if j < 0:
                continue
            E[i, col] = lams[i][j]
            W[i][col] = labels[j]
            TM[i, col] = macs[i][col]
            if keepShapes:
                S[i, :, col] = shapes[i][:, j]
    wn, wd, zeta, logdec = _ModalQuantities(E)
    info["time_s"] = time.perf_counter() - t0
    return CampbellResult(speeds, E, wn, wd, zeta, logdec, W, S, TM, method, info)


# ---------------------------------------------------------------------------------------------
# critical speeds
# ---------------------------------------------------------------------------------------------

def CriticalSpeeds(campbellResult, harmonic=1.0, system=None, refine=False, tolerance=1e-10,
                   maxIterations=30):
    """Speeds where a tracked damped-frequency curve crosses ``harmonic * speed``.

    Between grid points the crossing is found by linear interpolation of
    ``g(speed) = dampedFrequency(speed) - harmonic*speed``. With ``refine=True`` and a
    ``system``, each crossing is refined by a secant iteration on the dense modal analysis,
    following the mode of largest MAC with the branch shape.

    Args:
        campbellResult: a :class:`CampbellResult` (ideally tracked).
        harmonic: excitation order (> 0), 1 for synchronous (unbalance) excitation.
        system: the LinearRotorSystem, needed for ``refine``.
        refine: refine each crossing (secant iteration, relative ``tolerance``).

    Returns:
        list of dicts ``{"speed" (rad/s), "rpm", "frequencyHz", "mode" (column index),
        "whirl"}``, sorted by speed.

    Example:
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> b = [LinearBearing(axialPosition=-0.2, kxx=1e6, kyy=1e6),
        ...      LinearBearing(axialPosition=0.2, kxx=1e6, kyy=1e6)]
        >>> r = RigidRotorModel(mass=10.0, polarInertia=0.0, diametralInertia=0.025, bearings=b)
        >>> cr = Campbell(r, np.linspace(0, 1000, 11), nModes=4)
        >>> round(CriticalSpeeds(cr)[0]["speed"], 3)  # sqrt(2e6/10)
        447.214
    """
    w = "CriticalSpeeds"
    if not isinstance(campbellResult, CampbellResult):
        raise InputError(f"{w}: campbellResult = {type(campbellResult).__name__}: "
                         f"must be a CampbellResult")
    harmonic = CheckPositive("harmonic", harmonic, where=w)
    if refine and system is None:
        raise InputError(f"{w}: refine = True needs system (the LinearRotorSystem), got None")
    s = campbellResult.speeds
    wd = campbellResult.dampedFrequencies
    out = []
    for j in range(wd.shape[1]):
        g = wd[:, j] - harmonic * s
        for i in range(len(s) - 1):
            g0, g1 = g[i], g[i + 1]
            if not (np.isfinite(g0) and np.isfinite(g1)):
                continue
            if g0 == 0.0 or (g0 > 0) != (g1 > 0):
                if g0 == g1:
                    continue
                if g1 == 0.0 and i + 1 < len(s) - 1:
                    continue            # counted at the next interval as its g0 == 0
                sc = s[i] - g0 * (s[i + 1] - s[i]) / (g1 - g0)
                near = i if abs(sc - s[i]) <= abs(sc - s[i + 1]) else i + 1
                whirl = campbellResult.whirl[near][j]
                if refine:
                    shape = (campbellResult.modeShapes[near, :, j]
                             if campbellResult.modeShapes is not None else None)
                    sc, whirl = _RefineCrossing(system, harmonic, s[i], s[i + 1], sc, shape,
                                                wd[near, j], tolerance, maxIterations)
                out.append({"speed": float(sc), "rpm": float(sc * 60.0 / _TWO_PI),
                            "frequencyHz": float(harmonic * sc / _TWO_PI), "mode": int(j),
                            "whirl": whirl})
    out.sort(key=lambda d: d["speed"])
    return out


def _RefineCrossing(system, harmonic, sa, sb, s0, shape, wd0, tol, maxIt):
    """Secant iteration on g(s) = wd(s) - harmonic*s for the mode matching ``shape``."""
    def G(s):
        res = ModalAnalysis(system, s)
        if res.nModes == 0:
            raise NumericalError(f"CriticalSpeeds: no oscillatory mode at {s:g} rad/s")
        if shape is not None:
            j = int(np.argmax(ModalAssuranceCriterion(shape, res.modeShapes)[0]))
        else:
            j = int(np.argmin(np.abs(res.dampedFrequencies - wd0)))
        return res.dampedFrequencies[j] - harmonic * s, res.whirl[j]

    x0, x1 = sa, sb
    g0, _ = G(x0)
    g1, wh = G(x1)
    for _ in range(maxIt):
        if g1 == g0:
            break
        x2 = x1 - g1 * (x1 - x0) / (g1 - g0)
        x0, g0 = x1, g1
        x1 = x2
        g1, wh = G(x1)
        if abs(x1 - x0) <= tol * max(abs(x1), 1.0):
            return x1, wh
    raise NumericalError(f"CriticalSpeeds: refinement near {s0:g} rad/s did not converge")
