"""Exudyn time run of a rigid rotor whose MRF damper coefficients are scheduled on the rotor angle.

``CreateRigidRotor`` with the model's bearings and a :class:`~exurotor.laws.mrf.DirectionalMRFDamper`
as one more connector. The coil currents are set once per step in a pre-step user function
(:func:`~exurotor.builders.controls.AddControlInput`, zero-order hold): it reads the spin angle at the
step start, adds half a step (the value holds over the step, as in the LTP reference
:func:`exurotor.analysis.periodicresponse.PeriodicScheduleResponse`), picks the schedule step
k = floor(N theta / 2 pi) and sets the current whose coefficient is the schedule's. One schedule
drives both directions (one current); two schedules drive x and y separately (a current per
direction).
"""

import dataclasses
import math

import numpy as np

from ..checks import CheckFinite, CheckInteger, CheckPositive
from ..errors import InputError

__all__ = ["ScheduleRunResult", "BuildScheduledRotor", "ExudynScheduleRun", "CONTROL_NAMES"]

#: control-input names: one current (both directions) or one per direction (x, y)
CONTROL_NAMES = {1: ("mrfCurrent",), 2: ("mrfCurrentX", "mrfCurrentY")}


@dataclasses.dataclass
class ScheduleRunResult:
    """Result of :func:`ExudynScheduleRun`.

    Attributes:
        time, x1, y1: bearing-1 displacement history (s, m, m), every step.
        rms, rmsX, rmsY: RMS over the window per bearing (radial, x, y; m).
        meanEnergy: mean mechanical energy 1/2 (q^T K q + q'^T M q') over the window (J).
        stepSize, period, wallTime: s.
        currents: (nInputs, N) currents applied over the last revolution (A).
        scheduleIndexError: steps of the last revolution that picked another step than their own (0).
    """
    time: np.ndarray
    x1: np.ndarray
    y1: np.ndarray
    rms: list
    rmsX: list
    rmsY: list
    meanEnergy: float
    stepSize: float
    period: float
    wallTime: float
    currents: np.ndarray
    scheduleIndexError: int


def BuildScheduledRotor(mbs, rotor, damper, damperPosition, speed, nInputs=1, initialState=None,
                        sensorPositions=(), unbalance=True, symbolic=False):
    """CreateRigidRotor with the rotor's bearings and the MRF damper read from ``nInputs`` currents.

    The unbalance is part of the body's mass distribution at ``rotor.unbalancePosition``; none for
    ``unbalance=False`` (eigen-analyses: an offset centre of mass is not an equilibrium).

    Args:
        mbs: the MainSystem.
        rotor: RigidRotorModel. damper: MRFDamper (its current-to-coefficient map).
        damperPosition: axial position z of the damper (m).
        speed: prescribed spin speed (rad/s).
        nInputs: 1 (one current, both directions) or 2 (x and y currents, :data:`CONTROL_NAMES`).
        initialState: [q, q'] (8,) at t = 0, default rest.
        sensorPositions: axial positions of displacement sensors (m).
        symbolic: record the laws as exudyn.symbolic user functions.

    Returns:
        RigidRotorItems of :func:`~exurotor.builders.rigid.CreateRigidRotor`.
    """
    from ..laws.linear import LinearBearingLaw
    from ..laws.mrf import DirectionalMRFDamper
    from .rigid import CreateRigidRotor
    if nInputs not in CONTROL_NAMES:
        raise InputError(f"BuildScheduledRotor: nInputs = {nInputs!r}: must be 1 or 2")
    names = CONTROL_NAMES[nInputs]
    bear = [(be.axialPosition, LinearBearingLaw.FromBearing(be, speed)) for be in rotor.bearings]
    bear.append((float(damperPosition), DirectionalMRFDamper.FromDamper(damper),
                 names[0] if nInputs == 1 else names))
    q0 = v0 = None
    if initialState is not None:
        s = np.asarray(initialState, dtype=float).reshape(8)
        q0, v0 = s[:4].tolist(), s[4:].tolist()
    return CreateRigidRotor(mbs, rotorModel=rotor, bearings=bear, speed=speed,
                            unbalanceMagnitude=rotor.unbalanceMagnitude if unbalance else 0.0,
                            initialDisplacement=q0, initialVelocity=v0, sensorPositions=list(sensorPositions),
                            symbolic=symbolic)


def _Schedules(coefficients, where):
    c = np.asarray(coefficients, dtype=float)
    if c.ndim == 0:
        c = np.full((1, 128), float(c))
    elif c.ndim == 1:
        c = c[None, :] if c.size > 1 else np.full((1, 128), float(c[0]))
    if c.shape[0] not in CONTROL_NAMES or c.shape[1] < 1 or not np.all(np.isfinite(c)) or np.any(c < 0):
        raise InputError(f"{where}: coefficients of shape {c.shape}: must be (N,) or (2, N) finite values in "
                         "[0, inf) (N s/m)")
    return c


def ExudynScheduleRun(rotor, damper, damperPosition, speed, coefficients, nPeriods, windowPeriods=None,
                      initialState=None, solver="RK44", symbolic=False):
    """Exudyn run of the rigid rotor with the MRF coefficient(s) scheduled on the rotor angle.

    Args:
        rotor: RigidRotorModel (bearings, unbalance). damper: MRFDamper. damperPosition: z (m).
        speed: prescribed spin speed (rad/s), > 0.
        coefficients: (N,) one schedule (one current, both directions), (2, N) one per direction
            (x, y), or a scalar (constant; 128 steps per revolution), c_MR (N s/m) per angle step.
        nPeriods: simulated revolutions (>= 1).
        windowPeriods: revolutions at the end for RMS and energy (default half of nPeriods, >= 1).
        initialState: [q, q'] (8,) at t = 0 (e.g. the LTP periodic state), default rest.
        solver: SimulateTime solver (explicit RK44 default: the PD spin drive has bandwidth 1e4 rad/s).
        symbolic: record the laws as exudyn.symbolic user functions (the currents reach the damper
            through named symbolic variables set in the same pre-step).

    Returns:
        ScheduleRunResult.
    """
    import exudyn as exu
    from exudyn.itemInterface import SensorNode
    from .controls import AddControlInput
    from .simulate import SimulateTime
    from .system import NewSystem
    where = "ExudynScheduleRun"
    Om = CheckPositive("speed", speed, where=where)
    zd = CheckFinite("damperPosition", damperPosition, where=where)
    c = _Schedules(coefficients, where)
    P = CheckInteger("nPeriods", nPeriods, low=1, where=where)
    W = max(1, P // 2) if windowPeriods is None else CheckInteger("windowPeriods", windowPeriods, low=1, high=P,
                                                                  where=where)
    nIn, N = c.shape
    currents = np.array([[damper.CurrentForCoefficient(v) for v in row] for row in c])
    T = 2 * math.pi / Om
    h = T / N
    zs = [be.axialPosition for be in rotor.bearings]
    SC, mbs = NewSystem()
    items = BuildScheduledRotor(mbs, rotor, damper, zd, Om, nInputs=nIn, initialState=initialState,
                                sensorPositions=zs, symbolic=bool(symbolic))
    sens = [mbs.AddSensor(SensorNode(nodeNumber=items.node, storeInternal=True, writeToFile=False,
                                     outputVariableType=v))
            for v in (exu.OutputVariableType.Coordinates, exu.OutputVariableType.Coordinates_t)]
    mbs.Assemble()
    iSpin = int(mbs.GetNodeODE2Index(items.node)) + 5
    applied = []
    step = {"k": 0}

    def Index(mbs, t):
        theta = mbs.systemData.GetODE2Coordinates()[iSpin] + 0.5 * Om * h
        k = int(math.floor(N * (theta % (2 * math.pi)) / (2 * math.pi))) % N
        applied.append(k)
        step["k"] = k
        return k

    # the first input finds the step; the others read it (one angle lookup per step)
    for j, name in enumerate(CONTROL_NAMES[nIn]):
        row = currents[j]
        fun = (lambda mbs, t, row=row: float(row[Index(mbs, t)])) if j == 0 else \
            (lambda mbs, t, row=row: float(row[step["k"]]))
        AddControlInput(mbs, name, fun, samplePeriod=0.0, initialValue=float(row[0]))
    res = SimulateTime(mbs, P * T, stepSize=h, solver=solver, progress=None)
    rms, rx, ry = [], [], []
    hist = None
    for z in zs:
        t, x, y = items.Displacement(z)
        sel = t > (P - W) * T + 0.5 * h          # step-end samples of the last W revolutions
        rx.append(float(np.sqrt(np.mean(x[sel] ** 2))))
        ry.append(float(np.sqrt(np.mean(y[sel] ** 2))))
        rms.append(float(np.sqrt(np.mean(x[sel] ** 2 + y[sel] ** 2))))
        if hist is None:
            hist = (t, x, y)
    # mechanical energy from the node state: q = [x, y, thetaX, thetaY] are Rxyz coordinates 0, 1, 3, 4
    mats = rotor.Matrices(Om).Dense()
    qd = mbs.GetSensorStoredData(sens[0])
    vd = mbs.GetSensorStoredData(sens[1])
    sel = qd[:, 0] > (P - W) * T + 0.5 * h
    q = qd[sel][:, [1, 2, 4, 5]]
    v = vd[sel][:, [1, 2, 4, 5]]
    energy = 0.5 * (np.einsum("ki,ij,kj->k", q, mats.K, q) + np.einsum("ki,ij,kj->k", v, mats.M, v))
    ks = np.array(applied[-N:]) if applied else np.zeros(0, dtype=int)
    del SC
    return ScheduleRunResult(
        time=hist[0], x1=hist[1], y1=hist[2], rms=rms, rmsX=rx, rmsY=ry, meanEnergy=float(np.mean(energy)),
        stepSize=h, period=T, wallTime=res.wallTime, currents=currents[:, ks] if ks.size else np.zeros((nIn, 0)),
        scheduleIndexError=int(np.count_nonzero(ks != np.arange(ks.size) % N)) if ks.size == N else -1)
