"""Study: onset of self-excited whirl of a rigid rotor on gas bearings, linear and nonlinear.

The validation rotor of ``models/gas_bearing_transient.toml`` (rigid, symmetric, horizontal: the
weight sets the bearings' eccentricity) on two plain self-acting gas bearings, and on the hybrid
bearing of the gas-bearing studies fed at a low supply pressure. Two independent ways to the onset:

* linear: the frequency-dependent film impedances K(w), D(w) of the perturbation solver at the
  static equilibrium, det of the rotor's dynamic stiffness = 0 with a real whirl frequency
  (:func:`~exurotor.analysis.gaswhirl.WhirlOnset`);
* nonlinear: the Exudyn rigid rotor with two transient films
  (:func:`~exurotor.builders.transientfilm.CreateTransientGasBearing`), started at the static
  equilibrium with a small vertical velocity; the growth rate of the orbit's envelope at constant
  speeds (:func:`~exurotor.analysis.gaswhirl.OrbitGrowth`), its zero crossing interpolated linearly.

Both use the same Reynolds grid (the coarse 36 x 12 preset with ``quick``, else the solver's
default 72 x 24). Above the onset a longer run shows the limit cycle or the clear stop at the
stated fraction of the clearance; a run-up with a small unbalance gives the waterfall.

The controlled rig of the gas-bearing study (:mod:`~exurotor.studies.rig_transient`: flexible rotor,
PD-controlled injector gaps, case D at 0 rpm) with the transient film at a small and a large impulse
against its linear prediction: summary keys ``rig.*`` and a figure (its V&V rows: suite ``rig_transient``).
"""

import dataclasses
import math
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..analysis.gaswhirl import FilmImpedance, GasRotor, OrbitGrowth, WhirlOnset, ZeroCrossing
from ..errors import InputError
from ..io import ReadTomlFile
from ..model.provenance import ReadProvenance
from ..modelfiles import ModelFile
from ..units import RadPerSToRpm, RpmToRadPerS
from .base import StudyResult, ValidationCase

NAME = "gas_bearing_transient"
TITLE = "Rigid rotor on transient gas films: onset of whirl (linear vs nonlinear), limit cycle, run-up"

__all__ = ["NAME", "TITLE", "Run", "ValidationCases", "WhirlModel", "LoadWhirlModel", "LinearOnset",
           "SimulateWhirl", "WhirlRun", "NonlinearOnset", "OnsetComparison"]

_CACHE = {}


@dataclass
class WhirlModel:
    """The validation model: rotor data, the plain and hybrid bearings, simulation settings, provenance."""
    rotor: dict
    plain: Any
    hybrid: Any
    simulation: dict
    provenance: list = field(default_factory=list)

    @property
    def bearingLoad(self):
        """Static load on each journal (N): its share of the weight, along -y."""
        r = self.rotor
        return (0.0, -r["mass"] * r["gravity"] / len(r["bearingPositions"]))


def LoadWhirlModel(path=None):
    """Read ``models/gas_bearing_transient.toml`` (or ``path``) into a :class:`WhirlModel`."""
    from ..reynolds.geometry import Gas, GasBearing
    from ..reynolds.modelfile import LoadGasBearing
    path = ModelFile("gas_bearing_transient.toml") if path is None else path
    data = ReadTomlFile(path)
    b, g = data["bearing"], data["gas"]
    gas = Gas(viscosity=g["viscosity"], ambientPressure=g["ambientPressure"], supplyPressure=g["ambientPressure"])
    plain = GasBearing(radius=b["radius"], length=b["length"], clearance=b["clearance"], gas=gas,
                       name="plain gas bearing")
    h = data["hybrid"]
    base = LoadGasBearing(ModelFile(h["model"]))
    hybrid = dataclasses.replace(base, gas=dataclasses.replace(base.gas, supplyPressure=float(h["supplyPressure"])),
                                 name="hybrid gas bearing")
    if (hybrid.radius, hybrid.length, hybrid.clearance) != (plain.radius, plain.length, plain.clearance):
        raise InputError(f"{path}: the hybrid bearing ({h['model']}) must have the plain bearing's radius, length "
                         "and clearance")
    return WhirlModel(rotor=dict(data["rotor"]), plain=plain, hybrid=hybrid, simulation=dict(data["simulation"]),
                      provenance=ReadProvenance(data.get("provenance"), str(path)))


def _Grid(bearing, quick):
    from ..reynolds.static import DefaultGrid
    from ..reynolds.transient import CoarseGrid
    return CoarseGrid(bearing) if quick else DefaultGrid(bearing)


def LinearOnset(model, bearing, grid, speedsRpm=None):
    """Onset from the frequency-dependent coefficients (:func:`~exurotor.analysis.gaswhirl.WhirlOnset`)."""
    r = model.rotor
    films = [FilmImpedance(bearing, model.bearingLoad, grid=grid) for _ in r["bearingPositions"]]
    rotor = GasRotor(r["mass"], r["polarInertia"], r["diametralInertia"], r["bearingPositions"], films,
                     r["centerOfMass"])
    rpm = np.geomspace(3000.0, 60000.0, 12) if speedsRpm is None else np.asarray(speedsRpm, float)
    return WhirlOnset(rotor, RpmToRadPerS(rpm))


def Equilibrium(model, bearing, speed, grid):
    """Static journal position (m) under the bearing load at ``speed`` (rad/s)."""
    from ..reynolds.static import EquilibriumPosition
    return np.asarray(EquilibriumPosition(bearing, model.bearingLoad, speed, grid=grid).position, float)


@dataclass
class WhirlRun:
    """An Exudyn run of the rotor on two transient films (:func:`SimulateWhirl`).

    Attributes:
        t (s), x, y (m): the journal at the second bearing, relative to ``center``.
        center: the static equilibrium (m) for a constant speed, (0, 0) for a run-up.
        speed: spin (rad/s) at the samples.
        stopped: the run ended at the stop fraction of the clearance; message: its text.
        eccentricity: (t, eps) of the film's committed steps (both bearings: the larger).
        wallTime (s), steps: cost.
    """
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    center: np.ndarray
    speed: np.ndarray
    stopped: bool
    message: str
    eccentricity: tuple
    wallTime: float
    steps: int


def SimulateWhirl(model, bearing, speed, endTime, grid, perturbation=None, unbalance=0.0, coupling="linearised",
                  stepSize=None):
    """Run the rotor on two transient films in Exudyn from the static equilibrium.

    Args:
        model: :class:`WhirlModel`.
        bearing: the GasBearing of both bearings.
        speed: constant spin (rad/s) or an IdealSource (run-up; starts at its speed at t = 0).
        endTime: simulated time (s).
        grid: film grid.
        perturbation: vertical velocity (m/s) of the rotor at t = 0 (default the model's).
        unbalance: static unbalance at the centre of mass (kg m).
        coupling: film coupling (:data:`~exurotor.builders.transientfilm.COUPLINGS`).
        stepSize: rotor and film step (s); default 2 pi / (stepsPerRevolution * top speed).

    Returns:
        :class:`WhirlRun` (a stop at the clearance fraction is a result, not an error).
    """
    from ..builders import NewSystem
    from ..builders.rigid import CreateRigidRotor
    from ..builders.transientfilm import CreateTransientGasBearing, RotorPointMarker, SimulateToFilmLimit
    sim, r = model.simulation, model.rotor
    ramp = hasattr(speed, "Speed")
    s0 = float(speed.Speed(0.0)) if ramp else float(speed)
    sTop = max(abs(float(speed.Speed(endTime))), abs(s0)) if ramp else abs(s0)
    h = 2.0 * math.pi / (sim["stepsPerRevolution"] * sTop) if stepSize is None else float(stepSize)
    eq = Equilibrium(model, bearing, s0, grid)
    zs, zc = r["bearingPositions"], r["centerOfMass"]
    v0 = sim["perturbationVelocity"] if perturbation is None else float(perturbation)
    SC, mbs = NewSystem()          # SC owns the system: kept alive while mbs is used here
    # no bearing law: the films carry the rotor; an axial spring holds it along the axis
    rotor = CreateRigidRotor(mbs, mass=r["mass"], polarInertia=r["polarInertia"], diametralInertia=r["diametralInertia"],
                             centerOfMass=zc, bearings=[], axialStiffness=1e6,
                             speed=speed, gravity=[0.0, -r["gravity"], 0.0], unbalanceMagnitude=unbalance,
                             initialDisplacement=[eq[0], eq[1], 0.0, 0.0], initialVelocity=[0.0, v0, 0.0, 0.0],
                             sensorPositions=[zs[-1]], show=False)
    films = [CreateTransientGasBearing(mbs, RotorPointMarker(mbs, rotor, z), bearing, speed,
                                       localPosition=(0.0, 0.0, z), grid=grid, coupling=coupling,
                                       stopFraction=sim["stopFraction"], startPosition=eq) for z in zs]
    mbs.Assemble()
    stopped, message, wall = SimulateToFilmLimit(mbs, endTime, h, progress=False)
    t, x, y = rotor.Displacement(zs[-1])
    center = np.zeros(2) if ramp else eq
    spd = np.array([float(speed.Speed(v)) for v in t]) if ramp else np.full(t.size, s0)
    # the film that stopped the run has one committed step more than the other
    hist = sorted((f.EccentricityHistory() for f in films), key=lambda h: -h[0].size)
    te, eps = hist[0][0], hist[0][1].copy()
    for _, e in hist[1:]:
        eps[:e.size] = np.maximum(eps[:e.size], e)
    return WhirlRun(t=t, x=x - center[0], y=y - center[1], center=center, speed=spd, stopped=stopped,
                    message=message, eccentricity=(te, eps), wallTime=wall,
                    steps=int(round(t[-1] / h)) if t.size else 0)


def NonlinearOnset(model, bearing, speedsRpm, grid, endTime):
    """Growth rates (1/s) and whirl frequencies (rad/s) of Exudyn runs at constant speeds, their zero crossing.

    Returns:
        dict with 'rpm', 'growthRates', 'whirlFrequencies', 'onsetRpm', 'whirlFrequencyRatio' (at the
        onset, whirl frequency interpolated linearly), 'wallTime' (s), 'steps', 'runs'.
    """
    start = model.simulation["analysisStart"]
    runs, rates, freqs = [], [], []
    for rpm in speedsRpm:
        run = SimulateWhirl(model, bearing, RpmToRadPerS(rpm), endTime, grid)
        if run.stopped:
            raise InputError(f"NonlinearOnset: the run at {rpm:g} rpm reached the stop fraction ({run.message}); "
                             "choose speeds closer to the onset")
        g, w = OrbitGrowth(run.t, run.x, run.y, start=start)
        runs.append(run)
        rates.append(g)
        freqs.append(w)
    rpm = np.asarray(speedsRpm, float)
    onset = ZeroCrossing(rpm, rates)
    wS = float(np.interp(onset, rpm, freqs))
    return {"rpm": rpm, "growthRates": np.array(rates), "whirlFrequencies": np.array(freqs), "onsetRpm": onset,
            "whirlFrequencyRatio": wS / RpmToRadPerS(onset), "wallTime": sum(r.wallTime for r in runs),
            "steps": sum(r.steps for r in runs), "runs": runs}


def OnsetComparison(quick=False, model=None):
    """Linear and nonlinear onset of the plain and hybrid rotor (cached per ``quick`` for the default model)."""
    if model is None and quick in _CACHE:
        return _CACHE[quick]
    m = LoadWhirlModel() if model is None else model
    sim = m.simulation
    T = sim["durationQuick"] if quick else sim["duration"]
    out = {}
    for key, bearing, speeds in (("plain", m.plain, sim["plainSpeedsQuick_rpm"] if quick else sim["plainSpeeds_rpm"]),
                                 ("hybrid", m.hybrid, sim["hybridSpeeds_rpm"])):
        grid = _Grid(bearing, quick)
        t0 = time.perf_counter()
        lin = LinearOnset(m, bearing, grid)
        tl = time.perf_counter() - t0
        out[key] = {"linear": lin, "linearTime": tl, "nonlinear": NonlinearOnset(m, bearing, speeds, grid, T),
                    "grid": grid}
    if model is None:
        _CACHE[quick] = out
    return out


def ValidationCases(quick=False):
    """Nonlinear (Exudyn + transient film) onset and whirl frequency ratio against the linear analysis."""
    c = OnsetComparison(quick)
    g = c["plain"]["grid"]
    tag = f"{g.nTheta}x{g.nZ}"
    rows = []
    for key, label in (("plain", "plain gas bearings"), ("hybrid", "hybrid gas bearings (1.5 bar)")):
        lin, nl = c[key]["linear"], c[key]["nonlinear"]
        rows.append(ValidationCase(
            f"whirl onset speed, rigid rotor on {label}, {tag}", nl["onsetRpm"], lin.rpm, 0.02, "second method",
            "rpm", "zero crossing of the envelope growth rate in Exudyn with the transient film vs det S(w) = 0 with "
                   "the perturbation K(w), D(w) on the same grid; 2 % (issue), the zero crossing is interpolated "
                   "linearly between the runs"))
        rows.append(ValidationCase(
            f"whirl frequency ratio at onset, {label}, {tag}", nl["whirlFrequencyRatio"], lin.whirlFrequencyRatio,
            0.02, "second method", "-", "mean orbit angular rate at the onset (interpolated) / spin vs the linear "
                                        "null solution; forward whirl in both"))
    shiftNl = c["hybrid"]["nonlinear"]["onsetRpm"] / c["plain"]["nonlinear"]["onsetRpm"]
    shiftLin = c["hybrid"]["linear"].rpm / c["plain"]["linear"].rpm
    rows.append(ValidationCase(f"onset shift by injection (hybrid / plain onset), {tag}", shiftNl, shiftLin, 0.02,
                               "second method", "-", "ratio of the nonlinear onsets vs ratio of the linear ones"))
    return rows


# --- the controlled rig of the gas-bearing study with the transient film (studies.rig_transient) ---

def _RigImpulses(quick):
    """Small and large impulse of the rig (case D, 0 rpm) with the transient film: (summary keys, comparison)."""
    from .rig_transient import CompareImpulses, LoadRigForFilm, RigFilmGrid, SummaryKeys
    comp = CompareImpulses(LoadRigForFilm(grid=RigFilmGrid(quick)))
    return SummaryKeys(comp), comp


# --- figures -------------------------------------------------------------------------------------

def _FigureOrbits(outDir, below, above, limit, rpmBelow, rpmAbove, rpmLimit, clearance):
    from ..plots import Pyplot, SaveFigureInto
    plt = Pyplot()
    fig, axs = plt.subplots(1, 3, figsize=(13, 4.4))
    for ax, run, rpm, what in ((axs[0], below, rpmBelow, "below onset"), (axs[1], above, rpmAbove, "above onset"),
                               (axs[2], limit, rpmLimit, "far above onset")):
        ax.plot(run.x * 1e6, run.y * 1e6, lw=0.6)
        ax.set_aspect("equal")
        ax.set_xlabel("x - x_eq (um)")
        ax.set_ylabel("y - y_eq (um)")
        end = "stopped at the clearance fraction" if run.stopped else f"{run.t[-1]:.2f} s"
        ax.set_title(f"{what}: {rpm:.0f} rpm ({end})", fontsize=9)
    th = np.linspace(0, 2 * np.pi, 200)
    c = limit.center
    axs[2].plot((clearance * np.cos(th) - c[0]) * 1e6, (clearance * np.sin(th) - c[1]) * 1e6, "k--", lw=0.8,
                label="clearance")
    axs[2].legend(fontsize=8)
    fig.suptitle("Journal orbits at the second bearing (Exudyn, transient film)")
    fig.tight_layout()
    return SaveFigureInto(fig, outDir, "orbits.png")


def _FigureWaterfall(outDir, run, onsetRpm, window=0.04, nWindows=18):
    from ..plots import Pyplot, SaveFigureInto
    plt = Pyplot()
    t, x, spd = run.t, run.x - np.mean(run.x), run.speed
    dt = float(np.mean(np.diff(t)))
    n = min(len(t), int(round(window / dt)))
    starts = np.linspace(0, len(t) - n, nWindows).astype(int)
    nfft = 8 * int(2 ** math.ceil(math.log2(n)))            # zero padding: smooth lines, same resolution 1/window
    f = np.fft.rfftfreq(nfft, dt)
    spectra = []
    for k in starts:
        w = np.hanning(n)
        seg = x[k:k + n] - np.polyval(np.polyfit(t[k:k + n], x[k:k + n], 1), t[k:k + n])   # the drifting equilibrium
        a = 2.0 * np.abs(np.fft.rfft(seg * w, nfft)) / np.sum(w)
        spectra.append((RadPerSToRpm(np.mean(spd[k:k + n])), a))
    peak = max(a.max() for _, a in spectra)
    rows = np.array([r for r, _ in spectra])
    gap = float(np.mean(np.diff(rows))) if rows.size > 1 else 1.0
    fig, ax = plt.subplots(figsize=(7, 5.5))
    keep = f < 1.3 * rows.max() / 60.0
    for rpm, a in spectra:
        ax.plot(f[keep], rpm + 3.0 * gap * a[keep] / peak, "k", lw=0.7)
    ax.plot(rows / 60.0, rows, "b--", lw=0.8, label="1X (unbalance)")
    ax.plot(0.5 * rows / 60.0, rows, "g:", lw=0.8, label="0.5X")
    ax.axhline(onsetRpm, color="r", lw=0.8, label=f"linear onset {onsetRpm:.0f} rpm")
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel(f"spin speed (rpm); amplitude: 3 rows = {peak * 1e6:.2g} um")
    ax.set_title(f"Run-up through the onset: horizontal journal motion, {window * 1e3:.0f} ms windows", fontsize=10)
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    return SaveFigureInto(fig, outDir, "waterfall.png")


def _FigureTable(outDir, comp):
    from ..plots import Pyplot, SaveFigureInto
    plt = Pyplot()
    rows = []
    for key, label in (("plain", "plain"), ("hybrid", "hybrid, 1.5 bar")):
        lin, nl = comp[key]["linear"], comp[key]["nonlinear"]
        rows.append([label, f"{lin.rpm:.0f}", f"{nl['onsetRpm']:.0f}", f"{100 * (nl['onsetRpm'] / lin.rpm - 1):+.2f}",
                     f"{lin.whirlFrequencyRatio:.3f}", f"{nl['whirlFrequencyRatio']:.3f}"])
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.2), gridspec_kw={"width_ratios": [1.3, 1]})
    axs[0].axis("off")
    tab = axs[0].table(cellText=rows, colLabels=["bearings", "linear\n(rpm)", "nonlinear\n(rpm)", "diff.\n(%)",
                                                 "WFR\nlinear", "WFR\nnonlinear"], loc="center")
    tab.auto_set_font_size(False)
    tab.set_fontsize(8)
    tab.scale(1.0, 2.0)
    g = comp["plain"]["grid"]
    axs[0].set_title(f"Onset of whirl, film grid {g.nTheta} x {g.nZ} (WFR: whirl frequency ratio)", fontsize=10)
    ax = axs[1]
    for key, mk in (("plain", "o"), ("hybrid", "s")):
        lin, nl = comp[key]["linear"], comp[key]["nonlinear"]
        ax.plot(nl["rpm"], nl["growthRates"], mk + "-", label=f"{key}: Exudyn, transient film")
        ax.plot(RadPerSToRpm(lin.scanSpeeds), lin.scanGrowthRates, mk + ":", alpha=0.6,
                label=f"{key}: linear (rational-fit scan)")
        ax.axvline(lin.rpm, color="gray", lw=0.6)
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlim(0.8 * comp["plain"]["nonlinear"]["rpm"].min(), 1.15 * comp["hybrid"]["nonlinear"]["rpm"].max())
    ax.set_ylim(-60, 60)
    ax.set_xlabel("spin speed (rpm)")
    ax.set_ylabel("growth rate of the whirl mode (1/s)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    return SaveFigureInto(fig, outDir, "threshold_table.png")


def _FilmChecks(model, grid, speed, ratios):
    """(impedance, static) largest relative errors of the transient film against the perturbation and
    the static solver at the plain bearing's equilibrium at ``speed`` (rad/s) on the study's grid,
    computed with the functions of the film's validation suite (whirl frequency ratios ``ratios``)."""
    from .suites.transient_film import ImpedanceError, SteadyStateError
    pos = Equilibrium(model, model.plain, speed, grid)
    load, att, _ = SteadyStateError(model.plain, pos, speed, grid=grid)
    imp = max(ImpedanceError(model.plain, pos, speed, r, grid=grid)[0] for r in ratios)
    return float(imp), float(max(load, att))


def Run(outDir, quick=False):
    """Linear and nonlinear onset, orbits, run-up waterfall (see the module docstring)."""
    from ..laws.dcmotor import IdealSource
    from ..progress import Progress
    t0 = time.perf_counter()
    m = LoadWhirlModel()
    sim = m.simulation
    bar = Progress(total=5, desc="gas_bearing_transient")
    try:
        comp = OnsetComparison(quick)
        bar.update(1)
        plainGrid = comp["plain"]["grid"]
        runs = comp["plain"]["nonlinear"]["runs"]
        rpmLimit = sim["limitCycleSpeed_rpm"]
        limit = SimulateWhirl(m, m.plain, RpmToRadPerS(rpmLimit), sim["limitCycleDuration"] * (0.6 if quick else 1.0),
                              plainGrid, perturbation=sim["limitCyclePerturbation"])
        bar.update(1)
        r0, r1 = sim["runUp_rpm"]
        T = sim["runUpDuration"] * (0.6 if quick else 1.0)
        source = IdealSource(([0.0, T], [RpmToRadPerS(r0), RpmToRadPerS(r1)]))
        runUp = SimulateWhirl(m, m.plain, source, T, plainGrid, unbalance=sim["runUpUnbalance"])
        bar.update(1)
        ratios = (0.25, 0.5, 1.0, 1.5, 2.0) if not quick else (0.5, 1.0)
        impErr, staticErr = _FilmChecks(m, plainGrid, comp["plain"]["linear"].speed, ratios)
        bar.update(1)
        rig = _RigImpulses(quick)
        bar.update(1)
    finally:
        bar.close()
    nl = comp["plain"]["nonlinear"]
    lin = comp["plain"]["linear"]
    figs = [(_FigureTable(outDir, comp), "Onset of whirl: linear (det of the dynamic stiffness with K(w), D(w)) vs "
                                         "nonlinear (Exudyn, transient film) and the growth rates behind it"),
            (_FigureOrbits(outDir, runs[0], runs[-1], limit, nl["rpm"][0], nl["rpm"][-1], rpmLimit, m.plain.clearance),
             "Journal orbits below and above the onset and far above it"),
            (_FigureWaterfall(outDir, runUp, lin.rpm), "Waterfall of a run-up through the onset (unbalance line 1X, "
                                                       "subsynchronous whirl after the onset)")]
    tLim, eLim = limit.eccentricity
    summary = {
        "onset.linear_rpm": lin.rpm, "onset.nonlinear_rpm": nl["onsetRpm"],
        "onset.relativeDifference": nl["onsetRpm"] / lin.rpm - 1.0,
        "onset.whirlFrequencyRatio": nl["whirlFrequencyRatio"],
        "onset.linearWhirlFrequencyRatio": lin.whirlFrequencyRatio,
        "onset.eccentricityRatio": float(FilmImpedance(m.plain, m.bearingLoad, plainGrid).Solution(lin.speed)
                                         .eccentricityRatio),
        "onset.hybrid.linear_rpm": comp["hybrid"]["linear"].rpm,
        "onset.hybrid.nonlinear_rpm": comp["hybrid"]["nonlinear"]["onsetRpm"],
        "growthRates.rpm": nl["rpm"].tolist(), "growthRates.perSecond": nl["growthRates"].tolist(),
        "limitCycle.rpm": rpmLimit, "limitCycle.stopped": limit.stopped,
        "limitCycle.maxEccentricityRatio": float(eLim.max()) if eLim.size else float("nan"),
        "limitCycle.message": limit.message,
        "runUp.stopped": runUp.stopped,
        "impedanceMaxRelError": impErr, "staticMaxRelError": staticErr,
        "grid": f"{plainGrid.nTheta}x{plainGrid.nZ}",
        "cost.nonlinearOnset_s": nl["wallTime"] + comp["hybrid"]["nonlinear"]["wallTime"],
        "cost.msPerStep": 1e3 * nl["wallTime"] / max(1, nl["steps"]),
        **rig[0],
        "wallTime_s": time.perf_counter() - t0,
    }
    notes = (f"Linear onset {lin.rpm:.0f} rpm (whirl frequency ratio {lin.whirlFrequencyRatio:.3f}), nonlinear "
             f"{nl['onsetRpm']:.0f} rpm ({100 * (nl['onsetRpm'] / lin.rpm - 1):+.2f} %); with injection "
             f"{comp['hybrid']['linear'].rpm:.0f} / {comp['hybrid']['nonlinear']['onsetRpm']:.0f} rpm. Far above the "
             f"onset ({rpmLimit:.0f} rpm): " + ("the orbit grew to the stop fraction of the clearance "
                                                 f"({limit.message})." if limit.stopped else
                                                 f"bounded orbit, largest eccentricity ratio {eLim.max():.3f}.") +
             " The rotor is rigid and horizontal; the weight sets the eccentricity (a vertical rotor on centred plain "
             "gas bearings would be unstable at almost any speed).")
    rk = rig[0]
    notes += (f" Controlled rig (case D, 0 rpm, {rk['rig.grid']}) with the transient film: small impulse damping "
              f"{rk.get('rig.smallImpulse.vertical.dampingRatio', float('nan')):.4f} / "
              f"{rk.get('rig.smallImpulse.horizontal.dampingRatio', float('nan')):.4f} (linear "
              f"{rk.get('rig.smallImpulse.vertical.linearDampingRatio', float('nan')):.4f} / "
              f"{rk.get('rig.smallImpulse.horizontal.linearDampingRatio', float('nan')):.4f}); large impulse: peak "
              f"eccentricity ratio {rk['rig.largeImpulse.peakEccentricityRatio']:.3f}"
              + (", stopped at the clearance fraction." if rk["rig.largeImpulse.stopped"] else "."))
    from .rig_transient import FigureImpulses
    figs.append((FigureImpulses(outDir, rig[1]), "The controlled gas-bearing rig (case D, 0 rpm) with the transient "
                 "film vs the linear film: disc response per unit impulse, small (left) and large (right) impulse"))
    return StudyResult(name=NAME, title=TITLE, summary=summary, figures=figs, validation=ValidationCases(quick),
                       provenance=m.provenance, notes=notes)
