"""The transient compressible gas film (:class:`~exurotor.reynolds.transient.TransientFilm`) as an
Exudyn bearing connector: the force is the integrated film pressure, the film advanced with the rotor.

One ``ObjectConnectorCartesianSpringDamper`` between the support side (marker 0: ground at the
bearing's axial position, or any position marker) and the journal point (marker 1, e.g. a
MarkerBodyPosition on the rigid rotor at the bearing). Its displacement is the journal position
in the bearing (m) and its velocity the journal velocity; its ``springForceUserFunction`` returns
the film force (on marker 1). The film state (the pressure field) lives in the TransientFilm
object, stepped once per rotor step from exurotor's chained pre-step function
(:func:`~exurotor.builders.controls.PreStepTasks`). Couplings (measured in docs/transient_film.md,
section "The film in the Exudyn rotor"):

* ``"linearised"`` (the default): the pre-step takes the journal state at the start of the step,
  predicts it at the end (:func:`PredictedJournalState`: second order in position, with the
  acceleration from the last two committed velocities), advances the film there
  (``Advance(..., commit=False)``: one Newton solve) and takes the force sensitivities
  (``Sensitivity``, extrapolated between refinements); the force user function returns that force
  corrected linearly to the solver's iterate. The next pre-step stores the step at the converged
  journal state by the same linear correction (``CommitLinearised``; a Newton solve there only
  when its estimated error exceeds the film's tolerance), so the film state is the one whose force
  the rotor was given. One film solve per rotor step; meant for implicit rotor solvers
  (generalized-alpha). A film object without ``CommitLinearised`` is committed by ``Advance``.
* ``"implicit"``: the force user function advances the film from its last committed
  state to the solver's time at the solver's iterate (``Advance(..., commit=False)``), so the film
  force is consistent with the rotor state at the end of the step (Newton iterates of an implicit
  solver, stages of an explicit one); the pre-step of the next step commits the step with the
  converged state. Cost: one film step per force evaluation (+ one for the commit): the reference
  for the linearised coupling, and the coupling for explicit rotor solvers.

Each pre-step commits the film at the time of the state it sees (the start of the step, Exudyn's
StartOfStep time), so a step the solver retries from the same start commits nothing twice.

Film states as Exudyn ODE1 coordinates (one per film node) would hand Exudyn a dense numerical
Jacobian of the size of the film grid: not offered (cost in the doc).

Stop: when a committed step leaves the journal at ``stopFraction`` of the clearance or beyond, the
pre-step raises :class:`FilmLimitError` with the eccentricity history (Exudyn reports it as a
failed user function; :func:`SimulateTransient` re-raises the FilmLimitError itself), so an orbit
never runs into the wall or into NaN silently.
"""

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import exudyn as exu
from exudyn.itemInterface import ObjectConnectorCartesianSpringDamper

from ..checks import CheckChoice, CheckFinite, CheckRange
from ..errors import ConvergenceError, InputError, NumericalError
from .connectors import SupportMarker
from .controls import PreStepTasks
from .stations import StationItems

__all__ = ["TransientBearingItems", "CreateTransientGasBearing", "FilmLimitError", "SimulateTransient",
           "SimulateToFilmLimit", "RotorPointMarker", "PredictedJournalState", "COUPLINGS"]

#: couplings of the film to the rotor step (module docstring)
COUPLINGS = ("linearised", "implicit")
_FILMS_KEY = "exurotor.transientFilms"


class FilmLimitError(NumericalError):
    """The journal reached the stated fraction of the clearance; ``history`` = (t (s), eps (-)) arrays."""

    def __init__(self, message, history):
        super().__init__(message)
        self.history = history


@dataclass
class TransientBearingItems:
    """Items and state of a transient gas bearing made by :func:`CreateTransientGasBearing`.

    Attributes:
        connector: the CartesianSpringDamper (support -> journal).
        markers: (support marker, journal marker).
        film: the TransientFilm (pressure field, force, time).
        coupling: one of :data:`COUPLINGS`.
        stopFraction: eccentricity ratio at which the run stops (-).
        name: item name.
        history: committed steps as lists t (s), x, y (m), eps (-).
        filmSteps: film steps taken (committed and trial), for cost accounting.
    """
    connector: Any
    markers: tuple
    film: Any = field(repr=False)
    coupling: str
    stopFraction: float
    name: str
    history: dict = field(default_factory=lambda: {"t": [], "x": [], "y": [], "eps": []}, repr=False)
    filmSteps: int = 0
    state: dict = field(default_factory=dict, repr=False)

    def EccentricityHistory(self):
        """(t (s), eps (-)) of the committed film steps."""
        return np.array(self.history["t"]), np.array(self.history["eps"])

    def Orbit(self):
        """(t (s), x (m), y (m)) of the journal at the committed film steps."""
        h = self.history
        return np.array(h["t"]), np.array(h["x"]), np.array(h["y"])


def RotorPointMarker(mbs, rotor, axialPosition):
    """MarkerBodyPosition of the rotor axis point at ``axialPosition`` (m, global z) of a rigid rotor
    (:class:`~exurotor.builders.rigid.RigidRotorItems`): the journal side of a bearing."""
    from exudyn.itemInterface import MarkerBodyPosition
    z = CheckFinite("axialPosition", axialPosition, "RotorPointMarker")
    return mbs.AddMarker(MarkerBodyPosition(bodyNumber=rotor.body, localPosition=[0.0, 0.0, z - rotor.centerOfMass]))


def _SpeedFunction(speed, where):
    """speed(mbs, t) (rad/s) of a float, a callable (mbs, t) or an IdealSource (Speed(t))."""
    if callable(speed):
        return speed
    if hasattr(speed, "Speed"):
        return lambda mbs, t: float(speed.Speed(t))
    s = CheckFinite("speed", speed, where)
    return lambda mbs, t: s


def CreateTransientGasBearing(mbs, station, bearing, speed, support=None, localPosition=None, grid=None,
                              scheme="auto", coupling="linearised", stopFraction=0.9, startPosition=(0.0, 0.0),
                              gaps=None, film=None, name=None):
    """A gas bearing whose force is the transient Reynolds film, as an Exudyn connector.

    Args:
        mbs: the MainSystem.
        station: the journal point: a position MarkerIndex (e.g. ``MarkerBodyPosition`` on the rotor
            body at the bearing) or StationItems.
        bearing: :class:`~exurotor.reynolds.geometry.GasBearing`.
        speed: spin (rad/s): a float, a callable ``speed(mbs, t)`` or an IdealSource (run-up).
        support: the bearing sleeve: None (ground at ``localPosition``), SupportItems, HousingItems,
            a position MarkerIndex, a body ObjectIndex or a NodeIndex (as
            :func:`~exurotor.builders.connectors.CreateStationConnector`).
        localPosition: point of ground or of the support body (m), e.g. (0, 0, z_bearing); default origin.
        grid: film grid (:class:`~exurotor.reynolds.grid.Grid`), default the film solver's.
        scheme: the film's Couette scheme (TransientFilm).
        coupling: one of :data:`COUPLINGS`.
        stopFraction: eccentricity ratio in (0, 1) at which the run stops with :class:`FilmLimitError`.
        startPosition: journal position (m) of the film's initial (static) state; use the rotor's
            initial journal position (e.g. the static equilibrium under the load).
        gaps: injector gaps (m) for a hybrid bearing (default the bearing's).
        film: a film object of the TransientFilm interface to use instead of a new
            ``TransientFilm(bearing, grid, scheme)`` (it is started here).
        name: item name; default 'transientGasBearing0', '...1', ... in order of creation.

    Returns:
        :class:`TransientBearingItems`.
    """
    w = "CreateTransientGasBearing"
    from ..reynolds.geometry import GasBearing
    if not isinstance(bearing, GasBearing):
        raise InputError(f"{w}: bearing = {bearing!r}: must be a GasBearing")
    coupling = CheckChoice("coupling", coupling, COUPLINGS, where=w)
    stop = CheckRange("stopFraction", stopFraction, 0.0, 1.0, lowOpen=True, highOpen=True, where=w)
    pos0 = np.asarray(startPosition, dtype=float).reshape(-1)
    if pos0.size != 2 or not np.all(np.isfinite(pos0)) or np.hypot(*pos0) >= stop * bearing.clearance:
        raise InputError(f"{w}: startPosition = {startPosition!r}: must be two finite numbers (m) inside "
                         f"stopFraction * clearance = {stop * bearing.clearance:g} m")
    speedOf = _SpeedFunction(speed, w)
    if name is None:
        name = f"transientGasBearing{len(mbs.variables.get(_FILMS_KEY, []))}"
    if isinstance(station, StationItems):
        m1 = station.markerPosition
    elif isinstance(station, exu.MarkerIndex):
        m1 = station
    else:
        raise InputError(f"{w}: station = {station!r}: must be a position MarkerIndex (e.g. RotorPointMarker) or "
                         "StationItems")
    m0 = SupportMarker(mbs, support, localPosition, w)
    if film is None:
        from ..reynolds.transient import TransientFilm
        film = TransientFilm(bearing, grid=grid, scheme=scheme)
    elif not all(callable(getattr(film, a, None)) for a in ("Start", "Advance")):
        raise InputError(f"{w}: film = {film!r}: must have the TransientFilm interface (Start, Advance)")
    film.Start(pos0, speedOf(mbs, 0.0), gaps=gaps)
    con = mbs.AddObject(ObjectConnectorCartesianSpringDamper(
        name=name, markerNumbers=[m0, m1], stiffness=[0.0] * 3, damping=[0.0] * 3,
        visualization={"show": False, "drawSize": -1.0, "color": [-1.0] * 4}))
    items = TransientBearingItems(connector=con, markers=(m0, m1), film=film, coupling=coupling,
                                  stopFraction=stop, name=name)
    items.state.update(held=np.array(film.force, dtype=float), memo=None, gaps=gaps)
    clearance = bearing.clearance
    _Record(items, 0.0, pos0, clearance)
    displacement = exu.OutputVariableType.Displacement
    velocity = exu.OutputVariableType.Velocity
    st = items.state

    def JournalState(mbs):
        d = mbs.GetObjectOutput(con, displacement)
        v = mbs.GetObjectOutput(con, velocity)
        return np.array([d[0], d[1]]), np.array([v[0], v[1]])

    def Inside(x):
        if np.hypot(*x) >= clearance:
            raise FilmLimitError(f"{name}: journal position ({x[0]:.4g}, {x[1]:.4g}) m is at or beyond the "
                                 f"clearance {clearance:g} m", items.EccentricityHistory())

    def Advance(dt, x, v, s, commit):
        Inside(x)
        items.filmSteps += 1
        return np.asarray(film.Advance(dt, x, v, s, gaps=gaps, commit=commit), dtype=float)

    def StepStart(mbs):
        # the time of the state the pre-step sees: the converged end of the last step (the same again
        # when the solver retries a step, so nothing is committed twice)
        return mbs.systemData.GetTime(exu.ConfigurationType.StartOfStep)

    def SameTime(a, b):
        return abs(a - b) <= 1e-12 * max(1.0, abs(b))

    def Committed(t):
        return t <= film.time or SameTime(film.time, t)

    commitLinearised = getattr(film, "CommitLinearised", None) if coupling == "linearised" else None

    def Commit(mbs, t):
        # the converged state at the end of the last step (time t): the linearised coupling's trial step
        # for that end is stored by the linear correction the rotor saw, anything else by a film step
        if Committed(t):
            return
        x, v = JournalState(mbs)
        lin = st.get("lin")
        if commitLinearised is not None and lin is not None and SameTime(lin[5], t):
            Inside(x)
            st["held"] = np.asarray(commitLinearised(x, v), dtype=float)
        else:
            st["held"] = Advance(t - film.time, x, v, speedOf(mbs, t), True)
        st["memo"] = None
        _Record(items, t, x, clearance)

    if coupling == "linearised":
        def TaskLinearised(mbs, t):
            Commit(mbs, StepStart(mbs))
            dt = t - film.time
            if dt <= 0.0:
                return
            x, v = JournalState(mbs)
            a = JournalAcceleration(v, film.time)
            xp, vp = PredictedJournalState(x, v, a, dt)
            f = Advance(dt, xp, vp, speedOf(mbs, t), False)
            sx, sv = film.Sensitivity()
            st["lin"] = (f, xp, vp, np.asarray(sx, float), np.asarray(sv, float), t)

        def JournalAcceleration(v, t):
            # backward difference of the committed journal velocities (0 at the first step); the same
            # start again (a step the solver retries) keeps its estimate
            last = st["vLast"]
            if last is None:
                a = np.zeros(2)
            elif t > last[1]:
                a = (v - last[0]) / (t - last[1])
            else:
                a = last[2]
            st["vLast"] = (v, t, a)
            return a
        st["lin"], st["vLast"] = None, None
        PreStepTasks(mbs).append(TaskLinearised)

        def UFfilm(mbs, t, itemNumber, displacement, velocity, stiffness, damping, offset):
            lin = st["lin"]
            if lin is None:
                f = st["held"]
            else:
                f0, xp, vp, sx, sv, _ = lin
                dx0, dx1 = displacement[0] - xp[0], displacement[1] - xp[1]
                dv0, dv1 = velocity[0] - vp[0], velocity[1] - vp[1]
                f = (f0[0] + sx[0, 0] * dx0 + sx[0, 1] * dx1 + sv[0, 0] * dv0 + sv[0, 1] * dv1,
                     f0[1] + sx[1, 0] * dx0 + sx[1, 1] * dx1 + sv[1, 0] * dv0 + sv[1, 1] * dv1)
            return [-f[0], -f[1], stiffness[2] * displacement[2] + damping[2] * velocity[2]]
    else:
        def TaskCommit(mbs, t):
            Commit(mbs, StepStart(mbs))                  # the converged state at the end of the last step
        PreStepTasks(mbs).append(TaskCommit)

        def UFfilm(mbs, t, itemNumber, displacement, velocity, stiffness, damping, offset):
            if Committed(t):
                f = st["held"]
            else:
                dt = t - film.time
                key = (t, displacement[0], displacement[1], velocity[0], velocity[1])
                memo = st["memo"]
                if memo is not None and memo[0] == key:
                    f = memo[1]
                else:
                    f = Advance(dt, np.array(displacement[:2]), np.array(velocity[:2]), speedOf(mbs, t), False)
                    st["memo"] = (key, f)
            return [-f[0], -f[1], stiffness[2] * displacement[2] + damping[2] * velocity[2]]

    mbs.SetObjectParameter(con, "springForceUserFunction", UFfilm)
    mbs.variables.setdefault(_FILMS_KEY, []).append(items)
    return items


def PredictedJournalState(position, velocity, acceleration, dt):
    """Journal state at the end of a step of dt (s) predicted from the state at its start: position (m),
    velocity (m/s) and acceleration (m/s^2) (Taylor to second order in position, first in velocity).

    Example:
        >>> PredictedJournalState(np.zeros(2), np.array([1.0, 0.0]), np.array([0.0, 2.0]), 0.5)
        (array([0.5 , 0.25]), array([1., 1.]))
    """
    return position + dt * velocity + (0.5 * dt * dt) * acceleration, velocity + dt * acceleration


def _Record(items, t, x, clearance):
    """Append a committed step to the history; stop at stopFraction of the clearance."""
    eps = float(np.hypot(x[0], x[1])) / clearance
    h = items.history
    h["t"].append(float(t))
    h["x"].append(float(x[0]))
    h["y"].append(float(x[1]))
    h["eps"].append(eps)
    if not math.isfinite(eps):
        raise FilmLimitError(f"{items.name}: journal position not finite at t = {t:.6g} s",
                             items.EccentricityHistory())
    if eps >= items.stopFraction:
        tt, ee = items.EccentricityHistory()
        raise FilmLimitError(f"{items.name}: eccentricity ratio {eps:.4f} >= stopFraction {items.stopFraction:g} "
                             f"at t = {t:.6g} s (the orbit grows toward the clearance); eccentricity history: "
                             f"{len(ee)} steps, eps from {ee[0]:.4f} to {eps:.4f}", (tt, ee))


def SimulateTransient(mbs, endTime, stepSize, solver="GeneralizedAlpha", **kwargs):
    """:func:`~exurotor.builders.simulate.SimulateTime` of a model with transient gas bearings.

    Raises the :class:`FilmLimitError` of a bearing that stopped the run (Exudyn reports it only as a
    failed pre-step user function); refuses an explicit solver with the 'linearised' coupling. Other
    arguments as in SimulateTime (``spectralRadius`` 1 by default here: generalized-alpha without
    numerical damping, which would shift a stability threshold).

    Returns:
        TimeResult of SimulateTime.
    """
    from .simulate import EXPLICIT_SOLVERS, SimulateTime
    kwargs.setdefault("spectralRadius", 1.0)
    for items in mbs.variables.get(_FILMS_KEY, []):
        if items.coupling == "linearised" and solver in EXPLICIT_SOLVERS:
            raise InputError(f"SimulateTransient: solver = {solver!r} with the 'linearised' coupling of {items.name}: "
                             "its force is linearised about the end of the step, which the stages of an explicit "
                             "solver do not sit at; use an implicit solver (GeneralizedAlpha) or coupling='implicit'")
    try:
        return SimulateTime(mbs, endTime, stepSize=stepSize, solver=solver, **kwargs)
    except (ConvergenceError, NumericalError) as err:
        for items in mbs.variables.get(_FILMS_KEY, []):
            t, eps = items.EccentricityHistory()
            if eps.size and (eps[-1] >= items.stopFraction or not np.isfinite(eps[-1])):
                raise FilmLimitError(f"{items.name}: eccentricity ratio {eps[-1]:.4f} >= stopFraction "
                                     f"{items.stopFraction:g} at t = {t[-1]:.6g} s (run stopped)", (t, eps)) from err
        raise


def SimulateToFilmLimit(mbs, endTime, stepSize, **kwargs):
    """:func:`SimulateTransient` that reports a run stopped at a bearing's ``stopFraction`` instead of raising.

    Returns:
        (stopped, message, wallTime): True and the :class:`FilmLimitError` text when a journal reached its
        stop fraction (the eccentricity history stays in the bearing items), the run's wall time (s).
    """
    import time
    t0 = time.perf_counter()
    stopped, message = False, ""
    try:
        SimulateTransient(mbs, endTime, stepSize, **kwargs)
    except FilmLimitError as err:
        stopped, message = True, str(err)
    return stopped, message, time.perf_counter() - t0
