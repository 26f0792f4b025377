"""Study: flexible FE rotor on a ball bearing and a controllable gas bearing with PD control (seed 002).

The rig of ``models/gas_bearing_rig.toml`` (17 Timoshenko elements, disc, ball bearing, hybrid gas
bearing at node 6 = the seed's node 7) with the gas film from the Reynolds solver: the frequency
dependence enters through a rational fit realised with extra coordinates
(:class:`~exurotor.machines.gasbearingelement.FrequencyDependentBearing`). The study gives the Campbell
diagram and damping of the first four modes (seed Fig. 3), the damping maps over the PD gains on a
pseudo-modal 4-DOF reduced model (Figs. 5-6), Table 1 recomputed, Exudyn impulse responses of the
cases B, C, D with identified damping (Fig. 7) and the unstable case A growing to actuator
saturation (Fig. 9).

Conventions: x horizontal, y vertical (gravity -y); the error is ``e = r - y_s`` (reference r = 0,
y_s the disc displacement at the sensors), the PD voltage ``u = (Kp + Kd N s/(s + N)) e`` and the
actuator force on the rotor at the gas bearing ``F = B u`` (B > 0: +u pushes the rotor toward +x/+y).
"""

import math
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import InputError, ModelFileError
from ..io import ReadTomlFile
from ..plots import Pyplot as _Plt, SaveFigureInto as _Save
from ..analysis.identification import IdentifyDamping
from ..modelfiles import ModelFile
from .base import StudyResult, ValidationCase

NAME = "gas_bearing_rig"
TITLE = "Flexible rotor on a ball bearing and a controllable gas bearing: Campbell, PD control, Table 1"

__all__ = ["NAME", "TITLE", "Run", "ValidationCases", "LoadGasBearingRig", "GasBearingRig", "SEED_TABLE1",
           "SEED_TABLE2", "CASES", "SimulateImpulse"]

_TWO_PI = 2.0 * math.pi
_MODEL = ModelFile("gas_bearing_rig.toml")

#: seed Table 1 (theory) and Table 2 (experiment): {rpm: {case: (vertical, horizontal)}}
SEED_TABLE1 = {0: {"B": (0.029, 0.051), "C": (0.103, 0.137), "D": (0.167, 0.219)},
               2000: {"C": (0.099, 0.139), "D": (0.159, 0.227)},
               4000: {"C": (0.091, 0.142), "D": (0.146, 0.231)}}
SEED_TABLE2 = {0: {"B": (0.025, 0.050), "C": (0.131, 0.157), "D": (0.214, 0.208)},
               2000: {"C": (0.153, 0.215), "D": (0.119, 0.210)},
               4000: {"C": (0.157, 0.280), "D": (0.120, 0.220)}}
#: proportional gains of the seed's cases (V/m); B has no control
CASES = {"A": 2e5, "B": None, "C": -1e5, "D": -1.5e5}


@dataclass
class GasBearingRig:
    """The assembled rig: rotor model (with the gas bearing) and its data.

    Attributes:
        rotor: RotorModel with the ball bearing and the gas bearing (FrequencyDependentBearing or
            synchronous LinearBearing).
        gasBearing: the gas-bearing component in ``rotor.bearings``.
        bearing: the Reynolds GasBearing description (with the rig's overrides).
        table: CoefficientTable (frequencies x speeds) at the static load.
        gasNode, sensorNode: nodes (0-based).
        staticLoad: (Wx, Wy) on the gas bearing (N).
        measuredB: seed B_xx, B_yy (N/V); reynoldsB: the Reynolds model's B (2 x 2, N/V, 0 Hz, speed 0).
        raw: the parsed [gasBearingRig] table.
    """
    rotor: Any
    gasBearing: Any
    bearing: Any
    table: Any
    gasNode: int
    sensorNode: int
    staticLoad: tuple
    measuredB: np.ndarray
    reynoldsB: np.ndarray
    raw: dict = field(default_factory=dict)

    def InputMatrix(self, source="measured"):
        """B* (ndof x 2): force on x, y of the gas-bearing node per volt of (u_x, u_y)."""
        from ..checks import CheckChoice
        CheckChoice("source", source, ("measured", "reynolds"), "GasBearingRig.InputMatrix")
        Bs = np.zeros((self.rotor.ndof, 2))
        d = self.rotor.NodeDofs(self.gasNode)[:2]
        Bs[np.ix_(d, [0, 1])] = np.diag(self.measuredB) if source == "measured" else self.reynoldsB
        return Bs

    def OutputMatrix(self):
        """C (2 x ndof): x, y of the sensor node."""
        Cs = np.zeros((2, self.rotor.ndof))
        d = self.rotor.NodeDofs(self.sensorNode)[:2]
        Cs[0, d[0]] = Cs[1, d[1]] = 1.0
        return Cs


def _RigidMass(rotor):
    """Total mass and first moment sum m z (kg, kg m) from the rotor mass matrix (rigid translation)."""
    M = rotor.ConstantMatrices().M.toarray()
    n = rotor.nShaftDofs
    v = np.zeros(M.shape[0])
    v[1:n:4] = 1.0
    vz = np.zeros(M.shape[0])
    vz[1:n:4] = rotor.nodePositions
    vz[3:n:4] = 0.0
    # rotation compatible with the rigid tilt about x: y = z, thetaX = -1
    vz[2:n:4] = -1.0
    return float(v @ M @ v), float(v @ M @ vz)


def LoadGasBearingRig(path=None, model="frequency", speedsRpm=None, cacheDir=None, grid=None, overrides=None,
                      progress=False):
    """Load the rig (rotor TOML + [gasBearingRig] section) and build the gas-bearing component.

    Args:
        path: the rig file (default models/gas_bearing_rig.toml).
        model: 'frequency' (rational fit with extra coordinates) or 'synchronous' (K, D at w = Omega).
        speedsRpm: spin speeds (rpm) of the coefficient table (default [0]); more than one gives a
            speed-dependent component (linear interpolation between speeds).
        cacheDir: CoefficientTable cache folder (default $EXUROTOR_CACHE_DIR or ~/.cache/exurotor).
        grid: Reynolds Grid (default the file's ``grid``).
        overrides: dict to change ball-bearing stiffnesses ({'kxx': .., 'kyy': ..}) (calibration).
        progress: progress bar over the table speeds.

    Returns:
        :class:`GasBearingRig`.

    Example:
        >>> rig = LoadGasBearingRig()                           # doctest: +SKIP
        >>> rig.rotor.ndof, rig.gasNode                         # doctest: +SKIP
        (78, 6)
    """
    from ..checks import CheckChoice
    from ..machines.gasbearingelement import FrequencyDependentBearing, SynchronousGasBearing
    from ..model.modelio import RotorModelFromDict
    from ..model.rotor import RotorModel
    from ..reynolds.grid import Grid
    from ..reynolds.modelfile import LoadGasBearing
    from ..reynolds.tables import CoefficientTable

    CheckChoice("model", model, ("frequency", "synchronous"), "LoadGasBearingRig")
    p = Path(path) if path is not None else _MODEL
    data = ReadTomlFile(p)
    raw = data.pop("gasBearingRig", None)
    if not isinstance(raw, dict):
        raise ModelFileError(p, "gasBearingRig", "missing section (gasBearingFile, gasBearingNode, sensorNode)")
    if overrides:
        for k, v in overrides.items():
            data["bearing"][0][k] = float(v)
    base = RotorModelFromDict(data, source=str(p))
    nNodes = base.nNodes

    def Node(key):
        v = raw.get(key)
        if isinstance(v, bool) or not isinstance(v, int) or not 0 <= v < nNodes:
            raise ModelFileError(p, f"gasBearingRig.{key}", f"= {v!r}: must be an integer in [0, {nNodes - 1}]")
        return v
    gasNode, sensorNode = Node("gasBearingNode"), Node("sensorNode")
    bearing = LoadGasBearing(p.parent / str(raw.get("gasBearingFile", "gas_bearing.toml")))
    if "clearance" in raw:
        c = raw["clearance"]
        if isinstance(c, bool) or not isinstance(c, (int, float)) or not 0 < c < 1e-3:
            raise ModelFileError(p, "gasBearingRig.clearance", f"= {c!r}: allowed range (0, 1e-3) m")
        bearing = replace(bearing, clearance=float(c))
    # static load on the gas bearing: rotor weight shared by the two supports (statics)
    zb = float(base.nodePositions[base.bearings[0].node])
    zg = float(base.nodePositions[gasNode])
    m, mz = _RigidMass(base)
    g = float(raw.get("gravity", 9.81))
    if raw.get("staticLoad", "gravity") == "gravity":
        wy = -m * g * (zb - mz / m) / (zb - zg)
        load = (0.0, wy)
    else:
        load = tuple(float(v) for v in raw["staticLoad"])
    gr = grid or Grid(*[int(v) for v in raw.get("grid", [72, 24])])
    f0, f1, nf = raw.get("frequenciesHz", [0.0, 1500.0, 31])
    w = _TWO_PI * np.linspace(float(f0), float(f1), int(nf))
    rpm = [0.0] if speedsRpm is None else [float(v) for v in speedsRpm]
    speeds = np.array(rpm) * _TWO_PI / 60.0
    table = CoefficientTable.Compute(bearing, w, speeds=speeds, load=load, grid=gr, cacheDir=cacheDir,
                                     progress=progress)
    if model == "frequency":
        gb = FrequencyDependentBearing.FromTable(gasNode, table, nPoles=int(raw.get("nPoles", 3)))
    else:
        if speeds.size > 1 and speeds[-1] > w[-1]:
            raise InputError(f"LoadGasBearingRig: synchronous model needs frequencies up to the top speed "
                             f"{speeds[-1]:g} rad/s; the table stops at {w[-1]:g} rad/s")
        gb = SynchronousGasBearing(gasNode, table)
    rotor = RotorModel(base.shaft, discs=base.discs, bearings=list(base.bearings) + [gb],
                       unbalances=base.unbalances, pointMasses=base.pointMasses, name=base.name,
                       materials=base.materials, axialOffset=base.axialOffset, provenance=base.provenance)
    mb = np.asarray(raw.get("measuredInputMatrix", [9.2, 11.0]), float)
    rb = table.activeForce[0, 0].real.copy()
    return GasBearingRig(rotor=rotor, gasBearing=gb, bearing=bearing, table=table, gasNode=gasNode,
                         sensorNode=sensorNode, staticLoad=load, measuredB=mb, reynoldsB=rb, raw=raw)


# ---------------------------------------------------------------------------------------------------------
# closed-loop damping of the first vertical / horizontal modes (full model)

def FirstModes(lam, vec, outputC, nModes=2, zero=1e-3):
    """(vertical, horizontal) damping factors and eigenvalues of the lowest y- and x-dominated modes.

    Args:
        lam, vec: eigenvalues / eigenvectors of a closed (or open) loop whose first states are the plant's.
        outputC: sensor matrix (2 x nPlant) rows x, y.

    A mode is vertical if |y| > |x| at the sensor. Unstable modes give damping < 0.
    """
    nP = outputC.shape[1]
    # oscillatory, not the overdamped poles of the extra coordinates and the filter
    osc = np.nonzero((lam.imag > 1.0) & (np.abs(lam) > zero) & (-lam.real < 0.5 * np.abs(lam)))[0]
    osc = osc[np.argsort(lam.imag[osc])]
    out = {}
    for k in osc:
        s = outputC @ vec[:nP, k]
        d = "vertical" if abs(s[1]) > abs(s[0]) else "horizontal"
        if d not in out:
            out[d] = lam[k]
        if len(out) == 2:
            break
    z = {d: float(-v.real / abs(v)) for d, v in out.items()}
    return z, out


def ClosedLoopTable(rig, speedRpm, Kp, Kd=0.0, N=1e4, source="measured"):
    """Full-model closed-loop damping {vertical, horizontal} and stability at one speed (Kp None: open loop)."""
    from ..control.pd import ClosedLoopModes, RotorStateSpace
    A, B, C = RotorStateSpace(rig.rotor, speedRpm * _TWO_PI / 60.0, rig.InputMatrix(source), rig.OutputMatrix())
    lam, vec = ClosedLoopModes(A, B, C, 0.0 if Kp is None else Kp, Kd, N)
    z, ev = FirstModes(lam, vec, C)
    scale = np.max(np.abs(lam))
    live = np.abs(lam) > 1e-9 * scale
    z["stable"] = bool(np.all(lam.real[live] < 0))
    z["eigenvalues"] = {k: [float(v.real), float(v.imag)] for k, v in ev.items()}
    return z


# ---------------------------------------------------------------------------------------------------------
# Exudyn time domain: PD with zero-order hold, actuator saturation

def _ActuatorLaw(gain, axis):
    from ..laws.base import FLOAT_OPS, LateralLaw

    class ActuatorForce(LateralLaw):
        """Actuator force F = gain * u on one axis (N), u the control voltage (V)."""
        symbolic = False
        usesControl = True

        def Force(self, x, y, vx, vy, speed=0.0, u=0.0, ops=FLOAT_OPS):
            return (gain * u, 0.0) if axis == 0 else (0.0, gain * u)
    return ActuatorForce()


def SimulateImpulse(rig, Kp=None, Kd=0.0, N=1e4, speedRpm=0.0, impulse=(1e-3, 1e-3), endTime=0.06,
                    stepSize=1e-5, uMax=100.0, source="measured"):
    """Impulse response of the rig in Exudyn with the PD law and an actuator voltage limit.

    The impulse (N s, on x and y of the sensor node) is the initial velocity ``q'(0) = M^-1 P``. Each
    step the pre-step function reads the disc displacement, forms ``e = 0 - y``, updates the
    filter state exactly for one step (zero-order hold) and sets ``u = clip(Kp e + Kd N (e - z_f),
    -uMax, uMax)``; the actuator force ``B u`` acts on the gas-bearing node. GeneralizedAlpha with
    spectral radius 1 (no numerical damping).

    Returns:
        dict 't', 'x', 'y' (disc, m), 'ux', 'uy' (V), 'saturated' (bool), 'wallTime' (s).
    """
    from ..builders.controls import AddControlInput
    from ..builders.flexible import CreateFlexibleRotor
    from ..builders.simulate import SimulateTime
    from ..builders.system import NewSystem, NodeCoordinates
    from ..checks import CheckPositive
    from ..control.pd import PDController
    pd = PDController(0.0 if Kp is None else Kp, Kd, N)
    uMax = CheckPositive("uMax", uMax, where="SimulateImpulse")
    rotor = rig.rotor
    M = rotor.Matrices(0.0).M.toarray()
    P = np.zeros(rotor.ndof)
    d = rotor.NodeDofs(rig.sensorNode)
    P[d[0]], P[d[1]] = impulse
    v0 = np.linalg.solve(M, P)
    Bm = np.diag(rig.measuredB) if source == "measured" else rig.reynoldsB
    SC, mbs = NewSystem()
    laws = [] if Kp is None else [(rig.gasNode, _ActuatorLaw(float(Bm[0, 0]), 0), "ux"),
                                  (rig.gasNode, _ActuatorLaw(float(Bm[1, 1]), 1), "uy")]
    items = CreateFlexibleRotor(mbs, rotor, speed=speedRpm * _TWO_PI / 60.0, stationLaws=laws,
                                sensorNodes=[rig.sensorNode], initialVelocity=v0)
    log = {"t": [], "ux": [], "uy": [], "sat": False}
    if Kp is not None:
        nd, (ix, iy) = items.NodeCoordinates(rig.sensorNode)
        st = {"z": [0.0, 0.0], "t": 0.0}
        alpha = 1.0 - math.exp(-pd.N * stepSize)

        def Control(mbs, t):
            q = NodeCoordinates(mbs, nd)
            out = []
            for k, i in enumerate((ix, iy)):
                e = -float(q[i])
                u = pd.Kp * e + pd.Kd * pd.N * (e - st["z"][k])
                st["z"][k] += alpha * (e - st["z"][k])
                if abs(u) > uMax:
                    log["sat"] = True
                    u = math.copysign(uMax, u)
                out.append(u)
            mbs.variables["uy"] = out[1]
            log["t"].append(t)
            log["ux"].append(out[0])
            log["uy"].append(out[1])
            return out[0]
        AddControlInput(mbs, "ux", Control)
    mbs.Assemble()
    res = SimulateTime(mbs, endTime, stepSize=stepSize, solver="GeneralizedAlpha", spectralRadius=1.0,
                       progress=False)
    t, x, y = items.Displacement(rig.sensorNode)
    return {"t": t, "x": x, "y": y, "tu": np.array(log["t"]), "ux": np.array(log["ux"]),
            "uy": np.array(log["uy"]), "saturated": log["sat"], "wallTime": res.wallTime}


# ---------------------------------------------------------------------------------------------------------
# the study

#: PD derivative filter corner used throughout (rad/s); the seed does not give N
FILTER_N = 1e4
#: actuator voltage limit (V) of the PD law in the time domain (piezo amplifier range, reconstructed)
U_MAX = 100.0

#: the study's own choices; the rig's parameters carry their provenance in models/gas_bearing_rig.toml
STUDY_PROVENANCE = [
    {"quantity": "derivative filter N", "value": FILTER_N, "unit": "rad/s", "source": "reconstructed",
     "note": "not in the paper"},
    {"quantity": "actuator limit", "value": U_MAX, "unit": "V", "source": "reconstructed", "note": "piezo amplifier range, +-"},
]


def Provenance(rig):
    """Provenance rows: the rig model file's (through the rotor model) and the study's own choices."""
    from ..model.provenance import ReadProvenance
    return list(rig.rotor.provenance) + ReadProvenance(STUDY_PROVENANCE, __name__)


def Run(outDir, quick=False):
    """Run the study; write PNGs into outDir and return a :class:`StudyResult`."""
    from ..analysis.campbell import Campbell
    from ..control.pd import DampingMap, RotorStateSpace, StableRange
    from ..control.reduction import PseudoModalReduction
    from ..progress import Progress

    plt = _Plt()
    outDir = Path(outDir)
    outDir.mkdir(parents=True, exist_ok=True)
    cache = outDir / "cache"
    import os
    if os.environ.get("EXUROTOR_CACHE_DIR"):
        cache = None
    figures, summary = [], {}
    t0 = time.perf_counter()
    rpmTable = [0, 2000, 4000, 6000, 9000, 12000, 15000, 18000] if not quick else [0, 2000, 4000, 9000, 18000]
    rig = LoadGasBearingRig(speedsRpm=rpmTable, cacheDir=cache, progress=True)
    rig0 = LoadGasBearingRig(cacheDir=cache)
    summary["rig"] = {"ndof": rig.rotor.ndof, "nShaftDofs": rig.rotor.nShaftDofs, "mass_kg": rig.rotor.mass,
                      "staticLoad_N": list(rig.staticLoad), "gasNode": rig.gasNode, "sensorNode": rig.sensorNode,
                      "fitErrors": [float(f.fitError) for f in rig.gasBearing.fits],
                      "reynoldsB_N_V": rig0.reynoldsB.tolist(), "measuredB_N_V": rig0.measuredB.tolist(),
                      "filterN_rad_s": FILTER_N, "uMax_V": U_MAX}

    # --- Campbell and damping of the first four modes (seed Fig. 3) ------------------------------------
    speeds = np.linspace(0.0, 300.0, 31 if quick else 61) * _TWO_PI
    cr = Campbell(rig.rotor, speeds, nModes=14, method="dense", track=False, keepShapes=False)
    # the first four oscillatory modes; the poles of the extra coordinates (zeta ~ 1) are not modes
    fq = np.full((speeds.size, 4), np.nan)
    zt = np.full((speeds.size, 4), np.nan)
    for i in range(speeds.size):
        ok = np.nonzero(np.isfinite(cr.dampingRatios[i]) & (np.abs(cr.dampingRatios[i]) < 0.5))[0][:4]
        fq[i, :ok.size] = cr.dampedFrequencies[i, ok]
        zt[i, :ok.size] = cr.dampingRatios[i, ok]
    fig, axs = plt.subplots(1, 2, figsize=(12, 4))
    for j in range(4):
        axs[0].plot(speeds / _TWO_PI, fq[:, j] / _TWO_PI, ".", ms=4, label=f"mode {j + 1}")
        axs[1].plot(speeds / _TWO_PI, zt[:, j], ".", ms=4, label=f"mode {j + 1}")
    axs[0].plot(speeds / _TWO_PI, speeds / _TWO_PI, "k--", lw=0.8, label="1x")
    axs[0].set_xlabel("speed (Hz)")
    axs[0].set_ylabel("damped frequency (Hz)")
    axs[1].set_xlabel("speed (Hz)")
    axs[1].set_ylabel("damping factor (-)")
    for ax in axs:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    figures.append((_Save(fig, outDir, "campbell.png"),
                    "Campbell diagram (left) and damping factors (right) of the first four modes, 0-300 Hz, gas "
                    "film with frequency-dependent coefficients (3-pole rational fit, extra coordinates); seed Fig. 3."))
    summary["campbell"] = {"speeds_Hz": (speeds / _TWO_PI).tolist(),
                           "frequencies_Hz": np.round(fq / _TWO_PI, 4).tolist(),
                           "dampingRatios": np.round(zt, 6).tolist(), "time_s": cr.info["time_s"],
                           "minDampingFirstFour": float(np.nanmin(zt)),
                           "firstUnstableSpeed_Hz": (float(speeds[np.nonzero(np.nanmin(zt, axis=1) < 0)[0][0]] / _TWO_PI)
                                                     if np.any(np.nanmin(zt, axis=1) < 0) else None)}

    # --- reduced model and damping maps (seed Figs. 5-6) ------------------------------------------------
    A, B, C = RotorStateSpace(rig0.rotor, 0.0, rig0.InputMatrix(), rig0.OutputMatrix())
    red = PseudoModalReduction(A, B, C, nModes=4)
    dirs = ["vertical" if abs(red.C[1, 2 * m:2 * m + 2]).sum() > abs(red.C[0, 2 * m:2 * m + 2]).sum()
            else "horizontal" for m in range(4)]
    mv, mh = dirs.index("vertical"), dirs.index("horizontal")
    nG = 50
    kp = np.linspace(-2e6, 1e6, nG)
    kd = np.linspace(-300.0, 300.0, nG)
    dm = DampingMap(red, kp, kd, FILTER_N, modeStates=[[2 * mv, 2 * mv + 1], [2 * mh, 2 * mh + 1]])
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    zz = np.where(dm["stable"], dm["damping"][..., 0], np.nan)
    cs = ax.contourf(kp, kd, zz, 30, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="damping factor, first vertical mode")
    ax.contour(kp, kd, dm["stable"].astype(float), [0.5], colors="r", linewidths=1)
    for c, g in CASES.items():
        g = 0.0 if g is None else g
        ax.plot([g], [0.0], "wo", ms=4)
        ax.annotate(c, (g, 0.0), color="w", xytext=(3, 3), textcoords="offset points")
    ax.set_xlabel("Kp (V/m)")
    ax.set_ylabel("Kd (V s/m)")
    ax.set_title("0 rpm, 8 bar; white: unstable (red line: stability limit)", fontsize=9)
    figures.append((_Save(fig, outDir, "damping_map_kp_kd.png"),
                    "Damping factor of the first vertical mode over (Kp, Kd) on the 4-mode reduced model, "
                    f"N = {FILTER_N:g} rad/s, measured B (seed Fig. 5). Blank: closed loop unstable."))
    kpMeasured = np.linspace(-3e6, 1.5e6, 451)
    ranges = {}
    fig, axs = plt.subplots(1, 2, figsize=(12, 4))
    for src, ls in (("measured", "-"), ("reynolds", "--")):
        Bsrc = rig0.InputMatrix(src)
        # the loop depends on B * Kp: scan the same range of B * Kp for each B (a smaller B needs
        # larger gains), so that neither range is cut by the scan
        scale = float(np.abs(rig0.InputMatrix("measured")).max() / np.abs(Bsrc).max())
        kp1 = kpMeasured * scale
        A2, B2, C2 = RotorStateSpace(rig0.rotor, 0.0, Bsrc, rig0.OutputMatrix())
        r2 = PseudoModalReduction(A2, B2, C2, nModes=4)
        m1 = DampingMap(r2, kp1, [0.0], FILTER_N, modeStates=[[2 * mv, 2 * mv + 1], [2 * mh, 2 * mh + 1]])
        z = m1["damping"][0]
        st = m1["stable"][0]
        rr = {}
        for k, (d, ax) in enumerate((("vertical", axs[0]), ("horizontal", axs[1]))):
            ax.plot(kp1, np.where(st, z[:, k], np.nan), ls, label=f"{src} B")
            zb = z[np.argmin(np.abs(kp1)), k]
            stable = StableRange(kp1, st & (z[:, k] > 0))
            better = StableRange(kp1, st & (z[:, k] >= zb - 1e-12))
            # a range that reaches the end of the scan is a bound of the scan, not of the system
            edge = [bool(r is not None and (r[0] <= kp1[0] or r[1] >= kp1[-1])) for r in (stable, better)]
            rr[d] = {"stable_V_m": stable, "improving_V_m": better, "scanRange_V_m": [float(kp1[0]), float(kp1[-1])],
                     "stableReachesScanEnd": edge[0], "improvingReachesScanEnd": edge[1]}
        ranges[src] = rr
    for ax, d in zip(axs, ("vertical", "horizontal")):
        for c, g in CASES.items():
            ax.axvline(0.0 if g is None else g, color="k", lw=0.5, alpha=0.5)
            ax.text(0.0 if g is None else g, ax.get_ylim()[1] * 0.95, c, fontsize=8)
        ax.set_xlabel("Kp (V/m), Kd = 0")
        ax.set_ylabel(f"damping factor, first {d} mode")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    figures.append((_Save(fig, outDir, "damping_vs_kp.png"),
                    "Damping factor of the first vertical (left) and horizontal (right) mode vs Kp (Kd = 0), 0 rpm, "
                    "measured B (solid) and Reynolds-model B (dashed); gaps: unstable (seed Fig. 6)."))
    summary["stableKpRanges"] = ranges
    summary["seedKpRanges"] = {"vertical_improving_V_m": [-2.4e5, 1.1e5], "horizontal_improving_V_m": [-2.5e5, 1.0e5]}
    summary["dampingMap"] = {"Kp": kp.tolist(), "Kd": kd.tolist(), "nStable": int(dm["stable"].sum())}

    # reduction accuracy: two lowest modes, closed loop C and D (full vs reduced)
    from ..control.pd import ClosedLoopModes, ModeDamping
    acc = {}
    for case in ("B", "C", "D", "A"):
        g = CASES[case] or 0.0
        lf, vf = ClosedLoopModes(A, B, C, g, 0.0, FILTER_N)
        zf, ef = FirstModes(lf, vf, C)
        lr, vr = ClosedLoopModes(red.A, red.B, red.C, g, 0.0, FILTER_N)
        zr, er = ModeDamping(lr, vr, 8, [[2 * mv, 2 * mv + 1], [2 * mh, 2 * mh + 1]])
        acc[case] = {d: {"full": [float(ef[d].real), float(ef[d].imag)], "reduced": [float(er[k].real), float(er[k].imag)],
                         "relError": float(abs(er[k] - ef[d]) / abs(ef[d]))}
                     for k, d in enumerate(("vertical", "horizontal"))}
    summary["reductionAccuracy"] = acc

    # --- Table 1 recomputed --------------------------------------------------------------------------
    table, tableR = {}, {}
    for rpm in (0, 2000, 4000):
        table[rpm], tableR[rpm] = {}, {}
        for case in ("A", "B", "C", "D"):
            table[rpm][case] = ClosedLoopTable(rig, rpm, CASES[case], 0.0, FILTER_N)
            tableR[rpm][case] = ClosedLoopTable(rig, rpm, CASES[case], 0.0, FILTER_N, source="reynolds")
    summary["dampingFactors"] = {str(r): {c: {"vertical": v["vertical"], "horizontal": v["horizontal"],
                                              "stable": v["stable"]} for c, v in d.items()} for r, d in table.items()}
    summary["dampingFactorsReynoldsB"] = {str(r): {c: {"vertical": v["vertical"], "horizontal": v["horizontal"]}
                                                   for c, v in d.items()} for r, d in tableR.items()}
    rows = []
    for rpm, cs in SEED_TABLE1.items():
        for case, (v1, h1) in cs.items():
            v2, h2 = SEED_TABLE2[rpm][case]
            m = table[rpm][case]
            rows.append({"rpm": rpm, "case": case, "model_v": m["vertical"], "model_h": m["horizontal"],
                         "seedTheory_v": v1, "seedTheory_h": h1, "seedExp_v": v2, "seedExp_h": h2,
                         "errTheory_v": (m["vertical"] - v1) / v1, "errTheory_h": (m["horizontal"] - h1) / h1,
                         "errExp_v": (m["vertical"] - v2) / v2, "errExp_h": (m["horizontal"] - h2) / h2})
    summary["table1"] = rows

    # --- Exudyn impulse responses (seed Fig. 7) and case A (Fig. 9) ------------------------------------
    ident = {}
    fig, axs = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    sims = {}
    for case, col in Progress(list(zip(("B", "C", "D"), ("r", "b", "g"))), desc="impulse responses"):
        r = SimulateImpulse(rig0, CASES[case], 0.0, FILTER_N, endTime=0.04 if quick else 0.06, uMax=U_MAX)
        sims[case] = r
        pred = table[0][case]
        ident[case] = {}
        for d, sig, ax in (("vertical", r["y"], axs[0]), ("horizontal", r["x"], axs[1])):
            lam = complex(*pred["eigenvalues"][d])
            zi, wi = IdentifyDamping(r["t"], sig, [(pred[d], lam.imag), (0.09, 2.3 * lam.imag)])
            ident[case][d] = {"identified": zi, "predicted": pred[d], "relError": (zi - pred[d]) / pred[d],
                              "frequency_Hz": wi / _TWO_PI}
            ax.plot(r["t"] * 1e3, sig * 1e6, col, lw=0.8, label=f"case {case}: zeta = {zi:.3f}")
    for ax, d in zip(axs, ("vertical (y)", "horizontal (x)")):
        ax.set_ylabel(f"disc {d} (um)")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    axs[1].set_xlabel("time (ms)")
    figures.append((_Save(fig, outDir, "impulse_response.png"),
                    "Exudyn impulse response of the disc at 0 rpm: no control (B, red), Kp = -1e5 V/m (C, blue), "
                    "-1.5e5 V/m (D, green), with the damping factor identified by a damped-sinusoid fit (seed Fig. 7)."))
    summary["identifiedDamping"] = ident

    # case A, and the model's own unstable gain, until saturation
    thr = ranges["measured"]["vertical"]["stable_V_m"]
    kpU = 2.5 * thr[1] if thr else 1.5e6
    fig, axs = plt.subplots(1, 2, figsize=(12, 4))
    caseA = {}
    for ax, (lbl, g, T) in zip(axs, (("A (Kp = 2e5 V/m)", CASES["A"], 0.06), (f"model-unstable Kp = {kpU:.3g} V/m", kpU,
                                                                             0.12 if quick else 0.2))):
        r = SimulateImpulse(rig0, g, 0.0, FILTER_N, endTime=T, uMax=U_MAX, impulse=(0.0, 1e-2))
        ax.plot(r["t"] * 1e3, r["y"] * 1e6, lw=0.6)
        ax2 = ax.twinx()
        ax2.plot(r["tu"] * 1e3, r["uy"], "r", lw=0.4, alpha=0.6)
        ax2.set_ylabel("u_y (V)", color="r")
        ax.set_xlabel("time (ms)")
        ax.set_ylabel("disc vertical (um)")
        ax.set_title(lbl + (", saturated" if r["saturated"] else ""), fontsize=9)
        caseA[lbl] = {"Kp": g, "saturated": bool(r["saturated"]), "maxDisplacement_um": float(np.max(np.abs(r["y"])) * 1e6),
                      "finalAmplitude_um": float(np.max(np.abs(r["y"][r["t"] > 0.8 * T])) * 1e6)}
    figures.append((_Save(fig, outDir, "case_a_saturation.png"),
                    f"Time response with Kp = 2e5 V/m (case A, left) and with a gain beyond the model's own stability "
                    f"limit (right), PD voltage limited to +-{U_MAX:g} V (seed Fig. 9)."))
    summary["caseA"] = caseA

    validation = ValidationCases(quick=quick, rig=rig0, table=table, ident=ident, acc=acc)
    summary["validation"] = {"passed": int(sum(c.passed for c in validation)), "total": len(validation)}
    summary["time_s"] = time.perf_counter() - t0
    b0 = table[0]
    agree = (not b0["A"]["stable"]) and b0["C"]["vertical"] > b0["B"]["vertical"] and b0["D"]["vertical"] > b0["C"]["vertical"]
    notes = (
        "Rig geometry reconstructed (seed Fig. 1 is not in the text); only the ball-bearing support stiffnesses are "
        "calibrated, to Table 1 case B at 0 rpm. Cases C, D and the other speeds are predictions. "
        f"With the measured B the model gives, at 0 rpm, B: {b0['B']['vertical']:.3f}/{b0['B']['horizontal']:.3f}, "
        f"C: {b0['C']['vertical']:.3f}/{b0['C']['horizontal']:.3f}, D: {b0['D']['vertical']:.3f}/{b0['D']['horizontal']:.3f} "
        f"(vertical/horizontal), A: {b0['A']['vertical']:.3f}/{b0['A']['horizontal']:.3f} "
        f"({'unstable' if not b0['A']['stable'] else 'stable'}). "
        + ("This agrees with the seed qualitatively. " if agree else
           "The trend agrees with the seed (negative Kp adds damping, positive Kp removes it) but the effect is about "
           "5-6 times smaller: case A is still stable and C, D add much less damping than the seed reports; the model's "
           "stability limits in Kp are about 6 times wider than the seed's. The reconstructed gas film (about 2e7 N/m) "
           "is much stiffer relative to the actuator (B Kp ~ 1e6 N/m) than the seed's appears to be. ")
        + f"The Reynolds model's B ({rig0.reynoldsB[0, 0]:.2f}, {rig0.reynoldsB[1, 1]:.2f} N/V) is 5-6 times smaller "
        "than the measured one, and shrinks the control effect further.")
    return StudyResult(name=NAME, title=TITLE, summary=summary, figures=figures, validation=validation,
                       provenance=Provenance(rig), notes=notes)


def ValidationCases(quick=False, rig=None, table=None, ident=None, acc=None):
    """Validation rows of the rig study (fast subset without the Run data: ~10 s)."""
    from ..analysis.modalanalysis import ModalAnalysis
    from ..control.pd import ClosedLoopModes, RotorStateSpace
    from ..control.reduction import PseudoModalReduction
    V = ValidationCase
    rig = rig or LoadGasBearingRig()
    out = []
    z = ClosedLoopTable(rig, 0.0, None)
    out.append(V("case B vertical damping (calibrated)", z["vertical"], 0.029, 1e-4, "paper", "-",
                 "calibration target, seed Table 1"))
    out.append(V("case B horizontal damping (calibrated)", z["horizontal"], 0.051, 1e-4, "paper", "-",
                 "calibration target, seed Table 1"))
    fit = rig.gasBearing.fits[0]
    out.append(V("rational fit max rel. error vs Reynolds table (0 rpm)", fit.fitError, 0.0, 1e-4, "second method", "-",
                 "3 poles, 0-1.5 kHz"))
    # Exudyn eigenvalues of the augmented model vs matrix path
    from ..builders.eigen import ExudynEigenvalues
    from ..builders.flexible import CreateFlexibleRotor
    from ..builders.system import NewSystem
    SC, mbs = NewSystem()
    CreateFlexibleRotor(mbs, rig.rotor, speed=0.0)
    mbs.Assemble()
    le = ExudynEigenvalues(mbs)
    le = le[np.abs(le) > 1.0][:4]     # the extra coordinates' integration constants are zeros
    lm = ModalAnalysis(rig.rotor, 0.0, nModes=4).eigenvalues
    out.append(V("Exudyn vs matrix-path eigenvalues, 4 lowest (max rel.)", float(np.max(np.abs(le - lm) / np.abs(lm))), 0.0,
                 1e-6, "second method", "-", "same augmented matrices; eigen-solver round-off"))
    A, B, C = RotorStateSpace(rig.rotor, 0.0, rig.InputMatrix(), rig.OutputMatrix())
    red = PseudoModalReduction(A, B, C, nModes=4)
    for case in ("C", "D"):
        lf, vf = ClosedLoopModes(A, B, C, CASES[case], 0.0, FILTER_N)
        zf, ef = FirstModes(lf, vf, C)
        lr, vr = ClosedLoopModes(red.A, red.B, red.C, CASES[case], 0.0, FILTER_N)
        lr = lr[lr.imag > 0]
        for d in ("vertical", "horizontal"):
            near = lr[np.argmin(np.abs(lr - ef[d]))]
            out.append(V(f"reduced vs full closed-loop eigenvalue, case {case}, first {d} mode", abs(near),
                         abs(ef[d]), 1e-2, "second method", "rad/s", "4-mode pseudo-modal model; spill-over of truncated modes"))
    if ident:
        for case, dd in ident.items():
            for d, v in dd.items():
                out.append(V(f"identified (Exudyn impulse) vs predicted damping, case {case}, {d}", v["identified"],
                             v["predicted"], 5e-2, "second method", "-",
                             "zero-order hold of the PD law at the 1e-5 s step; fit of 2 damped sinusoids"))
    return out
