"""Study: semi-active optimal control (Pontryagin) of the blower rotor with an MRF damper (Szolc et al. 2016).

The paper (Vibrations in Physical Systems 27, 2016) is mapped onto library calls:

* matrix path (:mod:`exurotor.studies.blower_matrix`): Campbell diagram with and without the passive
  MRF damper; the paper's cases reduced to real SDOF oscillators: A, the 1B mode at 3080 rpm under a
  bearing x-force at the shaft speed (the paper's eq. (3) forcing f cos(Omega t - phi)); A_resonance,
  the same force at the damped 1B frequency (a second reading); B, the 1F mode under the unbalance at
  6600 rpm; no damping vs best passive vs OCT vs a numerical optimisation; the authority c_MR,max at
  which the OCT would reach the paper's reductions (:func:`~exurotor.studies.blower_matrix.AuthorityForReduction`);
* 4-DOF optimal schedules (:func:`~exurotor.control.oct.rotor.PeriodicRotorOCT`) with one current
  for both directions and with one current per direction (the paper's force vector has U(t) and V(t));
* Exudyn (:func:`~exurotor.builders.schedulerun.ExudynScheduleRun`): the rigid rotor with the rubber
  bearings and the MRF connector reading one or two currents set per step from the rotor angle; each
  run is checked against the exact periodic steady state of the same schedule
  (:func:`~exurotor.analysis.periodicresponse.PeriodicScheduleResponse`).

Two explicit conventions for where the forces act (:func:`ConventionModel`):

* ``'paper'``: control force, unbalance and the case-A force at the mass centre (the paper's force
  vector has them in the translational rows only);
* ``'consistent'``: the damper and the case-A force at bearing 1, the unbalance at the impeller station
  (:data:`IMPELLER_POSITION`, reconstructed).

The model file itself (``models/blower_R2.toml``) has the damper at bearing 1 and the unbalance at the
mass centre (``'modelFile'``).
"""

import dataclasses
from pathlib import Path

import numpy as np

from ..checks import CheckChoice, CheckFinite, CheckInteger, CheckNonNegative, CheckPositive
from ..errors import InputError, NumericalError
from ..plots import Pyplot as _Plt, SaveFigureInto as _Save
from ..progress import Progress
from ..units import TWO_PI, RadPerSToHz, RadPerSToRpm, RpmToRadPerS
from .base import StudyResult, ValidationCase

NAME = "blower_mrf"
TITLE = "Blower rotor with an MRF damper: semi-active optimal control (Pontryagin), matrix path and Exudyn"

__all__ = ["NAME", "TITLE", "Run", "ValidationCases", "IMPELLER_POSITION", "CONVENTIONS", "CASE_NAMES",
           "ConventionModel", "ConventionCases", "AngleSchedule", "OctSchedule", "DamperInputs", "RotorSchedules",
           "RotorOctSchedules", "CampbellCheck", "ExudynCampbellCheck", "LawRun", "ScheduleComparisonResult",
           "ScheduleComparison", "Provenance"]

#: axial position (m) of the impeller (unbalance station of the 'consistent' convention), from the mass
#: centre, outboard (z > 0). Reconstructed: an impeller of about 2/3 of the mass with the shaft centred
#: between the bearings puts it about 75 mm outboard; the paper gives no station.
IMPELLER_POSITION = 0.075

CONVENTIONS = ("paper", "consistent", "modelFile")
CASE_NAMES = ("A", "A_resonance", "B")

_CASE_B_SPEED = RpmToRadPerS(6600.0)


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
    """Cases A (1X), A_resonance and B (:func:`~exurotor.studies.blower_matrix.CompareControls`) in one convention.

    Returns:
        dict 'A', 'A_resonance', 'B' (CompareControls results), 'model' (the convention's BlowerModel).
    """
    from .blower_matrix import CompareControls
    b = ConventionModel(model, convention)
    out = {"model": b}
    for case in CASE_NAMES:
        out[case] = CompareControls(b, case, nPieces=nPieces, nPeriodsHistory=nPeriodsHistory)
    return out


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
# schedules locked to the rotor angle

@dataclasses.dataclass
class AngleSchedule:
    """The SDOF OCT solution of case B sampled on the rotor angle (:func:`OctSchedule`).

    Attributes:
        phase: step midpoints (rad); fraction: w / wMax per step in [0, 1]; coefficient: c_MR per step
        (N s/m); current: coil current per step (A) or None; duty: mean fraction; forcePhase: phi of
        the modal force (rad); octW, octFraction: the 256 OCT pieces (w and w / wMax); mrfMax (N s/m).
    """
    phase: np.ndarray
    fraction: np.ndarray
    coefficient: np.ndarray
    current: object
    duty: float
    forcePhase: float
    octW: np.ndarray
    octFraction: np.ndarray
    mrfMax: float


def OctSchedule(caseB, stepsPerPeriod=128, maxCurrent=None, mrfMax=None):
    """Periodic OCT switching schedule of case B sampled on the rotor angle (one current).

    The SDOF modal force is F cos(nu t - phi) and the dimensionless OCT solution w(tau) is computed for
    the forcing cos(rho tau), so the piece active at rotor angle theta = Omega t (unbalance phase 0,
    nu = Omega) is k = floor(((theta - phi) mod 2 pi) / (2 pi) * N), taken at each step midpoint; the
    SDOF control u = w / wMax * u_max maps to c_MR = w / wMax * c_MR,max.

    Args:
        caseB: a CompareControls result of case B (its 'modal' entry holds phi, wMax, mrfMax).
        stepsPerPeriod: number of equal angle steps per revolution (the time step of the Exudyn run).
        maxCurrent: I_max (A) for the current column (default: none).
        mrfMax: c_MR,max (N s/m); default the case's.

    Returns:
        AngleSchedule.
    """
    from ..control.oct.periodic import PeriodicOCT
    mc = caseB["modal"]
    N = CheckInteger("stepsPerPeriod", stepsPerPeriod, low=4, where="OctSchedule")
    cmax = mc["mrfMax"] if mrfMax is None else CheckNonNegative("mrfMax", mrfMax, where="OctSchedule")
    oct_ = PeriodicOCT(caseB["zeta"], caseB["rho"], caseB["wMax"], nPieces=256, polish=False)
    w = np.asarray(oct_.w, dtype=float)
    frac = np.clip(w / caseB["wMax"], 0.0, 1.0) if caseB["wMax"] > 0 else np.zeros_like(w)
    phi = float(mc["forcePhase"])
    theta = (np.arange(N) + 0.5) * TWO_PI / N
    k = np.floor(np.mod(theta - phi, TWO_PI) / TWO_PI * w.size).astype(int) % w.size
    f = frac[k]
    cur = None if maxCurrent is None else f * CheckPositive("maxCurrent", maxCurrent, where="OctSchedule")
    return AngleSchedule(phase=theta, fraction=f, coefficient=f * cmax, current=cur, duty=float(f.mean()),
                         forcePhase=phi, octW=w, octFraction=frac, mrfMax=cmax)


def DamperInputs(model, currents=1):
    """Station rows of the MRF damper inputs: one current (both rows) or one current per direction."""
    b = _Model(model)
    T = b.mrfStation
    if currents not in (1, 2):
        raise InputError(f"DamperInputs: currents = {currents!r}: must be 1 or 2")
    return [T] if currents == 1 else [T[0:1], T[1:2]]


@dataclasses.dataclass
class RotorSchedules:
    """4-DOF optimal schedules of case B (:func:`RotorOctSchedules`): one current and two currents.

    Attributes:
        oneCurrent, twoCurrents: RotorOctResult of :func:`~exurotor.control.oct.rotor.PeriodicRotorOCT`.
        phaseShiftDeg: rotor angle by which the y schedule lags the x schedule (deg).
    """
    oneCurrent: object
    twoCurrents: object
    phaseShiftDeg: float


def RotorOctSchedules(model, speed=_CASE_B_SPEED, nPieces=64, force=None):
    """Periodic optimal schedules on the 4-DOF rotor (energy functional) with one and with two currents."""
    from ..control.oct.rotor import PeriodicRotorOCT, SchedulePhaseShift
    b = _Model(model)
    cm = b.mrf.maxCoefficient
    one = PeriodicRotorOCT(b.rotor, speed, DamperInputs(b, 1), cm, nPieces=nPieces, force=force)
    two = PeriodicRotorOCT(b.rotor, speed, DamperInputs(b, 2), cm, nPieces=nPieces, force=force)
    return RotorSchedules(oneCurrent=one, twoCurrents=two,
                          phaseShiftDeg=SchedulePhaseShift(two.coefficients[0], two.coefficients[1]))


# ------------------------------------------------------------------------------------------------
# Exudyn: eigenvalues and scheduled runs

@dataclasses.dataclass
class CampbellCheck:
    """Exudyn eigenvalues against the matrix path (:func:`ExudynCampbellCheck`): speedsRpm, exudyn and
    matrix ((4,) complex per speed, 1/s), maxRelError (-), mrfCoefficient (N s/m), wallTime (s)."""
    speedsRpm: list
    exudyn: list
    matrix: list
    maxRelError: float
    mrfCoefficient: float
    wallTime: float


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
        CampbellCheck.
    """
    import time
    from ..analysis.statespace import StateMatrix
    from ..builders.eigen import ExudynEigenvalues, SetRotorSpeed
    from ..builders.schedulerun import CONTROL_NAMES, BuildScheduledRotor
    from ..builders.system import NewSystem
    b = _Model(model)
    c = CheckNonNegative("mrfCoefficient", mrfCoefficient, where="ExudynCampbellCheck")
    current = b.mrf.CurrentForCoefficient(c)
    rpm = [CheckFinite("speedsRpm[]", v, where="ExudynCampbellCheck") for v in np.atleast_1d(speedsRpm)]
    t0 = time.perf_counter()
    SC, mbs = NewSystem()
    items = BuildScheduledRotor(mbs, b.rotor, b.mrf, b.mrfPosition, 0.0, nInputs=1, unbalance=False)
    mbs.variables[CONTROL_NAMES[1][0]] = current
    mbs.Assemble()
    ex, mx, err = [], [], 0.0
    for r in rpm:
        Om = RpmToRadPerS(r)
        SetRotorSpeed(mbs, items, Om)
        le = np.asarray(ExudynEigenvalues(mbs))
        m = b.rotor.Matrices(Om).Dense()
        lm = np.linalg.eigvals(StateMatrix(m.M, m.K, m.C + b.MrfDampingMatrix(c), m.G, Om))
        lm = lm[lm.imag > 0]
        lm = lm[np.argsort(lm.imag)]
        if le.size != lm.size:
            raise NumericalError(f"ExudynCampbellCheck: {le.size} Exudyn eigenvalues against {lm.size} "
                                 f"from the matrix path at {r:g} rpm")
        match = np.array([le[np.argmin(np.abs(le - v))] for v in lm])
        err = max(err, float(np.max(np.abs(match - lm) / np.abs(lm))))
        ex.append(match)
        mx.append(lm)
    del SC
    return CampbellCheck(speedsRpm=rpm, exudyn=ex, matrix=mx, maxRelError=err, mrfCoefficient=c,
                         wallTime=time.perf_counter() - t0)


@dataclasses.dataclass
class LawRun:
    """One damper law in :func:`ScheduleComparison`: its schedule (nInputs, N) in N s/m, the Exudyn run
    (ScheduleRunResult) and the exact periodic steady state (PeriodicResponse)."""
    coefficients: np.ndarray
    exudyn: object
    ltp: object


@dataclasses.dataclass
class ScheduleComparisonResult:
    """Result of :func:`ScheduleComparison` (case B in one convention).

    Attributes:
        convention, speedRpm; schedule: the SDOF AngleSchedule (one current); rotorOct: RotorSchedules;
        runs: law name -> LawRun ('none', 'passive', 'oneCurrent', 'twoCurrents'); bestPassive: the
        constant c_MR in [0, c_max] minimising bearing-1 RMS and energy (N s/m); harmonicRms1 (m) and
        passiveStateError (-): the passive run against the harmonic solution; fromRest: law name ->
        ScheduleRunResult from rest, or None.
    """
    convention: str
    speedRpm: float
    schedule: AngleSchedule
    rotorOct: RotorSchedules
    runs: dict
    bestPassive: dict
    harmonicRms1: float
    passiveStateError: float
    fromRest: object

    def Ratio(self, law, reference, quantity="rms", source="exudyn", bearing=0):
        """``law`` over ``reference``: bearing RMS ('rms') or mean energy ('energy'), Exudyn or 'ltp'."""
        def Value(name):
            r = getattr(self.runs[name], source)
            return r.rms[bearing] if quantity == "rms" else r.meanEnergy
        return Value(law) / Value(reference)


def _BestPassive(b, speed, inputs):
    """Constant c_MR in [0, c_max] minimising bearing-1 RMS and the mean energy (bounded Brent)."""
    import scipy.optimize
    from ..analysis.periodicresponse import PeriodicScheduleResponse
    cm = b.mrf.maxCoefficient
    out = {}
    for key, get in (("rms", lambda r: r.rms[0]), ("energy", lambda r: r.meanEnergy)):
        f = lambda c: get(PeriodicScheduleResponse(b.rotor, speed, inputs, [max(c, 0.0)]))
        res = scipy.optimize.minimize_scalar(f, bounds=(0.0, cm), method="bounded", options={"xatol": 1e-3 * cm})
        c = cm if f(cm) <= res.fun else float(res.x)
        out[f"{key}Coefficient_Ns_per_m"] = c
    return out


def ScheduleComparison(model="R2", convention="consistent", caseB=None, stepsPerPeriod=128, nPeriods=20,
                       windowPeriods=10, fromRestPeriods=0, octPieces=64):
    """None / passive / one-current OCT / two-current OCT in Exudyn and in the LTP reference (case B).

    'oneCurrent' is the SDOF OCT schedule of the paper's method (one current for both directions);
    'twoCurrents' is the 4-DOF optimum with a current per direction (:func:`RotorOctSchedules`,
    ``octPieces`` per revolution, each held over stepsPerPeriod / octPieces steps). Each Exudyn run
    starts on the periodic orbit of the LTP reference; with ``fromRestPeriods`` > 0 the runs are
    repeated from rest for the time histories.

    Returns:
        ScheduleComparisonResult.
    """
    from ..analysis.response import HarmonicResponse
    from ..analysis.periodicresponse import PeriodicScheduleResponse
    from ..builders.schedulerun import ExudynScheduleRun
    from ..model.rigidrotor import StationMatrix
    b = ConventionModel(model, convention)
    N = CheckInteger("stepsPerPeriod", stepsPerPeriod, low=4, where="ScheduleComparison")
    nP = CheckInteger("octPieces", octPieces, low=2, where="ScheduleComparison")
    if N % nP:
        raise InputError(f"ScheduleComparison: octPieces = {octPieces!r}: must divide stepsPerPeriod = {N}")
    if caseB is None:
        from .blower_matrix import CompareControls
        caseB = CompareControls(b, "B", nPieces=256, nPeriodsHistory=4)
    Om = caseB["modal"]["frequency"]
    cmax = b.mrf.maxCoefficient
    sch = OctSchedule(caseB, N, maxCurrent=b.mrf.maxCurrent, mrfMax=cmax)
    rot = RotorOctSchedules(b, Om, nPieces=nP)
    laws = {"none": np.zeros((1, N)), "passive": np.full((1, N), cmax), "oneCurrent": sch.coefficient[None, :],
            "twoCurrents": np.repeat(rot.twoCurrents.coefficients, N // nP, axis=1)}
    runs = {}
    for name in Progress(list(laws), desc="Exudyn runs"):
        c = laws[name]
        ltp = PeriodicScheduleResponse(b.rotor, Om, DamperInputs(b, c.shape[0]), c)
        ex = ExudynScheduleRun(b.rotor, b.mrf, b.mrfPosition, Om, c if c.shape[0] == 2 else c[0], nPeriods,
                               windowPeriods, initialState=ltp.initialState)
        runs[name] = LawRun(coefficients=c, exudyn=ex, ltp=ltp)
    # passive Exudyn run against the harmonic solution (constant c: the LTP must equal it too)
    Q = HarmonicResponse(b.rotor, Om, b.rotor.UnbalanceForce(Om), Om, extraDamping=b.MrfDampingMatrix(cmax))
    X = StationMatrix(b.rotor.Arm(b.rotor.bearings[0].axialPosition)) @ Q
    ex = runs["passive"].exudyn
    sel = ex.time > (nPeriods - windowPeriods) * ex.period + 0.5 * ex.stepSize
    tt = ex.time[sel]
    dev = np.max(np.hypot(ex.x1[sel] - (X[0] * np.exp(1j * Om * tt)).real,
                          ex.y1[sel] - (X[1] * np.exp(1j * Om * tt)).real)) / abs(X[0])
    fromRest = None
    if fromRestPeriods:
        fromRest = {name: ExudynScheduleRun(b.rotor, b.mrf, b.mrfPosition, Om,
                                            laws[name] if laws[name].shape[0] == 2 else laws[name][0],
                                            fromRestPeriods, windowPeriods)
                    for name in Progress(list(laws), desc="Exudyn runs from rest")}
    return ScheduleComparisonResult(
        convention=convention, speedRpm=RadPerSToRpm(Om), schedule=sch, rotorOct=rot, runs=runs,
        bestPassive=_BestPassive(b, Om, DamperInputs(b, 1)),
        harmonicRms1=float(np.sqrt(0.5 * (abs(X[0]) ** 2 + abs(X[1]) ** 2))), passiveStateError=float(dev),
        fromRest=fromRest)


# ------------------------------------------------------------------------------------------------
# provenance

def Provenance(model="R2"):
    """Provenance rows of the model file plus the study's own reconstructed choices."""
    b = _Model(model)
    from ..model.provenance import ReadProvenance
    ref = "Szolc et al. 2016, Sec. 2-3"
    rows = [
        {"quantity": "impellerPosition", "value": IMPELLER_POSITION, "unit": "m", "source": "reconstructed",
         "reference": ref, "note": "unbalance station of the 'consistent' convention, outboard of the mass centre; "
                                   "the paper puts the unbalance at the mass centre and gives no impeller station"},
        {"quantity": "caseA.force", "value": "10 N x-force at the damper station at the shaft speed (1X)",
         "unit": "-", "source": "reconstructed", "reference": "Szolc et al. 2016, eq. (3) and Sec. 3",
         "note": "'periodic frictional loads in the bearings'; eq. (3) forces at the shaft speed Omega; ratios "
                 "do not depend on the amplitude"},
        {"quantity": "caseA_resonance.force", "value": "10 N x-force at the damper station at the damped 1B "
                                                       "frequency", "unit": "-", "source": "reconstructed",
         "reference": ref, "note": "second reading of case A, kept for comparison (resonance theorem)"},
        {"quantity": "controlForceLocation.paper", "value": "mass centre (translational rows)", "unit": "-",
         "source": "paper", "reference": "Szolc et al. 2016, eq. (2)",
         "note": "the force vector F = [.. + U(t), .. + V(t), 0, 0]"},
        {"quantity": "controlForceLocation.consistent", "value": "bearing 1 housing", "unit": "-",
         "source": "reconstructed", "reference": ref, "note": "where the MRF damper acts: T(a1)^T [U, V]"},
        {"quantity": "controlInputs", "value": "one current per direction (U vertical, V horizontal)", "unit": "-",
         "source": "paper", "reference": "Szolc et al. 2016, eq. (2)",
         "note": "separate control forces U(t), V(t); the one-current damper is run beside it"},
    ]
    return list(b.provenance) + ReadProvenance(rows, __name__)


# ------------------------------------------------------------------------------------------------
# figures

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
        for r, lam in zip(ex.speedsRpm, ex.exudyn):
            axs[0].plot([r] * lam.size, RadPerSToHz(lam.imag), mk, mfc="none", color="k", ms=5)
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


def _FigAuthority(outDir, auth, defaultCMax):
    plt = _Plt()
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for conv, ls in (("consistent", "-"), ("paper", "--")):
        for case, col in (("A", "C0"), ("B", "C3")):
            a = auth[conv][case]
            ax.semilogx(a["grid"], a["reductionPercent"]["energy"], ls, color=col, marker="o", ms=3,
                        label=f"case {case}, {conv}")
            c8 = a["cMax_Ns_per_m"]["energy"].get("8")
            if c8:
                ax.plot([c8], [8.0], "x", color=col, ms=8)
    ax.axhline(8.0, color="k", lw=0.7, ls=":", label="8 % (the paper's figure for 1B)")
    ax.axvline(defaultCMax, color="grey", lw=0.7, label=f"model default {defaultCMax:g} N s/m")
    ax.set_xlabel("c_MR,max (N s/m)")
    ax.set_ylabel("OCT energy reduction vs best passive (%)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    ax.set_title("SDOF OCT gain over the full passive damper as the damper authority grows "
                 "(A: 1B at 3080 rpm, 1X force; B: 1F at 6600 rpm)", fontsize=8)
    return _Save(fig, outDir, "reduction_vs_authority.png")


def _FigExudyn(outDir, cmp):
    plt = _Plt()
    fig, axs = plt.subplots(3, 1, figsize=(9, 8.5))
    sch = cmp.schedule
    two = cmp.runs["twoCurrents"].coefficients
    deg = np.degrees(sch.phase)
    axs[0].step(deg, sch.coefficient, where="mid", label="one current (SDOF OCT)")
    axs[0].step(deg, two[0], where="mid", label="two currents: x (vertical)")
    axs[0].step(deg, two[1], where="mid", ls="--", label="two currents: y (horizontal)")
    axs[0].set_xlabel("rotor angle (deg)")
    axs[0].set_ylabel("c_MR (N s/m)")
    axs[0].legend(fontsize=7)
    axs[0].set_title(f"Case-B schedules locked to the rotor angle (one current: duty {sch.duty:.3f}; two "
                     f"currents: y lags x by {cmp.rotorOct.phaseShiftDeg:.0f} deg)", fontsize=9)
    for law, col in (("none", "C0"), ("passive", "C1"), ("oneCurrent", "C2"), ("twoCurrents", "C3")):
        ex = cmp.runs[law].exudyn
        n = int(round(3 * ex.period / ex.stepSize))
        axs[1].plot(ex.time[-n:] * 1e3, ex.x1[-n:] * 1e6, color=col, label=f"{law} (steady state)")
    axs[1].set_xlabel("time (ms)")
    axs[1].set_ylabel("bearing-1 x (um)")
    axs[1].legend(fontsize=7)
    if cmp.fromRest:
        for law, col in (("none", "C0"), ("passive", "C1"), ("oneCurrent", "C2"), ("twoCurrents", "C3")):
            ex = cmp.fromRest[law]
            axs[2].plot(ex.time, np.hypot(ex.x1, ex.y1) * 1e6, color=col, lw=0.6, label=f"{law}, from rest")
        axs[2].set_xlabel("time (s)")
        axs[2].set_ylabel("bearing-1 radial (um)")
        axs[2].legend(fontsize=7)
    else:
        axs[2].axis("off")
    for ax in axs:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    return _Save(fig, outDir, "exudyn_schedule.png")


# ------------------------------------------------------------------------------------------------
# the study, step by step

def _StepCampbell(base, quick, outDir, figures, summary):
    """Campbell diagram, matrix path and Exudyn eigenvalues (the paper's Fig. 4)."""
    from .blower_matrix import CampbellWithAndWithoutMrf, ModalCase
    rpm = np.linspace(0.0, 7200.0, 49 if quick else 145)
    cw = CampbellWithAndWithoutMrf(base, rpm)
    exRpm = [0.0, 1000.0, 3080.0, 6600.0, 7200.0] if quick else [0.0, 600.0, 1800.0, 3080.0, 4800.0, 6600.0, 7200.0]
    ex0 = ExudynCampbellCheck(base, exRpm, 0.0)
    ex1 = ExudynCampbellCheck(base, exRpm, cw["mrfCoefficient"])
    figures.append((_FigCampbell(outDir, cw, ex0, ex1),
                    "Campbell diagram of the blower (R2): damped frequencies and modal damping of 1B, 1F, 2B, 2F "
                    "with the MRF damper off and acting passively at c_MR,max (the paper's Fig. 4). Lines: matrix "
                    "path; markers: eigenvalues of the Exudyn rigid-rotor model (CreateRigidRotor + MRF connector)."))
    summary["f1B_3080rpm_Hz"] = float(ModalCase(base, "A")["frequencyHz"])
    summary["f1F_6600rpm_Hz"] = float(ModalCase(base, "B")["frequencyHz"])
    summary["campbell"] = {
        "speedsRpm": rpm.tolist(), "names": cw["off"]["names"], "mrfCoefficient_Ns_m": cw["mrfCoefficient"],
        "frequencyHz_off": cw["off"]["frequencyHz"].tolist(), "delta_off": cw["off"]["delta"].tolist(),
        "frequencyHz_on": cw["on"]["frequencyHz"].tolist(), "delta_on": cw["on"]["delta"].tolist(),
        "crossingsRpm": cw["crossings"],
        "exudynCheck": {"speedsRpm": exRpm, "maxRelError_MRFoff": ex0.maxRelError,
                        "maxRelError_MRFon": ex1.maxRelError}}
    return ex0, ex1


def _StepCases(base, quick, outDir, figures, summary):
    """Cases A (1X), A_resonance and B in the three conventions (the paper's Figs. 5 and 6)."""
    nP = 128 if quick else 256
    cases = {conv: ConventionCases(base, conv, nPieces=nP, nPeriodsHistory=40 if quick else 60)
             for conv in Progress(["consistent", "paper", "modelFile"], desc="OCT cases")}
    for case in CASE_NAMES:
        summary[f"case{case}"] = _CaseSummary(cases["consistent"][case])
    summary["conventions"] = {conv: {**{f"case{case}": _CaseSummary(cases[conv][case]) for case in CASE_NAMES},
                                     "damperPosition_m": cases[conv]["model"].mrfPosition,
                                     "unbalancePosition_m": cases[conv]["model"].rotor.unbalancePosition}
                              for conv in cases}
    out = outDir
    figures.append((_FigEnergy(out, cases, "A", "caseA_energy.png",
                               "Case A: 1B (backward) at 3080 rpm, x-force at the shaft speed (1X): modal energy"),
                    "Case A as the paper's eq. (3) reads (like its Fig. 5): the 1B mode at 3080 rpm under a bearing "
                    "x-force at the shaft speed (rho ~ 8.4). Mean modal energy per period from rest with no MRF "
                    "damping, the best passive damping (c_MR,max) and the open-loop replay of the periodic OCT law."))
    figures.append((_FigEnergy(out, cases, "A_resonance", "caseA_resonance_energy.png",
                               "Case A at resonance (second reading): 1B driven at its damped frequency"),
                    "Case A at resonance (a second reading kept for comparison): the same force at the damped 1B "
                    "frequency. OCT and passive coincide (u = u_max is the Pontryagin solution at resonance)."))
    figures.append((_FigEnergy(out, cases, "B", "caseB_energy.png",
                               "Case B: 1F (forward) at 6600 rpm under unbalance: per-period modal energy from rest"),
                    "Case B (like the paper's Fig. 6): 1F mode at 6600 rpm under the unbalance (rho ~ 8). Same "
                    "three laws; the OCT gain over passive is a few percent with the reconstructed authority."))
    summary["paperClaims"] = _PaperClaims(cases)
    return cases


def _PaperClaims(cases):
    A, Ar, B = (cases["consistent"][k] for k in CASE_NAMES)
    return {"A": {"paper": "ca. 8 % (1B, 3080 rpm)", "reading": "1X x-force", "reductionVsPassivePercent":
                  A["reductionVsPassivePercent"], "rho": A["rho"], "wMax": A["wMax"]},
            "A_resonance": {"paper": "ca. 8 % (1B, 3080 rpm)", "reading": "x-force at the 1B frequency",
                            "reductionVsPassivePercent": Ar["reductionVsPassivePercent"], "rho": Ar["rho"]},
            "B": {"paper": "'?0 %' (1F, 6600 rpm; digit lost)", "reading": "unbalance",
                  "reductionVsPassivePercent": B["reductionVsPassivePercent"], "rho": B["rho"], "wMax": B["wMax"]}}


def _StepAuthority(cases, quick, outDir, figures, summary):
    """Map of the SDOF gain and the damper authority that would give the paper's reductions."""
    from .blower_matrix import AuthorityForReduction, ReductionMap
    if quick:
        mp = ReductionMap(0.02, rhos=(0.5, 1.0, 2.0, 8.0), wMaxs=(0.15, 2.0), nPieces=32)
        kw = {"nGrid": 9, "nPieces": 32}
    else:
        mp = ReductionMap(0.02, nPieces=128)
        kw = {"nGrid": 17, "nPieces": 128}
    auth = {conv: {case: AuthorityForReduction(cases[conv]["model"], case, targets=(8.0, 10.0, 20.0, 30.0), **kw)
                   for case in ("A", "B")} for conv in Progress(["consistent", "paper"], desc="authority")}
    out = outDir
    figures.append((_FigMap(out, mp), "E_OCT / E_passive(wMax) of the periodic OCT over the frequency ratio and "
                                      "the authority (zeta = 0.02); exactly 1 at resonance."))
    defaultC = cases["consistent"]["model"].mrf.maxCoefficient
    figures.append((_FigAuthority(out, auth, defaultC),
                    "SDOF OCT energy reduction against the full passive damper as c_MR,max grows, cases A (1X) and "
                    "B in both conventions; crosses: the authority at which the reduction reaches 8 %. The paper "
                    "does not state c_MR,max; the model keeps its reconstructed 2000 N s/m."))
    summary["reductionMap"] = mp
    summary["authority"] = {"defaultCMax_Ns_per_m": defaultC}
    for conv in auth:
        a = auth[conv]
        summary["authority"][conv] = {
            "cMaxFor8pct_Ns_per_m": a["B"]["cMax_Ns_per_m"]["energy"]["8"],
            "caseB": a["B"], "caseA": a["A"],
            "caseA_cMaxFor8pct_Ns_per_m": a["A"]["cMax_Ns_per_m"]["energy"]["8"],
            "caseA_cMaxFor8pctAmplitude_Ns_per_m": a["A"]["cMax_Ns_per_m"]["amplitude"]["8"]}


def _ExudynSummary(cmp):
    """Exudyn and LTP ratios of one ScheduleComparisonResult (bearing-1 RMS and 4-DOF energy)."""
    R = cmp.runs
    out = {"speedRpm": cmp.speedRpm, "bestPassive": cmp.bestPassive,
           "rmsBearing1_m": {k: R[k].exudyn.rms[0] for k in R}, "rmsBearing2_m": {k: R[k].exudyn.rms[1] for k in R},
           "meanEnergy_J": {k: R[k].exudyn.meanEnergy for k in R},
           "rmsBearing1_LTP_m": {k: R[k].ltp.rms[0] for k in R}, "meanEnergy_LTP_J": {k: R[k].ltp.meanEnergy for k in R},
           "rmsPassiveVsNone": cmp.Ratio("passive", "none")}
    for law in ("oneCurrent", "twoCurrents"):
        out[law] = {
            "rmsRatioOctVsPassive": cmp.Ratio(law, "passive"), "rmsRatioOctVsNone": cmp.Ratio(law, "none"),
            "energyRatioOctVsPassive": cmp.Ratio(law, "passive", "energy"),
            "energyRatioOctVsNone": cmp.Ratio(law, "none", "energy"),
            "rmsRatioOctVsPassive_bearing2": cmp.Ratio(law, "passive", bearing=1),
            "ltp": {"rmsRatioOctVsPassive": cmp.Ratio(law, "passive", source="ltp"),
                    "energyRatioOctVsPassive": cmp.Ratio(law, "passive", "energy", source="ltp")},
            "scheduleDuty": (R[law].coefficients.mean(axis=1) / cmp.schedule.mrfMax).tolist()}
    rot = cmp.rotorOct
    out["oneCurrent"]["schedule"] = "SDOF OCT of case B (the paper's method), one current for both directions"
    out["twoCurrents"].update(schedule="4-DOF OCT, one current per direction", phaseShiftDeg=rot.phaseShiftDeg,
                              pmpAgreement=rot.twoCurrents.pmpAgreement, octPieces=rot.twoCurrents.coefficients.shape[1])
    out["fourDofOptimum"] = {k: {"energyRatioVsPassive": getattr(rot, k).ratioVsPassive,
                                 "energyRatioVsNone": getattr(rot, k).ratioVsNone, "duty": getattr(rot, k).duty,
                                 "pmpAgreement": getattr(rot, k).pmpAgreement} for k in ("oneCurrent", "twoCurrents")}
    return out


def _StepExudyn(base, cases, quick, outDir, figures, summary, ex0, ex1):
    """The case-B schedules in the Exudyn time simulation, one current and a current per direction."""
    kw = {"stepsPerPeriod": 128, "nPeriods": 16 if quick else 40, "windowPeriods": 8 if quick else 20,
          "octPieces": 32 if quick else 64}
    cmp = ScheduleComparison(base, "consistent", caseB=cases["consistent"]["B"], fromRestPeriods=0 if quick else 330,
                             **kw)
    cmpP = ScheduleComparison(base, "paper", caseB=cases["paper"]["B"], **kw)
    figures.append((_FigExudyn(outDir, cmp),
                    "Exudyn rigid-rotor time simulation at 6600 rpm (consistent convention): the SDOF OCT schedule "
                    "(one current for both directions) and the 4-DOF optimum with one current per direction, set "
                    "each step from the rotor angle by a pre-step user function; bearing-1 response in steady state "
                    "for no damper, passive c_MR,max and both schedules"
                    + ("; bottom: the same runs from rest (3 s)." if not quick else ".")))
    ex = {"convention": "consistent", "stepsPerPeriod": kw["stepsPerPeriod"], **_ExudynSummary(cmp),
          "passiveHarmonicRms1_m": cmp.harmonicRms1, "passiveStateErrorVsHarmonic": cmp.passiveStateError,
          "wallTime_s": {k: v.exudyn.wallTime for k, v in cmp.runs.items()},
          "campbellMaxRelError": max(ex0.maxRelError, ex1.maxRelError),
          "paperConvention": _ExudynSummary(cmpP)}
    if cmp.fromRest:
        ex["fromRestRmsBearing1_m"] = {k: v.rms[0] for k, v in cmp.fromRest.items()}
    summary["exudyn"] = ex
    return cmp


def _Notes(summary):
    A, Ar, B = summary["caseA"], summary["caseA_resonance"], summary["caseB"]
    ex, au = summary["exudyn"], summary["authority"]
    one, two = ex["oneCurrent"], ex["twoCurrents"]

    def C(v):
        return "not reached" if v is None else f"{v / 1e3:.1f} kN s/m"
    return (
        "Parameters are the reconstructed set R2 (models/blower_R2.toml; the paper's Jp/Jd are read /10). "
        f"Consistent convention (damper at bearing 1, unbalance at the impeller station z = {IMPELLER_POSITION} m). "
        f"Case A as eq. (3) reads (1B at 3080 rpm, bearing x-force at the shaft speed, rho = {A['rho']:.2f}): OCT vs "
        f"passive {100 * A['octVsPassive']:+.2f} %, passive vs none {100 * A['passiveVsNone']:+.2f} % (the paper: "
        f"passive damping has almost no influence on 1B). At resonance (second reading, rho = {Ar['rho']:.4f}) OCT "
        f"equals the full damper by theorem ({100 * Ar['octVsPassive']:+.1g} %). Case B (1F, 6600 rpm, rho = "
        f"{B['rho']:.2f}): OCT vs passive {100 * B['octVsPassive']:+.2f} %. The paper: ca. 8 % (1B) and '?0 %' "
        f"(1F). With c_MR,max = {au['defaultCMax_Ns_per_m']:g} N s/m (reconstructed; the paper gives none) neither "
        f"is reproduced; the authority at which case B reaches 8 % is {C(au['consistent']['cMaxFor8pct_Ns_per_m'])} "
        f"(consistent) / {C(au['paper']['cMaxFor8pct_Ns_per_m'])} (paper convention), case A (1X) "
        f"{C(au['consistent']['caseA_cMaxFor8pct_Ns_per_m'])} / {C(au['paper']['caseA_cMaxFor8pct_Ns_per_m'])}; "
        "the default was not re-tuned. In the Exudyn 4-DOF run at 6600 rpm the one-current SDOF schedule gives "
        f"bearing-1 RMS {one['rmsRatioOctVsPassive']:.4f} x passive and energy {one['energyRatioOctVsPassive']:.4f} "
        f"x passive; the 4-DOF optimum with a current per direction (schedules phase-shifted by "
        f"{two['phaseShiftDeg']:.0f} deg) gives energy {two['energyRatioOctVsPassive']:.4f} x passive and "
        f"bearing-1 RMS {two['rmsRatioOctVsPassive']:.4f} x passive (Exudyn and the exact periodic solution agree "
        "to 1e-6). With one current the 4-DOF optimum is the full damper "
        f"(energy ratio {ex['fourDofOptimum']['oneCurrent']['energyRatioVsPassive']:.6f}). No parameter was tuned "
        "toward the paper's numbers.")


def Run(outDir, quick=False):
    """Run the study; write PNGs into outDir and return a :class:`StudyResult`."""
    outDir = Path(outDir)
    outDir.mkdir(parents=True, exist_ok=True)
    base = _Model("R2")
    figures, summary = [], {"model": base.name}
    ex0, ex1 = _StepCampbell(base, quick, outDir, figures, summary)
    cases = _StepCases(base, quick, outDir, figures, summary)
    _StepAuthority(cases, quick, outDir, figures, summary)
    cmp = _StepExudyn(base, cases, quick, outDir, figures, summary, ex0, ex1)
    validation = ValidationCases(quick=quick, _precomputed={"ex": (ex0, ex1), "cases": cases, "cmp": cmp})
    summary["validation"] = {"passed": int(sum(c.passed for c in validation)), "total": len(validation)}
    return StudyResult(name=NAME, title=TITLE, summary=summary, figures=figures, validation=validation,
                       provenance=Provenance(base), notes=_Notes(summary))


# ------------------------------------------------------------------------------------------------
# validation rows (computed live)

def ValidationCases(quick=False, _precomputed=None):
    """Validation rows of the blower study, computed live (the fast subset takes some seconds).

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
        cm = ComplexModes(und, RpmToRadPerS(rpm))
        out.append(V(f"R2 undamped f_{mode}({rpm:g} rpm) (calibration)", cm.frequencyHz[cm.Index(mode)], fRef, 1e-4,
                     "paper", "Hz", "k and l1 fitted to the two printed frequencies; file values to 9 digits"))
    ex0, ex1 = pre.get("ex") or (ExudynCampbellCheck(b, (0.0, 3080.0, 6600.0), 0.0),
                                 ExudynCampbellCheck(b, (0.0, 3080.0, 6600.0), b.mrf.maxCoefficient))
    out.append(V("Exudyn vs matrix Campbell, MRF off (max rel. eigenvalue error)", ex0.maxRelError, 0.0, 1e-8,
                 "second method", "-", "same linear model; Exudyn's numerical linearisation of the user functions"))
    out.append(V("Exudyn vs matrix Campbell, MRF at c_max (max rel. eigenvalue error)", ex1.maxRelError, 0.0, 1e-8,
                 "second method", "-", "MRF law in a CartesianSpringDamper user function, current from mbs.variables"))
    for case in CASE_NAMES:
        mc = ModalCase(b, case)
        out.append(V(f"case {case}: sum of modal SDOF responses vs 4-DOF harmonic response", mc["modalSumError"], 0.0,
                     1e-10, "closed form", "-", "exact decomposition with biorthonormal left/right vectors"))
    cases = pre.get("cases")
    if cases is None:
        cases = {"consistent": ConventionCases(b, "consistent", nPieces=64 if quick else 128, nPeriodsHistory=4)}
    for conv, cc in cases.items():
        if conv == "modelFile":
            continue
        out.append(V(f"case A_resonance ({conv}): E_OCT / E_passive", cc["A_resonance"]["octVsPassive"], 1.0, 1e-6,
                     "closed form", "-", "resonance theorem: a = 0, lam2 x2 >= 0, u = u_max (rho = 0.9998: a/b ~ 2e-3)"))
        for case in ("A", "B"):
            out.append(V(f"case {case} ({conv}): excess of E_OCT over E_passive (max(0, ratio - 1))",
                         max(0.0, cc[case]["octVsPassive"] - 1.0), 0.0, 1e-9, "closed form", "-", "optimality ordering"))
            out.append(V(f"case {case} ({conv}): excess of E_passive over E_none",
                         max(0.0, cc[case]["passiveVsNone"] - 1.0), 0.0, 1e-12, "closed form", "-",
                         "passive energy decreases with the damping"))
    cmp = pre.get("cmp")
    if cmp is None:
        cmp = ScheduleComparison(b, "consistent", caseB=cases["consistent"]["B"], stepsPerPeriod=128,
                                 nPeriods=8 if quick else 16, windowPeriods=4 if quick else 8, octPieces=32)
    R = cmp.runs
    out.append(V("LTP reference with constant c_max vs harmonic solution (bearing-1 RMS)", R["passive"].ltp.rms[0],
                 cmp.harmonicRms1, 1e-9, "closed form", "m", "piecewise exact exponentials vs direct solve"))
    out.append(V("Exudyn passive run vs harmonic solution (bearing-1 RMS)", R["passive"].exudyn.rms[0],
                 cmp.harmonicRms1, 1e-5, "closed form", "m",
                 "RK44, 128 steps per revolution (omega h = 0.05): O(h^4) error ~1e-7; started on the orbit"))
    out.append(V("Exudyn passive run: max state deviation from the harmonic orbit / |X|", cmp.passiveStateError, 0.0,
                 1e-4, "closed form", "-", "bearing-1 displacement history against Re(X e^{i Omega t})"))
    for law in ("none", "oneCurrent", "twoCurrents"):
        out.append(V(f"Exudyn {law} run vs LTP periodic steady state (bearing-1 RMS)", R[law].exudyn.rms[0],
                     R[law].ltp.rms[0], 1e-5, "second method", "m",
                     "same schedule per step (ZOH currents from the rotor angle); RK44 O(h^4)"))
        out.append(V(f"Exudyn {law} run vs LTP periodic steady state (mean 4-DOF energy)", R[law].exudyn.meanEnergy,
                     R[law].ltp.meanEnergy, 1e-4, "second method", "J",
                     "step-end samples of the node state (the velocity has a kink at each switch: O(h^2) ~1e-5) "
                     "vs the exact Van Loan integral"))
    rot = cmp.rotorOct
    out.append(V("two-current 4-DOF OCT: its energy vs the LTP evaluation of the same schedule",
                 rot.twoCurrents.meanEnergy, R["twoCurrents"].ltp.meanEnergy, 1e-9, "second method", "J",
                 "Hamiltonian Van Loan second moments vs piecewise exponentials of the state only"))
    out.append(V("two-current 4-DOF OCT: excess over the one-current optimum (max(0, E2 / E1 - 1))",
                 max(0.0, rot.twoCurrents.meanEnergy / rot.oneCurrent.meanEnergy - 1.0), 0.0, 1e-9, "closed form", "-",
                 "a one-current schedule is a feasible two-current schedule"))
    out.append(V("two-current 4-DOF OCT: fraction of pieces on the Pontryagin sign rule", rot.twoCurrents.pmpAgreement,
                 1.0, 1e-12, "closed form", "-", "each direction from its own switching function lam^T dS/dc_j x"))
    return out
