"""Campbell diagram of a linear rotor: damped modes over a speed grid, tracked by MAC.

Two solvers: ``dense`` (:func:`exurotor.analysis.statespace.DampedEigenvalues` at every speed,
the reference) and ``reduced`` (a modal Galerkin basis with per-mode a-posteriori error control
that enriches itself or falls back to the full model, :mod:`exurotor.analysis.reducedbasis`).
On large models the reduced solver's basis and fallback are sparse (cost linear in the model
size); the dense reference is refused up front where it would not fit in memory
(:mod:`exurotor.model.size`). Mode
branches are followed from speed to speed by an assignment on the MAC of consecutive shapes.
Critical speeds from the diagram: :mod:`exurotor.analysis.criticalspeeds`.
"""

import time
import warnings
from dataclasses import dataclass, field

import numpy as np

from ..checks import CheckChoice, CheckInteger, CheckPositive
from ..model.size import CheckModelSize
from ..progress import Progress
from ..units import TWO_PI
from .modalanalysis import ModalAssuranceCriterion, FrequenciesInHz, ModalQuantities, NormaliseShapes
from .reducedbasis import NotReducible, ReducedSolver
from .speedgrid import CheckShapes, CheckSpeeds, CheckSystem, MatrixFeed
from .sparseeigen import DENSE_MODAL_MAX_DOF, FullDampedModes
from .statespace import SelectOscillatory, ZeroLevel
from .resultio import LosslessResult
from .whirl import TiltDofs, WhirlLabels

__all__ = ["CampbellResult", "Campbell"]

#: seconds before a progress bar appears (short analyses stay silent)
_PROGRESS_DELAY = 2.0


@dataclass
class CampbellResult(FrequenciesInHz, LosslessResult):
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
        method: "reduced", "dense" or "sparse" (full-model Arnoldi at every speed, where the
            reduced method did not apply to a large model).
        info: solver statistics (basis size, enrichments, full-model fallbacks, max error
            estimate, time).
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
        """Number of speeds of the grid."""
        return len(self.speeds)

    @property
    def nModes(self):
        """Number of columns (branches)."""
        return self.eigenvalues.shape[1]

    @property
    def speedsRpm(self):
        """Speeds in rpm."""
        return self.speeds * 60.0 / TWO_PI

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
             "logDecrements": [[...], ...],
             "whirl": [["forward"|"backward"|"mixed", ...], ...]}
        """
        out = {"speeds_rpm": [float(v) for v in self.speedsRpm],
               "naturalFrequencies_Hz": [], "dampedFrequencies_Hz": [], "dampingRatios": [],
               "logDecrements": [], "whirl": []}
        for i in range(self.nSpeeds):
            o = self.SortedOrder(i)
            out["naturalFrequencies_Hz"].append([float(v) for v in self.naturalFrequenciesHz[i, o]])
            out["dampedFrequencies_Hz"].append([float(v) for v in self.dampedFrequenciesHz[i, o]])
            out["dampingRatios"].append([float(v) for v in self.dampingRatios[i, o]])
            out["logDecrements"].append([float(v) for v in self.logDecrements[i, o]])
            out["whirl"].append([str(self.whirl[i][j]) for j in o])
        return out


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


def _FullName(n):
    """What the full-model solver of ``FullDampedModes(method="auto")`` is at this size."""
    return "dense" if n <= DENSE_MODAL_MAX_DOF else "sparse"


def Campbell(system, speeds, nModes=12, method="reduced", track=True, tolerance=1e-5,
             basisSize=None, maxEnrichments=3, keepShapes=True, speedDependent=None):
    """Campbell diagram: damped modes at each speed of a grid, optionally tracked by MAC.

    Args:
        system: a LinearRotorSystem.
        speeds: spin speeds (rad/s), finite, at least one.
        nModes: lowest oscillatory modes kept per speed (int >= 1).
        method: "reduced" (modal basis with per-mode error control, fast; sparse on large models)
            or "dense" (state-space reference; up to DENSE_MODAL_MAX_DOF coordinates it is also
            what the reduced method falls back to).
        track: order columns so that each follows one mode (MAC of consecutive mode shapes,
            frequency as tie-break); else column j is the j-th lowest at each speed.
        tolerance: largest accepted estimated relative eigenvalue error of the reduced path.
        basisSize: starting number of undamped modes in the basis (default nModes + 4); the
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
    n = CheckSystem(system, w)
    speeds = CheckSpeeds(speeds, w)
    nModes = CheckInteger("nModes", nModes, low=1, where=w)
    method = CheckChoice("method", method, ("reduced", "dense"), where=w)
    tolerance = CheckPositive("tolerance", tolerance, where=w)
    if basisSize is not None:
        basisSize = CheckInteger("basisSize", basisSize, low=1, where=w)
    maxEnrichments = CheckInteger("maxEnrichments", maxEnrichments, low=0, where=w)
    if speedDependent is None:
        speedDependent = bool(getattr(system, "isSpeedDependent", True))

    CheckModelSize(n, "campbell", where=w, nModes=nModes, nSpeeds=len(speeds),
                   dense=method == "dense" and n > DENSE_MODAL_MAX_DOF, keepShapes=keepShapes)
    t0 = time.perf_counter()
    lams, shapes = [], []
    info = {"method": method, "tolerance": tolerance}
    feed = MatrixFeed(system, speedDependent, speeds[0])
    CheckShapes(feed.first, speeds[0], n, w)
    solver = None
    fullMethod = "dense" if method == "dense" else "auto"
    if method == "reduced":
        try:
            solver = ReducedSolver(system, speeds, nModes, tolerance, basisSize, maxEnrichments,
                                    feed.first)
        except NotReducible as e:
            method = _FullName(n)
            warnings.warn(f"Campbell: reduced method not applicable ({e}); using {method}", stacklevel=2)
    zero = None
    # the bar appears only if the diagram takes more than a few seconds
    bar = Progress(total=len(speeds), desc="Campbell: speeds", delay=_PROGRESS_DELAY)
    for i, s in enumerate(speeds):
        mats = feed.first if i == 0 else CheckShapes(feed.At(s), s, n, w)
        if zero is None:
            zero = ZeroLevel(mats)
        if solver is not None:
            try:
                lam, Phi = solver.Solve(s, mats)
            except NotReducible as e:
                method = _FullName(n)
                warnings.warn(f"Campbell: reduced method failed at {s:g} rad/s ({e}); {method}",
                              stacklevel=2)
                solver = None
        if solver is None:
            # the dense reference where asked for; otherwise dense or sparse by size
            lamAll, PhiAll = FullDampedModes(mats, s, nModes, zero, w, method=fullMethod)
            idx = SelectOscillatory(lamAll, zero)[:nModes]
            lam, Phi = lamAll[idx], PhiAll[:, idx]
        lams.append(lam)
        shapes.append(NormaliseShapes(Phi))
        bar.update(1)
    bar.close()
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
        labels = WhirlLabels(shapes[i], ld, tiltDofs=td)
        for col, j in enumerate(order[i]):
            if j < 0:
                continue
            E[i, col] = lams[i][j]
            W[i][col] = labels[j]
            TM[i, col] = macs[i][col]
            if keepShapes:
                S[i, :, col] = shapes[i][:, j]
    wn, wd, zeta, logdec = ModalQuantities(E)
    info["time_s"] = time.perf_counter() - t0
    return CampbellResult(speeds, E, wn, wd, zeta, logdec, W, S, TM, method, info)
