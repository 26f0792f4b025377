"""Study: flexible FE rotor on a ball bearing and a controllable gas bearing with PD control.

Pierart & Santos, "Lateral dynamics of flexible rotors supported by controllable gas bearings:
theory & experiment" (DTU). The rig of ``models/gas_bearing_rig.toml``
(:func:`~exurotor.machines.gasbearingrig.LoadGasBearingRig`: 17 Timoshenko elements, disc, ball
bearing, hybrid gas bearing at node 6 = the paper's node 7) with the gas film from the Reynolds
solver as frequency-dependent extra coordinates.

Calibrated (to data of the paper that are then not compared): the injector feed length l and the
ball-bearing support kxx, kyy, to case B (no control) and the stable range of the proportional
gain (Fig. 6); see :mod:`~exurotor.studies.gas_bearing_rig_calibration`. Predicted: cases A, C, D
at 0 rpm and cases C, D at 2000 and 4000 rpm (Table 1), the Campbell diagram (Fig. 3), the Exudyn
impulse responses (Fig. 7) and the growth of case A to the actuator's limit (Fig. 9).

Conventions: x horizontal, y vertical (gravity -y); the error is ``e = r - y_s`` (reference r = 0,
y_s the disc displacement at the sensors), the PD voltage ``u = (Kp + Kd N s/(s + N)) e`` and the
actuator force on the rotor at the gas bearing ``F = B u`` (B > 0: +u pushes the rotor toward +x/+y).
"""

import math
import time
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path

import numpy as np

from ..analysis.identification import IdentifyDamping
from ..checks import CheckPositive
from ..errors import ConvergenceError
from ..machines.gasbearingrig import GasBearingRig, LoadGasBearingRig
from ..plots import Pyplot as _Plt, SaveFigureInto as _Save
from ..units import HzToRadPerS, RadPerSToHz, RpmToRadPerS
from .base import StudyResult, ValidationCase
from .gas_bearing_rig_calibration import (CASE_B_TARGET, PAPER_GAIN_LIMITS, EvaluateFeedLength,
                                          GainLimits)

NAME = "gas_bearing_rig"
TITLE = "Flexible rotor on a ball bearing and a controllable gas bearing: Campbell, PD control, Table 1"

__all__ = ["NAME", "TITLE", "Run", "ValidationCases", "PAPER_TABLE1", "PAPER_TABLE2", "CASES", "SimulateImpulse",
           "ImpulseResponse", "ActuatorForceLimit", "LINEAR_FILM_FRACTION", "FILTER_N", "PIEZO_LIMIT_V",
           "LoadGasBearingRig", "GasBearingRig"]

#: Table 1 (theory) and Table 2 (experiment): {rpm: {case: (vertical, horizontal)}}
PAPER_TABLE1 = {0: {"B": (0.029, 0.051), "C": (0.103, 0.137), "D": (0.167, 0.219)},
                2000: {"C": (0.099, 0.139), "D": (0.159, 0.227)},
                4000: {"C": (0.091, 0.142), "D": (0.146, 0.231)}}
PAPER_TABLE2 = {0: {"B": (0.025, 0.050), "C": (0.131, 0.157), "D": (0.214, 0.208)},
                2000: {"C": (0.153, 0.119), "D": (0.215, 0.210)},
                4000: {"C": (0.157, 0.120), "D": (0.280, 0.220)}}
#: proportional gains of the paper's cases (V/m); B has no control
CASES = {"A": 2e5, "B": None, "C": -1e5, "D": -1.5e5}
#: PD derivative filter corner (rad/s); the paper does not give N
FILTER_N = 1e4
#: piezo stack voltage range (V) of the reconstructed actuator (with gapPerInput: 15 um of pin travel)
PIEZO_LIMIT_V = 100.0
#: start of the damped-sinusoid fit of the impulse responses (s): after the higher, film-damped modes decayed
IDENTIFY_START_S = 0.015
#: bearing amplitude (fraction of the clearance) up to which the linear film model is taken as valid
LINEAR_FILM_FRACTION = 0.2
#: time step (s) of the impulse responses = sample period of the digital PD law
IMPULSE_STEP_S = 1e-5
#: excitation frequencies (Hz) of the film's grid-convergence check (the table spans 0-1500 Hz)
GRID_CHECK_HZ = (0.0, 500.0, 1500.0)


# ---------------------------------------------------------------------------------------------------------
# time domain

@dataclass
class ImpulseResponse:
    """Exudyn response of the rig with the digital PD law.

    Attributes:
        t: times (s); x, y: disc displacement (m); bearingRadius: |(x, y)| at the gas bearing (m).
        tu, ux, uy: controller output (V) at the sample times.
        saturated: the actuator limit was reached. uLimit: controller output limit (V) per axis.
        wallTime: s.
    """
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    bearingRadius: np.ndarray
    tu: np.ndarray
    ux: np.ndarray
    uy: np.ndarray
    saturated: bool
    uLimit: tuple
    wallTime: float


def SimulateImpulse(rig, Kp=None, Kd=0.0, N=FILTER_N, speedRpm=0.0, impulse=(1e-3, 1e-3), endTime=0.06,
                    stepSize=1e-5, forceLimit=None, source="measured", reducedModes=None):
    """Impulse response of the rig in Exudyn with the digital PD law and an actuator force limit.

    The impulse (N s, on x and y of the sensor node) is the initial velocity ``q'(0) = M^-1 P``. Each
    step a pre-step function reads the disc displacement and the :class:`~exurotor.control.digital.DigitalPD`
    forms the voltage (zero-order hold); it is limited to ``forceLimit / B`` per axis, and the
    actuator force ``B u`` acts on the gas-bearing node. GeneralizedAlpha with spectral radius 1.

    Args:
        forceLimit: largest actuator force (N) per axis (x, y), e.g. :func:`ActuatorForceLimit`;
            None: no limit.
        reducedModes: None (the full FE shaft) or N: the shaft reduced to its stations (nodes 0,
            6, 17) plus N fixed-interface modes (``CreateFlexibleRotor(reducedModes=N)``).
            Measured (docs/benchmarks.md): N = 16 (cut-off 33 kHz, 13x the highest film pole
            2.5 kHz and 21x the 1.6 kHz PD filter corner) gives the identified damping of cases
            B, C, D unchanged to 5 digits at 0.8-0.9x the CPU time; the cost at h = 10 us is in
            the control pre-step and the film connector, not in the shaft.

    Returns:
        :class:`ImpulseResponse`.
    """
    from ..builders.controls import AddControlInput
    from ..builders.flexible import CreateFlexibleRotor
    from ..builders.simulate import SimulateTime
    from ..builders.system import NewSystem, NodeCoordinates
    from ..control.digital import ActuatorForce, DigitalPD
    from ..control.pd import PDController
    pd = PDController(0.0 if Kp is None else Kp, Kd, N)
    CheckPositive("stepSize", stepSize, where="SimulateImpulse")
    gains = np.diag(rig.ActuatorGains(source))
    if forceLimit is None:
        uLim = (math.inf, math.inf)
    else:
        fl = [CheckPositive(f"forceLimit[{i}]", f, where="SimulateImpulse") for i, f in enumerate(forceLimit)]
        uLim = tuple(f / abs(b) for f, b in zip(fl, gains))
    rotor = rig.rotor
    M = rotor.Matrices(0.0).M.toarray()
    P = np.zeros(rotor.ndof)
    d = rotor.NodeDofs(rig.sensorNode)
    P[d[0]], P[d[1]] = impulse
    v0 = np.linalg.solve(M, P)
    SC, mbs = NewSystem()
    laws = [] if Kp is None else [(rig.gasNode, ActuatorForce(float(gains[0]), "x"), "ux"),
                                  (rig.gasNode, ActuatorForce(float(gains[1]), "y"), "uy")]
    items = CreateFlexibleRotor(mbs, rotor, speed=RpmToRadPerS(speedRpm), stationLaws=laws, bearingForm="connector",
                                sensorNodes=[rig.sensorNode, rig.gasNode], initialVelocity=v0,
                                reducedModes=reducedModes)
    log = {"t": [], "ux": [], "uy": []}
    laws = [DigitalPD(pd, stepSize, uLim[0]), DigitalPD(pd, stepSize, uLim[1])]
    if Kp is not None:
        nd, (ix, iy) = items.NodeCoordinates(rig.sensorNode)

        def Control(mbs, t):
            q = NodeCoordinates(mbs, nd)
            ux, uy = laws[0].Step(-float(q[ix])), laws[1].Step(-float(q[iy]))
            mbs.variables["uy"] = uy
            log["t"].append(t)
            log["ux"].append(ux)
            log["uy"].append(uy)
            return ux
        AddControlInput(mbs, "ux", Control)
    mbs.Assemble()
    res = SimulateTime(mbs, endTime, stepSize=stepSize, solver="GeneralizedAlpha", spectralRadius=1.0,
                       progress=False)
    t, x, y = items.Displacement(rig.sensorNode)
    _, xb, yb = items.Displacement(rig.gasNode)
    return ImpulseResponse(t=t, x=x, y=y, bearingRadius=np.hypot(xb, yb), tu=np.array(log["t"]),
                           ux=np.array(log["ux"]), uy=np.array(log["uy"]),
                           saturated=bool(laws[0].saturated or laws[1].saturated), uLimit=uLim,
                           wallTime=res.wallTime)


def ActuatorForceLimit(rig, piezoVoltage=PIEZO_LIMIT_V):
    """Largest actuator force (N) per axis (x, y) the film can produce: the nonlinear film force change
    at the piezo stroke limit (``piezoVoltage`` on the stack), at the static equilibrium, 0 rpm.

    The smaller of the two directions (+u, -u) of each axis is returned, so the limit holds both ways.
    """
    from ..reynolds.static import SolveStatic
    b, pos = rig.bearing, rig.table.positions[0]
    f0 = SolveStatic(b, pos, grid=rig.grid).force
    out = []
    for ax in range(2):
        df = []
        for sgn in (1.0, -1.0):
            u = np.zeros(b.nInputs)
            u[ax] = sgn * piezoVoltage
            df.append(abs(SolveStatic(b, pos, grid=rig.grid, inputs=u).force[ax] - f0[ax]))
        out.append(float(min(df)))
    return tuple(out)


def FilmNonlinearity(rig, fraction=LINEAR_FILM_FRACTION):
    """Relative departure of the static film force at a displacement ``fraction * C`` (along -y, the
    load direction, and +x) from the linear K x, at the equilibrium, 0 rpm: max over the two directions."""
    from ..reynolds.static import SolveStatic
    b, pos = rig.bearing, np.asarray(rig.table.positions[0])
    f0 = SolveStatic(b, pos, grid=rig.grid).force
    K = rig.table.stiffness[0, 0]
    err = []
    for ax, sgn in ((1, -1.0), (0, 1.0)):
        dx = np.zeros(2)
        dx[ax] = sgn * fraction * b.clearance
        df = SolveStatic(b, pos + dx, grid=rig.grid).force - f0
        lin = -K @ dx
        err.append(float(np.linalg.norm(df - lin) / np.linalg.norm(lin)))
    return max(err)


# ---------------------------------------------------------------------------------------------------------
# the study's steps

@dataclass
class _Context:
    """What the steps share: output folder, figures, summary, and the rigs."""
    outDir: Path
    quick: bool
    cache: object
    figures: list = field(default_factory=list)
    summary: dict = field(default_factory=dict)
    plt: object = None
    rig: GasBearingRig = None        # speed table, frequency-dependent film
    rig0: GasBearingRig = None       # 0 rpm only

    def Figure(self, fig, name, caption):
        self.figures.append((_Save(fig, self.outDir, name), caption))


def _Damping(rig, rpm, Kp, source="measured"):
    from ..control.modefilter import ClosedLoopDamping
    return ClosedLoopDamping(rig.rotor, RpmToRadPerS(rpm), rig.InputMatrix(source), rig.OutputMatrix(), Kp, 0.0,
                             FILTER_N)


def _StepRig(ctx):
    # table speeds (rpm): the 2000 / 4000 rpm rows of Table 1 and the Campbell range to 18000 rpm
    rpmTable = [0, 2000, 4000, 9000, 18000] if not ctx.quick else [0, 4000, 18000]
    ctx.rig = LoadGasBearingRig(speedsRpm=rpmTable, cacheDir=ctx.cache, progress=True)
    ctx.rig0 = LoadGasBearingRig(cacheDir=ctx.cache)
    r, r0 = ctx.rig, ctx.rig0
    K, D = r0.table.stiffness[0, 0], r0.table.damping[0, 0]
    ctx.summary["rig"] = {"ndof": r.rotor.ndof, "nShaftDofs": r.rotor.nShaftDofs, "mass_kg": r.rotor.mass,
                          "staticLoad_N": list(r.staticLoad), "gasNode": r.gasNode, "sensorNode": r.sensorNode,
                          "clearance_m": r.bearing.clearance, "grid": [r.grid.nTheta, r.grid.nZ, r.grid.clustering],
                          "gridOptions": r.grid.Describe(), "gridRichardson": bool(r.raw.get("gridRichardson", False)),
                          "filmStiffness0Hz_N_m": [float(K[0, 0]), float(K[1, 1])],
                          "filmDamping0Hz_Ns_m": [float(D[0, 0]), float(D[1, 1])],
                          "fitErrors": [float(f.fitError) for f in r.gasBearing.fits],
                          "reynoldsB_N_V": r0.reynoldsB.tolist(), "measuredB_N_V": r0.measuredB.tolist(),
                          "amplifierGain": r0.amplifierGain, "filterN_rad_s": FILTER_N}


def _StepGridConvergence(ctx):
    """The rig film on the grid family n, 2n, 4n of the file's grid: order, Richardson estimate, table error."""
    from ..machines.gasbearingrig import CoarserGrid
    from .gas_bearing_rig_grid import GridConvergence, GridFamily, RichardsonPairError
    r0 = ctx.rig0
    base = CoarserGrid(r0.grid) if r0.raw.get("gridRichardson", False) else r0.grid
    fam = GridFamily(base, 3)
    res = GridConvergence(r0.bearing, r0.staticLoad, fam, speedsRpm=(0.0, 2000.0, 4000.0),
                          frequenciesHz=GRID_CHECK_HZ)
    pair = RichardsonPairError(res)
    ctx.summary["gridConvergence"] = {
        "grids": [[g.nTheta, g.nZ] for g in fam], "orificeRefinement": base.orificeRefinement,
        "orificeSource": base.orificeSource, "frequencies_Hz": list(GRID_CHECK_HZ), "rows": res.Rows(),
        "observedOrder": {str(int(rpm)): {n: np.atleast_1d(p).tolist() for n, p in o.items()}
                          for rpm, o in res.order.items()},
        "tableError": {str(int(rpm)): e for rpm, e in pair.items()},
        "maxTableError": max(v["vsEstimate"] for e in pair.values() for v in e.values())}
    return ctx.summary["gridConvergence"]["maxTableError"]


def _StepCampbell(ctx):
    from ..analysis.campbell import Campbell
    plt, rig = ctx.plt, ctx.rig
    speeds = HzToRadPerS(np.linspace(0.0, 300.0, 31 if ctx.quick else 61))
    cr = Campbell(rig.rotor, speeds, nModes=14, method="dense", track=False, keepShapes=False)
    # the first four oscillatory modes; the poles of the extra coordinates (zeta ~ 1) are not modes
    fq = np.full((speeds.size, 4), np.nan)
    zt = np.full((speeds.size, 4), np.nan)
    for i in range(speeds.size):
        ok = np.nonzero(np.isfinite(cr.dampingRatios[i]) & (np.abs(cr.dampingRatios[i]) < 0.5))[0][:4]
        fq[i, :ok.size] = cr.dampedFrequencies[i, ok]
        zt[i, :ok.size] = cr.dampingRatios[i, ok]
    fig, axs = plt.subplots(1, 2, figsize=(12, 4))
    hz = RadPerSToHz(speeds)
    for j in range(4):
        axs[0].plot(hz, RadPerSToHz(fq[:, j]), ".", ms=4, label=f"mode {j + 1}")
        axs[1].plot(hz, zt[:, j], ".", ms=4, label=f"mode {j + 1}")
    axs[0].plot(hz, hz, "k--", lw=0.8, label="1x")
    axs[0].set_ylabel("damped frequency (Hz)")
    axs[1].set_ylabel("damping factor (-)")
    for ax in axs:
        ax.set_xlabel("speed (Hz)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    ctx.Figure(fig, "campbell.png", "Campbell diagram (left) and damping factors (right) of the first four modes, "
               "0-300 Hz, gas film with frequency-dependent coefficients (3-pole rational fit, extra coordinates); "
               "Pierart & Santos Fig. 3.")
    unstable = np.nonzero(np.nanmin(zt, axis=1) < 0)[0]
    ctx.summary["campbell"] = {"speeds_Hz": hz.tolist(), "frequencies_Hz": np.round(RadPerSToHz(fq), 4).tolist(),
                               "dampingRatios": np.round(zt, 6).tolist(), "time_s": cr.info["time_s"],
                               "minDampingFirstFour": float(np.nanmin(zt)),
                               "firstUnstableSpeed_Hz": float(hz[unstable[0]]) if unstable.size else None}


def _StepCalibration(ctx):
    """The stored calibration checked: case B and the gain limits at the file's l, kxx, kyy."""
    r0 = ctx.rig0
    m = _Damping(r0, 0.0, None)
    lim = GainLimits(r0, N=FILTER_N)
    limR = GainLimits(r0, source="reynolds", N=FILTER_N)
    ctx.summary["calibration"] = {
        "feedLength_m": r0.feedLength, "supportStiffness_N_m": list(r0.supportStiffness),
        "targets": {"caseB": CASE_B_TARGET, "gainLimits_V_m": {d: list(v) for d, v in PAPER_GAIN_LIMITS.items()}},
        "caseB": {"vertical": m.vertical, "horizontal": m.horizontal},
        "gainLimits_V_m": {d: list(v) for d, v in lim.items()},
        "gainLimitsReynoldsB_V_m": {d: list(v) for d, v in limR.items()},
        "reading": "Fig. 6 range = stable range of Kp per direction (loop closed on that axis), measured B"}
    return lim


def _StepSensitivity(ctx, limits0):
    """Predictions vs the feed length, supports recalibrated to case B at each l (``limits0``: at the file's l)."""
    plt, r0 = ctx.plt, ctx.rig0
    l0 = r0.feedLength
    factors = (0.83, 1.0, 1.25) if ctx.quick else (0.67, 0.83, 1.0, 1.25, 1.67)
    load = partial(_LoadWith, cache=ctx.cache)
    rows = []
    k = r0.supportStiffness
    for f in factors:
        lf = float(f"{f * l0:.2g}") if f != 1.0 else l0     # round: the same l as a calibration scan point
        try:
            p = EvaluateFeedLength(load, lf, k, FILTER_N, relTol=2e-3) if f != 1.0 else None
        except ConvergenceError as exc:   # a feed length where case B cannot be reached is a result
            rows.append({"feedLength_m": lf, "error": str(exc)})
            continue
        rig = r0 if p is None else p.rig
        lim = limits0 if p is None else p.gainLimits
        pred = {c: _Damping(rig, 0.0, CASES[c]).Describe() for c in ("A", "C", "D")}
        rows.append({"feedLength_m": lf, "supportStiffness_N_m": list(rig.supportStiffness),
                     "gainLimits_V_m": {d: list(v) for d, v in lim.items()}, "predictions": pred})
    ok = [r for r in rows if "error" not in r]
    fig, axs = plt.subplots(1, 2, figsize=(12, 4))
    L = np.array([r["feedLength_m"] for r in ok]) * 1e3
    for c, mk in (("C", "o-"), ("D", "s-")):
        for d, col in (("vertical", "C0"), ("horizontal", "C1")):
            axs[0].plot(L, [r["predictions"][c][d] for r in ok], mk, color=col, label=f"case {c}, {d}")
            axs[0].axhline(PAPER_TABLE1[0][c][d == "horizontal"], color=col, ls=":", lw=0.8)
    axs[0].set_ylabel("damping factor, first mode (-)")
    axs[0].set_title("predictions at 0 rpm (dotted: Table 1 theory)", fontsize=9)
    for d, col in (("vertical", "C0"), ("horizontal", "C1")):
        for i, mk in ((0, "v-"), (1, "^-")):
            axs[1].plot(L, [abs(r["gainLimits_V_m"][d][i] or np.nan) for r in ok], mk, color=col,
                        label=f"{d}, {'lower' if i == 0 else 'upper'} limit")
            axs[1].axhline(abs(PAPER_GAIN_LIMITS[d][i]), color=col, ls=":", lw=0.8)
    axs[1].set_yscale("log")
    axs[1].set_ylabel("|Kp| at the stability limit (V/m)")
    axs[1].set_title("calibration data (dotted: Fig. 6)", fontsize=9)
    for ax in axs:
        ax.axvline(l0 * 1e3, color="k", lw=0.6)
        ax.set_xlabel("feed length l (mm); supports recalibrated to case B at each l")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    ctx.Figure(fig, "feed_length_sensitivity.png",
               "Sensitivity to the calibrated feed length l (vertical line): predicted damping of cases C and D "
               "(left) and the stable gain limits used for the calibration (right), with the supports re-solved "
               "for case B at each l.")
    ctx.summary["feedLengthSensitivity"] = rows


def _LoadWith(overrides, cache):
    return LoadGasBearingRig(cacheDir=cache, overrides=overrides)


def _StepDampingMaps(ctx):
    """Reduced model, damping map over (Kp, Kd) (Fig. 5) and damping vs Kp (Fig. 6)."""
    from ..control.pd import DampingMap, RotorStateSpace, StableRange
    from ..control.reduction import PseudoModalReduction
    plt, r0 = ctx.plt, ctx.rig0
    A, B, C = RotorStateSpace(r0.rotor, 0.0, r0.InputMatrix(), r0.OutputMatrix())
    red = PseudoModalReduction(A, B, C, nModes=4)
    dirs = ["vertical" if abs(red.C[1, 2 * m:2 * m + 2]).sum() > abs(red.C[0, 2 * m:2 * m + 2]).sum()
            else "horizontal" for m in range(4)]
    mv, mh = dirs.index("vertical"), dirs.index("horizontal")
    modes = [[2 * mv, 2 * mv + 1], [2 * mh, 2 * mh + 1]]
    kp = np.linspace(-4e5, 2e5, 50)
    kd = np.linspace(-100.0, 100.0, 50)
    dm = DampingMap(red, kp, kd, FILTER_N, modeStates=modes)
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    cs = ax.contourf(kp, kd, np.where(dm.stable, dm.damping[..., 0], np.nan), 30, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="damping factor, first vertical mode")
    ax.contour(kp, kd, dm.stable.astype(float), [0.5], colors="r", linewidths=1)
    for c, g in CASES.items():
        ax.plot([g or 0.0], [0.0], "wo", ms=4)
        ax.annotate(c, (g or 0.0, 0.0), color="w", xytext=(3, 3), textcoords="offset points")
    ax.set_xlabel("Kp (V/m)")
    ax.set_ylabel("Kd (V s/m)")
    ax.set_title("0 rpm, 8 bar; blank: unstable (red line: stability limit)", fontsize=9)
    ctx.Figure(fig, "damping_map_kp_kd.png", "Damping factor of the first vertical mode over (Kp, Kd) on the 4-mode "
               f"reduced model, N = {FILTER_N:g} rad/s, measured B (Pierart & Santos Fig. 5). Blank: unstable.")
    ctx.summary["dampingMap"] = {"Kp": kp.tolist(), "Kd": kd.tolist(), "nStable": int(dm.stable.sum())}
    fig, axs = plt.subplots(1, 2, figsize=(12, 4))
    kp1 = np.linspace(-6e5, 3e5, 361)
    line = DampingMap(red, kp1, [0.0], FILTER_N, modeStates=modes)
    improving = {}
    for k, (d, ax) in enumerate((("vertical", axs[0]), ("horizontal", axs[1]))):
        z = line.damping[0, :, k]
        ax.plot(kp1, np.where(line.stable[0], z, np.nan), label="model (measured B)")
        ax.axhline(z[np.argmin(np.abs(kp1))], color="k", lw=0.5)
        for c, g in CASES.items():
            ax.axvline(g or 0.0, color="k", lw=0.5, alpha=0.5)
            ax.text(g or 0.0, ax.get_ylim()[1] * 0.95, c, fontsize=8)
        for e in PAPER_GAIN_LIMITS[d]:
            ax.axvline(e, color="r", ls=":", lw=1.0)
        ax.set_xlabel("Kp (V/m), Kd = 0")
        ax.set_ylabel(f"damping factor, first {d} mode")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        zb = z[np.argmin(np.abs(kp1))]
        improving[d] = StableRange(kp1, line.stable[0] & (z >= zb - 1e-12))
    ctx.Figure(fig, "damping_vs_kp.png", "Damping factor of the first vertical (left) and horizontal (right) mode vs "
               "Kp (Kd = 0), 0 rpm, measured B, reduced model; red dotted: the paper's range (Fig. 6); gaps: unstable.")
    ctx.summary["improvingKpRanges_V_m"] = improving
    acc = {}
    for case in ("B", "C", "D", "A"):
        full = _Damping(r0, 0.0, CASES[case])
        from ..control.pd import ClosedLoopModes, ModeDamping
        lr, vr = ClosedLoopModes(red.A, red.B, red.C, CASES[case] or 0.0, 0.0, FILTER_N)
        _, er = ModeDamping(lr, vr, 8, modes)
        acc[case] = {d: float(abs(er[k] - full.eigenvalues[d]) / abs(full.eigenvalues[d]))
                     for k, d in enumerate(("vertical", "horizontal"))}
    ctx.summary["reductionRelError"] = acc


def _StepTable1(ctx):
    """Table 1 recomputed (measured and Reynolds B) and compared with the paper's theory-vs-experiment spread."""
    table, tableR = {}, {}
    for rpm in (0, 2000, 4000):
        table[rpm] = {c: _Damping(ctx.rig, rpm, CASES[c]) for c in ("A", "B", "C", "D")}
        tableR[rpm] = {c: _Damping(ctx.rig, rpm, CASES[c], "reynolds") for c in ("A", "B", "C", "D")}
    ctx.summary["dampingFactors"] = {str(r): {c: {"vertical": v.vertical, "horizontal": v.horizontal, "stable": v.stable}
                                              for c, v in d.items()} for r, d in table.items()}
    ctx.summary["dampingFactorsReynoldsB"] = {str(r): {c: {"vertical": v.vertical, "horizontal": v.horizontal,
                                                           "stable": v.stable}
                                                       for c, v in d.items()} for r, d in tableR.items()}
    rows = []
    for rpm, cs in PAPER_TABLE1.items():
        for case, theory in cs.items():
            exp = PAPER_TABLE2[rpm][case]
            for k, d in enumerate(("vertical", "horizontal")):
                m = getattr(table[rpm][case], d)
                lo, hi = min(theory[k], exp[k]), max(theory[k], exp[k])
                rows.append({"rpm": rpm, "case": case, "direction": d, "model": m, "paperTheory": theory[k],
                             "paperExperiment": exp[k], "errTheory": (m - theory[k]) / theory[k],
                             "role": "calibrated" if case == "B" else "prediction",
                             "insideTheoryExperimentSpread": bool(lo <= m <= hi)})
    ctx.summary["table1"] = rows
    return table


def _StepImpulses(ctx, table):
    plt = ctx.plt
    ident = {}
    fig, axs = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    from ..control.pd import PDController, RotorStateSpace, SampledClosedLoopModes
    from ..progress import Progress
    plant = RotorStateSpace(ctx.rig0.rotor, 0.0, ctx.rig0.InputMatrix(), ctx.rig0.OutputMatrix())
    for case, col in Progress(list(zip(("B", "C", "D"), ("r", "b", "g"))), desc="impulse responses"):
        r = SimulateImpulse(ctx.rig0, CASES[case], endTime=0.08, stepSize=IMPULSE_STEP_S)
        pred = table[0][case]
        # the same loop sampled with the zero-order hold of the run (1e-5 s): the hold's share of any difference
        sampled = SampledClosedLoopModes(*plant, PDController(CASES[case] or 0.0, 0.0, FILTER_N), IMPULSE_STEP_S)
        ident[case] = {}
        for d, sig, ax in (("vertical", r.y, axs[0]), ("horizontal", r.x, axs[1])):
            lam = pred.eigenvalues[d]
            ls = sampled[np.argmin(np.abs(sampled - lam))]
            # one damped sinusoid after the heavily damped film modes (zeta 0.2-0.5) have decayed, plus one
            # real exponential: the closed loop has a real pole (115 1/s vertical, 260 1/s horizontal in
            # case D) of about the mode's amplitude that a sinusoid-only fit turns into a 10 % damping bias
            zi, wi = IdentifyDamping(r.t, sig, [(getattr(pred, d), lam.imag)], tStart=IDENTIFY_START_S,
                                     realDecays=[abs(lam.real)])
            ident[case][d] = {"identified": zi, "predicted": getattr(pred, d),
                              "predictedWithHold": float(-ls.real / abs(ls)),
                              "relError": (zi - getattr(pred, d)) / getattr(pred, d), "frequency_Hz": RadPerSToHz(wi)}
            ax.plot(r.t * 1e3, sig * 1e6, col, lw=0.8, label=f"case {case}: zeta = {zi:.3f}")
    for ax, d in zip(axs, ("vertical (y)", "horizontal (x)")):
        ax.set_ylabel(f"disc {d} (um)")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    axs[1].set_xlabel("time (ms)")
    ctx.Figure(fig, "impulse_response.png", "Exudyn impulse response of the disc at 0 rpm: no control (B, red), "
               "Kp = -1e5 V/m (C, blue), -1.5e5 V/m (D, green), damping identified by a damped-sinusoid fit "
               "(Pierart & Santos Fig. 7).")
    ctx.summary["identifiedDamping"] = ident
    return ident


def _StepLimitCycles(ctx, table):
    """Case A (and a larger gain) until the actuator limit: the film's own force limit at full piezo stroke."""
    plt, r0 = ctx.plt, ctx.rig0
    fLim = ActuatorForceLimit(r0)
    C = r0.bearing.clearance
    runs = [("A", CASES["A"])]
    if table[0]["A"].stable:
        runs.append(("2.5 x upper gain limit", 2.5 * ctx.summary["calibration"]["gainLimits_V_m"]["vertical"][1]))
    fig, axs = plt.subplots(1, len(runs), figsize=(6 * len(runs), 4), squeeze=False)
    out = {}
    for ax, (lbl, g) in zip(axs[0], runs):
        T = 0.3      # case A grows at about 14 1/s: long enough to reach the limit cycle
        r = SimulateImpulse(r0, g, endTime=T, forceLimit=fLim, impulse=(0.0, 1e-2))
        late = r.t > 0.8 * T
        amp = float(np.max(r.bearingRadius[late]))
        inside = bool(np.max(r.bearingRadius) <= LINEAR_FILM_FRACTION * C)
        ax.plot(r.t * 1e3, r.y * 1e6, lw=0.6)
        ax2 = ax.twinx()
        ax2.plot(r.tu * 1e3, r.uy, "r", lw=0.4, alpha=0.6)
        ax2.set_ylabel("controller output u_y (V)", color="r")
        ax.set_xlabel("time (ms)")
        ax.set_ylabel("disc vertical (um)")
        flag = "inside" if inside else "OUTSIDE"
        ax.set_title(f"Kp = {g:.3g} V/m ({lbl}){', saturated' if r.saturated else ''}; bearing amplitude "
                     f"{amp / C:.2f} C: {flag} the linear film (<= {LINEAR_FILM_FRACTION:g} C)", fontsize=8)
        out[lbl] = {"Kp_V_m": g, "saturated": r.saturated, "uLimit_V": list(r.uLimit),
                    "maxDisc_um": float(np.max(np.abs(r.y)) * 1e6), "finalDisc_um": float(np.max(np.abs(r.y[late])) * 1e6),
                    "maxBearing_um": float(np.max(r.bearingRadius) * 1e6), "finalBearing_um": amp * 1e6,
                    "finalBearingOverClearance": amp / C, "withinLinearFilm": inside}
    ctx.Figure(fig, "case_a_saturation.png",
               f"Time response with Kp = 2e5 V/m (case A) until the actuator limit (Pierart & Santos Fig. 9): the "
               f"force is limited to what the film produces at the full piezo stroke ({fLim[0]:.0f} / {fLim[1]:.0f} N "
               f"in x / y, i.e. {fLim[1] / r0.measuredB[1]:.1f} V of controller output with the measured B); the "
               f"title flags bearing amplitudes above {LINEAR_FILM_FRACTION:g} C as outside the linear film model.")
    ctx.summary["actuatorForceLimit_N"] = list(fLim)
    ctx.summary["linearFilmFraction"] = LINEAR_FILM_FRACTION
    ctx.summary["limitCycles"] = out


PROVENANCE = [
    {"quantity": "FE model", "value": "17 Timoshenko elements, 72 DOF, disc, ball bearing, gas bearing", "unit": "-",
     "source": "paper", "reference": "Pierart & Santos, Sec. 3", "note": ""},
    {"quantity": "gas bearing node", "value": "6 (0-based) = node 7", "unit": "-", "source": "paper",
     "reference": "Pierart & Santos, Eq. 9", "note": "24 zero rows above B_xx"},
    {"quantity": "B_xx, B_yy", "value": "9.2, 11", "unit": "N/V", "source": "paper",
     "reference": "Pierart & Santos, Eq. 9", "note": "default input matrix (controller-output volts)"},
    {"quantity": "Kp of cases A, C, D", "value": "2e5, -1e5, -1.5e5", "unit": "V/m", "source": "paper",
     "reference": "Pierart & Santos, Sec. 4.4", "note": ""},
    {"quantity": "filter corner N", "value": FILTER_N, "unit": "rad/s", "source": "reconstructed",
     "reference": "", "note": "not in the paper"},
    {"quantity": "piezo voltage range", "value": PIEZO_LIMIT_V, "unit": "V", "source": "reconstructed",
     "reference": "", "note": "with gapPerInput 0.15 um/V: 15 um of pin travel; sets the actuator force limit"},
    {"quantity": "linear film limit", "value": LINEAR_FILM_FRACTION, "unit": "C", "source": "defined",
     "reference": "", "note": "bearing amplitude up to which the linearised film is used (V&V row: force departure)"},
]


def Run(outDir, quick=False):
    """Run the study; write PNGs into outDir and return a :class:`StudyResult`."""
    import os
    outDir = Path(outDir)
    outDir.mkdir(parents=True, exist_ok=True)
    ctx = _Context(outDir=outDir, quick=quick, cache=None if os.environ.get("EXUROTOR_CACHE_DIR") else outDir / "cache",
                   plt=_Plt())
    t0 = time.perf_counter()
    _StepRig(ctx)
    gridError = None if quick else _StepGridConvergence(ctx)
    _StepCampbell(ctx)
    _StepSensitivity(ctx, _StepCalibration(ctx))
    _StepDampingMaps(ctx)
    table = _StepTable1(ctx)
    ident = _StepImpulses(ctx, table)
    _StepLimitCycles(ctx, table)
    validation = ValidationCases(quick=quick, rig=ctx.rig0, ident=ident, gridError=gridError)
    ctx.summary["validation"] = {"passed": int(sum(c.passed for c in validation)), "total": len(validation)}
    ctx.summary["time_s"] = time.perf_counter() - t0
    return StudyResult(name=NAME, title=TITLE, summary=ctx.summary, figures=ctx.figures, validation=validation,
                       provenance=PROVENANCE + list(ctx.rig0.provenance), notes=_Notes(ctx, table))


def _Notes(ctx, table):
    s, b0 = ctx.summary, table[0]
    cal = s["calibration"]
    lc = s["limitCycles"]["A"]
    f = lambda c: f"{b0[c].vertical:.3f}/{b0[c].horizontal:.3f}"   # noqa: E731
    return (
        "Rig geometry reconstructed (Fig. 1 of Pierart & Santos is not in the text). **Calibrated**: the injector feed "
        f"length l = {cal['feedLength_m'] * 1e3:.2f} mm and the ball-bearing support kxx, kyy = "
        f"{cal['supportStiffness_N_m'][0]:.3g}, {cal['supportStiffness_N_m'][1]:.3g} N/m, to case B (no control) and "
        "the stable range of Kp (Fig. 6). **Predicted**: cases A, C, D and the 2000/4000 rpm rows. "
        f"At 0 rpm (vertical/horizontal, measured B): B {f('B')}, C {f('C')}, D {f('D')}, A {f('A')} "
        f"({'unstable, as in the paper' if not b0['A'].stable else 'stable, unlike the paper'}). "
        f"Model gain limits: vertical {cal['gainLimits_V_m']['vertical'][0]:.3g} ... "
        f"{cal['gainLimits_V_m']['vertical'][1]:.3g} V/m, horizontal {cal['gainLimits_V_m']['horizontal'][0]:.3g} ... "
        f"{cal['gainLimits_V_m']['horizontal'][1]:.3g} V/m (paper -2.4e5 ... 1.1e5, -2.5e5 ... 1.0e5). "
        f"Case A grows until the actuator limit ({s['actuatorForceLimit_N'][1]:.0f} N, the film's force at the full "
        f"piezo stroke); its bearing amplitude is {lc['finalBearingOverClearance']:.2f} C: "
        f"{'inside' if lc['withinLinearFilm'] else 'outside'} the linear film model (limit {LINEAR_FILM_FRACTION:g} C).")


def ValidationCases(quick=False, rig=None, ident=None, gridError=None):
    """Validation rows of the rig study (without the Run data: the model's checks only; ``ident``: the
    identified damping of the impulse responses, ``gridError``: the film table's grid error, from Run)."""
    from ..analysis.modalanalysis import ModalAnalysis
    from ..builders.eigen import ExudynEigenvalues
    from ..builders.flexible import CreateFlexibleRotor
    from ..builders.system import NewSystem
    V = ValidationCase
    rig = rig or LoadGasBearingRig()
    out = []
    fit = rig.gasBearing.fits[0]
    out.append(V("rational fit max rel. error vs Reynolds table (0 rpm)", fit.fitError, 0.0, 1e-3, "second method", "-",
                 "3 poles, 0-1.5 kHz"))
    SC, mbs = NewSystem()
    CreateFlexibleRotor(mbs, rig.rotor, speed=0.0, bearingForm="connector")
    mbs.Assemble()
    le = ExudynEigenvalues(mbs)
    le = le[np.abs(le) > 1.0][:4]     # the extra coordinates' integration constants are zeros
    lm = ModalAnalysis(rig.rotor, 0.0, nModes=4).eigenvalues
    out.append(V("Exudyn vs matrix-path eigenvalues, 4 lowest (max rel.)", float(np.max(np.abs(le - lm) / np.abs(lm))),
                 0.0, 1e-6, "second method", "-", "same augmented matrices; eigen-solver round-off"))
    out.append(V(f"film force at {LINEAR_FILM_FRACTION:g} C vs linear K x (departure)", FilmNonlinearity(rig), 0.0, 0.1,
                 "second method", "-", "nonlinear static Reynolds solves; defines the linear-film limit"))
    if gridError is not None:
        out.append(V("rig film table: Richardson pair vs three-grid estimate (max rel. over K, D, B; 0/2000/4000 rpm)",
                     gridError, 0.0, 1e-2, "second method", "-",
                     "grids n, 2n, 4n refined at the orifices; table = pair (n, 2n) extrapolated at order 2"))
    if ident:
        for case, dd in ident.items():
            for d, v in dd.items():
                out.append(V(f"identified (Exudyn impulse) vs predicted damping, case {case}, {d}", v["identified"],
                             v["predicted"], 1e-2, "second method", "-",
                             "one damped sinusoid and one real exponential fitted after 15 ms; the zero-order hold "
                             "of the PD law at the 1e-5 s step changes the damping by < 0.1 % (discrete-time model)"))
    return out
