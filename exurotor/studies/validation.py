"""The foundation validation suite: every core path of exurotor against an independent reference.

Cases (each a :class:`~exurotor.studies.base.ValidationCase`):

* Jeffcott/Laval rotor: closed-form amplitude and phase vs the frequency path, and vs Exudyn time
  integration from rest to steady state (rigid body on an Rxyz node, DOPRI5).
* 4-DOF rigid rotor on two anisotropic bearings: roots of the closed-form characteristic polynomial
  vs the matrix path and vs the Exudyn eigenvalues of both builders.
* Uniform simply supported shaft: FE frequencies vs the closed-form Euler-Bernoulli and Timoshenko
  values, and the observed order of convergence.
* Rigid disc on a massless overhung shaft: forward/backward whirl vs the closed-form quartic.
* 17-element FE rotor: Exudyn eigenvalues vs the matrix path at several speeds; Exudyn steady-state
  unbalance amplitude (generalized-alpha) vs the frequency path; reduced-basis Campbell vs dense.
* Identities: M, K symmetric (isotropic bearings), G skew, undamped gyroscopic rotor has purely
  imaginary eigenvalues; Jeffcott critical speed from the Campbell crossing vs sqrt(k/m).

``SuiteCases`` adds the topic suites of :mod:`exurotor.studies.suites` (one module per topic);
``AllValidationCases`` adds the fast validation subsets of the paper studies (each study module's
``ValidationCases(quick)``), which is what ``exurotor validate`` prints.
"""

import importlib
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..modelfiles import ModelsFolder
from .base import StudyResult, ValidationCase

__all__ = ["NAME", "TITLE", "Run", "FoundationCases", "SuiteCases", "AllValidationCases", "ShaftConvergence",
           "ShaftConvergenceResult"]

NAME = "validation"
TITLE = "Foundation validation: FE shaft, rigid rotor, Exudyn builders vs closed forms"

_MODELS = ModelsFolder()
_FE17 = _MODELS / "fe17_benchmark.toml"
_FE17_DISC = 6


def _ModelPath(name):
    """Model file shipped in the checkout's models/ folder."""
    p = _MODELS / name
    if not p.exists():
        raise FileNotFoundError(f"model file {p} not found (run from a source checkout)")
    return p


# --------------------------------------------------------------------------- Jeffcott / Laval
def _LavalRotor():
    """10 kg rotor, bearings symmetric about the centre of mass (translation and tilt decouple),
    lateral natural frequencies 60 Hz (x) and 75 Hz (y), 5 % damping in x, e = 100 um."""
    from ..model.components import LinearBearing
    from ..model.rigidrotor import RigidRotorModel
    m = 10.0
    kx = m * (2 * math.pi * 60.0) ** 2
    ky = m * (2 * math.pi * 75.0) ** 2
    c = 0.05 * 2 * math.sqrt(kx * m)
    b = [LinearBearing(axialPosition=z, kxx=kx / 2, kyy=ky / 2, cxx=c / 2, cyy=c / 2) for z in (-0.2, 0.2)]
    U, phase = m * 1e-4, 0.3
    model = RigidRotorModel(m, 0.05, 0.025, b, unbalanceMagnitude=U, unbalancePhase=phase)
    return model, dict(mass=m, kx=kx, ky=ky, cx=c, cy=c, unbalance=U, phase=phase)


def _JeffcottCases(quick):
    from ..analysis.jeffcott import JeffcottResponse
    from ..analysis.response import UnbalanceResponse
    from ..builders.rigid import CreateRigidRotor
    from ..builders.simulate import HarmonicComponent, SimulateTime
    from ..builders.system import NewSystem

    model, p = _LavalRotor()
    W = 2 * math.pi * 100.0
    Xc, Yc = JeffcottResponse(p["mass"], p["kx"], p["ky"], p["cx"], p["cy"], p["unbalance"], W, p["phase"])
    res = UnbalanceResponse(model, [W], nodes=[0])
    Xf, Yf = res.ResponseX(0)[0], res.ResponseY(0)[0]
    cases = [
        ValidationCase("Jeffcott |X| frequency path", abs(Xf), abs(Xc), 1e-10, "closed form", "m",
                       "same linear equations, round-off only"),
        ValidationCase("Jeffcott |Y| frequency path", abs(Yf), abs(Yc), 1e-10, "closed form", "m"),
        ValidationCase("Jeffcott phase X frequency path", math.degrees(np.angle(Xf)),
                       math.degrees(np.angle(Xc)), 1e-10, "closed form", "deg"),
    ]
    # Exudyn from rest: the free transient decays as exp(-zeta w t) (zeta w = 18.8 1/s in x); after
    # 1.0 s it is below 1e-8 of the steady amplitude, so DOPRI5 at tol 1e-10 must meet 1e-6.
    endTime = 1.2
    SC, mbs = NewSystem()
    items = CreateRigidRotor(mbs, model, speed=W, sensorPositions=[0.0])
    mbs.Assemble()
    SimulateTime(mbs, endTime, stepSize=1e-3, solver="DOPRI5", tolerance=1e-10, progress=False)
    t, x, y = items.Displacement(0.0)
    Xe = HarmonicComponent(t, x, W, window=(endTime - 0.2, endTime))
    Ye = HarmonicComponent(t, y, W, window=(endTime - 0.2, endTime))
    note = "Exudyn rigid body (Rxyz), from rest to steady state, DOPRI5 tol 1e-10"
    cases += [
        ValidationCase("Jeffcott |X| Exudyn time integration", abs(Xe), abs(Xc), 1e-6, "closed form", "m", note),
        ValidationCase("Jeffcott |Y| Exudyn time integration", abs(Ye), abs(Yc), 1e-6, "closed form", "m", note),
        ValidationCase("Jeffcott phase X Exudyn time integration", math.degrees(np.angle(Xe)),
                       math.degrees(np.angle(Xc)), 1e-6, "closed form", "deg", note),
    ]
    return cases, dict(t=t, x=x, Xc=Xc, W=W)


# --------------------------------------------------------------------------- 4-DOF rigid rotor
def _AnisotropicRigid():
    from ..model.components import LinearBearing
    from ..model.rigidrotor import RigidRotorModel
    bearings = [(-0.2, 7e5, 1.1e6), (0.3, 8e5, 1.2e6)]
    lb = [LinearBearing(axialPosition=z, kxx=kx, kyy=ky) for z, kx, ky in bearings]
    return RigidRotorModel(10.0, 0.05, 0.025, lb, centerOfMass=0.05), bearings


def _RigidRotorCases():
    from ..analysis.jeffcott import RigidRotorEigenvalues
    from ..analysis.modalanalysis import ModalAnalysis
    from ..builders.eigen import ExudynEigenvalues, SetRotorSpeed
    from ..builders.flexible import CreateFlexibleRotor
    from ..builders.rigid import CreateRigidRotor
    from ..builders.system import NewSystem

    model, bearings = _AnisotropicRigid()
    cases = []
    SCR, mbsR = NewSystem()
    itR = CreateRigidRotor(mbsR, model, speed=0.0)
    mbsR.Assemble()
    SCF, mbsF = NewSystem()
    itF = CreateFlexibleRotor(mbsF, model, speed=0.0)
    mbsF.Assemble()
    for W in (0.0, 600.0, 1200.0):
        ref = RigidRotorEigenvalues(10.0, 0.05, 0.025, bearings, W, centerOfMass=0.05)
        ref = np.sort(np.abs(np.asarray(ref)))
        ref = ref[ref > 0]
        mat = np.sort(ModalAnalysis(model, W).naturalFrequencies)
        SetRotorSpeed(mbsR, itR, W)
        exR = np.sort(np.abs(ExudynEigenvalues(mbsR)))
        SetRotorSpeed(mbsF, itF, W)
        exF = np.sort(np.abs(ExudynEigenvalues(mbsF)))
        for label, val in (("matrix path", mat), ("Exudyn rigid body", exR), ("Exudyn GenericODE2", exF)):
            err = np.max(np.abs(val - ref) / ref)
            cases.append(ValidationCase(f"4-DOF rigid rotor {label}, {W:.0f} rad/s, max rel. freq. error",
                                        err, 0.0, 1e-8, "characteristic polynomial", "",
                                        "all 4 whirl frequencies; reference = roots of det(l^2 M + l W G + K)"))
    return cases


# --------------------------------------------------------------------------- simply supported shaft
def _PinnedShaftFrequencies(nElements, shearDeformation, nModes=3, length=1.0, diameter=0.1):
    """Lowest bending frequencies (rad/s) of a uniform steel shaft pinned at both ends (FE)."""
    import scipy.linalg as sl
    from ..model.material import STEEL
    from ..model.rotor import RotorModel
    from ..model.shaft import ShaftElement
    el = [ShaftElement(length / nElements, diameter, STEEL, shearDeformation=shearDeformation,
                       rotaryInertia=shearDeformation) for _ in range(nElements)]
    S = RotorModel(el).Matrices(0.0).Dense()
    pinned = [0, 1, 4 * nElements, 4 * nElements + 1]
    keep = np.setdiff1d(np.arange(S.M.shape[0]), pinned)
    w2 = sl.eigh(S.K[np.ix_(keep, keep)], S.M[np.ix_(keep, keep)], eigvals_only=True)
    w = np.sqrt(np.abs(w2))
    return w[0:2 * nModes:2]  # each bending mode twice (x-z and y-z planes)


def _ShaftReferences(nModes=3, length=1.0, diameter=0.1):
    from ..analysis.beamtheory import SimplySupportedEulerBernoulli, SimplySupportedTimoshenko
    from ..model.material import STEEL
    from ..model.shaft import ShaftElement
    A = math.pi * diameter ** 2 / 4
    I = math.pi * diameter ** 4 / 64
    kappa = ShaftElement(length, diameter, STEEL).shearCoefficient
    eb = np.array([SimplySupportedEulerBernoulli(n, length, STEEL.density, STEEL.youngsModulus, A, I)
                   for n in range(1, nModes + 1)])
    ti = np.array([SimplySupportedTimoshenko(n, length, STEEL.density, STEEL.youngsModulus,
                                             STEEL.shearModulus, A, I, kappa) for n in range(1, nModes + 1)])
    return eb, ti


@dataclass
class ShaftConvergenceResult:
    """Mesh convergence of the pinned-pinned shaft frequencies (see :func:`ShaftConvergence`).

    Attributes:
        meshes: element counts.
        errorEB, errorTimoshenko: (len(meshes) x 3) relative errors of the first 3 frequencies.
        orderEB, orderTimoshenko: (3,) observed order between the two finest meshes, per mode.
    """
    meshes: list
    errorEB: Any
    errorTimoshenko: Any
    orderEB: Any
    orderTimoshenko: Any


def ShaftConvergence(meshes=(2, 4, 8, 16, 32)):
    """Relative errors of the first 3 pinned-pinned frequencies vs the closed forms per mesh.

    Returns:
        :class:`ShaftConvergenceResult`.
    """
    eb, ti = _ShaftReferences()
    errEB = np.array([np.abs(_PinnedShaftFrequencies(n, False) - eb) / eb for n in meshes])
    errTi = np.array([np.abs(_PinnedShaftFrequencies(n, True) - ti) / ti for n in meshes])
    r = meshes[-1] / meshes[-2]
    return ShaftConvergenceResult(meshes=list(meshes), errorEB=errEB, errorTimoshenko=errTi,
                                  orderEB=np.log(errEB[-2] / errEB[-1]) / np.log(r),
                                  orderTimoshenko=np.log(errTi[-2] / errTi[-1]) / np.log(r))


def _ShaftCases(conv):
    i16 = conv.meshes.index(16)
    return [
        ValidationCase("SS shaft Euler-Bernoulli mode 1, 16 elements (rel. error)", conv.errorEB[i16, 0], 0.0,
                       1e-5, "closed form", "", "Hermite cubic element, error O(h^4)"),
        ValidationCase("SS shaft Euler-Bernoulli mode 3, 16 elements (rel. error)", conv.errorEB[i16, 2], 0.0,
                       2e-4, "closed form", ""),
        ValidationCase("SS shaft Euler-Bernoulli observed convergence order (mode 1)", conv.orderEB[0], 4.0,
                       0.05, "theory (Hermite cubics)", ""),
        ValidationCase("SS shaft Timoshenko mode 1, 16 elements (rel. error)", conv.errorTimoshenko[i16, 0],
                       0.0, 1e-4, "closed form", "",
                       "L/D = 10: shear lowers mode 3 by 9 %, so the test separates the theories"),
        ValidationCase("SS shaft Timoshenko mode 3, 16 elements (rel. error)", conv.errorTimoshenko[i16, 2],
                       0.0, 3e-3, "closed form", ""),
        ValidationCase("SS shaft Timoshenko observed convergence order (mode 1)", conv.orderTimoshenko[0],
                       2.0, 0.1, "theory (constant shear strain per element)", "",
                       "Nelson element: shear strain constant per element limits the order to 2"),
    ]


# --------------------------------------------------------------------------- spinning disc
def _DiscCases():
    """Disc (m, Jp, Jd) at the free end of a massless cantilever (FE shaft with tiny density)."""
    from ..analysis.jeffcott import CantileverStiffness, DiscWhirlFrequencies
    from ..model.components import Disc
    from ..model.material import Material
    from ..model.rotor import RotorModel
    from ..model.shaft import ShaftElement
    L, d = 0.5, 0.03
    light = Material("massless steel", 1e-9, 211e9, 81.2e9)
    shaft = [ShaftElement(L / 4, d, light, shearDeformation=False) for _ in range(4)]
    m, Jp, Jd = 5.0, 0.05, 0.03
    # the clamp at node 0 is exact: its four coordinates are eliminated below
    model = RotorModel(shaft, discs=[Disc(4, m, Jp, Jd)])
    I = math.pi * d ** 4 / 64
    k = CantileverStiffness(211e9, I, L)
    cases = []
    for W in (0.0, 500.0, 2000.0):
        fw, bw = DiscWhirlFrequencies(m, Jp, Jd, k, W)
        S = model.Matrices(W).Dense()
        keep = np.arange(4, model.ndof)
        sub = type(S)(S.M[np.ix_(keep, keep)], S.K[np.ix_(keep, keep)], S.C[np.ix_(keep, keep)],
                      S.G[np.ix_(keep, keep)])
        lam = _StateEig(sub, W)
        low = np.sort(lam.imag)[:4]  # the disc's 4 whirl modes; shaft modes are at ~1e7 rad/s
        ref = np.sort(np.concatenate([fw, bw]))
        err = np.max(np.abs(low - ref) / ref)
        cases.append(ValidationCase(f"disc on massless cantilever, FW/BW whirl, {W:.0f} rad/s (max rel. error)",
                                    err, 0.0, 1e-6, "closed form (quartic)", "",
                                    "shaft density 1e-9 kg/m^3: residual shaft inertia ~1e-13 relative"))
    return cases


def _StateEig(S, W):
    """Eigenvalues with Im > 0 of the dense SystemMatrices S at speed W (the matrix path)."""
    from ..analysis.statespace import DampedEigenvalues
    lam = DampedEigenvalues(S.M, S.K, S.C + W * S.G, vectors=False)
    return lam[lam.imag > 0]


# --------------------------------------------------------------------------- FE rotor
def _FeCases(quick):
    import scipy.sparse.linalg as spl
    from ..builders.system import NewSystem
    from ..analysis.campbell import Campbell
    from ..builders.eigen import ExudynEigenvalues, SetRotorSpeed
    from ..builders.flexible import CreateFlexibleRotor
    from ..builders.simulate import HarmonicComponent, SimulateTime
    from ..model.modelio import LoadRotorModel

    rotor = LoadRotorModel(_FE17)
    cases = []
    SC, mbs = NewSystem()
    items = CreateFlexibleRotor(mbs, rotor, speed=0.0)
    mbs.Assemble()
    for W in (0.0, 400.0, 2 * math.pi * 100.0):
        SetRotorSpeed(mbs, items, W)
        lam = ExudynEigenvalues(mbs)
        ref = np.sort_complex(_StateEig(rotor.Matrices(W).Dense(), W))
        ref = ref[np.argsort(ref.imag)]
        err = np.max(np.abs(lam - ref) / np.abs(ref))
        cases.append(ValidationCase(f"FE rotor Exudyn eigenvalues vs matrix path, {W:.0f} rad/s (max rel. error)",
                                    err, 0.0, 1e-8, "second method", "", "72 lateral DOF, all 72 eigenvalue pairs"))

    speeds = np.linspace(0.0, 2 * math.pi * 150.0, 50)
    fast = Campbell(rotor, speeds, nModes=12, method="reduced")
    dense = Campbell(rotor, speeds, nModes=12, method="dense", track=False)
    ef = []
    for k in range(len(speeds)):
        a = np.sort(fast.dampedFrequencies[k][np.isfinite(fast.dampedFrequencies[k])])[:12]
        b = np.sort(dense.dampedFrequencies[k][np.isfinite(dense.dampedFrequencies[k])])[:12]
        ef.append(np.max(np.abs(a - b) / b))
    cases.append(ValidationCase("FE rotor reduced-basis Campbell vs dense (50 speeds, 12 modes, max rel. error)",
                                max(ef), 0.0, 1e-4, "second method", ""))

    # Exudyn steady state vs the frequency path: started on the harmonic solution, generalized-alpha
    # must hold it; its amplitude error is O((W h)^2): ~9e-5 at h = 2.5e-5 (1.4e-3 at h = 1e-4)
    W = 2 * math.pi * 100.0
    S = rotor.Matrices(W)
    X = spl.spsolve((S.K - W ** 2 * S.M + 1j * W * (S.C + W * S.G)).tocsc(), rotor.UnbalanceForce(W))
    h, tol = (5e-5, 6e-4) if quick else (2.5e-5, 2e-4)
    endTime = 0.05
    SC2, mbs = NewSystem()
    it = CreateFlexibleRotor(mbs, rotor, speed=W, sensorNodes=[_FE17_DISC], initialDisplacement=X.real,
                             initialVelocity=(1j * W * X).real)
    mbs.Assemble()
    SimulateTime(mbs, endTime, stepSize=h, solver="GeneralizedAlpha", progress=False)
    t, x, y = it.Displacement(_FE17_DISC)
    ix, iy = rotor.lateralDofs[_FE17_DISC]
    Xe = HarmonicComponent(t, x, W, window=(endTime / 2, endTime))
    Ye = HarmonicComponent(t, y, W, window=(endTime / 2, endTime))
    note = f"generalized-alpha h = {h:g} s (error O((W h)^2))"
    cases += [
        ValidationCase("FE rotor disc |X| Exudyn steady state vs frequency path", abs(Xe), abs(X[ix]), tol,
                       "second method", "m", note),
        ValidationCase("FE rotor disc |Y| Exudyn steady state vs frequency path", abs(Ye), abs(X[iy]), tol,
                       "second method", "m", note),
    ]
    return cases, dict(rotor=rotor, campbell=fast, t=t, x=x, X=X[ix], W=W)


def _IdentityCases():
    from ..model.components import LinearBearing
    from ..model.modelio import LoadRotorModel
    from ..model.rotor import RotorModel
    rotor = LoadRotorModel(_FE17)
    iso = RotorModel(rotor.shaft, discs=rotor.discs,
                     bearings=[LinearBearing(node=0, kxx=2e7, kyy=2e7), LinearBearing(node=17, kxx=1e6, kyy=1e6)])
    S = iso.Matrices(300.0).Dense()

    def scale(A):
        return np.max(np.abs(A))

    lam = _StateEig(type(S)(S.M, S.K, 0.0 * S.C, S.G), 1000.0)
    return [
        ValidationCase("identity: M symmetric (max |M - M^T| / max |M|)", scale(S.M - S.M.T) / scale(S.M), 0.0,
                       1e-14, "identity", ""),
        ValidationCase("identity: K symmetric, isotropic bearings", scale(S.K - S.K.T) / scale(S.K), 0.0,
                       1e-14, "identity", ""),
        ValidationCase("identity: G skew (max |G + G^T| / max |G|)", scale(S.G + S.G.T) / scale(S.G), 0.0,
                       1e-14, "identity", ""),
        ValidationCase("identity: undamped gyroscopic rotor, max |Re l| / |l| at 1000 rad/s",
                       np.max(np.abs(lam.real) / np.abs(lam)), 0.0, 1e-9, "identity", "",
                       "conservative gyroscopic system: eigenvalues on the imaginary axis"),
    ]


def _CriticalSpeedCase():
    from ..analysis.jeffcott import JeffcottCriticalSpeed
    from ..analysis.campbell import Campbell
    from ..analysis.criticalspeeds import CriticalSpeeds
    model, p = _LavalRotor()
    speeds = np.linspace(0.0, 2 * math.pi * 120.0, 61)
    crit = CriticalSpeeds(Campbell(model, speeds, nModes=4, method="dense"), refine=True, system=model)
    # translation in x does not couple to the spin: its damped frequency w_n sqrt(1 - zeta^2) is the
    # same at every speed, so the 1X crossing is exactly there
    zeta = p["cx"] / (2.0 * math.sqrt(p["kx"] * p["mass"]))
    ref = JeffcottCriticalSpeed(p["mass"], p["kx"]) * math.sqrt(1.0 - zeta ** 2)
    best = min((c.speed for c in crit), key=lambda s: abs(s - ref))
    return [ValidationCase("Jeffcott first critical speed from the Campbell 1X crossing (refined)", best, ref,
                           1e-8, "closed form sqrt(k/m) sqrt(1 - zeta^2)", "rad/s")]


# --------------------------------------------------------------------------- assembly
def FoundationCases(quick=False, details=None):
    """All foundation validation cases (list of ValidationCase).

    Args:
        quick: coarser time steps where that only widens a stated tolerance.
        details: optional dict filled with intermediate data for the figures.
    """
    jc, jd = _JeffcottCases(quick)
    conv = ShaftConvergence()
    fe, fd = _FeCases(quick)
    if details is not None:
        details.update(jeffcott=jd, convergence=conv, fe=fd)
    return (jc + _RigidRotorCases() + _ShaftCases(conv) + _DiscCases() + fe + _IdentityCases()
            + _CriticalSpeedCase())


def SuiteCases(quick=False, log=None):
    """The cases of every topic suite in :mod:`exurotor.studies.suites` (named ``topic: case``)."""
    from .suites import SuiteModules
    say = log or (lambda s: None)
    cases = []
    for mod in SuiteModules():
        topic = mod.__name__.rsplit(".", 1)[-1]
        say(f"validation: {topic} cases ...")
        for c in mod.ValidationCases(quick=quick):
            c.name = f"{topic}: {c.name}"
            cases.append(c)
    return cases


def AllValidationCases(quick=False, log=None):
    """Foundation and suite cases plus each available study's ``ValidationCases(quick)`` (prefixed
    by study)."""
    from . import STUDIES, AvailableStudies
    say = log or (lambda s: None)
    say("validation: foundation cases ...")
    cases = FoundationCases(quick) + SuiteCases(quick, log)
    for name in AvailableStudies():
        if name == NAME:
            continue
        mod = importlib.import_module(STUDIES[name])
        fn = getattr(mod, "ValidationCases", None)
        if fn is None:
            continue
        say(f"validation: {name} cases ...")
        try:
            studyCases = fn(quick=quick)
        except Exception as e:  # a broken study shows as a failing row; the others still run
            say(f"validation: {name} raised {type(e).__name__}: {e}")
            studyCases = [ValidationCase(f"cases could not be computed ({type(e).__name__}: {e})",
                                         float("nan"), 0.0, 0.0, "error")]
        for c in studyCases:
            c.name = f"{name}: {c.name}"
            cases.append(c)
    return cases


def _Figures(outDir, d):
    from ..plots import PlotCampbell, Pyplot, SaveFigureInto
    plt = Pyplot()
    figs = []
    conv = d["convergence"]
    fig, ax = plt.subplots(figsize=(6, 4))
    h = 1.0 / np.array(conv.meshes)
    for k in range(3):
        ax.loglog(h, conv.errorEB[:, k], "o-", label=f"Euler-Bernoulli mode {k + 1}")
        ax.loglog(h, conv.errorTimoshenko[:, k], "s--", label=f"Timoshenko mode {k + 1}")
    ax.set_xlabel("element length / shaft length")
    ax.set_ylabel("relative frequency error")
    ax.set_title("Simply supported shaft: FE vs closed form")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    figs.append((SaveFigureInto(fig, outDir, "shaft_convergence.png", dpi=120), "FE frequency error of a pinned-pinned shaft vs element size "
                 f"(observed order {conv.orderEB[0]:.2f} Euler-Bernoulli, {conv.orderTimoshenko[0]:.2f} "
                 "Timoshenko)"))
    PlotCampbell(d["fe"]["campbell"], path=outDir / "fe17_campbell.png")
    figs.append(("fe17_campbell.png", "Campbell diagram of the 17-element benchmark rotor (reduced basis, tracked)"))
    j = d["jeffcott"]
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(j["t"], j["x"] * 1e6, lw=0.6, label="Exudyn (rigid body, DOPRI5)")
    tt = j["t"][j["t"] > j["t"][-1] - 0.05]
    ax.plot(tt, (j["Xc"] * np.exp(1j * j["W"] * tt)).real * 1e6, "k--", lw=0.8, label="closed form")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("x (um)")
    ax.set_title("Jeffcott rotor run from rest to steady state, 6000 rpm")
    ax.legend(fontsize=8)
    fig.tight_layout()
    figs.append((SaveFigureInto(fig, outDir, "jeffcott_time.png", dpi=120), "Jeffcott rotor: Exudyn time history vs closed-form steady state"))
    return figs


def Run(outDir, quick=False):
    """Run the foundation validation suite (study interface; see exurotor.studies.base)."""
    outDir = Path(outDir)
    details = {}
    cases = FoundationCases(quick, details) + SuiteCases(quick)
    figs = _Figures(outDir, details)
    conv = details["convergence"]
    summary = {
        "nCases": len(cases), "nPassed": sum(c.passed for c in cases),
        "shaftConvergenceOrderEB": conv.orderEB.tolist(),
        "shaftConvergenceOrderTimoshenko": conv.orderTimoshenko.tolist(),
        "shaftMeshes": conv.meshes,
        "shaftErrorEB": conv.errorEB.tolist(), "shaftErrorTimoshenko": conv.errorTimoshenko.tolist(),
    }
    notes = ("Every core path against an independent reference: closed forms (Jeffcott, characteristic "
             "polynomial of the rigid rotor, pinned-pinned beam theories, disc on a massless shaft) and "
             "second methods (Exudyn eigenvalues and time integration vs the matrix path).\n\n"
             f"Observed convergence order of the pinned-pinned shaft frequencies: Euler-Bernoulli "
             f"{conv.orderEB[0]:.2f} (Hermite cubics, theory 4); Timoshenko {conv.orderTimoshenko[0]:.2f} "
             "(the Nelson element's shear strain is constant per element, which limits the order to 2).")
    from ..model.modelio import LoadRotorModel
    from ..model.provenance import ReadProvenance
    prov = ReadProvenance([
        {"quantity": "benchmark rotor", "value": "models/fe17_benchmark.toml", "unit": "-", "source": "defined",
         "note": "steel shaft 1 m, d = 40 mm, 17 elements, disc at node 6, anisotropic bearings"},
        {"quantity": "Jeffcott rotor", "value": "m = 10 kg, 60/75 Hz, 5 % damping, e = 100 um", "unit": "-",
         "source": "defined"}], __name__) + LoadRotorModel(_FE17).provenance
    return StudyResult(NAME, TITLE, summary=summary, figures=figs, validation=cases, provenance=prov, notes=notes)
