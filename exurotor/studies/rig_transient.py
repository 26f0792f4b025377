"""The controlled gas-bearing rig with the transient (nonlinear) gas film instead of the linear one.

The rig of :mod:`~exurotor.studies.gas_bearing_rig` (Pierart & Santos: flexible 17-element shaft,
disc, ball bearing, hybrid gas bearing with piezo-actuated injectors, digital PD law) built in
Exudyn with :func:`~exurotor.builders.transientfilm.CreateTransientGasBearing` at the gas-bearing
node: the film force is the integrated pressure of the transient compressible Reynolds equation
and the controller moves the injector gaps, as the rig's linear model assumes:

* gaps = nominal + ``gapPerInput * inputMap @ (amplifierGain * u)`` (the bearing file's actuator:
  0.15 um of radial pin gap per piezo volt; the rig file's ``amplifierGain`` piezo volts per
  controller volt), the map whose linearisation is the Reynolds actuator gain ``rig.reynoldsB``;
* the piezo stack limited to :data:`~exurotor.studies.gas_bearing_rig.PIEZO_LIMIT_V` (the stroke
  limit of the rig study's actuator force limit), i.e. ``PIEZO_LIMIT_V / amplifierGain`` controller volts;
* the static load of the rig study (the gas-bearing share of the rotor weight, two-support statics)
  as a constant force at the gas-bearing node, the journal starting at the film's equilibrium
  under it. Shaft and ball bearing are linear, so the rest of the weight only adds a static
  deflection that does not change the dynamics.

The linear prediction is the closed-loop eigenvalue of the rig's linear model (frequency-dependent
film of the same grid, Reynolds actuator gain at 0 Hz, continuous PD law with the derivative filter):
:func:`LinearPrediction`; with the film's active force at the mode frequency (the pressure lags the
gap): :func:`LinearPredictionWithActuatorLag`; the same impulse with the linear film connector in
Exudyn: :func:`LinearImpulse`. :func:`CompareImpulses` runs a small and a large impulse. With the
file's amplifier gain (1) the Reynolds actuator gain is 40-50x below the paper's measured B;
:func:`MeasuredBAmplifierGain` gives the gain of the real rig's authority. Measured numbers:
docs/transient_film.md, "The controlled rig with the nonlinear film".
"""

import math
from dataclasses import dataclass

import numpy as np

from ..analysis.identification import IdentifyDamping
from ..checks import CheckPositive
from ..errors import InputError
from ..units import RadPerSToHz, RpmToRadPerS
from .gas_bearing_rig import CASES, FILTER_N, IDENTIFY_START_S, IMPULSE_STEP_S, PIEZO_LIMIT_V

__all__ = ["RigTransientRun", "ControlledFilm", "RigFilmGrid", "LoadRigForFilm", "SimulateRigTransient",
           "LinearPrediction", "LinearPredictionWithActuatorLag", "LinearImpulse", "ResponseDeviation", "IdentifyRun", "CompareImpulses",
           "MeasuredBAmplifierGain", "SummaryKeys", "FigureImpulses", "SMALL_IMPULSE", "LARGE_IMPULSE", "CASE"]

#: the controlled case of the study compared (Kp = -1.5e5 V/m)
CASE = "D"
#: impulse (N s, x and y at the disc) of the linear range: journal orbit about 2 % of the clearance
SMALL_IMPULSE = 2e-3
#: impulse (N s) of the large orbit: the journal swings by 0.9-1 clearance from its equilibrium
#: (eccentricity ratio 0.46) through the bearing centre, up to an eccentricity ratio of about 0.7
LARGE_IMPULSE = 0.12


def RigFilmGrid(quick=True):
    """The film grid of the transient runs: 36 x 12 (quick) or 72 x 24, with the rig file's orifice
    refinement (8) and feed region ('disc'), no end clustering."""
    from ..reynolds.grid import Grid
    n = (36, 12) if quick else (72, 24)
    return Grid(n[0], n[1], 0.0, orificeRefinement=8.0, orificeSource="disc")


def LoadRigForFilm(grid=None, amplifierGain=None, speedsRpm=None):
    """The rig with its linear film table computed on the transient film's grid (same discretisation
    for the linear prediction and the nonlinear run); ``amplifierGain`` overrides the file's."""
    from ..machines.gasbearingrig import LoadGasBearingRig
    over = None if amplifierGain is None else {"amplifierGain": float(amplifierGain)}
    return LoadGasBearingRig(grid=grid or RigFilmGrid(), overrides=over, speedsRpm=speedsRpm)


class ControlledFilm:
    """A :class:`~exurotor.reynolds.transient.TransientFilm` whose injector gaps follow the controller.

    :meth:`SetInputs` sets the piezo voltages held during the coming step (zero-order hold). A trial
    step (``commit=False``: the coupling's prediction to the end of the step) uses them and remembers
    them; the commit of that step (``commit=True``, at the next pre-step, when the controller may
    already have set the next voltages) uses the remembered ones, so each step sees the gaps that
    were held during it.
    """

    def __init__(self, film):
        self.film = film
        self.bearing = film.bearing
        self.gaps = film.bearing.InjectorGaps()
        self._stepGaps = self.gaps

    def SetInputs(self, piezoVolts):
        """Actuator inputs (piezo V, length nInputs) for the coming step."""
        self.gaps = self.bearing.InjectorGaps(piezoVolts)

    def Start(self, position, speed, gaps=None):
        return self.film.Start(position, speed, gaps=self.gaps)

    def Advance(self, dt, position, velocity, speed, gaps=None, commit=True):
        if not commit:
            self._stepGaps = self.gaps
        return self.film.Advance(dt, position, velocity, speed, gaps=self._stepGaps, commit=commit)

    def Sensitivity(self, *args, **kwargs):
        return self.film.Sensitivity(*args, **kwargs)

    def CommitLinearised(self, position, velocity):
        return self.film.CommitLinearised(position, velocity)      # the gaps of its trial step

    @property
    def time(self):
        return self.film.time

    @property
    def force(self):
        return self.film.force


@dataclass
class RigTransientRun:
    """Exudyn impulse response of the rig with the transient film.

    Attributes:
        t: times (s); x, y: disc displacement (m).
        tb, eps: times (s) and eccentricity ratio (-) of the journal (committed film steps);
        orbit: journal position minus the equilibrium, (n, 2) (m), at ``tb``; clearance: m.
        tu, ux, uy: controller output (V); piezoPeak: largest |piezo voltage| (V).
        uLimit: controller output limit (V); saturated: the piezo limit was reached;
        saturatedFraction: share of the samples at the limit (-).
        stopped: the orbit reached ``stopFraction`` (FilmLimitError); message: its text.
        impulse: N s per axis; staticPosition: journal equilibrium (m); wallTime: s; filmSteps: count.
    """
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    tb: np.ndarray
    eps: np.ndarray
    orbit: np.ndarray
    clearance: float
    tu: np.ndarray
    ux: np.ndarray
    uy: np.ndarray
    piezoPeak: float
    uLimit: float
    saturated: bool
    saturatedFraction: float
    stopped: bool
    message: str
    impulse: float
    staticPosition: tuple
    wallTime: float
    filmSteps: int

    @property
    def peakEccentricityRatio(self):
        """Largest journal eccentricity ratio (-) of the run."""
        return float(np.max(self.eps))

    @property
    def peakOrbitRatio(self):
        """Largest distance of the journal from its equilibrium over the clearance (-)."""
        return float(np.max(np.hypot(self.orbit[:, 0], self.orbit[:, 1]))) / self.clearance


def SimulateRigTransient(rig, Kp=CASES[CASE], impulse=SMALL_IMPULSE, speedRpm=0.0, endTime=0.06,
                         stepSize=IMPULSE_STEP_S, piezoLimit=PIEZO_LIMIT_V, stopFraction=0.9,
                         coupling="linearised"):
    """Impulse response of the rig in Exudyn with the transient film at the gas bearing and the digital PD law.

    Args:
        rig: :class:`~exurotor.machines.gasbearingrig.GasBearingRig` (e.g. :func:`LoadRigForFilm`); its
            grid is the film's, its static load the film's operating point.
        Kp: proportional gain (V/m) (None: no control); derivative gain 0, filter ``FILTER_N`` as in the study.
        impulse: N s on x and y of the disc (initial velocity M^-1 P).
        speedRpm: spin speed (rpm).
        endTime, stepSize: s; the step is the sample period of the PD law.
        piezoLimit: piezo stack voltage limit (V).
        stopFraction: eccentricity ratio at which the run stops (FilmLimitError, reported in the result).
        coupling: film coupling of :func:`~exurotor.builders.transientfilm.CreateTransientGasBearing`.

    Returns:
        :class:`RigTransientRun`.
    """
    from ..builders.controls import PreStepTasks
    from ..builders.flexible import CreateFlexibleRotor
    from ..builders.stationload import CreateStationForce
    from ..builders.system import NewSystem, NodeCoordinates
    from ..builders.transientfilm import CreateTransientGasBearing, SimulateToFilmLimit
    from ..control.digital import DigitalPD
    from ..control.pd import PDController
    from ..model.rotor import RotorModel
    from ..reynolds.transient import TransientFilm
    w = "SimulateRigTransient"
    CheckPositive("stepSize", stepSize, where=w)
    CheckPositive("endTime", endTime, where=w)
    CheckPositive("piezoLimit", piezoLimit, where=w)
    imp = float(impulse)
    if not math.isfinite(imp):
        raise InputError(f"{w}: impulse = {impulse!r}: must be a finite number (N s)")
    gain = rig.amplifierGain
    uLim = piezoLimit / gain
    r = rig.rotor
    rotor = RotorModel(r.shaft, discs=r.discs, bearings=[b for b in r.bearings if b is not rig.gasBearing],
                       unbalances=r.unbalances, pointMasses=r.pointMasses, name=r.name, materials=r.materials,
                       axialOffset=r.axialOffset, provenance=r.provenance)
    M = rotor.Matrices(0.0).M.toarray()
    P = np.zeros(rotor.ndof)
    d = rotor.NodeDofs(rig.sensorNode)
    P[d[0]] = P[d[1]] = imp
    v0 = np.linalg.solve(M, P)
    x0 = np.asarray(rig.table.positions[0], float)
    speed = RpmToRadPerS(speedRpm)
    SC, mbs = NewSystem()
    items = CreateFlexibleRotor(mbs, rotor, speed=speed, bearingForm="connector",
                                sensorNodes=[rig.sensorNode, rig.gasNode], stations=[rig.gasNode],
                                initialVelocity=v0, reducedModes=None)
    station = items.stations[rig.gasNode]
    CreateStationForce(mbs, station, rig.staticLoad, name="gasBearingStaticLoad")
    film = ControlledFilm(TransientFilm(rig.bearing, grid=rig.grid))
    pd = PDController(0.0 if Kp is None else Kp, 0.0, FILTER_N)
    laws = [DigitalPD(pd, stepSize, uLim), DigitalPD(pd, stepSize, uLim)]
    log = {"t": [], "ux": [], "uy": []}
    nd, (ix, iy) = items.NodeCoordinates(rig.sensorNode)

    def TaskControl(mbs, t):
        # before the film's task: the voltages of the coming step set the gaps of its trial step
        q = NodeCoordinates(mbs, nd)
        ux, uy = laws[0].Step(-float(q[ix])), laws[1].Step(-float(q[iy]))
        film.SetInputs([gain * ux, gain * uy])
        log["t"].append(t)
        log["ux"].append(ux)
        log["uy"].append(uy)
    if Kp is not None:
        PreStepTasks(mbs).append(TaskControl)
    # the journal position in the bearing = node displacement + equilibrium offset (ground point at -x0)
    bear = CreateTransientGasBearing(mbs, station, rig.bearing, speed, localPosition=(-x0[0], -x0[1], 0.0),
                                     grid=rig.grid, coupling=coupling, stopFraction=stopFraction,
                                     startPosition=x0, film=film)
    mbs.Assemble()
    stopped, message, wall = SimulateToFilmLimit(mbs, endTime, stepSize, progress=False)
    t, x, y = items.Displacement(rig.sensorNode)
    tb, eps = bear.EccentricityHistory()
    _, xj, yj = bear.Orbit()
    n = min(t.size, tb.size)
    ux, uy = np.array(log["ux"]), np.array(log["uy"])
    u = np.abs(np.concatenate([ux, uy])) if ux.size else np.zeros(1)
    return RigTransientRun(t=t[:n], x=x[:n], y=y[:n], tb=tb, eps=eps,
                           orbit=np.column_stack([xj - x0[0], yj - x0[1]]), clearance=rig.bearing.clearance,
                           tu=np.array(log["t"]), ux=ux, uy=uy,
                           piezoPeak=float(gain * u.max()), uLimit=float(uLim),
                           saturated=bool(laws[0].saturated or laws[1].saturated),
                           saturatedFraction=float(np.mean(u >= uLim * (1.0 - 1e-12))),
                           stopped=stopped, message=message, impulse=imp, staticPosition=tuple(x0.tolist()),
                           wallTime=wall, filmSteps=bear.filmSteps)


def LinearPrediction(rig, Kp=CASES[CASE], speedRpm=0.0):
    """Closed-loop first vertical and horizontal modes of the rig's linear model (frequency-dependent
    film of ``rig``, the Reynolds actuator gain: the linearisation of the gap map the transient run
    uses): :class:`~exurotor.control.modefilter.DirectionalModeSet`."""
    from ..control.modefilter import ClosedLoopDamping
    return ClosedLoopDamping(rig.rotor, RpmToRadPerS(speedRpm), rig.InputMatrix("reynolds"), rig.OutputMatrix(),
                             Kp, 0.0, FILTER_N)


def LinearPredictionWithActuatorLag(rig, Kp=CASES[CASE], speedRpm=0.0, iterations=4):
    """:func:`LinearPrediction` with the film's actuator dynamics: the active force per volt B(w) of the
    film table (complex: the pressure lags the gap) at each mode's own frequency instead of B(0).

    Per axis a = x, y, ``B(w) u = B'(w) u + (B''(w)/w) du/dt``: the loop with the input matrix B'(w) and a
    derivative gain ``Kd = Kp B''/(B' w)`` of that axis (the mode's own axis: exact for the decoupled
    axes at 0 rpm, an approximation with spin), ``w`` iterated to the mode's damped frequency.

    Returns:
        :class:`~exurotor.control.modefilter.DirectionalModeSet`.
    """
    from ..control.modefilter import ClosedLoopDamping, DirectionalModeSet
    speed = RpmToRadPerS(speedRpm)
    first = LinearPrediction(rig, Kp, speedRpm)
    d = rig.rotor.NodeDofs(rig.gasNode)
    out, stable = {}, first.stable
    for dn, ax in (("vertical", 1), ("horizontal", 0)):
        lam = first.eigenvalues[dn]
        for _ in range(iterations):
            w = abs(lam.imag)
            Bw = rig.table.ActiveForce(w, speed) * rig.amplifierGain
            Bin = np.zeros((rig.rotor.ndof, 2))
            Bin[d[0], 0], Bin[d[1], 1] = Bw[0, 0].real, Bw[1, 1].real
            b = Bw[ax, ax]
            modes = ClosedLoopDamping(rig.rotor, speed, Bin, rig.OutputMatrix(), Kp, Kp * b.imag / (b.real * w),
                                      FILTER_N)
            lam = modes.eigenvalues[dn]
        out[dn] = lam
        stable = stable and modes.stable
    return DirectionalModeSet(eigenvalues=out, stable=stable)


def MeasuredBAmplifierGain(rig):
    """Amplifier gain (piezo V per controller V) at which the Reynolds actuator gain B_yy of ``rig`` equals
    the paper's measured B_yy (11 N/V): the variant with the actuator authority of the real rig."""
    return float(rig.measuredB[1] / (rig.reynoldsB[1, 1] / rig.amplifierGain))


def LinearImpulse(rig, Kp=CASES[CASE], impulse=SMALL_IMPULSE, speedRpm=0.0, endTime=0.06, stepSize=IMPULSE_STEP_S,
                  piezoLimit=PIEZO_LIMIT_V):
    """The same impulse in Exudyn with the rig's LINEAR film connector (frequency-dependent film of
    ``rig``, Reynolds actuator gain, the same controller-output limit ``piezoLimit / amplifierGain``):
    :func:`~exurotor.studies.gas_bearing_rig.SimulateImpulse`."""
    from .gas_bearing_rig import SimulateImpulse
    uLim = piezoLimit / rig.amplifierGain
    b = np.abs(np.diag(rig.ActuatorGains("reynolds")))
    return SimulateImpulse(rig, Kp, speedRpm=speedRpm, impulse=(impulse, impulse), endTime=endTime,
                           stepSize=stepSize, forceLimit=tuple(b * uLim), source="reynolds")


def ResponseDeviation(run, linearRun):
    """Largest difference of the disc response (x and y) between a transient-film run and the linear run
    of the same impulse, over the largest linear response (-): a comparison without a fit."""
    n = min(run.t.size, linearRun.t.size)
    if not np.allclose(run.t[:n], linearRun.t[:n], rtol=0.0, atol=1e-9):
        raise InputError("ResponseDeviation: the two runs have different sample times")
    return float(max(np.max(np.abs(getattr(run, a)[:n] - getattr(linearRun, a)[:n])) /
                     np.max(np.abs(getattr(linearRun, a)[:n])) for a in ("x", "y")))


def IdentifyRun(run, prediction, tStart=IDENTIFY_START_S, coupled=False):
    """Damping ratio and frequency of the first vertical and horizontal mode identified from a run, with
    the fit of the rig study (one damped sinusoid and one real exponential after ``tStart``).

    ``coupled``: fit both modes in each signal (two damped sinusoids): with spin the gyroscopic and
    film cross-coupling put the vertical and the horizontal mode (4 % apart) into both x and y, and
    one sinusoid fitted to the two biases the damping (by 8-15 % at 4000 rpm, measured).

    Returns:
        {'vertical'/'horizontal': {'dampingRatio', 'frequency_Hz', 'linearDampingRatio',
        'linearFrequency_Hz', 'dampingRelError', 'frequencyRelError'}}.
    """
    out = {}
    for dn, sig in (("vertical", run.y), ("horizontal", run.x)):
        lam = prediction.eigenvalues[dn]
        z0 = getattr(prediction, dn)
        other = "horizontal" if dn == "vertical" else "vertical"
        lo = prediction.eigenvalues[other]
        guesses = [(z0, lam.imag)] + ([(getattr(prediction, other), lo.imag)] if coupled else [])
        zi, wi = IdentifyDamping(run.t, sig, guesses, tStart=tStart, realDecays=[abs(lam.real)])
        fl = RadPerSToHz(abs(lam.imag))
        out[dn] = {"dampingRatio": float(zi), "frequency_Hz": float(RadPerSToHz(wi)), "linearDampingRatio": float(z0),
                   "linearFrequency_Hz": float(fl), "dampingRelError": float((zi - z0) / z0),
                   "frequencyRelError": float((RadPerSToHz(wi) - fl) / fl)}
    return out


def CompareImpulses(rig=None, speedRpm=0.0, Kp=CASES[CASE], small=SMALL_IMPULSE, large=LARGE_IMPULSE, endTime=0.06,
                    stepSize=IMPULSE_STEP_S, stopFraction=0.9, linearRuns=True):
    """Small and large impulse of the rig with the transient film against the linear prediction.

    Args:
        rig: the rig (default :func:`LoadRigForFilm`: the quick grid, the file's amplifier gain).
        linearRuns: also run each impulse with the linear film connector (:func:`LinearImpulse`).

    Returns:
        dict: 'linear' (eigenvalue modes, DirectionalModeSet), 'small' / 'large': {'run':
        RigTransientRun, 'identified': :func:`IdentifyRun` (None for a stopped run), 'linearRun':
        ImpulseResponse or None, 'linearPeakOrbitRatio': its largest journal displacement / C,
        'responseDeviation': :func:`ResponseDeviation` or None},
        'clearance_m', 'grid', 'amplifierGain'.
    """
    rig = rig or LoadRigForFilm(speedsRpm=[speedRpm])
    pred = LinearPrediction(rig, Kp, speedRpm)
    C = rig.bearing.clearance
    out = {"linear": pred, "clearance_m": C, "grid": rig.grid, "amplifierGain": rig.amplifierGain}
    for key, imp in (("small", small), ("large", large)):
        run = SimulateRigTransient(rig, Kp, imp, speedRpm, endTime, stepSize, stopFraction=stopFraction)
        ident = (None if run.stopped or run.t[-1] < 2.0 * IDENTIFY_START_S else
                 IdentifyRun(run, pred, coupled=speedRpm != 0.0))
        lin = LinearImpulse(rig, Kp, imp, speedRpm, endTime, stepSize) if linearRuns else None
        out[key] = {"run": run, "identified": ident, "linearRun": lin,
                    "linearPeakOrbitRatio": None if lin is None else float(np.max(lin.bearingRadius)) / C,
                    "responseDeviation": None if lin is None else ResponseDeviation(run, lin)}
    return out


def SummaryKeys(comparison, prefix="rig."):
    """Flat summary keys of a :func:`CompareImpulses` result (damping ratios, frequencies, peaks, saturation)."""
    c = comparison
    g = c["grid"]
    out = {f"{prefix}grid": f"{g.nTheta}x{g.nZ}", f"{prefix}case": CASE, f"{prefix}amplifierGain": c["amplifierGain"]}
    for key, name in (("small", "smallImpulse"), ("large", "largeImpulse")):
        d = c[key]
        run, p = d["run"], f"{prefix}{name}."
        out.update({f"{p}impulse_Ns": run.impulse, f"{p}peakEccentricityRatio": run.peakEccentricityRatio,
                    f"{p}peakOrbitRatio": run.peakOrbitRatio, f"{p}linearPeakOrbitRatio": d["linearPeakOrbitRatio"],
                    f"{p}responseDeviation": d["responseDeviation"], f"{p}piezoPeak_V": run.piezoPeak, f"{p}saturated": run.saturated,
                    f"{p}saturatedFraction": run.saturatedFraction, f"{p}stopped": run.stopped,
                    f"{p}wallTime_s": run.wallTime})
        for dn, v in (d["identified"] or {}).items():
            out.update({f"{p}{dn}.dampingRatio": v["dampingRatio"], f"{p}{dn}.linearDampingRatio": v["linearDampingRatio"],
                        f"{p}{dn}.frequency_Hz": v["frequency_Hz"], f"{p}{dn}.linearFrequency_Hz": v["linearFrequency_Hz"]})
    return out


def FigureImpulses(outDir, comparison, name="rig_transient_impulses.png"):
    """Disc response per unit impulse (um per N s), vertical and horizontal, small and large impulse,
    transient film vs linear film connector; returns the file name (for the figure list)."""
    from ..plots import Pyplot, SaveFigureInto
    plt = Pyplot()
    fig, axs = plt.subplots(2, 2, figsize=(12, 6), sharex=True)
    for j, key in enumerate(("small", "large")):
        d = comparison[key]
        run, lin = d["run"], d["linearRun"]
        for i, a in enumerate(("y", "x")):
            ax = axs[i, j]
            if lin is not None:
                ax.plot(lin.t * 1e3, getattr(lin, a) / run.impulse * 1e6, "k", lw=1.6, alpha=0.5, label="linear film")
            ax.plot(run.t * 1e3, getattr(run, a) / run.impulse * 1e6, "r", lw=0.7, label="transient film")
            ax.set_ylabel(f"disc {a} / impulse (um/(N s))")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        sat = f", piezo saturated {100 * run.saturatedFraction:.0f} % of the samples" if run.saturated else ""
        axs[0, j].set_title(f"impulse {run.impulse:g} N s: peak eccentricity ratio {run.peakEccentricityRatio:.2f}{sat}",
                            fontsize=8)
        axs[1, j].set_xlabel("time (ms)")
    return SaveFigureInto(fig, outDir, name)
