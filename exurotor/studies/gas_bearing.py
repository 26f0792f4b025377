"""Study: the controllable hybrid gas journal bearing of the paper (Reynolds solver with injection).

Pressure fields, load and attitude vs eccentricity and bearing number, K(w) and D(w) with and
without injection, active-force coefficients B(w) against the paper's measured B, a rational fit
for the time domain, grid convergence, and the solver's validation rows (computed live).
"""

import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..plots import Pyplot as _Plt, SaveFigureInto as _Save
from ..progress import Progress
from ..reynolds import closedform as cf   # the reynolds modules are cheap to import (no work at import)
from ..reynolds.geometry import GasBearing
from ..reynolds.grid import Grid
from ..reynolds.modelfile import LoadGasBearing
from ..reynolds.perturbation import DynamicCoefficients
from ..reynolds.static import EquilibriumPosition, SolveStatic, StaticStiffness
from ..reynolds.validation import (FiniteDifferenceActiveForce, FiniteDifferenceStiffness, GridConvergence,
                                   PlainBearing)
from ..model.provenance import ReadProvenance
from ..modelfiles import ModelFile
from ..units import TWO_PI
from .base import StudyResult, ValidationCase

NAME = "gas_bearing"
TITLE = "Controllable hybrid gas bearing: compressible Reynolds equation with injection, K(w), D(w), B(w)"

__all__ = ["NAME", "TITLE", "Run", "ValidationCases"]

_MODEL = ModelFile("gas_bearing.toml")


@dataclass
class _Setup:
    """What every step of the study uses: the bearing file, its plain twin, the load and the grid."""
    bearing: Any
    plain: Any
    load: tuple
    grid: Any
    quick: bool
    outDir: Path
    plt: Any


def Run(outDir, quick=False):
    """Run the study; write PNGs into outDir and return a :class:`StudyResult`."""
    from ..reynolds.modelfile import ReadGasBearingFile

    outDir = Path(outDir)
    outDir.mkdir(parents=True, exist_ok=True)
    bearing, raw = ReadGasBearingFile(_MODEL)
    op = raw.get("operatingPoint", {})
    st = _Setup(bearing=bearing, load=tuple(op.get("staticLoad", [0.0, -20.0])),
                grid=Grid(48, 16) if quick else Grid(72, 24), quick=quick, outDir=outDir, plt=_Plt(),
                plain=GasBearing(radius=bearing.radius, length=bearing.length, clearance=bearing.clearance,
                                 gas=bearing.gas, name="same bearing, no injection"))
    figures, summary = [], {}
    eqs, eqPlain = _OperatingPoints(st, summary)
    figures.append(_PressureFields(st, eqs[0.0], eqPlain))
    figures.append(_LoadMaps(st, summary))
    w, fHz, cases, fig3 = _DynamicCoefficientMaps(st, eqs, eqPlain, summary)
    figures.append(fig3)
    fig4, bxx, byy = _ActiveForceCoefficients(st, eqs, w, fHz, cases, summary)
    figures.append(fig4)
    figures.append(_RationalFitFigure(st, w, fHz, cases["hybrid 0 rpm"], summary))
    _GridStudy(st, eqs[0.0], summary)

    # --- validation (live) --------------------------------------------------------------------------
    gpi = st.bearing.gapPerInput
    validation = ValidationCases(quick=quick)
    summary["validation"] = {"passed": int(sum(c.passed for c in validation)), "total": len(validation)}

    notes = (
        "The geometry of the DTU rig (R, L, C, injector layout, C_d, feed length, actuator sensitivity) is not in "
        "the paper and is reconstructed (see provenance). The injection follows the paper's Eq. 2-3 (annular "
        "Hagen-Poiseuille flow, dp/dx = (p_s - p)/l). With the reconstructed 0.15 um/V sensitivity the model gives "
        f"B_xx = {bxx:.2f} N/V and B_yy = {byy:.2f} N/V at 0 rpm, 8 bar, i.e. {bxx / 9.2:.2f} and {byy / 11:.2f} "
        "of the paper's measured 9.2 and 11 N/V; B is linear in the sensitivity, and "
        f"{gpi * 9.2 / bxx * 1e6:.2f} um/V would reproduce B_xx (not applied). The model gives B_xx ~ B_yy "
        "because the reconstructed load gives a small eccentricity; the model also predicts a phase lag of B "
        "with frequency (gas film compressibility), which the paper's constant-B assumption neglects. "
        "Injected-case damping converges more slowly with the grid than stiffness because the 2 mm orifice "
        "spans about one cell on 72 x 24 (see hybridGridStudy).")
    return StudyResult(name=NAME, title=TITLE, summary=summary, figures=figures, validation=validation,
                       provenance=ReadProvenance(raw.get("provenance"), _MODEL), notes=notes)


def _LegendAndGrid(axes, fontsize):
    """Legend and a light grid on each of ``axes``."""
    for ax in axes:
        ax.legend(fontsize=fontsize)
        ax.grid(alpha=0.3)


def _OperatingPoints(st, summary):
    """Equilibria of the hybrid bearing at 0, 2000, 4000 rpm and of the plain one at 4000 rpm."""
    bearing, plain, load, grid = st.bearing, st.plain, st.load, st.grid
    speedsRpm = [0.0, 2000.0, 4000.0]
    eqs = {}
    for rpm in Progress(speedsRpm, desc="equilibria"):
        eqs[rpm] = EquilibriumPosition(bearing, load, speed=rpm * TWO_PI / 60, grid=grid)
    eq0 = eqs[0.0]
    s0 = eq0.solution
    eqPlain = EquilibriumPosition(plain, load, speed=4000 * TWO_PI / 60, grid=grid)
    summary["operatingPoint"] = {
        "speed_rpm": 0.0, "staticLoad_N": list(load), "position_um": [v * 1e6 for v in eq0.position],
        "eccentricityRatio": eq0.eccentricityRatio, "newtonIterations": s0.iterations,
        "maxPressure_bar_abs": float(s0.pressurePa.max() / 1e5),
        "massFlowInjected_kg_s": s0.massFlowInjected, "massFlowLeaked_kg_s": s0.massFlowLeaked,
        "massFlow_NL_min": s0.massFlowInjected / 1.204 * 60e3, "massBalanceError": s0.massBalanceError}
    summary["plainBearing4000rpm"] = {"eccentricityRatio": eqPlain.eccentricityRatio,
                                      "attitudeAngle_deg": eqPlain.attitudeAngle,
                                      "bearingNumber": eqPlain.solution.bearingNumber}
    return eqs, eqPlain


def _PressureFields(st, eq0, eqPlain):
    """Figure 1: film pressure of the hybrid (0 rpm) and the plain (4000 rpm) bearing."""
    bearing, outDir, plt = st.bearing, st.outDir, st.plt
    s0 = eq0.solution
    fig, axs = plt.subplots(1, 2, figsize=(11, 3.8))
    for ax, s, ttl in ((axs[0], s0, f"hybrid, 0 rpm, 8 bar, eps = {eq0.eccentricityRatio:.3f}"),
                       (axs[1], eqPlain.solution,
                        f"no injection, 4000 rpm, eps = {eqPlain.eccentricityRatio:.3f}")):
        cs = ax.contourf(np.degrees(s.theta), s.z * 1e3, (s.pressurePa - bearing.gas.ambientPressure) / 1e5, 30,
                         cmap="viridis")
        fig.colorbar(cs, ax=ax, label="p - p_a (bar)")
        ax.set_xlabel("theta (deg, from +x toward +y)")
        ax.set_ylabel("z (mm)")
        ax.set_title(ttl, fontsize=9)
    return (_Save(fig, outDir, "pressure_fields.png"),
            "Film pressure above ambient at the 20 N equilibrium: hybrid bearing at 0 rpm (left, the four "
            "injectors at 0/90/180/270 deg) and the same bearing without injection at 4000 rpm (right).")


def _LoadMaps(st, summary):
    """Figure 2: load and attitude of the plain bearing (L/D = 1) and load of the hybrid one."""
    bearing, plain, load, grid, quick, outDir, plt = st.bearing, st.plain, st.load, st.grid, st.quick, st.outDir, st.plt
    C = bearing.clearance
    epsList = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]) if not quick else np.array([0.1, 0.3, 0.5, 0.7])
    lams = [0.3, 1.0, 3.0, 10.0, 30.0]
    pb = PlainBearing(1.0)
    gPlain = Grid(48, 17) if quick else Grid(72, 25)
    W = np.zeros((len(lams), epsList.size))
    PHI = np.zeros_like(W)
    for i, lam in enumerate(Progress(lams, desc="load maps")):
        prev = None
        for k, e in enumerate(epsList):
            s = SolveStatic(pb, (0.0, -e * C), bearingNumber=lam, grid=gPlain, initial=prev)
            prev = s.pressure
            W[i, k], PHI[i, k] = s.loadCapacityBar, s.attitudeAngle
    # hybrid bearing load vs eccentricity at 0 and 4000 rpm (load along -y)
    Wh = np.zeros((2, epsList.size))
    for i, rpm in enumerate((0.0, 4000.0)):
        for k, e in enumerate(epsList):
            s = SolveStatic(bearing, (0.0, -e * C), speed=rpm * TWO_PI / 60, grid=grid)
            Wh[i, k] = s.loadCapacity
    fig, axs = plt.subplots(1, 3, figsize=(14, 3.8))
    for i, lam in enumerate(lams):
        axs[0].plot(epsList, W[i], "o-", label=f"Lambda = {lam:g}")
        axs[1].plot(epsList, PHI[i], "o-", label=f"Lambda = {lam:g}")
    ee = np.linspace(0.05, 0.85, 50)
    axs[0].plot(ee, [cf.HighBearingNumberLoad(e) for e in ee], "k--", label="Lambda -> inf limit")
    axs[0].set_xlabel("eccentricity ratio")
    axs[0].set_ylabel("W / (p_a L D)")
    axs[0].legend(fontsize=7)
    axs[0].set_title("plain bearing, L/D = 1", fontsize=9)
    axs[1].set_xlabel("eccentricity ratio")
    axs[1].set_ylabel("attitude angle (deg)")
    axs[1].set_title("plain bearing, L/D = 1", fontsize=9)
    axs[2].plot(epsList, Wh[0], "o-", label="hybrid, 0 rpm")
    axs[2].plot(epsList, Wh[1], "s-", label="hybrid, 4000 rpm")
    axs[2].set_xlabel("eccentricity ratio")
    axs[2].set_ylabel("load capacity (N)")
    axs[2].set_title("studied bearing, 8 bar, load along -y", fontsize=9)
    axs[2].legend(fontsize=7)
    figure = (_Save(fig, outDir, "load_attitude.png"),
              "Load capacity and attitude angle of the plain self-acting bearing vs eccentricity for several "
              "bearing numbers (dashed: Elrod-Burgdorfer Lambda -> inf limit), and the load capacity of the "
              "hybrid bearing at 0 and 4000 rpm.")
    summary["plainLoadMap"] = {"eccentricity": epsList.tolist(), "bearingNumbers": lams, "Wbar": W.tolist(),
                               "attitude_deg": PHI.tolist()}
    return figure


def _DynamicCoefficientMaps(st, eqs, eqPlain, summary):
    """Figure 3: K(w), D(w) with and without injection."""
    bearing, grid, quick, outDir, plt = st.bearing, st.grid, st.quick, st.outDir, st.plt
    s0 = eqs[0.0].solution
    fHz = np.linspace(0.0, 1000.0, 11 if quick else 41)
    w = TWO_PI * fHz
    cases = {"hybrid 0 rpm": DynamicCoefficients(s0, w),
             "hybrid 4000 rpm": DynamicCoefficients(eqs[4000.0].solution, w),
             "no injection 4000 rpm": DynamicCoefficients(eqPlain.solution, w, includeInputs=False)}
    fig, axs = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    for (lbl, r), ls in zip(cases.items(), ("-", "--", ":")):
        for (i, j), col in (((0, 0), "C0"), ((1, 1), "C1"), ((0, 1), "C2"), ((1, 0), "C3")):
            nm = "xy"[i] + "xy"[j]
            direct = i == j
            axs[0, 0 if direct else 1].plot(fHz, r.stiffness[:, i, j] / 1e6, ls, color=col, label=f"K{nm}, {lbl}")
            axs[1, 0 if direct else 1].plot(fHz, r.damping[:, i, j], ls, color=col, label=f"D{nm}, {lbl}")
    axs[0, 0].set_ylabel("direct K (N/um)")
    axs[0, 1].set_ylabel("cross K (N/um)")
    axs[1, 0].set_ylabel("direct D (N s/m)")
    axs[1, 1].set_ylabel("cross D (N s/m)")
    for ax in axs[1]:
        ax.set_xlabel("excitation frequency (Hz)")
    _LegendAndGrid(axs.ravel(), fontsize=6)
    figure = (_Save(fig, outDir, "dynamic_coefficients.png"),
              "Frequency-dependent stiffness and damping (row = force, column = displacement) of the hybrid "
              "bearing at 0 and 4000 rpm (8 bar) and of the same bearing without injection at 4000 rpm, all "
              "at the 20 N equilibrium. Gas compressibility makes K rise and D fall with frequency.")
    r0 = cases["hybrid 0 rpm"]
    summary["dynamicCoefficients0rpm"] = {
        "frequencies_Hz": fHz.tolist(),
        "Kxx_N_m": r0.stiffness[:, 0, 0].tolist(), "Kyy_N_m": r0.stiffness[:, 1, 1].tolist(),
        "Dxx_Ns_m": r0.damping[:, 0, 0].tolist(), "Dyy_Ns_m": r0.damping[:, 1, 1].tolist(),
        "K0_N_m": r0.stiffness[0].tolist(), "D0_Ns_m": r0.damping[0].tolist()}
    rp = cases["no injection 4000 rpm"]
    summary["dynamicCoefficientsNoInjection4000rpm"] = {"K0_N_m": rp.stiffness[0].tolist(),
                                                        "D0_Ns_m": rp.damping[0].tolist()}
    return w, fHz, cases, figure


def _ActiveForceCoefficients(st, eqs, w, fHz, cases, summary):
    """Figure 4: active-force coefficients B(w) at the three speeds against the measured values."""
    bearing, grid, outDir, plt = st.bearing, st.grid, st.outDir, st.plt
    speedsRpm = list(eqs)
    fig, axs = plt.subplots(1, 2, figsize=(11, 3.8))
    bsum = {}
    for (rpm, ls) in zip(speedsRpm, ("-", "--", ":")):
        r = cases["hybrid 0 rpm"] if rpm == 0 else (cases["hybrid 4000 rpm"] if rpm == 4000 else
                                                    DynamicCoefficients(eqs[rpm].solution, w))
        B = r.activeForce
        for (i, m), col in (((0, 0), "C0"), ((1, 1), "C1")):
            axs[0].plot(fHz, np.abs(B[:, i, m]), ls, color=col, label=f"|B_{'xy'[i]}{'xy'[m]}|, {rpm:g} rpm")
            axs[1].plot(fHz, np.degrees(np.angle(B[:, i, m])), ls, color=col, label=f"B_{'xy'[i]}{'xy'[m]}, {rpm:g} rpm")
        bsum[f"{rpm:g}rpm"] = {"Bxx_N_V": float(B[0, 0, 0].real), "Byy_N_V": float(B[0, 1, 1].real),
                               "Bxy_N_V": float(B[0, 0, 1].real), "Byx_N_V": float(B[0, 1, 0].real),
                               "absBxx_1kHz_N_V": float(abs(B[-1, 0, 0])),
                               "phaseBxx_1kHz_deg": float(np.degrees(np.angle(B[-1, 0, 0])))}
    axs[0].axhline(9.2, color="C0", lw=0.8, alpha=0.6)
    axs[0].axhline(11.0, color="C1", lw=0.8, alpha=0.6)
    axs[0].text(5, 9.4, "paper's measured B_xx = 9.2 N/V", fontsize=7)
    axs[0].text(5, 11.2, "paper's measured B_yy = 11 N/V", fontsize=7)
    axs[0].set_ylabel("|B| (N/V)")
    axs[1].set_ylabel("phase of B (deg)")
    for ax in axs:
        ax.set_xlabel("input frequency (Hz)")
    _LegendAndGrid(axs, fontsize=6)
    figure = (_Save(fig, outDir, "active_force.png"),
              "Active-force coefficients B(w) (force per volt) from perturbing the injector gaps through the "
              "reconstructed actuator map (0.15 um/V, push-pull pairs). Horizontal lines: the paper's measured "
              "static values. The model value scales linearly with the assumed um/V sensitivity.")
    gpi = bearing.gapPerInput
    bxx = bsum["0rpm"]["Bxx_N_V"]
    byy = bsum["0rpm"]["Byy_N_V"]
    summary["activeForce"] = {
        "perSpeed": bsum, "gapPerInput_m_V": gpi, "seedMeasured": {"Bxx_N_V": 9.2, "Byy_N_V": 11.0},
        "ratioModelToSeed": {"Bxx": bxx / 9.2, "Byy": byy / 11.0},
        "sensitivityThatWouldMatchSeedBxx_um_V": gpi * 9.2 / bxx * 1e6,
        "note": "B is linear in the actuator sensitivity; no calibration to the paper's values is applied"}
    return figure, bxx, byy


def _RationalFitFigure(st, w, fHz, r0, summary):
    """Figure 5: rational fit of the 0 rpm coefficients for the time domain."""
    from ..reynolds.rationalfit import RationalFit
    grid, outDir, plt = st.grid, st.outDir, st.plt
    nPoles = 3
    fit = RationalFit.Fit(w, r0.impedance, nPoles=nPoles)
    wf = np.linspace(0.0, w[-1], 200)
    Kf, Df = fit.StiffnessDamping(wf)
    fig, axs = plt.subplots(1, 2, figsize=(11, 3.8))
    for (i, j), col in (((0, 0), "C0"), ((1, 1), "C1")):
        axs[0].plot(fHz, r0.stiffness[:, i, j] / 1e6, "o", color=col, ms=4, label=f"K{'xy'[i]}{'xy'[j]} Reynolds")
        axs[0].plot(wf / TWO_PI, Kf[:, i, j] / 1e6, "-", color=col, label=f"K{'xy'[i]}{'xy'[j]} fit")
        axs[1].plot(fHz, r0.damping[:, i, j], "o", color=col, ms=4, label=f"D{'xy'[i]}{'xy'[j]} Reynolds")
        axs[1].plot(wf / TWO_PI, Df[:, i, j], "-", color=col, label=f"D{'xy'[i]}{'xy'[j]} fit")
    axs[0].set_ylabel("K (N/um)")
    axs[1].set_ylabel("D (N s/m)")
    for ax in axs:
        ax.set_xlabel("frequency (Hz)")
    _LegendAndGrid(axs, fontsize=7)
    axs[0].set_title(f"{nPoles}-pole rational fit, max rel. error {fit.fitError:.1e}", fontsize=9)
    figure = (_Save(fig, outDir, "rational_fit.png"),
              f"Rational fit K0 + sum k_m s/(s + a_m) ({nPoles} stable poles, Maxwell elements) of the 0 rpm "
              f"coefficients: realised as {fit.nStates} extra coordinates for the time domain.")
    summary["rationalFit"] = {"nPoles": nPoles, "poles_rad_s": fit.poles.tolist(), "fitError": fit.fitError,
                              "nStates": fit.nStates}
    return figure


def _GridStudy(st, eq0, summary):
    """Grid convergence of the hybrid case (force, K, D, B at 0 rpm)."""
    bearing, grid, quick = st.bearing, st.grid, st.quick
    gridsHyb = [Grid(36, 12), Grid(72, 24), Grid(144, 48)] if not quick else [Grid(24, 8), Grid(48, 16)]
    conv = []
    for g in Progress(gridsHyb, desc="grid study"):
        t = time.perf_counter()
        s = SolveStatic(bearing, eq0.position, grid=g)
        r = DynamicCoefficients(s, [0.0])
        conv.append({"grid": f"{g.nTheta}x{g.nZ}", "Fy_N": float(s.force[1]), "Kyy_N_m": float(r.stiffness[0, 1, 1]),
                     "Dyy_Ns_m": float(r.damping[0, 1, 1]), "Byy_N_V": float(r.activeForce[0, 1, 1].real),
                     "seconds": time.perf_counter() - t})
    summary["hybridGridStudy"] = conv


# --- validation rows (computed live; also for `exurotor validate`) ------------------------------------


def _Cases(quick):
    out = []
    V = ValidationCase
    # 1) eps -> 0 closed form (Ausman / Al-Bender), Lambda = 1 and 10, L/D = 1
    b = PlainBearing(1.0)
    for lam in (1.0, 10.0):
        s = SolveStatic(b, (0.0, -0.01 * b.clearance), bearingNumber=lam, grid=Grid(72, 24), scheme="central")
        wRef, phiRef = cf.SmallEccentricityLoad(lam, 1.0)
        out.append(V(f"eps=0.01 load W/(eps p_a L D), Lambda={lam:g}", s.loadCapacityBar / 0.01, wRef, 5e-3,
                     "closed form", "-", "72x24 central: 2nd-order grid error 0.25 % measured; O(eps^2) 1e-4"))
        out.append(V(f"eps=0.01 attitude angle, Lambda={lam:g}", s.attitudeAngle, phiRef, 5e-3, "closed form", "deg",
                     "72x24 grid error 0.01 deg (Lambda=1) to 0.08 deg (Lambda=10)"))
    # 2) concentric exact K(w), D(w): Richardson of 72x24 and 144x47 (nested) vs closed form
    for lam, gam in ((1.0, 0.5), (5.0, 0.25)):
        vals = []
        for g in (Grid(72, 24), Grid(144, 47)):
            s = SolveStatic(b, bearingNumber=lam, grid=g, scheme="central")
            r = DynamicCoefficients(s, [gam * s.speed], includeInputs=False)
            vals.append(np.array(r.Normalised(b))[:, 0])
        kb, db = (4 * vals[1] - vals[0]) / 3   # h^2 extrapolation (ratio 2 in theta; zeta ratio ~2)
        Z = cf.ConcentricImpedance(lam, gam, 1.0)
        tag = f"Lambda={lam:g}, gamma={gam:g}"
        note = "Richardson of 72x24/144x47 (single grid 0.2-1.5 %); remaining O(h^4) error ~1e-5"
        out.append(V(f"concentric K_xx ({tag})", kb[0, 0], Z[0, 0].real, 2e-4, "closed form", "-", note))
        out.append(V(f"concentric K_xy ({tag})", kb[0, 1], Z[0, 1].real, 2e-4, "closed form", "-", note))
        out.append(V(f"concentric D_xx ({tag})", db[0, 0], Z[0, 0].imag / gam, 2e-4, "closed form", "-",
                     note + "; negative at Lambda=5, gamma=0.25 (half-speed whirl), physical"))
        out.append(V(f"concentric D_xy ({tag})", db[0, 1], Z[0, 1].imag / gam, 2e-4, "closed form", "-", note))
    # 3) zero-frequency perturbation stiffness = FD of the nonlinear force (5 digits)
    g = Grid(48, 16) if quick else Grid(72, 24)
    pos = (0.1 * b.clearance, -0.5 * b.clearance)
    Kfd, base = FiniteDifferenceStiffness(b, pos, g, bearingNumber=1.0, scheme="central")
    K = StaticStiffness(base)
    err = np.max(np.abs(K - Kfd)) / np.max(np.abs(Kfd))
    out.append(V("K(w=0) vs FD of film force, plain eps=0.51 Lambda=1 (max rel)", err, 0.0, 1e-5, "second method",
                 "-", "5 digits; FD step 1e-6 C, truncation ~1e-10"))
    # 4) Ocvirk short-bearing limit (L/D = 1/16, Lambda = 1e-3, eps = 0.5)
    bs = PlainBearing(1.0 / 16.0)
    s = SolveStatic(bs, (0.0, -0.5 * bs.clearance), bearingNumber=1e-3, grid=Grid(72, 17), scheme="central")
    out.append(V("Ocvirk load, L/D=1/16, eps=0.5, Lambda=1e-3", s.loadCapacityBar, cf.OcvirkLoad(1e-3, 0.5, 1 / 16),
                 1.5e-2, "closed form", "-", "finite L/D effect ~0.4 % + axial grid 0.3 %"))
    out.append(V("Ocvirk attitude angle", s.attitudeAngle, 90.0, 1e-3, "closed form", "deg", "incompressible limit"))
    r = DynamicCoefficients(s, [s.speed], includeInputs=False)
    kb, db = r.Normalised(bs)
    f = 1e-3 / 16 ** 2
    er = np.array([0.0, -1.0])
    et = np.array([-er[1], er[0]])
    oc = cf.OcvirkCoefficients(0.5)
    out.append(V("Ocvirk D_rr/(Lambda (L/D)^2), eps=0.5", er @ db[0] @ er / f, oc["Drr"], 2e-2, "closed form", "-",
                 "finite L/D + grid, 1-2 %"))
    out.append(V("Ocvirk abs(K_tr)/(Lambda (L/D)^2), eps=0.5", abs(et @ kb[0] @ er) / f, oc["Ktr"], 2e-2, "closed form",
                 "-", "finite L/D + grid, 1-2 %"))
    # 5) Sommerfeld long-bearing limit: extrapolate L/D = 4, 8 in D/L (clean 1/L end effect)
    wl = []
    for ld in (4.0, 8.0):
        bl = PlainBearing(ld)
        s = SolveStatic(bl, (0.0, -0.5 * bl.clearance), bearingNumber=1e-3, grid=Grid(48, 33, 0.5), scheme="central")
        wl.append(s.loadCapacityBar / 1e-3)
    out.append(V("Sommerfeld W/Lambda, eps=0.5 (L/D=4,8 extrapolated in D/L)", 2 * wl[1] - wl[0],
                 cf.SommerfeldLoad(1.0, 0.5), 1e-2, "closed form", "-", "extrapolation residual O((D/L)^2) ~0.2 %"))
    # 6) high bearing number limit: extrapolate Lambda = 300, 1000 in 1/sqrt(Lambda)
    g = Grid(96, 36, 0.7) if quick else Grid(144, 48, 0.7)
    wh, phis = [], []
    prev = None
    for lam in (300.0, 1000.0):
        s = SolveStatic(b, (0.0, -0.5 * b.clearance), bearingNumber=lam, grid=g, initial=prev)
        prev = s.pressure
        wh.append(s.loadCapacityBar)
        phis.append(s.attitudeAngle)
    q1, q2 = math.sqrt(300.0), math.sqrt(1000.0)
    wInf = (q2 * wh[1] - q1 * wh[0]) / (q2 - q1)
    out.append(V("high-Lambda load W_inf, eps=0.5 (300/1000 extrapolated in 1/sqrt(Lambda))", wInf,
                 cf.HighBearingNumberLoad(0.5), 1e-2, "closed form", "-",
                 "end boundary-layer deficit ~ c/sqrt(Lambda); upwind grid error ~0.1 %"))
    out.append(V("high-Lambda attitude angle at Lambda=1000 (-> 0)", phis[1], 0.0, 5.0, "closed form", "deg",
                 "absolute tolerance 5 deg: phi decays slowly with Lambda and with the upwind grid"))
    # 7) grid convergence: observed order of the central scheme
    g3 = ((24, 9), (48, 17), (96, 33)) if quick else ((36, 13), (72, 25), (144, 49))
    w, p, rich = GridConvergence(grids=g3)
    out.append(V("observed grid-convergence order (central, W at eps=0.5, Lambda=1)", p, 2.0, 0.1, "closed form", "-",
                 f"W on 3 nested grids {', '.join(f'{v:.6f}' for v in w)}; Richardson {rich:.6f}"))
    # 8) Elrod-Burgdorfer invariant and equilibrium
    s = SolveStatic(b, (0.2 * b.clearance, -0.5 * b.clearance), bearingNumber=3.0, grid=Grid(72, 24))
    out.append(V("Elrod-Burgdorfer invariant max_j abs(sum_i H^3 (P^2-1) dtheta)", s.ellipticInvariant, 0.0, 1e-10, "closed form",
                 "-", "exact for the P^2-flux finite volumes (round-off)"))
    ref = SolveStatic(b, (0.0, -0.5 * b.clearance), bearingNumber=1.0, grid=Grid(72, 24))
    eq = EquilibriumPosition(b, -ref.force, bearingNumber=1.0, grid=Grid(72, 24))
    out.append(V("equilibrium eccentricity for the eps=0.5 load", eq.eccentricityRatio, 0.5, 1e-7, "second method",
                 "-", "forward solve at eps=0.5 gives the load; Newton tolerance 1e-9"))
    return out


def _InjectedCases(quick):
    V = ValidationCase
    out = []
    if not _MODEL.exists():
        return out
    bi = LoadGasBearing(_MODEL)
    g = Grid(48, 16) if quick else Grid(72, 24)
    pos = (0.05 * bi.clearance, -0.3 * bi.clearance)
    s = SolveStatic(bi, pos, grid=g)
    out.append(V("mass balance: injected vs leaked (studied bearing, 8 bar, eps=0.3)", s.massFlowInjected,
                 s.massFlowLeaked, 1e-8, "second method", "kg/s", "sum of sources vs end fluxes; exact in FV"))
    Kfd, base = FiniteDifferenceStiffness(bi, pos, g)
    K = StaticStiffness(base)
    err = np.max(np.abs(K - Kfd)) / np.max(np.abs(Kfd))
    out.append(V("K(w=0) vs FD of film force, studied bearing 0 rpm (max rel)", err, 0.0, 1e-5, "second method", "-",
                 "5 digits"))
    Bfd, base = FiniteDifferenceActiveForce(bi, pos, g)
    B = DynamicCoefficients(base, [0.0]).activeForce[0].real
    err = np.max(np.abs(B - Bfd)) / np.max(np.abs(Bfd))
    out.append(V("B(w=0) vs FD of film force in u (max rel)", err, 0.0, 1e-5, "second method", "-", "5 digits"))
    return out


def ValidationCases(quick=True):
    """All Reynolds-solver validation rows, computed live (quick: coarser grids, ~10-20 s).

    Example:
        >>> rows = ValidationCases(quick=True)      # doctest: +SKIP
        >>> all(r.passed for r in rows)             # doctest: +SKIP
        True
    """
    return _Cases(quick) + _InjectedCases(quick)
