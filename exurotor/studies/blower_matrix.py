"""Matrix-path parts of the blower MRF study (Szolc et al.): Campbell diagram, modal SDOF cases, OCT.

Pure numpy/scipy functions returning plain dicts and arrays; the Exudyn time simulations are added
elsewhere. The two cases of the paper:

* case A: the 1B (backward) mode at 3080 rpm, excited by a harmonic x-force at the damper station
  (the paper's "periodic frictional loads in the bearings"; amplitude reconstructed, 10 N; the control
  problem is homogeneous in the force, so ratios do not depend on it) at the shaft speed: the paper's
  modal force f cos(Omega t - phi), eq. (3), has the same frequency symbol as the unbalance
  M e Omega^2 cos(Omega t) of its force vector (1X forcing, rho = Omega / omega_1B ~ 8.4);
* case A_resonance: the same force at the damped 1B frequency (rho ~ 1, a second reading kept for
  comparison: there OCT equals the full damper by the resonance theorem);
* case B: the 1F (forward) mode under the unbalance at 6600 rpm (forcing at the spin frequency).

Each case is reduced to the real SDOF oscillator of that mode (complex modal reduction, reference =
x displacement at bearing 1, damper = isotropic MRF at bearing 1), then compared: no extra damping,
best passive constant damping (c_MR,max, since the passive energy decreases with the damping), the
periodic OCT, and a numerical optimisation of a piecewise-constant schedule without PMP.
"""

import math

import numpy as np

from ..analysis.complexmodes import ComplexModes, ModalResponseSum, ModalSdof
from ..analysis.statespace import StateMatrix
from ..analysis.whirl import ForwardRatio, WhirlStations
from ..checks import CheckNonNegative, CheckPositive
from ..control.oct.baseline import NumericalOptimisationBaseline
from ..control.oct.model import PassiveEnergy
from ..control.oct.periodic import PeriodicOCT, ReplayControl
from ..errors import ConvergenceError, InputError
from ..machines.blower import BlowerRotor, LoadBlowerModel
from ..units import RPM, TWO_PI, RadPerSToHz, RpmToHz

__all__ = ["CalibrateBlower", "BlowerCampbell", "CampbellWithAndWithoutMrf", "SynchronousCrossings", "ModalCase",
           "CompareControls", "ReductionMap", "ReductionVsAuthority", "AuthorityForReduction", "PaperClaims",
           "MODE_NAMES", "CASES"]

#: the paper's cases: (mode, speed in rpm, forcing). 'x-force 1X': harmonic x-force at the damper
#: station at the shaft speed; 'x-force at resonance': the same at the damped mode frequency.
CASES = {"A": ("1B", 3080.0, "x-force 1X"), "A_resonance": ("1B", 3080.0, "x-force at resonance"),
         "B": ("1F", 6600.0, "unbalance")}


def _UndampedFrequencies(m, Jp, Jd, k, l1, span, speed):
    """Undamped whirl frequencies (Hz) at speed: dict name -> f, names 1B, 1F, 2B, 2F."""
    cm = ComplexModes(BlowerRotor(m, Jp, Jd, k, l1, span), speed)
    names = cm.ModeNames()
    return {nm: cm.frequencyHz[j] for j, nm in enumerate(names)}


def CalibrateBlower(mass, polarInertia, diametralInertia, span, targets=(("1B", 3080.0, 6.1), ("1F", 6600.0, 13.67)),
                    guess=(4e5, 0.08)):
    """Bearing stiffness k and overhang l1 such that the undamped model meets two frequencies.

    Args:
        mass, polarInertia, diametralInertia: rotor data (kg, kg m^2).
        span: bearing span l2 - l1 (m).
        targets: two (mode name, speed rpm, frequency Hz) triples.
        guess: starting (k N/m, l1 m).

    Returns:
        (k, l1) in (N/m, m).

    Example:
        >>> k, l1 = CalibrateBlower(60.13, 0.702, 1.275, 0.275)
        >>> round(k, -1), round(l1, 5)
        (407250.0, 0.0837)
    """
    import scipy.optimize
    w = "CalibrateBlower"
    m = CheckPositive("mass", mass, where=w)
    Jp = CheckNonNegative("polarInertia", polarInertia, where=w)
    Jd = CheckPositive("diametralInertia", diametralInertia, where=w)
    s = CheckPositive("span", span, where=w)
    if len(targets) != 2:
        raise InputError(f"{w}: targets has {len(targets)} entries: need exactly 2 (two unknowns k, l1)")

    def Res(p):
        k, l1 = math.exp(p[0]), p[1]
        out = []
        for name, rpm, f in targets:
            out.append(_UndampedFrequencies(m, Jp, Jd, k, l1, s, rpm * RPM)[name] / f - 1.0)
        return out

    sol, info, ok, msg = scipy.optimize.fsolve(Res, [math.log(guess[0]), guess[1]], full_output=True, xtol=1e-13)
    r = np.abs(Res(sol))
    if ok != 1 or np.max(r) > 1e-9:
        raise ConvergenceError(f"{w}: could not meet the target frequencies ({msg}); residuals {r.tolist()}")
    return math.exp(sol[0]), float(sol[1])

MODE_NAMES = ("1B", "1F", "2B", "2F")


def _Model(model):
    return LoadBlowerModel(model) if isinstance(model, str) else model


def BlowerCampbell(model="R2", speedsRpm=None, mrfCoefficient=0.0):
    """Campbell diagram of the blower: frequencies and modal damping of 1B, 1F, 2B, 2F.

    One batched dense eigen-decomposition of the 8 x 8 state matrices over all speeds; modes are
    labelled forward/backward from their circular components at the two bearings and numbered by
    frequency within each class (at speed 0 the degenerate pairs are taken in frequency order).

    Args:
        model: a BlowerModel or a model name ('R2', 'R1').
        speedsRpm: speeds (rpm), default 145 speeds 0 .. 7200 rpm.
        mrfCoefficient: passive MRF damping c_MR (N s/m) at the damper bearing.

    Returns:
        dict: speedsRpm (nS,), names, frequencyHz (4, nS), delta (4, nS) = -Re lambda (1/s),
        zeta (4, nS), forwardRatio (4, nS), mrfCoefficient.

    Example:
        >>> c = BlowerCampbell("R2", speedsRpm=[3080.0])
        >>> round(float(c["frequencyHz"][0, 0]), 3)
        6.098
    """
    b = _Model(model)
    c = CheckNonNegative("mrfCoefficient", mrfCoefficient, where="BlowerCampbell")
    rpm = np.linspace(0.0, 7200.0, 145) if speedsRpm is None else np.asarray(speedsRpm, dtype=float).reshape(-1)
    if rpm.size == 0 or not np.all(np.isfinite(rpm)):
        raise InputError("BlowerCampbell: speedsRpm must be a non-empty array of finite speeds (rpm)")
    mats = b.rotor.Matrices(0.0).Dense()
    C = mats.C + b.MrfDampingMatrix(c)
    # S(speed) = S0 + speed * SG is affine in the speed: one batched eig over all speeds
    S0 = StateMatrix(mats.M, mats.K, C)
    Z = np.zeros_like(mats.M)
    SG = StateMatrix(mats.M, Z, Z, mats.G, speed=1.0) - StateMatrix(mats.M, Z, Z)   # [[0, 0], [0, -M^-1 G]]
    om = rpm * RPM
    S = S0[None] + om[:, None, None] * SG[None]
    lam, V = np.linalg.eig(S)                                   # (nS, 8), (nS, 8, 8)
    Ts = WhirlStations(b.rotor)                                 # the two bearings, (nb, 2, 4)
    XY = np.einsum("bij,sjm->sbim", Ts, V[:, :4, :])            # (nS, nb, 2, 8)
    ratio = ForwardRatio(XY[:, :, 0], XY[:, :, 1], axis=1)
    nS = rpm.size
    f = np.full((4, nS), np.nan)
    d = np.full((4, nS), np.nan)
    zt = np.full((4, nS), np.nan)
    fr = np.full((4, nS), np.nan)
    for s in range(nS):
        pos = np.where(lam[s].imag > 1e-9 * np.abs(lam[s]).max())[0]
        pos = pos[np.argsort(lam[s, pos].imag)]
        if pos.size != 4:
            continue                                          # overdamped pair: leave NaN
        isF = ratio[s, pos] > 0.5
        if om[s] == 0.0 or isF.sum() != 2:
            order = pos                                       # 1B, 1F, 2B, 2F by frequency
        else:
            fwd, bwd = pos[isF], pos[~isF]
            order = np.array([bwd[0], fwd[0], bwd[1], fwd[1]])
        L = lam[s, order]
        f[:, s] = RadPerSToHz(L.imag)
        d[:, s] = -L.real
        zt[:, s] = -L.real / np.abs(L)
        fr[:, s] = ratio[s, order]
    return {"speedsRpm": rpm, "names": list(MODE_NAMES), "frequencyHz": f, "delta": d, "zeta": zt,
            "forwardRatio": fr, "mrfCoefficient": c}


def CampbellWithAndWithoutMrf(model="R2", speedsRpm=None, mrfCoefficient=None):
    """Campbell diagrams with the MRF damper off and acting passively at c_MR (default its maximum).

    Returns:
        dict: 'off' and 'on' (each as :func:`BlowerCampbell`), 'mrfCoefficient' (N s/m),
        'deltaGain' (4, nS) = delta_on - delta_off (1/s), 'crossings' (of the undamped-MRF diagram).

    Example:
        >>> c = CampbellWithAndWithoutMrf("R2", speedsRpm=[0.0, 7200.0])
        >>> bool((c["deltaGain"] > 0).all())
        True
    """
    b = _Model(model)
    c = b.mrf.maxCoefficient if mrfCoefficient is None else CheckNonNegative(
        "mrfCoefficient", mrfCoefficient, where="CampbellWithAndWithoutMrf")
    off = BlowerCampbell(b, speedsRpm, 0.0)
    on = BlowerCampbell(b, speedsRpm, c)
    return {"off": off, "on": on, "mrfCoefficient": c, "deltaGain": on["delta"] - off["delta"],
            "crossings": SynchronousCrossings(off)}


def SynchronousCrossings(campbell):
    """Speeds (rpm) where each mode's frequency equals the spin frequency (linear interpolation).

    Returns:
        dict name -> list of crossing speeds in rpm (forward modes give the critical speeds).

    Example:
        >>> cr = SynchronousCrossings(BlowerCampbell("R2"))
        >>> 540 < cr["1F"][0] < 580
        True
    """
    rpm = campbell["speedsRpm"]
    out = {}
    for i, name in enumerate(campbell["names"]):
        g = campbell["frequencyHz"][i] - RpmToHz(rpm)
        xs = []
        for k in range(rpm.size - 1):
            if np.isfinite(g[k]) and np.isfinite(g[k + 1]) and g[k] * g[k + 1] < 0.0:
                xs.append(float(rpm[k] - g[k] * (rpm[k + 1] - rpm[k]) / (g[k + 1] - g[k])))
        out[name] = xs
    return out


def ModalCase(model="R2", case="A", forceAmplitude=10.0, mrfMax=None):
    """SDOF reduction of one of the paper's cases (:data:`CASES`).

    Case A: 1B at 3080 rpm, x-force at the damper station at the shaft speed (1X); A_resonance: the
    same force at the damped 1B frequency; B: 1F at 6600 rpm under the unbalance.

    Args:
        model: BlowerModel or name.
        case: 'A', 'A_resonance' or 'B'.
        forceAmplitude: case A force amplitude (N) (reconstructed; ratios do not depend on it).
        mrfMax: maximum MRF coefficient (N s/m); default the damper's maxCoefficient.

    Returns:
        dict: case, mode, speedRpm, frequency nu (rad/s), the ModalSdof numbers (mass, damping,
        stiffness, delta, omega, frequencyHz, zeta, forceAmplitude, forcePhase, controlFactor, uMax,
        deltaFirstOrder, deltaExact), the dimensionless zeta, rho, wMax, and the modal shares of the
        bearing-1 response (shares, names) with the modal-sum error.

    Example:
        >>> mc = ModalCase("R2", "B")
        >>> round(mc["mass"], 2), round(mc["rho"], 3)
        (156.31, 8.045)
    """
    b = _Model(model)
    if case not in CASES:
        raise InputError(f"ModalCase: case = {case!r}: must be one of {sorted(CASES)}")
    cmax = b.mrf.maxCoefficient if mrfMax is None else CheckNonNegative("mrfMax", mrfMax, where="ModalCase")
    T1 = b.mrfStation
    ref = T1[0]
    mode, rpm, forcing = CASES[case]
    cm = ComplexModes(b.rotor, rpm * RPM)
    if forcing == "unbalance":
        nu = rpm * RPM
        F = b.rotor.UnbalanceForce(nu)
    else:
        nu = rpm * RPM if forcing == "x-force 1X" else float(cm.eigenvalues[cm.Index(mode)].imag)
        F = CheckPositive("forceAmplitude", forceAmplitude, where="ModalCase") * ref.astype(complex)
    s = ModalSdof(cm, mode, ref, force=F, frequency=nu, damper=T1, damperCoefficient=cmax)
    ms = ModalResponseSum(cm, F, nu, ref)
    omegaN = math.sqrt(s.stiffness / s.mass)
    out = {k: (float(v) if isinstance(v, (float, np.floating)) else v) for k, v in s.AsDict().items()
           if not isinstance(v, (np.ndarray, complex))}
    out.update(case=case, mode=mode, speedRpm=rpm, frequency=nu, forcing=forcing, forceVector=F, uMax=s.controlCoefficient, mrfMax=cmax,
               omegaN=omegaN, zeta=s.damping / (2 * math.sqrt(s.stiffness * s.mass)), rho=nu / omegaN,
               wMax=s.controlCoefficient / (2 * s.mass * omegaN), shares=ms.shares.tolist(),
               names=ms.names, modalSumError=ms.relativeError,
               bearing1Amplitude=float(abs(ms.full)))
    return out


def CompareControls(model="R2", case="A", nPieces=256, nPeriodsHistory=40, baselinePieces=32, mrfMax=None):
    """Case A or B: none / best passive / OCT / numerical optimisation (steady-state energies).

    Returns:
        dict: the ModalCase numbers under 'modal'; energies (dimensionless, mean over one period)
        'energyNone', 'energyPassive', 'energyOCT', 'energyNumOpt'; their dimensional values in J
        ('energyScale' = F_modal^2 / k_modal); ratios 'octVsPassive', 'octVsNone', 'passiveVsNone',
        'numOptVsPassive'; 'reductionVsPassivePercent', 'reductionVsNonePercent'; OCT duty and switches
        per period; 'history' (per-period mean energies from rest, like the paper's Fig. 5/6, with
        'timeS' the period end times) for none, passive and OCT (open-loop replay of the periodic law).
    """
    mc = ModalCase(model, case, mrfMax=mrfMax)
    z, r, wm = mc["zeta"], mc["rho"], mc["wMax"]
    oct_ = PeriodicOCT(z, r, wm, nPieces=nPieces)
    num = NumericalOptimisationBaseline(z, r, wm, nPieces=baselinePieces)
    En, Ep, Eo = PassiveEnergy(z, r, 0.0), PassiveEnergy(z, r, wm), oct_.bestEnergy
    scale = mc["forceAmplitude"] ** 2 / mc["stiffness"]
    P = int(nPeriodsHistory)
    hist = {"none": ReplayControl(z, r, np.zeros(16), P).tolist(),
            "passive": ReplayControl(z, r, np.full(16, wm), P).tolist(),
            "oct": ReplayControl(z, r, oct_.w, P).tolist()}
    Tper = TWO_PI / mc["frequency"]
    return {"modal": mc, "zeta": z, "rho": r, "wMax": wm, "energyNone": En, "energyPassive": Ep,
            "energyOCT": Eo, "energyOCTDirect": oct_.energy, "energyNumOpt": num["energy"],
            "energyScale": scale, "energyNoneJ": En * scale, "energyPassiveJ": Ep * scale,
            "energyOCTJ": Eo * scale, "energyNumOptJ": num["energy"] * scale,
            "octVsPassive": Eo / Ep, "octVsNone": Eo / En, "passiveVsNone": Ep / En,
            "numOptVsPassive": num["energy"] / Ep, "reductionVsPassivePercent": 100 * (1 - Eo / Ep),
            "reductionVsNonePercent": 100 * (1 - Eo / En), "octDuty": oct_.duty, "octSwitches": oct_.switches,
            "shootingConverged": bool(oct_.shooting and oct_.shooting.get("converged")),
            "history": {"timeS": (Tper * np.arange(1, P + 1)).tolist(),
                        "energyJ": {k: (np.array(v) * scale).tolist() for k, v in hist.items()}}}


def ReductionMap(zeta=0.02, rhos=(0.25, 0.5, 0.8, 1.0, 1.25, 2.0, 4.0, 8.0), wMaxs=(0.05, 0.15, 0.5, 2.0),
                 nPieces=128):
    """E_OCT / E_passive(wMax) over frequency ratio rho and authority wMax (periodic direct method).

    Returns:
        dict: zeta, rhos, wMaxs, ratio (len(wMaxs), len(rhos)), duty (same shape).

    Example:
        >>> m = ReductionMap(0.02, rhos=(1.0,), wMaxs=(0.15,), nPieces=32)
        >>> abs(m["ratio"][0][0] - 1.0) < 1e-9
        True
    """
    R = np.zeros((len(wMaxs), len(rhos)))
    D = np.zeros_like(R)
    for i, wm in enumerate(wMaxs):
        for j, rho in enumerate(rhos):
            res = PeriodicOCT(zeta, rho, wm, nPieces=nPieces, polish=False)
            R[i, j] = res.ratio
            D[i, j] = res.duty
    return {"zeta": zeta, "rhos": list(rhos), "wMaxs": list(wMaxs), "ratio": R.tolist(), "duty": D.tolist()}


def ReductionVsAuthority(model="R2", case="B", factors=(0.25, 0.5, 1.0, 2.0, 4.0, 8.0), nPieces=128):
    """OCT reduction as the damper authority grows: c_MR,max scaled by each factor.

    Returns:
        dict: factors, mrfMax (N s/m), wMax, octVsPassive, octVsNone, passiveVsNone, reductionVsPassivePercent.
    """
    b = _Model(model)
    base = b.mrf.maxCoefficient
    out = {"factors": list(factors), "mrfMax": [], "wMax": [], "octVsPassive": [], "octVsNone": [],
           "passiveVsNone": [], "reductionVsPassivePercent": []}
    for fct in factors:
        mc = ModalCase(b, case, mrfMax=base * fct)
        z, r, wm = mc["zeta"], mc["rho"], mc["wMax"]
        res = PeriodicOCT(z, r, wm, nPieces=nPieces, polish=False)
        En, Ep = PassiveEnergy(z, r, 0.0), PassiveEnergy(z, r, wm)
        out["mrfMax"].append(float(base * fct))
        out["wMax"].append(float(wm))
        out["octVsPassive"].append(float(res.energy / Ep))
        out["octVsNone"].append(float(res.energy / En))
        out["passiveVsNone"].append(float(Ep / En))
        out["reductionVsPassivePercent"].append(float(100 * (1 - res.energy / Ep)))
    return out


def _EnergyRatio(model, case, cMax, nPieces):
    """E_OCT / E_passive of the SDOF case at authority cMax (N s/m)."""
    mc = ModalCase(model, case, mrfMax=cMax)
    z, r, wm = mc["zeta"], mc["rho"], mc["wMax"]
    return PeriodicOCT(z, r, wm, nPieces=nPieces, polish=False).energy / PassiveEnergy(z, r, wm)


def _ReductionPercent(ratio, measure):
    return 100.0 * (1.0 - (ratio if measure == "energy" else math.sqrt(ratio)))


def AuthorityForReduction(model="R2", case="B", targets=(8.0,), bounds=(100.0, 1e6), nGrid=13, nPieces=128):
    """Smallest c_MR,max (N s/m) at which the SDOF OCT beats the best passive damper by each target.

    The energy ratio E_OCT / E_passive is scanned on a log grid of c_MR,max over ``bounds`` and the
    first crossing of each target is refined by Brent's method, for two measures: 'energy' (the mean
    modal energy the paper plots) and 'amplitude' (its square root: the paper's text speaks of
    "fluctuation amplitudes"). This inverts a reported reduction into the damper authority that would
    give it (the paper does not state c_MR,max); it is a reading, not a calibration (the model's
    default authority stays).

    Args:
        model: BlowerModel or name. case: a key of :data:`CASES`.
        targets: reductions against passive (percent), each in (0, 100).
        bounds: (low, high) c_MR,max searched (N s/m).
        nGrid: grid points; nPieces: OCT pieces per period.

    Returns:
        dict: grid (N s/m), energyRatio (on the grid), reductionPercent {'energy': [...], 'amplitude':
        [...]}, maxReductionPercent {measure: value}, cMax_Ns_per_m {measure: {target: value or None
        (not reached within the bounds)}}.
    """
    import scipy.optimize
    w = "AuthorityForReduction"
    tg = [CheckPositive("targets[]", t, where=w) for t in targets]
    lo, hi = (CheckPositive("bounds[0]", bounds[0], where=w), CheckPositive("bounds[1]", bounds[1], where=w))
    if not lo < hi:
        raise InputError(f"{w}: bounds = {bounds!r}: need low < high (N s/m)")
    b = _Model(model)
    grid = np.geomspace(lo, hi, int(nGrid))
    ratio = np.array([_EnergyRatio(b, case, c, nPieces) for c in grid])
    out = {"case": case, "grid": grid.tolist(), "energyRatio": ratio.tolist(), "reductionPercent": {},
           "maxReductionPercent": {}, "cMax_Ns_per_m": {}}
    for measure in ("energy", "amplitude"):
        red = np.array([_ReductionPercent(r, measure) for r in ratio])
        out["reductionPercent"][measure] = red.tolist()
        out["maxReductionPercent"][measure] = float(red.max())
        found = {}
        for t in tg:
            above = np.nonzero(red >= t)[0]
            if above.size == 0:
                found[f"{t:g}"] = None
                continue
            k = int(above[0])
            if k == 0:
                found[f"{t:g}"] = float(grid[0])
                continue
            fun = lambda lc, t=t, m=measure: _ReductionPercent(_EnergyRatio(b, case, math.exp(lc), nPieces), m) - t
            found[f"{t:g}"] = float(math.exp(scipy.optimize.brentq(fun, math.log(grid[k - 1]), math.log(grid[k]),
                                                                   xtol=1e-5)))
        out["cMax_Ns_per_m"][measure] = found
    return out


def PaperClaims(model="R2", nPieces=256):
    """What this model gives for the paper's two reduction claims, and why.

    Returns:
        dict per case ('A' = 1X reading, 'A_resonance', 'B') with the paper's claim text, the OCT
        reduction against the best passive damping and against no extra damping (percent), and why.
    """
    b = _Model(model)
    A = CompareControls(b, "A", nPieces=nPieces)
    Ar = CompareControls(b, "A_resonance", nPieces=nPieces)
    B = CompareControls(b, "B", nPieces=nPieces)
    claimA = "1B backward, 6.1 Hz at 3080 rpm: the semi-active control reduces fluctuation amplitudes by ca. 8 %"
    return {
        "A": {"claim": claimA, "reading": "x-force at the damper station at the shaft speed (1X, eq. (3))",
              "reductionVsPassivePercent": A["reductionVsPassivePercent"],
              "reductionVsNonePercent": A["reductionVsNonePercent"], "rho": A["rho"], "wMax": A["wMax"],
              "why": "far above the 1B resonance the switching can beat the constant damper; the gain depends on "
                     "the authority wMax, which the paper does not give"},
        "A_resonance": {"claim": claimA, "reading": "the same force at the damped 1B frequency (rho ~ 1)",
                        "reductionVsPassivePercent": Ar["reductionVsPassivePercent"],
                        "reductionVsNonePercent": Ar["reductionVsNonePercent"], "rho": Ar["rho"],
                        "wMax": Ar["wMax"],
                        "why": "at resonance the periodic costate gain a ~ 0, lam2 x2 >= 0, so the Pontryagin law "
                               "is u = u_max all the time: OCT equals the best passive damper (a theorem of the "
                               "formulation, so this reading cannot give the 8 %)"},
        "B": {"claim": "1F forward, 13.67 Hz at 6600 rpm (unbalance): reduction 'even by ?0 %' (digit lost)",
              "reductionVsPassivePercent": B["reductionVsPassivePercent"],
              "reductionVsNonePercent": B["reductionVsNonePercent"], "rho": B["rho"], "wMax": B["wMax"],
              "why": "far above resonance (rho ~ 8) with the reconstructed authority (wMax ~ 0.15) the "
                     "switching gains only a few percent over passive; larger gains need a larger authority, "
                     "see AuthorityForReduction. The 1F SDOF also carries only part of the bearing response."},
    }
