"""Study: semi-active optimal control (Pontryagin) of the blower rotor with an MRF damper (seed 000).

Matrix path (pure numpy/scipy, :mod:`exurotor.studies.blower_matrix`): Campbell diagram with and
without the passive MRF damper, the two cases of the paper reduced to real SDOF oscillators
(A: 1B near resonance at 3080 rpm; B: 1F under the unbalance at 6600 rpm), no damping vs best passive
vs OCT vs numerical optimisation, the map E_OCT/E_passive and the reduction as the authority grows.

Exudyn part: the rigid rotor (``CreateRigidRotor``, 4 lateral DOF on an Rxyz node, PD-prescribed spin)
with the two rubber bearings and the MRF damper law as a third connector. Its linearisation is checked
against the matrix Campbell diagram; then the periodic OCT switching schedule of case B is applied in a
time simulation, locked to the rotor angle: a pre-step user function (``AddControlInput``) reads the spin
angle, looks up the schedule and sets the coil current that the MRF connector reads (zero-order hold).
The bearing vibration RMS is compared with the passive damper (c_MR = c_max) and with no damper
(c_MR = 0), and each Exudyn run is checked against a second method, the exact periodic steady state of
the same linear time-periodic 4-DOF system (:func:`PeriodicScheduleResponse`, matrix exponentials).

Two explicit conventions for where the forces act (:func:`ConventionModel`):

* ``'paper'``: control force, unbalance and the case-A force at the mass centre (the paper's force
  vector has them in the translational rows only);
* ``'consistent'``: the damper and the case-A force at bearing 1, the unbalance at the impeller station
  (:data:`IMPELLER_POSITION`, reconstructed).

The model file itself (``models/blower_R2.toml``) has the damper at bearing 1 and the unbalance at the
mass centre (``'modelFile'``, the numbers of docs/blower.md section 4).
"""

import dataclasses
import math
import time
from pathlib import Path

import numpy as np

from ..checks import CheckChoice, CheckFinite, CheckInteger, CheckNonNegative, CheckPositive
from ..errors import InputError, NumericalError
from ..plots import Pyplot as _Plt, SaveFigureInto as _Save
from ..progress import Progress
from .base import StudyResult, ValidationCase

NAME = "blower_mrf"
TITLE = "Blower rotor with an MRF damper: semi-active optimal control (Pontryagin), matrix path and Exudyn"

__all__ = ["NAME", "TITLE", "Run", "ValidationCases", "IMPELLER_POSITION", "CONVENTIONS", "ConventionModel",
           "ConventionCases", "OctSchedule", "PeriodicScheduleResponse", "ExudynCampbellCheck",
           "ExudynScheduleRun", "ScheduleComparison", "Provenance"]

#: axial position (m) of the impeller (unbalance station of the 'consistent' convention), from the mass
#: centre, outboard (z > 0). Reconstructed: an impeller of about 2/3 of the mass with the shaft centred
#: between the bearings puts it about 75 mm outboard; the paper gives no station.
IMPELLER_POSITION = 0.075

CONVENTIONS = ("paper", "consistent", "modelFile")

_RPM = 2.0 * math.pi / 60.0
_CASE_B_RPM = 6600.0


def _Model(model):
    from ..machines.blower import LoadBlowerModel
    return LoadBlowerModel(model) if isinstance(model, (str, Path)) else model


# ------------------------------------------------------------------------------------------------
# conventions and the matrix-path cases

def ConventionModel(model="R2", convention="consistent", impellerPosition=IMPELLER_POSITION):
    """The blower model with the point of action of the control force and the unbalance station set.

    Args:
        model: a BlowerModel or a model name ('R2', 'R1').
        convention: 'paper' (damper and unbalance at the mass centre), 'consistent' (damper at the
            model's MRF bearing, unbalance at ``impellerPosition``) or 'modelFile' (as in the file).
        impellerPosition: z (m) of the unbalance for 'consistent' (relative to the model's origin).

    Returns:
        BlowerModel (a copy; ``mrfPosition`` and ``rotor.unbalancePosition`` set).

    Example:
        >>> b = ConventionModel("R2", "paper")
        >>> b.mrfPosition, b.rotor.unbalancePosition
        (0.0, 0.0)
    """
    from ..model.rigidrotor import RigidRotorModel
    b = _Model(model)
    conv = CheckChoice("convention", convention, CONVENTIONS, where="ConventionModel")
    zi = CheckFinite("impellerPosition", impellerPosition, where="ConventionModel")
    r = b.rotor
    if conv == "modelFile":
        return b
    zc = r.centerOfMass
    zu = zc if conv == "paper" else zi
    zd = zc if conv == "paper" else b.rotor.bearings[b.mrfBearing].axialPosition
    rotor = RigidRotorModel(mass=r.mass, polarInertia=r.polarInertia, diametralInertia=r.diametralInertia,
                            bearings=list(r.bearings), centerOfMass=zc, unbalanceMagnitude=r.unbalanceMagnitude,
                            unbalancePhase=r.unbalancePhase, unbalancePosition=zu, name=f"{r.name} ({conv})")
    return dataclasses.replace(b, rotor=rotor, mrfPosition=float(zd))


def ConventionCases(model="R2", convention="consistent", nPieces=256, nPeriodsHistory=40):
    """Cases A and B (:func:`~exurotor.studies.blower_matrix.CompareControls`) in one convention.

    Returns:
        dict 'A', 'B' (CompareControls results), 'model' (the convention's BlowerModel).
    """
    from .blower_matrix import CompareControls
    b = ConventionModel(model, convention)
    return {"model": b, "A": CompareControls(b, "A", nPieces=nPieces, nPeriodsHistory=nPeriodsHistory),
            "B": CompareControls(b, "B", nPieces=nPieces, nPeriodsHistory=nPeriodsHistory)}


def _CaseSummary(cc):
    """The relative energy changes of one CompareControls result (negative = reduction)."""
    keys = ("passiveVsNone", "octVsPassive", "octVsNone", "numOptVsPassive")
    out = {k: float(cc[k] - 1.0) for k in keys}
    mc = cc["modal"]
    out.update(energyRatios={k: float(cc[k]) for k in keys},
               energyJ={"none": cc["energyNoneJ"], "passive": cc["energyPassiveJ"], "oct": cc["energyOCTJ"],
                        "numOpt": cc["energyNumOptJ"]},
               zeta=cc["zeta"], rho=cc["rho"], wMax=cc["wMax"], octDuty=cc["octDuty"],
               octSwitchesPerPeriod=cc["octSwitches"], mode=mc["mode"], speedRpm=mc["speedRpm"],
               frequencyHz=mc["frequencyHz"], modalMass_kg=mc["mass"], modalShares=dict(zip(mc["names"], mc["shares"])),
               modalSumError=mc["modalSumError"], controlFactor=mc["controlFactor"])
    return out


# ------------------------------------------------------------------------------------------------
# the OCT schedule locked to the rotor angle

def OctSchedule(caseB, stepsPerPeriod=128, maxCurrent=None, mrfMax=None):
    """Periodic OCT switching schedule of case B sampled on the rotor angle.

    The SDOF modal force is F cos(nu t - phi) and the dimensionless OCT solution w(tau) is computed for
    the forcing cos(rho tau), so the piece of the schedule active at rotor angle theta = Omega t (unbalance
    phase 0, nu = Omega) is k = floor(((theta - phi) mod 2 pi) / (2 pi) * N). The value on each of the
    ``stepsPerPeriod`` equal angle steps is taken at the step midpoint; the SDOF control u = w / wMax * u_max
    maps to c_MR = w / wMax * c_MR,max and to the coil current through the MRF law.

    Args:
        caseB: a CompareControls result of case B (its 'modal' entry holds phi, wMax, mrfMax).
        stepsPerPeriod: number of equal angle steps per revolution (the time step of the Exudyn run).
        maxCurrent: I_max (A) for the current column (default: from the coefficient ratio only).
        mrfMax: c_MR,max (N s/m); default the case's.

    Returns:
        dict: phase (rad, step midpoints), fraction (w/wMax per step in [0, 1]), coefficient (N s/m),
        current (A, if maxCurrent given), duty, forcePhase (rad), octW and octFraction (the 256 OCT
        pieces, w and w/wMax), mrfMax.
    """
    from ..control.optimal import PeriodicOCT
    mc = caseB["modal"]
    N = CheckInteger("stepsPerPeriod", stepsPerPeriod, low=4, where="OctSchedule")
    cmax = mc["mrfMax"] if mrfMax is None else CheckNonNegative("mrfMax", mrfMax, where="OctSchedule")
    oct_ = PeriodicOCT(caseB["zeta"], caseB["rho"], caseB["wMax"], nPieces=256, polish=False)
    w = np.asarray(oct_.w, dtype=float)
    frac = np.clip(w / caseB["wMax"], 0.0, 1.0) if caseB["wMax"] > 0 else np.zeros_like(w)
    phi = float(mc["forcePhase"])
    theta = (np.arange(N) + 0.5) * 2 * math.pi / N
    k = np.floor(np.mod(theta - phi, 2 * math.pi) / (2 * math.pi) * w.size).astype(int) % w.size
    f = frac[k]
    out = {"phase": theta, "fraction": f, "coefficient": f * cmax, "duty": float(f.mean()), "forcePhase": phi,
           "octW": w, "octFraction": frac, "mrfMax": cmax}
    if maxCurrent is not None:
        out["current"] = f * CheckPositive("maxCurrent", maxCurrent, where="OctSchedule")
    return out


def PeriodicScheduleResponse(model, speed, coefficients, stations=None, force=None):
    """Exact periodic steady state of the 4-DOF rotor with a piecewise-constant MRF coefficient.

    The coefficient c_MR takes ``coefficients[k]`` on the k-th of N equal steps of one revolution
    (time step h = 2 pi / (N speed)); the unbalance force Re(F e^{i speed t}) is carried as two extra
    states (cos, sin), so each step is one exact matrix exponential of the 10-state system; the periodic
    state solves (I - Phi_T) s0 = forced part; mean squares are exact Van Loan integrals. This is the
    linear time-periodic (LTP) reference for the Exudyn run with the same schedule.

    Args:
        model: BlowerModel (its mrfPosition is the damper station; rotor.UnbalanceForce the forcing).
        speed: spin speed (rad/s), > 0.
        coefficients: (N,) c_MR (N s/m) per step, >= 0; a scalar means constant.
        stations: axial positions z (m) for the RMS (default: the bearings).
        force: optional complex generalised force amplitude (4,) at frequency ``speed`` (default the unbalance).

    Returns:
        dict: s0 (8,) periodic state [q, q'] at t = 0, rms (per station, radial sqrt(<x^2 + y^2>), m),
        rmsX, rmsY (m), stations, stepSize (s), period (s).

    Example:
        >>> r = PeriodicScheduleResponse("R2", 691.15, 2000.0)
        >>> 1e-6 < r["rms"][0] < 1e-4
        True
    """
    from ..analysis.complexmodes import StateMatrix
    from ..control.oct.pieces import VanLoan
    from ..model.rigidrotor import StationMatrix
    b = _Model(model)
    where = "PeriodicScheduleResponse"
    Om = CheckPositive("speed", speed, where=where)
    c = np.atleast_1d(np.asarray(coefficients, dtype=float)).reshape(-1)
    if c.size == 0 or not np.all(np.isfinite(c)) or np.any(c < 0):
        raise InputError(f"{where}: coefficients = {coefficients!r}: must be finite values in [0, inf) (N s/m)")
    N = c.size
    T = 2 * math.pi / Om
    h = T / N
    mats = b.rotor.Matrices(Om).Dense()
    F = b.rotor.UnbalanceForce(Om) if force is None else np.asarray(force, dtype=complex).reshape(4)
    Minv = np.linalg.inv(mats.M)
    B = b.mrfStation
    zs = [be.axialPosition for be in b.rotor.bearings] if stations is None else [float(z) for z in stations]
    Ts = [StationMatrix(b.rotor.Arm(z)) for z in zs]
    nq = 10

    def Aug(cv):
        A = np.zeros((nq, nq))
        A[:8, :8] = StateMatrix(mats.M, mats.K, mats.C + cv * B.T @ B, mats.G, Om)
        A[4:8, 8] = Minv @ F.real
        A[4:8, 9] = -Minv @ F.imag
        A[8, 9] = -Om
        A[9, 8] = Om
        return A

    # one Van Loan per distinct value and per station direction (x and y separately)
    Qs = []
    for Tm in Ts:
        for row in range(2):
            Q = np.zeros((nq, nq))
            Q[:4, :4] = np.outer(Tm[row], Tm[row])
            Qs.append(Q)
    cache = {}
    for cv in np.unique(c):
        A = Aug(cv)[None]                  # VanLoan works on a stack of matrices: a stack of one
        pieces = [VanLoan(A, Q, h) for Q in Qs]
        cache[float(cv)] = (pieces[0][0][0], [W[0] for _, W in pieces])
    P = np.eye(nq)
    for k in range(N):
        P = cache[float(c[k])][0] @ P
    f0 = np.array([1.0, 0.0])
    s0 = np.linalg.solve(np.eye(8) - P[:8, :8], P[:8, 8:] @ f0)
    z = np.concatenate([s0, f0])
    acc = np.zeros(len(Qs))
    for k in range(N):
        Phi, Ws = cache[float(c[k])]
        acc += np.array([z @ W @ z for W in Ws])
        z = Phi @ z
    closure = float(np.linalg.norm(z[:8] - s0) / max(np.linalg.norm(s0), 1e-300))
    if not np.all(np.isfinite(acc)) or closure > 1e-6:
        raise NumericalError(f"{where}: periodic orbit not closed (relative mismatch {closure:.2e})")
    ms = acc / T
    rmsX = np.sqrt(ms[0::2])
    rmsY = np.sqrt(ms[1::2])
    return {"s0": s0, "rms": np.sqrt(ms[0::2] + ms[1::2]).tolist(), "rmsX": rmsX.tolist(), "rmsY": rmsY.tolist(),
            "stations": zs, "stepSize": h, "period": T, "closure": closure}


# ------------------------------------------------------------------------------------------------
# Exudyn models

def _NewSystem():
    """A fresh Exudyn MainSystem (exudyn is loaded only when an Exudyn run is asked for)."""
    from ..builders.system import NewSystem
    return NewSystem()[1]


def _BuildRotor(mbs, b, speed, controlName="mrfCurrent", initialState=None, sensorPositions=(), unbalance=True,
                symbolic=False):
    """CreateRigidRotor with the rubber bearings and the MRF connector; the unbalance at its station
    (``rotor.unbalancePosition``) as part of the body's mass distribution (centre-of-mass offset and,
    off the mass centre, products of inertia); none for ``unbalance=False`` (eigen-analyses: a
    centre-of-mass offset makes the initial state a non-equilibrium)."""
    from ..builders.rigid import CreateRigidRotor
    from ..laws.linear import LinearBearingLaw
    r = b.rotor
    bear = [(be.axialPosition, LinearBearingLaw.FromBearing(be, speed)) for be in r.bearings]
    bear.append((b.mrfPosition, b.mrf, controlName))
    q0 = v0 = None
    if initialState is not None:
        s = np.asarray(initialState, dtype=float).reshape(8)
        q0, v0 = s[:4].tolist(), s[4:].tolist()
    return CreateRigidRotor(mbs, rotorModel=r, bearings=bear, speed=speed,
                            unbalanceMagnitude=r.unbalanceMagnitude if unbalance else 0.0,
                            initialDisplacement=q0, initialVelocity=v0, sensorPositions=list(sensorPositions),
                            symbolic=symbolic)


def ExudynCampbellCheck(model="R2", speedsRpm=(0.0, 1000.0, 3080.0, 6600.0, 7200.0), mrfCoefficient=0.0):
    """Eigenvalues of the Exudyn rigid-rotor model against the matrix path at several speeds.

    One mbs (``CreateRigidRotor``, rubber bearings + MRF connector with the current set for the passive
    coefficient); ``SetRotorSpeed`` + ``ExudynEigenvalues`` at each speed; each matrix eigenvalue
    (Im > 0) is matched to the nearest Exudyn one.

    Args:
        model: BlowerModel (any bearings, anisotropic allowed) or name.
        speedsRpm: speeds (rpm).
        mrfCoefficient: passive c_MR (N s/m) in [minCoefficient, maxCoefficient] of the model's MRF law.

    Returns:
        dict: speedsRpm, exudyn (list of (4,) complex), matrix (same), maxRelError (max |d lambda| / |lambda|),
        wallTime (s).

    Example:
        >>> r = ExudynCampbellCheck("R2", speedsRpm=[3080.0], mrfCoefficient=2000.0)   # doctest: +SKIP
        >>> r["maxRelError"] < 1e-8                                                    # doctest: +SKIP
        True
    """
    from ..analysis.complexmodes import StateMatrix
    from ..builders.eigen import ExudynEigenvalues, SetRotorSpeed
    b = _Model(model)
    c = CheckNonNegative("mrfCoefficient", mrfCoefficient, where="ExudynCampbellCheck")
    current = b.mrf.CurrentForCoefficient(c)
    rpm = [CheckFinite("speedsRpm[]", v, where="ExudynCampbellCheck") for v in np.atleast_1d(speedsRpm)]
    t0 = time.perf_counter()
    mbs = _NewSystem()
    items = _BuildRotor(mbs, b, 0.0, unbalance=False)
    mbs.variables["mrfCurrent"] = current
    mbs.Assemble()
    ex, mx, err = [], [], 0.0
    for r in rpm:
        Om = r * _RPM
        SetRotorSpeed(mbs, items, Om)
        le = np.asarray(ExudynEigenvalues(mbs))
        m = b.rotor.Matrices(Om).Dense()
        lm = np.linalg.eigvals(StateMatrix(m.M, m.K, m.C + b.MrfDampingMatrix(c), m.G, Om))
        lm = np.sort_complex(lm[lm.imag > 0])
        lm = lm[np.argsort(lm.imag)]
        if le.size != lm.size:
            raise NumericalError(f"ExudynCampbellCheck: {le.size} Exudyn eigenvalues against {lm.size} "
                                 f"from the matrix path at {r:g} rpm")
        match = np.array([le[np.argmin(np.abs(le - v))] for v in lm])
        err = max(err, float(np.max(np.abs(match - lm) / np.abs(lm))))
        ex.append(match)
        mx.append(lm)
    return {"speedsRpm": rpm, "exudyn": ex, "matrix": mx, "maxRelError": err, "mrfCoefficient": c,
            "wallTime": time.perf_counter() - t0}


def ExudynScheduleRun(model, speed, coefficients, nPeriods, windowPeriods=None, initialState=None,
                      solver="RK44", symbolic=False):
    """Exudyn time run of the rigid rotor with the MRF coefficient scheduled on the rotor angle.

    The coil current is set in a pre-step user function (``AddControlInput``, zero-order hold over one
    step): it reads the spin angle of the rotor node at the step start, adds half a step (the value
    holds over the step, as in the LTP reference), picks the step k = floor(N theta / 2 pi) of the
    schedule and sets the current whose c_MR is ``coefficients[k]``; the MRF connector at the damper
    station reads it. The time step is one schedule step (T / N).

    Args:
        model: BlowerModel (convention via :func:`ConventionModel`).
        speed: prescribed spin speed (rad/s), > 0.
        coefficients: (N,) c_MR (N s/m) per angle step of one revolution, or a scalar (constant).
            A scalar uses 128 steps per revolution.
        nPeriods: simulated revolutions (>= 1).
        windowPeriods: revolutions at the end used for the RMS (default half of nPeriods, >= 1).
        initialState: [q, q'] (8,) at t = 0 (e.g. the periodic state of :func:`PeriodicScheduleResponse`),
            default rest.
        solver: SimulateTime solver (explicit RK44 default: the PD spin drive has bandwidth 1e4 rad/s).
        symbolic: record the bearing, MRF and drive laws as exudyn.symbolic user functions (the current
            then reaches the MRF connector through a named symbolic variable set in the same pre-step).

    Returns:
        dict: t, x1, y1 (bearing-1 displacement, m), rms (radial, per bearing, over the window), rmsX, rmsY,
        stepSize, wallTime, currents (the applied current per step, A, last revolution).
    """
    from ..builders.flexible import AddControlInput
    from ..builders.simulate import SimulateTime
    where = "ExudynScheduleRun"
    b = _Model(model)
    Om = CheckPositive("speed", speed, where=where)
    c = np.atleast_1d(np.asarray(coefficients, dtype=float)).reshape(-1)
    if c.size == 1:
        c = np.full(128, float(c[0]))
    if not np.all(np.isfinite(c)) or np.any(c < 0):
        raise InputError(f"{where}: coefficients: must be finite values in [0, inf) (N s/m)")
    N = c.size
    P = CheckInteger("nPeriods", nPeriods, low=1, where=where)
    W = max(1, P // 2) if windowPeriods is None else CheckInteger("windowPeriods", windowPeriods, low=1, high=P,
                                                                  where=where)
    currents = np.array([b.mrf.CurrentForCoefficient(v) for v in c])
    T = 2 * math.pi / Om
    h = T / N
    zs = [be.axialPosition for be in b.rotor.bearings]
    mbs = _NewSystem()
    items = _BuildRotor(mbs, b, Om, initialState=initialState, sensorPositions=zs, symbolic=bool(symbolic))
    mbs.Assemble()
    spinNode, spinLocal = items.spinCoordinate
    iSpin = int(mbs.GetNodeODE2Index(spinNode)) + spinLocal
    applied = []

    def Current(mbs, t):
        theta = mbs.systemData.GetODE2Coordinates()[iSpin] + 0.5 * Om * h
        k = int(math.floor(N * (theta % (2 * math.pi)) / (2 * math.pi))) % N
        applied.append(k)
        return float(currents[k])

    AddControlInput(mbs, "mrfCurrent", Current, samplePeriod=0.0, initialValue=float(currents[0]))
    res = SimulateTime(mbs, P * T, stepSize=h, solver=solver, progress=None)
    out = {"stepSize": h, "wallTime": res.wallTime, "period": T}
    rms, rx, ry = [], [], []
    for z in zs:
        t, x, y = items.Displacement(z)
        sel = t > (P - W) * T + 0.5 * h          # step-end samples of the last W revolutions
        rx.append(float(np.sqrt(np.mean(x[sel] ** 2))))
        ry.append(float(np.sqrt(np.mean(y[sel] ** 2))))
        rms.append(float(np.sqrt(np.mean(x[sel] ** 2 + y[sel] ** 2))))
        if z == zs[0]:
            out.update(t=t, x1=x, y1=y)
    ks = np.array(applied[-N:]) if applied else np.zeros(0, dtype=int)
    out.update(rms=rms, rmsX=rx, rmsY=ry, currents=currents[ks] if ks.size else ks,
               scheduleIndexError=int(np.count_nonzero(ks != np.arange(ks.size) % N)) if ks.size == N else -1)
    return out


def ScheduleComparison(model="R2", convention="consistent", caseB=None, stepsPerPeriod=128, nPeriods=20,
                       windowPeriods=10, fromRestPeriods=0, log=None):
    """None / passive / OCT schedule in the Exudyn time simulation and in the LTP reference (case B).

    Each Exudyn run starts on the periodic orbit of the matrix path (so the window is after the transient
    by construction); with ``fromRestPeriods`` > 0 the OCT and passive runs are repeated from rest for
    the time histories.

    Returns:
        dict with per law ('none', 'passive', 'oct'): exudyn (ExudynScheduleRun result), ltp
        (PeriodicScheduleResponse); the ratios rmsOctVsPassive, rmsOctVsNone, rmsPassiveVsNone (bearing 1
        and 2, Exudyn and LTP), the schedule, and the harmonic amplitude check of the passive run.
    """
    from ..analysis.complexmodes import HarmonicResponse
    from ..model.rigidrotor import StationMatrix
    b = ConventionModel(model, convention)
    if caseB is None:
        from .blower_matrix import CompareControls
        caseB = CompareControls(b, "B", nPieces=256, nPeriodsHistory=4)
    Om = caseB["modal"]["frequency"]
    cmax = b.mrf.maxCoefficient
    sch = OctSchedule(caseB, stepsPerPeriod, maxCurrent=b.mrf.maxCurrent, mrfMax=cmax)
    laws = {"none": np.zeros(stepsPerPeriod), "passive": np.full(stepsPerPeriod, cmax), "oct": sch["coefficient"]}
    out = {"convention": convention, "speedRpm": Om / _RPM, "schedule": sch, "runs": {}}
    for name in Progress(list(laws), desc="Exudyn runs"):
        ltp = PeriodicScheduleResponse(b, Om, laws[name])
        ex = ExudynScheduleRun(b, Om, laws[name], nPeriods, windowPeriods, initialState=ltp["s0"])
        out["runs"][name] = {"exudyn": ex, "ltp": ltp}
        if log:
            log(f"  {name}: Exudyn rms {ex['rms'][0]:.6e} m, LTP {ltp['rms'][0]:.6e} m, {ex['wallTime']:.2f} s")
    R = out["runs"]
    for src in ("exudyn", "ltp"):
        for a, bb in (("oct", "passive"), ("oct", "none"), ("passive", "none")):
            key = f"rms{a.capitalize()}Vs{bb.capitalize()}"
            out.setdefault(key, {})[src] = [R[a][src]["rms"][i] / R[bb][src]["rms"][i] for i in range(2)]
    # passive Exudyn run against the harmonic solution (constant c: the LTP must equal it too)
    Q = HarmonicResponse(b.rotor, Om, b.rotor.UnbalanceForce(Om), Om, extraDamping=b.MrfDampingMatrix(cmax))
    X = StationMatrix(b.rotor.Arm(b.rotor.bearings[0].axialPosition)) @ Q
    out["harmonicRms1"] = float(np.sqrt(0.5 * (abs(X[0]) ** 2 + abs(X[1]) ** 2)))
    ex = R["passive"]["exudyn"]
    P = nPeriods
    sel = ex["t"] > (P - windowPeriods) * ex["period"] + 0.5 * ex["stepSize"]
    tt = ex["t"][sel]
    dev = np.max(np.hypot(ex["x1"][sel] - (X[0] * np.exp(1j * Om * tt)).real,
                          ex["y1"][sel] - (X[1] * np.exp(1j * Om * tt)).real)) / abs(X[0])
    out["passiveStateError"] = float(dev)
    if fromRestPeriods:
        out["fromRest"] = {}
        for name in Progress(["none", "passive", "oct"], desc="Exudyn runs from rest"):
            ex = ExudynScheduleRun(b, Om, laws[name], fromRestPeriods, windowPeriods)
            out["fromRest"][name] = ex
    return out


# ------------------------------------------------------------------------------------------------
# provenance, figures, the study

def Provenance(model="R2"):
    """Provenance rows of the model file plus the study's own reconstructed choices."""
    b = _Model(model)
    rows = [{"quantity": p.get("quantity", ""), "value": p.get("value", ""), "source": p.get("source", ""),
             "note": p.get("note", "")} for p in b.provenance]
    rows += [
        {"quantity": "impeller station (unbalance, 'consistent' convention)", "value": f"{IMPELLER_POSITION} m",
         "source": "reconstructed", "note": "outboard of the mass centre; the paper puts the unbalance at the mass "
                                             "centre and gives no impeller station"},
        {"quantity": "case A excitation", "value": "10 N x-force at the damper station, at the damped 1B frequency",
         "source": "reconstructed", "note": "paper: 'periodic frictional loads'; ratios do not depend on the amplitude"},
        {"quantity": "control force location, 'paper' convention", "value": "mass centre (translational rows)",
         "source": "paper", "note": "the paper's force vector F = [.. + U(t), .. + V(t), 0, 0]"},
        {"quantity": "control force location, 'consistent' convention", "value": "bearing 1 housing",
         "source": "reconstructed", "note": "where the MRF damper physically acts: T(a1)^T [U, V]"},
    ]
    return rows


def _FigCampbell(outDir, cw, ex0, ex1):
    plt = _Plt()
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.2))
    off, on = cw["off"], cw["on"]
    rpm = off["speedsRpm"]
    for i, nm in enumerate(off["names"]):
        col = f"C{i}"
        axs[0].plot(rpm, off["frequencyHz"][i], "-", color=col, label=f"{nm}, MRF off")
        axs[0].plot(rpm, on["frequencyHz"][i], "--", color=col, label=f"{nm}, MRF {cw['mrfCoefficient']:g} N s/m")
        axs[1].plot(rpm, off["delta"][i], "-", color=col, label=f"{nm}, MRF off")
        axs[1].plot(rpm, on["delta"][i], "--", color=col, label=f"{nm}, MRF on")
    for ex, mk in ((ex0, "o"), (ex1, "s")):
        for r, lam in zip(ex["speedsRpm"], ex["exudyn"]):
            axs[0].plot([r] * lam.size, lam.imag / (2 * math.pi), mk, mfc="none", color="k", ms=5)
            axs[1].plot([r] * lam.size, -lam.real, mk, mfc="none", color="k", ms=5)
    axs[0].plot(rpm, rpm / 60.0, "k:", lw=0.8, label="1x rev")
    axs[0].set_ylabel("damped frequency (Hz)")
    axs[1].set_ylabel("modal damping delta = -Re lambda (1/s)")
    for ax in axs:
        ax.set_xlabel("speed (rpm)")
        ax.grid(alpha=0.3)
    axs[0].legend(fontsize=6, ncol=2)
    axs[0].set_title("Campbell diagram (lines: matrix path; markers: Exudyn, o MRF off, s MRF on)", fontsize=8)
    return _Save(fig, outDir, "campbell.png")


def _FigEnergy(outDir, cases, key, name, title):
    plt = _Plt()
    fig, ax = plt.subplots(figsize=(7, 4))
    for conv, ls in (("consistent", "-"), ("paper", "--")):
        h = cases[conv][key]["history"]
        for law, col in (("none", "C0"), ("passive", "C1"), ("oct", "C2")):
            ax.plot(h["timeS"], h["energyJ"][law], ls, color=col, label=f"{law}, {conv}")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("mean modal energy per period (J)")
    ax.set_yscale("log")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(title, fontsize=9)
    return _Save(fig, outDir, name)


def _FigMap(outDir, mp):
    plt = _Plt()
    fig, ax = plt.subplots(figsize=(7, 4))
    R = np.array(mp["ratio"])
    for i, wm in enumerate(mp["wMaxs"]):
        ax.semilogx(mp["rhos"], R[i], "o-", label=f"wMax = {wm:g}")
    ax.axvline(1.0, color="k", lw=0.6)
    ax.set_xlabel("frequency ratio rho = nu / omega_n")
    ax.set_ylabel("E_OCT / E_passive(wMax)")
    ax.set_title(f"Periodic OCT gain over the best passive damper (zeta = {mp['zeta']:g})", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    return _Save(fig, outDir, "reduction_map.png")


def _FigAuthority(outDir, auth):
    plt = _Plt()
    fig, ax = plt.subplots(figsize=(7, 4))
    for conv, mk in (("consistent", "o-"), ("paper", "s--")):
        a = auth[conv]
        ax.semilogx(a["mrfMax"], a["reductionVsPassivePercent"], mk, label=f"case B, {conv}")
    ax.set_xlabel("c_MR,max (N s/m)")
    ax.set_ylabel("OCT energy reduction vs best passive (%)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    ax.set_title("Case B (1F, 6600 rpm): OCT gain as the damper authority grows", fontsize=9)
    return _Save(fig, outDir, "reduction_vs_authority.png")


def _FigExudyn(outDir, cmp):
    plt = _Plt()
    fig, axs = plt.subplots(3, 1, figsize=(9, 8))
    sch = cmp["schedule"]
    axs[0].step(np.degrees(sch["phase"]), sch["coefficient"], where="mid", label="applied (per step)")
    tau = np.linspace(0, 360, sch["octW"].size, endpoint=False)
    axs[0].plot(np.degrees(np.mod(np.radians(tau) + sch["forcePhase"], 2 * math.pi)),
                sch["octFraction"] * sch["mrfMax"], ".", ms=2, label="SDOF OCT pieces")
    axs[0].set_xlabel("rotor angle (deg)")
    axs[0].set_ylabel("c_MR (N s/m)")
    axs[0].legend(fontsize=7)
    axs[0].set_title(f"OCT schedule of case B locked to the rotor angle (duty {sch['duty']:.3f})", fontsize=9)
    for law, col in (("none", "C0"), ("passive", "C1"), ("oct", "C2")):
        ex = cmp["runs"][law]["exudyn"]
        n = int(round(3 * ex["period"] / ex["stepSize"]))
        axs[1].plot(ex["t"][-n:] * 1e3, ex["x1"][-n:] * 1e6, color=col, label=f"{law} (steady state)")
    axs[1].set_xlabel("time (ms)")
    axs[1].set_ylabel("bearing-1 x (um)")
    axs[1].legend(fontsize=7)
    fr = cmp.get("fromRest")
    if fr:
        for law, col in (("none", "C0"), ("passive", "C1"), ("oct", "C2")):
            ex = fr[law]
            axs[2].plot(ex["t"], np.hypot(ex["x1"], ex["y1"]) * 1e6, color=col, lw=0.6, label=f"{law}, from rest")
        axs[2].set_xlabel("time (s)")
        axs[2].set_ylabel("bearing-1 radial (um)")
        axs[2].legend(fontsize=7)
    else:
        axs[2].axis("off")
    for ax in axs:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    return _Save(fig, outDir, "exudyn_schedule.png")


def Run(outDir, quick=False):
    """Run the study; write PNGs into outDir and return a :class:`StudyResult`."""
    from .blower_matrix import CampbellWithAndWithoutMrf, ModalCase, PaperClaims, ReductionMap, ReductionVsAuthority
    outDir = Path(outDir)
    outDir.mkdir(parents=True, exist_ok=True)
    base = _Model("R2")
    nP = 128 if quick else 256
    figures, summary = [], {"model": base.name}

    # --- Campbell, matrix path and Exudyn ---------------------------------------------------------------
    rpm = np.linspace(0.0, 7200.0, 49 if quick else 145)
    cw = CampbellWithAndWithoutMrf(base, rpm)
    exRpm = [0.0, 1000.0, 3080.0, 6600.0, 7200.0] if quick else [0.0, 600.0, 1800.0, 3080.0, 4800.0, 6600.0, 7200.0]
    ex0 = ExudynCampbellCheck(base, exRpm, 0.0)
    ex1 = ExudynCampbellCheck(base, exRpm, cw["mrfCoefficient"])
    figures.append((_FigCampbell(outDir, cw, ex0, ex1),
                    "Campbell diagram of the blower (R2): damped frequencies and modal damping of 1B, 1F, 2B, 2F "
                    "with the MRF damper off and acting passively at c_MR,max (the paper's Fig. 4). Lines: matrix "
                    "path; markers: eigenvalues of the Exudyn rigid-rotor model (CreateRigidRotor + MRF connector)."))
    c3080 = ModalCase(base, "A")
    cB = ModalCase(base, "B")
    summary["f1B_3080rpm_Hz"] = float(c3080["frequencyHz"])
    summary["f1F_6600rpm_Hz"] = float(cB["frequencyHz"])
    summary["campbell"] = {
        "speedsRpm": rpm.tolist(), "names": cw["off"]["names"], "mrfCoefficient_Ns_m": cw["mrfCoefficient"],
        "frequencyHz_off": cw["off"]["frequencyHz"].tolist(), "delta_off": cw["off"]["delta"].tolist(),
        "frequencyHz_on": cw["on"]["frequencyHz"].tolist(), "delta_on": cw["on"]["delta"].tolist(),
        "crossingsRpm": cw["crossings"],
        "exudynCheck": {"speedsRpm": exRpm, "maxRelError_MRFoff": ex0["maxRelError"],
                        "maxRelError_MRFon": ex1["maxRelError"]}}

    # --- cases A and B in both conventions -------------------------------------------------------------
    cases = {}
    for conv in Progress(["consistent", "paper", "modelFile"], desc="OCT cases"):
        cases[conv] = ConventionCases(base, conv, nPieces=nP, nPeriodsHistory=40 if quick else 60)
    summary["caseA"] = _CaseSummary(cases["consistent"]["A"])
    summary["caseB"] = _CaseSummary(cases["consistent"]["B"])
    summary["conventions"] = {conv: {"caseA": _CaseSummary(cases[conv]["A"]), "caseB": _CaseSummary(cases[conv]["B"]),
                                     "damperPosition_m": cases[conv]["model"].mrfPosition,
                                     "unbalancePosition_m": cases[conv]["model"].rotor.unbalancePosition}
                              for conv in cases}
    figures.append((_FigEnergy(outDir, cases, "A", "caseA_energy.png",
                               "Case A: 1B (backward) at 3080 rpm, near resonance: per-period modal energy from rest"),
                    "Case A (like the paper's Fig. 5): 1B mode at 3080 rpm driven at its damped frequency. Mean modal "
                    "energy per period from rest with no MRF damping, the best passive damping (c_MR,max) and the "
                    "open-loop replay of the periodic OCT law. At resonance OCT and passive coincide (u = u_max is "
                    "the Pontryagin solution)."))
    figures.append((_FigEnergy(outDir, cases, "B", "caseB_energy.png",
                               "Case B: 1F (forward) at 6600 rpm under unbalance: per-period modal energy from rest"),
                    "Case B: 1F mode at 6600 rpm under the unbalance (rho ~ 8). Same three laws; the OCT gain over "
                    "passive is a few percent with the reconstructed authority."))

    # --- map and authority -----------------------------------------------------------------------------
    if quick:
        mp = ReductionMap(0.02, rhos=(0.5, 1.0, 2.0, 8.0), wMaxs=(0.15, 2.0), nPieces=32)
        factors = (0.5, 1.0, 4.0, 16.0)
    else:
        mp = ReductionMap(0.02, nPieces=128)
        factors = (0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0)
    auth = {conv: ReductionVsAuthority(cases[conv]["model"], "B", factors=factors, nPieces=64 if quick else 128)
            for conv in ("consistent", "paper")}
    figures.append((_FigMap(outDir, mp), "E_OCT / E_passive(wMax) of the periodic OCT over the frequency ratio and "
                                         "the authority (zeta = 0.02); exactly 1 at resonance."))
    figures.append((_FigAuthority(outDir, auth), "Case B: OCT energy reduction against the best passive damper as "
                                                 "c_MR,max grows (both conventions)."))
    summary["reductionMap"] = mp
    summary["reductionVsAuthority"] = auth
    summary["paperClaims"] = {k: {kk: vv for kk, vv in v.items()} for k, v in PaperClaims(base, nPieces=nP).items()}

    # --- Exudyn: the OCT schedule in the time simulation -----------------------------------------------
    cmp = ScheduleComparison(base, "consistent", caseB=cases["consistent"]["B"], stepsPerPeriod=128,
                             nPeriods=16 if quick else 40, windowPeriods=8 if quick else 20,
                             fromRestPeriods=0 if quick else 330)
    figures.append((_FigExudyn(outDir, cmp),
                    "Exudyn rigid-rotor time simulation at 6600 rpm (consistent convention): the case-B OCT "
                    "schedule mapped to c_MR(rotor angle) and set each step by a pre-step user function; bearing-1 "
                    "response in steady state for no damper, passive c_MR,max and the OCT schedule"
                    + ("; bottom: the same runs from rest (3 s)." if not quick else ".")))
    R = cmp["runs"]
    summary["exudyn"] = {
        "convention": "consistent", "speedRpm": cmp["speedRpm"], "stepsPerPeriod": 128,
        "scheduleDuty": cmp["schedule"]["duty"],
        "rmsBearing1_m": {k: R[k]["exudyn"]["rms"][0] for k in R},
        "rmsBearing2_m": {k: R[k]["exudyn"]["rms"][1] for k in R},
        "rmsBearing1_LTP_m": {k: R[k]["ltp"]["rms"][0] for k in R},
        "rmsOctVsPassive": cmp["rmsOctVsPassive"]["exudyn"][0], "rmsOctVsNone": cmp["rmsOctVsNone"]["exudyn"][0],
        "rmsPassiveVsNone": cmp["rmsPassiveVsNone"]["exudyn"][0],
        "rmsOctVsPassive_bearing2": cmp["rmsOctVsPassive"]["exudyn"][1],
        "rmsOctVsPassive_LTP": cmp["rmsOctVsPassive"]["ltp"][0], "rmsOctVsNone_LTP": cmp["rmsOctVsNone"]["ltp"][0],
        "passiveHarmonicRms1_m": cmp["harmonicRms1"], "passiveStateErrorVsHarmonic": cmp["passiveStateError"],
        "wallTime_s": {k: R[k]["exudyn"]["wallTime"] for k in R},
        "campbellMaxRelError": max(ex0["maxRelError"], ex1["maxRelError"])}
    cmpP = ScheduleComparison(base, "paper", caseB=cases["paper"]["B"], stepsPerPeriod=128,
                              nPeriods=16 if quick else 40, windowPeriods=8 if quick else 20)
    summary["exudyn"]["paperConvention"] = {
        "scheduleDuty": cmpP["schedule"]["duty"],
        "rmsBearing1_m": {k: v["exudyn"]["rms"][0] for k, v in cmpP["runs"].items()},
        "rmsOctVsPassive": cmpP["rmsOctVsPassive"]["exudyn"][0], "rmsOctVsNone": cmpP["rmsOctVsNone"]["exudyn"][0],
        "rmsPassiveVsNone": cmpP["rmsPassiveVsNone"]["exudyn"][0],
        "rmsOctVsPassive_LTP": cmpP["rmsOctVsPassive"]["ltp"][0], "rmsOctVsNone_LTP": cmpP["rmsOctVsNone"]["ltp"][0]}
    if cmp.get("fromRest"):
        summary["exudyn"]["fromRestRmsBearing1_last20rev_m"] = {k: v["rms"][0] for k, v in cmp["fromRest"].items()}

    # --- validation ---------------------------------------------------------------------------------------
    validation = ValidationCases(quick=quick, _precomputed={"ex": (ex0, ex1), "cases": cases, "cmp": cmp})
    summary["validation"] = {"passed": int(sum(c.passed for c in validation)), "total": len(validation)}
    A, B = summary["caseA"], summary["caseB"]
    ex = summary["exudyn"]
    notes = (
        "Parameters are the reconstructed set R2 (models/blower_R2.toml; the paper's Jp/Jd are read /10). "
        f"Consistent convention (damper at bearing 1, unbalance at the impeller station z = {IMPELLER_POSITION} m): "
        f"case A (1B, 3080 rpm, rho = {A['rho']:.4f}) OCT vs passive {100 * A['octVsPassive']:+.2g} %, "
        f"passive vs none {100 * A['passiveVsNone']:+.1f} %; case B (1F, 6600 rpm, rho = {B['rho']:.2f}, "
        f"wMax = {B['wMax']:.3f}) OCT vs passive {100 * B['octVsPassive']:+.2f} %, OCT vs none "
        f"{100 * B['octVsNone']:+.2f} %. The paper claims about 8 % (1B) and some tens of % (1F). Case A sits at "
        "resonance, where the Pontryagin law is u = u_max all the time (OCT = best passive, a theorem of this "
        "formulation), and case B's gain is limited by the reconstructed authority (it grows with c_MR,max, see "
        "reduction_vs_authority.png). No parameter was tuned toward the claims. "
        f"In the Exudyn 4-DOF time simulation the SDOF-derived OCT schedule gives bearing-1 RMS "
        f"{ex['rmsOctVsPassive']:.4f} x passive and {ex['rmsOctVsNone']:.4f} x none (LTP reference "
        f"{ex['rmsOctVsPassive_LTP']:.4f} / {ex['rmsOctVsNone_LTP']:.4f}): the SDOF gain does not carry over to "
        "the rotor, because the one current switches the damper in both lateral directions at once while the "
        "whirl at the bearing is nearly circular (the dissipation c(t)|v|^2 hardly depends on the switching "
        "phase, so a duty below 1 just lowers the mean damping), and the 1F SDOF carries only part of the "
        "bearing response at 6600 rpm.")
    return StudyResult(name=NAME, title=TITLE, summary=summary, figures=figures, validation=validation,
                       provenance=Provenance(base), notes=notes)


# ------------------------------------------------------------------------------------------------
# validation rows (computed live)

def ValidationCases(quick=False, _precomputed=None):
    """Validation rows of the blower study, computed live (the fast subset takes a few seconds).

    Example:
        >>> rows = ValidationCases(quick=True)      # doctest: +SKIP
        >>> all(r.passed for r in rows)             # doctest: +SKIP
        True
    """
    from ..analysis.complexmodes import ComplexModes
    from ..machines.blower import BlowerRotor
    from .blower_matrix import ModalCase
    pre = _precomputed or {}
    V = ValidationCase
    out = []
    b = _Model("R2")
    r = b.rotor
    k = r.bearings[0].Value("kxx", 0.0)
    und = BlowerRotor(r.mass, r.polarInertia, r.diametralInertia, k, -r.bearings[0].axialPosition, b.span)
    for mode, rpm, fRef in (("1B", 3080.0, 6.1), ("1F", 6600.0, 13.67)):
        cm = ComplexModes(und, rpm * _RPM)
        out.append(V(f"R2 undamped f_{mode}({rpm:g} rpm) (calibration)", cm.frequencyHz[cm.Index(mode)], fRef, 1e-4,
                     "paper", "Hz", "k and l1 fitted to the two printed frequencies; file values to 9 digits"))
    ex0, ex1 = pre.get("ex") or (ExudynCampbellCheck(b, (0.0, 3080.0, 6600.0), 0.0),
                                 ExudynCampbellCheck(b, (0.0, 3080.0, 6600.0), b.mrf.maxCoefficient))
    out.append(V("Exudyn vs matrix Campbell, MRF off (max rel. eigenvalue error)", ex0["maxRelError"], 0.0, 1e-8,
                 "second method", "-", "same linear model; Exudyn's numerical linearisation of the user functions"))
    out.append(V("Exudyn vs matrix Campbell, MRF at c_max (max rel. eigenvalue error)", ex1["maxRelError"], 0.0, 1e-8,
                 "second method", "-", "MRF law in a CartesianSpringDamper user function, current from mbs.variables"))
    for case in ("A", "B"):
        mc = ModalCase(b, case)
        out.append(V(f"case {case}: sum of modal SDOF responses vs 4-DOF harmonic response", mc["modalSumError"], 0.0,
                     1e-10, "closed form", "-", "exact decomposition with biorthonormal left/right vectors"))
    cases = pre.get("cases")
    if cases is None:
        cases = {"consistent": ConventionCases(b, "consistent", nPieces=64 if quick else 128, nPeriodsHistory=4)}
    for conv, cc in cases.items():
        if conv == "modelFile":
            continue
        A, B = cc["A"], cc["B"]
        out.append(V(f"case A ({conv}): E_OCT / E_passive at resonance", A["octVsPassive"], 1.0, 1e-6, "closed form",
                     "-", "resonance theorem: a = 0, lam2 x2 >= 0, u = u_max (rho = 0.9998: a/b ~ 2e-3)"))
        out.append(V(f"case B ({conv}): excess of E_OCT over E_passive (max(0, ratio - 1))",
                     max(0.0, B["octVsPassive"] - 1.0), 0.0, 1e-9, "closed form", "-", "optimality ordering"))
        out.append(V(f"case B ({conv}): excess of E_passive over E_none", max(0.0, B["passiveVsNone"] - 1.0), 0.0, 1e-12,
                     "closed form", "-", "passive energy decreases with the damping"))
    cmp = pre.get("cmp")
    if cmp is None:
        cmp = ScheduleComparison(b, "consistent", caseB=cases["consistent"]["B"], stepsPerPeriod=128,
                                 nPeriods=8 if quick else 16, windowPeriods=4 if quick else 8)
    R = cmp["runs"]
    ltpPassive = R["passive"]["ltp"]["rms"][0]
    out.append(V("LTP reference with constant c_max vs harmonic solution (bearing-1 RMS)", ltpPassive,
                 cmp["harmonicRms1"], 1e-9, "closed form", "m", "piecewise exact exponentials vs direct solve"))
    out.append(V("Exudyn passive run vs harmonic solution (bearing-1 RMS)", R["passive"]["exudyn"]["rms"][0],
                 cmp["harmonicRms1"], 1e-5, "closed form", "m",
                 "RK44, 128 steps per revolution (omega h = 0.05): O(h^4) error ~1e-7; started on the orbit"))
    out.append(V("Exudyn passive run: max state deviation from the harmonic orbit / |X|", cmp["passiveStateError"], 0.0,
                 1e-4, "closed form", "-", "bearing-1 displacement history against Re(X e^{i Omega t})"))
    for law in ("none", "oct"):
        out.append(V(f"Exudyn {law} run vs LTP periodic steady state (bearing-1 RMS)", R[law]["exudyn"]["rms"][0],
                     R[law]["ltp"]["rms"][0], 1e-5, "second method", "m",
                     "same schedule per step (ZOH current from the rotor angle); RK44 O(h^4)"))
    out.append(V("OCT schedule: RMS ratio oct/passive, Exudyn vs LTP", cmp["rmsOctVsPassive"]["exudyn"][0],
                 cmp["rmsOctVsPassive"]["ltp"][0], 1e-5, "second method", "-", "ordering measured, not assumed"))
    return out
