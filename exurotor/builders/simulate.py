"""Headless time integration of an assembled mbs, with NaN checks, and steady-state amplitudes.

:func:`SimulateTime` wraps ``mbs.SolveDynamic`` with settings for scripted use: no solution file,
sensors sampled every step (or every ``sampleTime``), no console output, a tqdm progress bar for
long runs, and a check of the final state and of all sensor data: NaN/inf raises
:class:`~exurotor.errors.NumericalError` that names the solver and step size, with the stable
step of explicit solvers estimated from the fastest mode.

:func:`SteadyStateAmplitude` and :func:`HarmonicComponent` evaluate sensor signals; both resample
irregular (adaptive-step) samples onto a uniform grid first, because sensors are written at solver
steps without interpolation.
"""

import math
import time as _time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import exudyn as exu

from ..checks import CheckChoice, CheckFinite, CheckPositive
from ..errors import ConvergenceError, InputError, NumericalError
from ..progress import ProgressEnabled

__all__ = ["TimeResult", "SimulateTime", "SteadyStateAmplitude", "HarmonicComponent",
           "SOLVERS", "EXPLICIT_SOLVERS", "CoarseSamplingWarning", "WarnCoarseSampling",
           "MIN_SAMPLES_PER_PERIOD"]

#: fewer samples than this per period of the spin (or of the analysed harmonic) warn
MIN_SAMPLES_PER_PERIOD = 10


class CoarseSamplingWarning(UserWarning):
    """Sensor samples are too far apart for the spin frequency: amplitudes and phases are unreliable."""


def WarnCoarseSampling(t, frequency, where):
    """Warn (CoarseSamplingWarning) if the largest sample spacing of ``t`` exceeds
    1/MIN_SAMPLES_PER_PERIOD of the period 2 pi/``frequency`` (frequency in rad/s; 0 or None: no check).

    Returns:
        True if it warned.

    Example:
        >>> import warnings, numpy as np
        >>> with warnings.catch_warnings(record=True) as caught:
        ...     warnings.simplefilter("always")
        ...     WarnCoarseSampling(np.arange(0.0, 1.0, 0.01), 2 * np.pi * 100.0, "example")
        True
    """
    if not frequency or not math.isfinite(frequency):
        return False
    t = np.asarray(t, dtype=float).ravel()
    if t.size < 2:
        return False
    dt = float(np.max(np.diff(t)))
    period = 2.0 * math.pi / abs(float(frequency))
    if dt * MIN_SAMPLES_PER_PERIOD > period:
        import warnings
        warnings.warn(f"{where}: the sensor samples are {dt:.3g} s apart, {period / dt:.3g} per period of "
                      f"{period:.3g} s ({abs(frequency) / (2 * math.pi):.4g} Hz): fewer than "
                      f"{MIN_SAMPLES_PER_PERIOD}; the amplitude and phase are unreliable. Sample every step "
                      "(SimulateTime does; with your own SimulationSettings set "
                      "solution.sensors.writePeriod) or give a smaller sampleTime",
                      CoarseSamplingWarning, stacklevel=3)
        return True
    return False

SOLVERS = {
    "GeneralizedAlpha": exu.DynamicSolverType.GeneralizedAlpha,
    "TrapezoidalIndex2": exu.DynamicSolverType.TrapezoidalIndex2,
    "ExplicitEuler": exu.DynamicSolverType.ExplicitEuler,
    "ExplicitMidpoint": exu.DynamicSolverType.ExplicitMidpoint,
    "RK33": exu.DynamicSolverType.RK33,
    "RK44": exu.DynamicSolverType.RK44,
    "RK67": exu.DynamicSolverType.RK67,
    "ODE23": exu.DynamicSolverType.ODE23,
    "DOPRI5": exu.DynamicSolverType.DOPRI5,
    "DVERK6": exu.DynamicSolverType.DVERK6,
    "VelocityVerlet": exu.DynamicSolverType.VelocityVerlet,
}
EXPLICIT_SOLVERS = ("ExplicitEuler", "ExplicitMidpoint", "RK33", "RK44", "RK67", "ODE23", "DOPRI5",
                    "DVERK6", "VelocityVerlet")
ADAPTIVE_SOLVERS = ("ODE23", "DOPRI5", "DVERK6")
#: |h*lambda| limit on the imaginary axis (undamped oscillation), approximately
_STABILITY_LIMIT = {"ExplicitEuler": 0.0, "ExplicitMidpoint": 0.0, "RK33": 1.73, "RK44": 2.83,
                    "RK67": 3.0, "ODE23": 1.73, "DOPRI5": 3.3, "DVERK6": 3.0, "VelocityVerlet": 2.0}


@dataclass
class TimeResult:
    """Outcome of :func:`SimulateTime`.

    Attributes:
        time: sample times (s) of the sensors (from the first stored sensor; empty without sensors).
        wallTime: wall-clock time of the solve (s).
        endTime: simulated time (s).
        solver: solver name.
        stepSize: (maximum) step size (s).
        numberOfSteps: steps taken (accepted steps for adaptive solvers).
    """
    mbs: Any = field(repr=False)
    time: np.ndarray
    wallTime: float
    endTime: float
    solver: str
    stepSize: float
    numberOfSteps: int

    def Sensor(self, sensor):
        """Stored data of ``sensor`` as array, rows [t, values...]."""
        return self.mbs.GetSensorStoredData(sensor)

    @property
    def wallTimePerSimulatedSecond(self):
        """Wall time per simulated second (s/s)."""
        return self.wallTime / self.endTime if self.endTime > 0 else math.nan


def _FastestMode(mbs):
    """omega_max (rad/s) of the linearised mbs, or None if it cannot be computed."""
    try:
        vals = mbs.ComputeODE2Eigenvalues(computeComplexEigenvalues=True, useAbsoluteValues=False)[0]
        vals = np.asarray(vals)
        return float(np.max(np.abs(vals[np.isfinite(vals)])))
    except Exception:  # the hint is best effort; the NumericalError is raised anyway
        return None


def _StateFinite(mbs):
    try:
        state = np.concatenate([np.asarray(mbs.systemData.GetODE2Coordinates(), dtype=float),
                                np.asarray(mbs.systemData.GetODE2Coordinates_t(), dtype=float)])
    except Exception:
        return True
    return bool(np.all(np.isfinite(state)))


def _StepHint(mbs, solver):
    if solver not in EXPLICIT_SOLVERS:
        return ""
    wmax = _FastestMode(mbs)
    lim = _STABILITY_LIMIT.get(solver, 2.8)
    if wmax and lim > 0:
        return (f"; the fastest mode has |lambda| = {wmax:.4g} rad/s, so {solver} needs "
                f"h < {lim / wmax:.3g} s; use a smaller step or GeneralizedAlpha")
    return "; an explicit solver needs h < ~2.8/omega_max; use a smaller step or GeneralizedAlpha"


def SimulateTime(mbs, endTime, stepSize=None, solver="RK44", tolerance=1e-8, sampleTime=None,
                 progress=None, spectralRadius=0.9, linearSolver="EigenSparse",
                 modifiedNewton=True, newtonTolerance=1e-10, settings=None):
    """Integrate the assembled ``mbs`` from its initial state to ``endTime``.

    Args:
        mbs: an assembled MainSystem (``mbs.Assemble()`` done).
        endTime: simulated time (s), > 0.
        stepSize: fixed step (s); for adaptive solvers the maximum step. Default endTime/1000.
        solver: one of :data:`SOLVERS` ('RK44', 'DOPRI5', 'GeneralizedAlpha', ...).
        tolerance: absolute and relative tolerance of the adaptive solvers (ODE23, DOPRI5, DVERK6).
        sampleTime: sensor write period (s); default every step (adaptive: every accepted step).
        progress: show a tqdm bar (default: for runs of more than 20,000 steps, unless
            EXUROTOR_NO_PROGRESS is set). Uses the post-step user function slot (chained).
        spectralRadius: generalized-alpha numerical damping rho_inf in [0, 1].
        linearSolver: 'EigenSparse' (for sparse MatrixContainers) or 'EXUdense' (implicit solvers).
        modifiedNewton: use modified Newton (Jacobian kept while it converges) in implicit solvers.
        newtonTolerance: relative Newton tolerance of implicit solvers.
        settings: an ``exu.SimulationSettings`` to start from (its time and output fields are set).

    Returns:
        TimeResult.

    Raises:
        NumericalError: NaN/inf in the final state or in a sensor.
        ConvergenceError: the solver stopped (e.g. Newton failure).

    Example:
        >>> import exudyn as exu
        >>> from exudyn.itemInterface import NodePoint, MassPoint, MarkerNodeCoordinate, SensorNode
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> n = mbs.AddNode(NodePoint(referenceCoordinates=[0, 0, 0], initialVelocities=[1, 0, 0]))
        >>> o = mbs.AddObject(MassPoint(nodeNumber=n, mass=1.0))
        >>> s = mbs.AddSensor(SensorNode(nodeNumber=n, storeInternal=True, writeToFile=False,
        ...                   outputVariableType=exu.OutputVariableType.Position))
        >>> mbs.Assemble()
        >>> r = SimulateTime(mbs, 1.0, stepSize=0.01, progress=False)
        >>> round(float(r.Sensor(s)[-1, 1]), 6)
        1.0
    """
    w = "SimulateTime"
    from .controls import CheckPreStep
    from .drive import CheckSpinLoads
    endTime = CheckPositive("endTime", endTime, where=w)
    solver = CheckChoice("solver", solver, SOLVERS, where=w)
    adaptive = solver in ADAPTIVE_SOLVERS
    h = endTime / 1000.0 if stepSize is None else CheckPositive("stepSize", stepSize, where=w)
    if h > endTime:
        raise InputError(f"{w}: stepSize = {h!r}: must be <= endTime = {endTime!r}")
    tol = CheckPositive("tolerance", tolerance, where=w)
    rho = CheckFinite("spectralRadius", spectralRadius, where=w)
    if not 0.0 <= rho <= 1.0:
        raise InputError(f"{w}: spectralRadius = {spectralRadius!r}: allowed range [0, 1]")
    linearSolver = CheckChoice("linearSolver", linearSolver, ("EigenSparse", "EXUdense", "EigenDense"), where=w)
    if sampleTime is not None:
        sampleTime = CheckPositive("sampleTime", sampleTime, where=w)
    nSteps = max(1, int(round(endTime / h)))
    CheckSpinLoads(mbs)
    CheckPreStep(mbs)

    s = settings if settings is not None else exu.SimulationSettings()
    ti = s.timeIntegration
    ti.endTime = endTime
    ti.numberOfSteps = nSteps
    ti.verboseMode = 0
    ti.automaticStepSize = adaptive
    if adaptive:
        ti.absoluteTolerance = tol
        ti.relativeTolerance = tol
        ti.initialStepSize = min(h, endTime * 1e-4)
    ti.generalizedAlpha.spectralRadius = rho
    ti.newton.useModifiedNewton = bool(modifiedNewton)
    ti.newton.relativeTolerance = CheckPositive("newtonTolerance", newtonTolerance, where=w)
    s.linearSolver.solverType = getattr(exu.LinearSolverType, linearSolver)
    s.solution.file.write = False
    s.solution.sensors.writePeriod = sampleTime if sampleTime is not None else (0.0 if adaptive else h * 0.5)
    s.show.statistics = False
    s.show.computationTime = False

    show = (nSteps > 20000 and ProgressEnabled()) if progress is None else bool(progress)
    previous = mbs.GetPostStepUserFunction()
    # 1.13 returns {'function': f, 'type': 'Python'} (0 when none is set)
    previous = previous.get("function") if isinstance(previous, dict) else previous
    previous = previous if callable(previous) else None
    bar = None
    if show:
        from ..progress import Progress
        bar = Progress(total=1000, desc=f"{solver} to {endTime:g} s")
        shown = [0]

        def UFprogress(mbs, t):
            k = int(1000 * t / endTime)
            if k > shown[0]:
                bar.update(k - shown[0])
                shown[0] = k
            return previous(mbs, t) if previous is not None else True
        mbs.SetPostStepUserFunction(UFprogress)

    t0 = _time.perf_counter()
    try:
        ok = mbs.SolveDynamic(s, solverType=SOLVERS[solver])
    except Exception as err:  # Exudyn raises its own error types on solver failure
        msg = f"{w}: solver {solver} (step {h:g} s) stopped: {err}"
        if not _StateFinite(mbs) or (solver in EXPLICIT_SOLVERS and "singular" in str(err)):
            # a diverged explicit run ends as NaN state or as a 'singular mass matrix' of NaN angles
            raise NumericalError(msg + _StepHint(mbs, solver)) from err
        raise ConvergenceError(msg) from err
    finally:
        wall = _time.perf_counter() - t0
        if bar is not None:
            bar.close()
            mbs.SetPostStepUserFunction(previous if previous is not None else 0)
    try:
        steps = int(mbs.sys["dynamicSolver"].it.currentStepIndex)
    except Exception:
        steps = nSteps

    finite = _StateFinite(mbs)
    sensors = list(range(mbs.systemData.NumberOfSensors()))
    timeArray = np.zeros(0)
    for k in sensors:
        try:
            data = mbs.GetSensorStoredData(k)
        except Exception:  # sensor without internal storage
            continue
        data = np.asarray(data)
        if timeArray.size == 0 and data.ndim == 2:
            timeArray = data[:, 0].copy()
        if not np.all(np.isfinite(data)):
            finite = False
    if not finite or not ok:
        msg = (f"{w}: solver {solver} with step {h:g} s produced NaN/inf" if not finite
               else f"{w}: solver {solver} with step {h:g} s did not finish")
        msg += _StepHint(mbs, solver)
        if not finite:
            raise NumericalError(msg)
        raise ConvergenceError(msg)
    return TimeResult(mbs=mbs, time=timeArray, wallTime=wall, endTime=endTime, solver=solver,
                      stepSize=h, numberOfSteps=steps)


def _Window(t, x, window, where):
    t = np.asarray(t, dtype=float).ravel()
    x = np.asarray(x, dtype=float).ravel()
    if t.shape != x.shape or t.size < 4:
        raise InputError(f"{where}: t and x must have the same length >= 4 (got {t.size}, {x.size})")
    if not np.all(np.isfinite(x)):
        raise NumericalError(f"{where}: the signal contains NaN/inf")
    if window is None:
        t0, t1 = t[0] + 0.5 * (t[-1] - t[0]), t[-1]
    elif np.ndim(window) == 0:
        t1 = t[-1]
        t0 = t1 - CheckPositive("window", window, where=where)
    else:
        t0, t1 = (float(v) for v in window)
    if not (t[0] - 1e-12 <= t0 < t1 <= t[-1] + 1e-12):
        raise InputError(f"{where}: window = {window!r}: must lie inside [{t[0]:g}, {t[-1]:g}] s")
    # uniform resampling: adaptive solvers write sensors at irregular steps. A cubic spline keeps
    # the resampling error O(h^4) (linear interpolation damps the amplitude by ~(w h)^2/8).
    from scipy.interpolate import CubicSpline
    keep = np.concatenate([[True], np.diff(t) > 0.0])
    t, x = t[keep], x[keep]
    nIn = int(np.count_nonzero((t >= t0) & (t <= t1)))
    nu = max(4 * nIn, 2000)
    tu = np.linspace(t0, t1, nu)
    return tu, CubicSpline(t, x)(tu)


def _CheckSampling(t, x, window, frequency, where):
    """WarnCoarseSampling over the window's raw samples; without a frequency, the signal's own one
    from its mean crossings (two per period)."""
    t = np.asarray(t, dtype=float).ravel()
    x = np.asarray(x, dtype=float).ravel()
    if t.shape != x.shape or t.size < 4:
        return
    if window is None:
        t0 = t[0] + 0.5 * (t[-1] - t[0])
    elif np.ndim(window) == 0:
        t0 = t[-1] - float(window)
    else:
        t0 = float(window[0])
    sel = t >= t0 - 1e-12
    ts, xs = t[sel], x[sel]
    if ts.size < 2:
        return
    if frequency is None:
        sign = np.signbit(xs - np.mean(xs))
        crossings = int(np.count_nonzero(sign[1:] != sign[:-1]))
        span = ts[-1] - ts[0]
        if crossings < 2 or span <= 0.0:
            return
        frequency = math.pi * crossings / span
    WarnCoarseSampling(ts, frequency, where)


def SteadyStateAmplitude(t, x, window=None, removeMean=True, frequency=None):
    """0-peak amplitude sqrt(2)*RMS of a (nearly) harmonic signal over a time window.

    Warns (:class:`CoarseSamplingWarning`) when the samples are too coarse for the signal: fewer
    than MIN_SAMPLES_PER_PERIOD per period of ``frequency``, or, without it, of the signal's own
    oscillation (estimated from its mean crossings).

    Args:
        t: sample times (s), increasing (irregular allowed).
        x: samples.
        window: (t0, t1) in s, or a length (the last ``window`` seconds); default the second half.
            Choose a whole number of periods for an unbiased RMS.
        removeMean: subtract the mean first.
        frequency: the signal's frequency (rad/s), e.g. the spin speed, for the sampling check.

    Example:
        >>> import numpy as np
        >>> t = np.linspace(0, 1, 5001)
        >>> round(SteadyStateAmplitude(t, 2e-5 * np.cos(2 * np.pi * 50 * t), window=(0.5, 1.0)), 9)
        2e-05
    """
    _CheckSampling(t, x, window, frequency, "SteadyStateAmplitude")
    tu, xu = _Window(t, x, window, "SteadyStateAmplitude")
    if removeMean:
        xu = xu - np.trapezoid(xu, tu) / (tu[-1] - tu[0])
    return float(math.sqrt(2.0 * np.trapezoid(xu * xu, tu) / (tu[-1] - tu[0])))


def HarmonicComponent(t, x, frequency, window=None):
    """Complex amplitude X of x(t) ~ Re(X e^{i w t}) + c by least squares over a window.

    Args:
        t, x: samples (irregular allowed).
        frequency: w (rad/s), > 0.
        window: as in :func:`SteadyStateAmplitude`.

    Returns:
        complex X: |X| is the 0-peak amplitude, arg(X) the phase (rad) of ``|X| cos(w t + phase)``.

    Example:
        >>> import numpy as np
        >>> t = np.linspace(0, 1, 4001)
        >>> X = HarmonicComponent(t, 3.0 * np.cos(40.0 * t + 0.5), 40.0)
        >>> round(abs(X), 9), round(float(np.angle(X)), 9)
        (3.0, 0.5)
    """
    wf = CheckPositive("frequency", frequency, where="HarmonicComponent")
    _CheckSampling(t, x, window, wf, "HarmonicComponent")
    tu, xu = _Window(t, x, window, "HarmonicComponent")
    A = np.column_stack([np.cos(wf * tu), -np.sin(wf * tu), np.ones_like(tu)])
    coef, *_ = np.linalg.lstsq(A, xu, rcond=None)
    return complex(coef[0], coef[1])
