"""Study: the Iskakov et al. 2022 centrifuge -- gyroscopic rigid rotor, cubic rubber support, non-ideal DC motor.

Frequency responses (C3 = +-0.1, mu3 = 0.01, 0.02), the boundaries of the instability region vs mu3,
slow passages through resonance (nu = 0.00025) up and down, ideal and non-ideal source, by three
methods on one figure (Exudyn multibody model, full dimensionless equations, averaged equations),
the anisotropic passage with two resonances, critical speeds vs c12 (closed form and Exudyn), and
phase trajectories of the averaged equations. Equations and choices: docs/centrifuge.md.

``summary.json`` layout (all dimensionless unless the key says otherwise)::

    omega1_rad_s, omega2_rad_s, e_over_r, JP1, mu3VanishIdeal, mu3VanishNonideal, ...
    passageUp / passageDown
        ideal / nonideal
            aMax, OmegaAtMax, u1AtJump, OmegaAtJump      (full dimensionless equations, radial form)
            byMethod: {full, averaged, exudyn} -> the same keys (+ u1AtMax)
            averagedValid: fraction of averaged points inside the validity criterion
            exudynWallTime_s, fullWallTime_s, maxTilt_rad

For the ideal source u1AtJump is the speed W at the jump (u1 is not defined there).
"""

import dataclasses
import math
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from ..plots import Pyplot as _Plt, SaveFigureInto as _Save
from ..progress import Progress
from .base import StudyResult, ValidationCase

NAME = "centrifuge"
TITLE = ("Centrifuge (Iskakov et al. 2022): gyroscopic rigid rotor on a cubic rubber support with a DC motor -- "
         "resonance passage, Sommerfeld effect, averaged solutions, Exudyn model")

__all__ = ["NAME", "TITLE", "Run", "ValidationCases", "Provenance", "PassageSet", "ThresholdReadings", "PASSAGE_RANGE",
           "RotorFigures"]

#: u1 (or W) range of the slow passages, up and down
PASSAGE_RANGE = (0.9, 1.3)
#: paper values (TEXT)
_PAPER = {"omega1": 64.94, "omega2": 71.34, "e_over_r": 0.0346, "JP1": 0.021, "mu3Ideal": 0.03788,
          "mu3Nonideal": 0.0565}


def _Model():
    from ..machines.centrifuge import LoadCentrifugeModel
    return LoadCentrifugeModel("centrifuge")


def Provenance(model=None):
    """Provenance rows: the model file's table plus the multibody-model choices."""
    from ..model.provenance import ReadProvenance
    m = model or _Model()
    rows = [
        {"quantity": "Exudyn amplitude scale eps", "value": 0.1, "unit": "-", "source": "reconstructed",
         "note": "e*eps, c3/eps^2, b3/eps^2, R/eps^2: tilt = eps * dimensionless amplitude (<= 0.13 rad); "
                 "motor inertia of the X-equations j/eps^2 (docs/centrifuge.md §6)"},
        {"quantity": "weight point of application", "value": "disc centre on the axis", "unit": "-",
         "source": "reconstructed",
         "note": "reproduces -m g L exactly; the moment m g e of the eccentric weight (0.5 % of the forcing) "
                 "is not in the paper's equations"},
        {"quantity": "support form in the passages", "value": "radial", "unit": "-", "source": "reconstructed",
         "note": "per-axis whirl loses stability near the peak (docs/centrifuge.md); radial keeps it exact"},
    ]
    return list(m.provenance) + ReadProvenance(rows, __name__)


def _Summ(passage):
    from ..analysis.centrifuge import PassageSummary
    s = PassageSummary(passage)
    if passage.source == "ideal":
        s["u1AtJump"] = s["OmegaAtJump"]
    return s


def PassageSet(model, rate, direction, source, form="radial", scale=0.1, withExudyn=True):
    """One passage by the three methods (Exudyn, full, averaged) on the same ramp.

    Args:
        model: CentrifugeModel.
        rate: |nu| (-), > 0.
        direction: 'up' or 'down' (u1 or W from PASSAGE_RANGE[0] to [1], or back).
        source: 'ideal' or 'nonIdeal'.
        form: support form ('radial' for the comparison).
        scale: eps of the Exudyn rig.
        withExudyn: also run the multibody model.

    Returns:
        dict with 'full', 'averaged', 'exudyn' (Passage or None), summaries, wall times, maxTilt.
    """
    from ..analysis.averaging import CheckValidity
    from ..analysis.centrifuge import SimulateAveraged, SimulateFull
    from .centrifuge_mbs import EquivalentParameters, SimulateCentrifugeMbs
    lo, hi = PASSAGE_RANGE
    start, nu = (lo, abs(rate)) if direction == "up" else (hi, -abs(rate))
    tauEnd = (hi - lo) / abs(rate)
    par, _ = EquivalentParameters(model, scale, form=form)
    kw = dict(u1Start=start) if source == "nonIdeal" else dict(speedStart=start)
    t0 = time.perf_counter()
    full = SimulateFull(par, tauEnd, form=form, source=source, rate=nu, **kw)
    tFull = time.perf_counter() - t0
    av = SimulateAveraged(par, tauEnd, source=source, rate=nu, **kw)
    out = {"full": full, "averaged": av, "exudyn": None, "fullWallTime_s": tFull, "tauEnd": tauEnd, "par": par}
    if withExudyn:
        r = SimulateCentrifugeMbs(model, tauEnd, source=source, rate=nu, form=form, scale=scale, **kw)
        out.update(exudyn=r.passage, exudynWallTime_s=r.wallTime, maxTilt_rad=r.maxTilt, exudynSteps=r.steps)
    ok = CheckValidity(av.amplitude, av.speed, par)[0]
    out["averagedValid"] = float(np.mean(ok))
    out["summaries"] = {k: _Summ(out[k]) for k in ("full", "averaged", "exudyn") if out[k] is not None}
    return out


def _FrcFigure(base, outDir, quick):
    from ..analysis.averaging import FrequencyResponseCurve
    plt = _Plt()
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.2))
    res = {}
    n = 300 if quick else 800
    for C3, ls in ((0.1, "-"), (-0.1, "--")):
        for mu3, col in ((0.01, "C0"), (0.02, "C3")):
            p = base.With(C3=C3, mu3=mu3)
            frc = FrequencyResponseCurve(p, nPoints=n, speedRange=(0.6, 1.5))
            st = frc.stableIdeal
            lbl = f"C3 = {C3:+g}, mu3 = {mu3:g}"
            axs[0].plot(frc.speed, np.where(st, frc.amplitude, np.nan), ls, color=col, label=lbl)
            axs[0].plot(frc.speed, np.where(~st, frc.amplitude, np.nan), ":", color=col, lw=1)
            axs[1].plot(frc.controlParameter, np.where(frc.stableNonIdeal, frc.amplitude, np.nan), ls, color=col,
                        label=lbl)
            axs[1].plot(frc.controlParameter, np.where(~frc.stableNonIdeal, frc.amplitude, np.nan), ":", color=col,
                        lw=1)
            bad = ~frc.valid
            axs[0].plot(frc.speed[bad], frc.amplitude[bad], "x", color=col, ms=1.5, alpha=0.25)
            res[f"C3={C3:+g},mu3={mu3:g}"] = {"aMax": float(frc.peak[0]), "OmegaAtMax": float(frc.peak[1]),
                                             "invalidPoints": int(np.count_nonzero(bad)),
                                             "nPoints": int(len(frc.speed))}
    axs[0].set_xlabel("W = Omega / p")
    axs[0].set_ylabel("amplitude a")
    axs[0].set_title("ideal source (dotted: unstable; x: outside the averaging validity)", fontsize=9)
    axs[1].set_xlabel("u1 (motor voltage parameter)")
    axs[1].set_ylabel("amplitude a")
    axs[1].set_title(f"non-ideal source, chi = {base.chi:g} (dotted: unstable, Routh-Hurwitz)", fontsize=9)
    for ax in axs:
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    name = _Save(fig, outDir, "frequency_response.png")
    return name, res


def _BoundaryFigure(base, outDir):
    from ..analysis.averaging import IdealStabilityBoundary, NonIdealStabilityFunction
    plt = _Plt()
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.2))
    Ws = np.linspace(0.6, 1.5, 500)
    for mu3, col in zip((0.0, 0.01, 0.02, 0.03, 0.036), ("k", "C0", "C3", "C2", "C1")):
        p = base.With(mu3=mu3)
        lo, hi = [], []
        for W in Ws:
            b = IdealStabilityBoundary(W, p)
            lo.append(b[0] if len(b) == 2 else np.nan)
            hi.append(b[1] if len(b) == 2 else np.nan)
        axs[0].plot(Ws, lo, color=col, label=f"mu3 = {mu3:g}")
        axs[0].plot(Ws, hi, color=col)
        aa = np.linspace(1e-3, 2.0, 300)
        S, WW = np.meshgrid(aa ** 2, Ws)
        Phi = NonIdealStabilityFunction(S, WW, p)
        axs[1].contour(WW, np.sqrt(S), Phi, levels=[0.0], colors=[col])
        axs[1].plot([], [], color=col, label=f"mu3 = {mu3:g}")
    axs[0].set_title("ideal source: boundary dG/ds = 0 (49), region between the branches", fontsize=9)
    axs[1].set_title(f"non-ideal source (hypothesis B, chi = {base.chi:g}): Phi = 0 (44)", fontsize=9)
    for ax in axs:
        ax.set_xlabel("W")
        ax.set_ylabel("a")
        ax.set_ylim(0, 2.0)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    return _Save(fig, outDir, "instability_boundaries.png")


def _PassageFigure(sets, outDir, rate):
    plt = _Plt()
    fig, axs = plt.subplots(2, 2, figsize=(13, 8))
    for i, src in enumerate(("nonIdeal", "ideal")):
        for dirn, shade in (("up", 1.0), ("down", 0.6)):
            s = sets[(dirn, src)]
            ax = axs[i, 0]
            x = lambda p: p.controlParameter  # noqa: E731
            if s["exudyn"] is not None:
                ax.plot(x(s["exudyn"]), s["exudyn"].envelope, color="C0", alpha=shade, lw=2.2,
                        label=f"Exudyn multibody ({dirn})")
            ax.plot(x(s["full"]), s["full"].envelope, color="C1", alpha=shade, lw=1.2, label=f"full equations ({dirn})")
            ax.plot(x(s["averaged"]), s["averaged"].amplitude, "--", color="k", alpha=shade, lw=1,
                    label=f"averaged ({dirn})")
            ax2 = axs[i, 1]
            if s["exudyn"] is not None:
                ax2.plot(x(s["exudyn"]), s["exudyn"].speed, color="C0", alpha=shade, lw=2.2, label=f"Exudyn ({dirn})")
            ax2.plot(x(s["full"]), s["full"].speed, color="C1", alpha=shade, lw=1.2, label=f"full ({dirn})")
            ax2.plot(x(s["averaged"]), s["averaged"].speed, "--", color="k", alpha=shade, lw=1,
                     label=f"averaged ({dirn})")
        xl = "u1 (voltage)" if src == "nonIdeal" else "W (prescribed speed)"
        axs[i, 0].set_xlabel(xl)
        axs[i, 0].set_ylabel("envelope of sqrt(x^2 + y^2)")
        axs[i, 0].set_title(f"{'non-ideal (DC motor, chi = 1)' if src == 'nonIdeal' else 'ideal'} source, "
                            f"|nu| = {rate:g}", fontsize=9)
        axs[i, 1].set_xlabel(xl)
        axs[i, 1].set_ylabel("spin speed W")
        axs[i, 1].set_title("spin speed: capture at resonance (Sommerfeld effect)" if src == "nonIdeal"
                            else "spin speed (prescribed)", fontsize=9)
        for ax in axs[i]:
            ax.legend(fontsize=6)
            ax.grid(alpha=0.3)
    return _Save(fig, outDir, "passage_three_methods.png")


def _AnisotropicFigure(model, rate, criticalSpeeds, outDir):
    """Full-equation passage through both critical speeds of the anisotropic support: (figure, summary)."""
    from ..analysis.centrifuge import DimensionlessParameters, RevolutionEnvelope, SimulateFull
    plt = _Plt()
    w1, w2 = criticalSpeeds
    da = DimensionlessParameters(model, timeScale=65.0, form="perAxis")
    pa = da.Averaged(je=0.0)
    tauA = 0.5 / rate
    aniso = {}
    fig, axs = plt.subplots(1, 2, figsize=(12, 4))
    for src, ax in (("ideal", axs[0]), ("nonIdeal", axs[1])):
        kw = dict(speedStart=0.85) if src == "ideal" else dict(u1Start=0.85, initial=[0.0, 0.0, 0.0, 0.0, 0.0, 0.85])
        run = SimulateFull(pa, tauA, form="perAxis", source=src, rate=rate, omegaYSq=da.omegaYSq, **kw)
        W = run.speed
        ex, ey = RevolutionEnvelope(np.abs(run.x), run.tau, W), RevolutionEnvelope(np.abs(run.y), run.tau, W)
        xv = W if src == "ideal" else run.controlParameter   # the non-ideal speed oscillates at 2 Omega
        ax.plot(xv, ex, color="C0", lw=1, label="|x| = |alpha| (c11 direction)")
        ax.plot(xv, ey, color="C3", lw=1, label="|y| = |beta| (c12 direction)")
        ax.set_xlabel("spin speed W" if src == "ideal" else "u1 (voltage)")
        ax.set_ylabel("envelope")
        for wc in (w1 / 65.0, w2 / 65.0):
            ax.axvline(wc, color="k", lw=0.6, ls=":")
        ax.set_title(f"anisotropic support c12 = {model.stiffnessY:g} N/m, {src} source, nu = {rate:g}", fontsize=9)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        kx, ky = int(np.argmax(ex)), int(np.argmax(ey))
        aniso[src] = {"peakX": {"a": float(ex[kx]), "W": float(W[kx]), "u1": float(run.controlParameter[kx])},
                      "peakY": {"a": float(ey[ky]), "W": float(W[ky]), "u1": float(run.controlParameter[ky])}}
    figure = (_Save(fig, outDir, "anisotropic_passage.png"),
              "Passage through both critical speeds of the anisotropic support (c11 = 2e4, c12 = 2.4e4 N/m, "
              "time scale 65 1/s, per-axis cubic terms, full equations): the x (alpha) component resonates "
              "first, the y (beta) component at the second critical speed; both peaks are bent to higher "
              "speed by the hardening support. Dotted: the linear critical speeds 64.94/65 and 71.34/65.")
    result = {"timeScale_1_s": 65.0, "omegaXSq": da.omegaXSq, "omegaYSq": da.omegaYSq,
              "criticalSpeedsDimensionless": [w1 / 65.0, w2 / 65.0], **aniso}
    return figure, result


def _CriticalSpeedFigure(model, quick, outDir):
    """Critical speeds against c12, closed form and Exudyn: (figure, summary)."""
    from ..analysis.centrifuge import CentrifugeCriticalSpeeds
    from .centrifuge_mbs import CentrifugeCriticalSpeedsMbs
    plt = _Plt()
    c12s = np.linspace(1.8e4, 3.0e4, 61)
    cs = np.array([CentrifugeCriticalSpeeds(replace(model, stiffnessY=c)) for c in c12s])
    exPts = [2.0e4, 2.4e4, 2.8e4] if not quick else [2.4e4]
    ex = []
    for c in exPts:
        mm = replace(model, stiffnessY=c, damping=0.0, cubicDamping=0.0)
        ex.append((c, *CentrifugeCriticalSpeedsMbs(mm, isotropic=(c == model.stiffnessX), jointStiffness=1e10)))
    ex = np.array(ex)
    fig, ax = plt.subplots(figsize=(6.5, 4))
    ax.plot(c12s, cs[:, 0], "C0", label="omega1 (closed form)")
    ax.plot(c12s, cs[:, 1], "C3", label="omega2 (closed form)")
    ax.plot(ex[:, 0], ex[:, 1], "o", color="C0", mfc="none", label="Exudyn eigenvalues")
    ax.plot(ex[:, 0], ex[:, 2], "o", color="C3", mfc="none")
    ax.plot([model.stiffnessY] * 2, [_PAPER["omega1"], _PAPER["omega2"]], "k+", ms=10, label="paper (TEXT)")
    ax.set_xlabel("c12 (N/m), c11 = 2e4 N/m")
    ax.set_ylabel("critical speed (rad/s)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    figure = (_Save(fig, outDir, "critical_speeds_c12.png"),
              "Critical speeds vs c12 (synchronous whirl of the gyroscopic rotor with gravity destiffening): "
              "closed form, Exudyn (fixed point of the linearised eigenfrequency = spin speed), and the paper's "
              "64.94 / 71.34 1/s.")
    result = {"c12_N_m": c12s.tolist(), "omega1_rad_s": cs[:, 0].tolist(),
              "omega2_rad_s": cs[:, 1].tolist(),
              "exudyn": {"c12_N_m": ex[:, 0].tolist(), "omega1_rad_s": ex[:, 1].tolist(),
                         "omega2_rad_s": ex[:, 2].tolist()}}
    return figure, result


def _PhasePlaneFigure(base, quick, outDir):
    """Averaged phase trajectories at a bistable speed (ideal source): (figure, summary)."""
    from scipy.integrate import solve_ivp
    from ..analysis.averaging import AmplitudesAtSpeed, AveragedCartesianRates, FrequencyResponseDerivatives, Phase
    plt = _Plt()
    W = 1.08
    amps = AmplitudesAtSpeed(W, base)
    Gs = FrequencyResponseDerivatives(amps ** 2, W, base)[1]
    fig, ax = plt.subplots(figsize=(6, 5.5))
    tauP = 400.0 if quick else 1200.0
    ends = []
    for a0 in np.linspace(0.05, 1.6, 6 if quick else 10):
        for psi0 in (-2.5, -0.5, 1.0):
            sol = solve_ivp(lambda t, s: list(AveragedCartesianRates(s[0], s[1], W, base)[:2]), (0, tauP),
                            [a0 * math.cos(psi0), a0 * math.sin(psi0)], rtol=1e-8, atol=1e-10, max_step=2.0)
            ax.plot(sol.y[0], sol.y[1], lw=0.7, color="C0", alpha=0.7)
            ax.plot(sol.y[0][0], sol.y[1][0], ".", color="C0", ms=3)
            ends.append(float(np.hypot(sol.y[0][-1], sol.y[1][-1])))
    for a, g in zip(amps, Gs):
        ps = Phase(a, W, base)
        ax.plot(a * math.cos(ps), a * math.sin(ps), "o" if g > 0 else "x", color="C3" if g > 0 else "k", ms=8,
                label=f"{'stable' if g > 0 else 'saddle'} a = {a:.3f}")
    ax.set_xlabel("u = a cos psi")
    ax.set_ylabel("v = a sin psi")
    ax.set_aspect("equal")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    ax.set_title(f"averaged phase trajectories, ideal source, W = {W:g} (bistable), C3 = 0.1, mu3 = 0.01", fontsize=8)
    figure = (_Save(fig, outDir, "phase_trajectories.png"),
              f"Phase trajectories of the averaged equations at W = {W:g} inside the bistability range: two stable "
              f"foci (small and large whirl) separated by the saddle's separatrices.")
    result = {"W": W, "stationaryAmplitudes": amps.tolist(), "stable": (Gs > 0).tolist(),
              "finalAmplitudes": sorted(set(round(float(e), 4) for e in ends))}
    return figure, result


def _Notes(summary, d, quick, rate):
    """The study's prose: each paper number and whether it is reproduced (and under which reading)."""
    up = summary["passageUp"]["nonideal"]
    conv = summary["idealThresholdConventions"]
    band = summary["nonIdealThresholdSensitivity"]["hypothesisABand"]
    hb = summary["hypothesisB"]
    amp = summary["amplitudeArgument"]["aMaxUpPassageAveraged"]
    chiB = hb["chiForPaperValue"]
    return (
        f"Dimensionless model with time scale p = {d.timeScale:.2f} 1/s; omega1, omega2 = "
        f"{summary['omega1_rad_s']:.3f}, {summary['omega2_rad_s']:.3f} 1/s (paper 64.94, 71.34: reproduced, with "
        f"gravity in the natural frequency). Ideal threshold: this model (gravity kept in the equations) gives "
        f"mu3 = {conv[0]['mu3Star']:.5f} (paper 0.03788, {100 * (conv[0]['mu3Star'] / 0.03788 - 1):+.2f} %); under the "
        f"reading of Appendix A (time scale with gravity, gravity moments neglected in the equations, w0^2 = "
        f"{conv[1]['omega0Sq']:.5f}) it is {conv[1]['mu3Star']:.5f} ({100 * (conv[1]['mu3Star'] / 0.03788 - 1):+.2f} %): "
        f"reproduced under that named reading, no fitted parameter. Non-ideal threshold 0.0565: hypothesis A (the "
        f"Kononenko form) gives {band[0]:.4f}-{band[1]:.4f} depending on the speed window judged (W <= 1.5 / 2 / "
        f"unbounded) and on lambda (1 or omega_n), so the match ({summary['mu3VanishNonideal']:.4f} for W <= 1.5, "
        "lambda = 1) is a choice within that band; hypothesis B (the det condition of the implemented model) gives "
        f"{hb['mu3Star_chi1']:.4f} at the model's chi = 1 (not reproduced)"
        + (f" and would need chi = {chiB:.2f}" if chiB else "") + ". The paper's 'much greater amplitudes' of the "
        f"non-ideal passage do not discriminate: averaged up-passages at |nu| = 0.00025 give aMax "
        f"{amp['ideal']:.4f} (ideal) against " + ", ".join(f"{v:.4f} (non-ideal, chi = {k.split('_chi')[1]})"
                                                           for k, v in amp.items() if k != 'ideal')
        + f". Passages at |nu| = {rate:g}{' (quick mode: 4x faster ramp than the paper, 0.00025)' if quick else ''}: "
        f"non-ideal up-passage aMax = {up['aMax']:.4f}, escape at u1 = {up['u1AtJump']:.4f}; the Exudyn multibody "
        f"model agrees with the full equations to {abs(up['exudynVsFull_aMaxRelError']) * 100:.2f} % in aMax (tilt "
        f"<= {up['maxTilt_rad']:.3f} rad). chi (motor slope) is not in the surviving text: chi = 1 is a "
        "reconstruction, so non-ideal passage numbers are conditional on it.")


def ThresholdReadings(model, base, quick=False, rate=2.5e-4):
    """The paper's two thresholds under the readings its text allows (summary entries).

    * ideal 0.03788: the conventions of Appendix A (gravity in the natural frequency or not) and of the
      time scale (:func:`~exurotor.analysis.centrifuge.IdealThresholdConventions`);
    * non-ideal 0.0565: hypothesis A over the speed window and lambda
      (:func:`~exurotor.analysis.averaging.NonIdealThresholdSensitivity`), hypothesis B at the model's
      chi = 1 and (full run) the chi it would need;
    * the "much greater amplitudes" argument: averaged up-passages (radial form, |nu| = rate) of the
      ideal source and of the non-ideal one at chi = 1 and at the chi that B would need.
    """
    import scipy.optimize
    from ..analysis.averaging import NonIdealInstabilityThreshold, NonIdealThresholdSensitivity
    from ..analysis.centrifuge import IdealThresholdConventions, SimulateAveraged
    conv = IdealThresholdConventions(model, base)
    rows = NonIdealThresholdSensitivity(base)
    band = [min(r.mu3Star for r in rows), max(r.mu3Star for r in rows)]
    tableA = [{**dataclasses.asdict(r), "speedWindow": r.speedWindow if math.isfinite(r.speedWindow) else "unbounded"}
              for r in rows]
    out = {"idealThresholdConventions": [dataclasses.asdict(c) for c in conv],
           "nonIdealThresholdSensitivity": {
               "hypothesisA": tableA, "hypothesisABand": band,
               "paperInsideBand": bool(band[0] <= _PAPER["mu3Nonideal"] <= band[1])}}
    chiB = None
    if not quick:
        # the chi at which hypothesis B would give the paper's value: a reading, not a prediction
        f = lambda lc: NonIdealInstabilityThreshold(base.With(chi=math.exp(lc)), "B") - _PAPER["mu3Nonideal"]
        chiB = float(math.exp(scipy.optimize.brentq(f, math.log(5.0), math.log(30.0), xtol=1e-4)))
    out["hypothesisB"] = {"mu3Star_chi1": float(NonIdealInstabilityThreshold(base, "B")), "chi": base.chi,
                          "chiForPaperValue": chiB}
    # amplitude argument: averaged passages over u1 (W) in PASSAGE_RANGE, radial form
    lo, hi = PASSAGE_RANGE
    par = base.With(kappa=1.0)
    tauEnd = (hi - lo) / rate
    amp = {"ideal": float(np.max(SimulateAveraged(par, tauEnd, source="ideal", rate=rate, speedStart=lo).amplitude))}
    # quick mode skips the chi inversion and uses the full run's value (11.16 for this model's j)
    for chi in (1.0, chiB if chiB is not None else 11.16):
        pa = SimulateAveraged(par.With(chi=chi), tauEnd, source="nonIdeal", rate=rate, u1Start=lo)
        amp[f"nonIdeal_chi{chi:.4g}"] = float(np.max(pa.amplitude))
    out["amplitudeArgument"] = {"rate": rate, "aMaxUpPassageAveraged": amp}
    return out


def Run(outDir, quick=False):
    """Run the study; write PNGs into outDir and return a :class:`StudyResult`.

    quick: passages at |nu| = 0.001 instead of the paper's 0.00025 (4x shorter), coarser curves, one
    Exudyn critical-speed point; under a minute. Full run: a few minutes.
    """
    from ..analysis.averaging import IdealInstabilityThreshold, NonIdealInstabilityThreshold
    from ..analysis.centrifuge import CentrifugeCriticalSpeeds, DimensionlessParameters
    from .centrifuge_mbs import DEFAULT_SCALE
    outDir = Path(outDir)
    outDir.mkdir(parents=True, exist_ok=True)
    model = _Model()
    d = DimensionlessParameters(model, isotropic=True)
    base = d.Averaged(je=0.0)          # the paper's dimensionless model (kappa 3/4, chi = 1, je = 0)
    w1, w2 = CentrifugeCriticalSpeeds(model)
    summary = {"omega1_rad_s": w1, "omega2_rad_s": w2, "e_over_r": d.q, "JP1": d.j, "timeScale_1_s": d.timeScale,
               "chi": d.chi, "paper": dict(_PAPER)}
    figures = []
    steps = ["frequency response", "boundaries", "passages", "anisotropic", "critical speeds", "phase plane",
             "rotor figures"]
    bar = Progress(total=len(steps), desc="centrifuge")

    # --- frequency responses ----------------------------------------------------------------------
    name, frcRes = _FrcFigure(base, outDir, quick)
    summary["frequencyResponse"] = frcRes
    figures.append((name, "Stationary frequency responses of the averaged model (per-axis cubic terms, kappa = 3/4) "
                          "for C3 = +0.1 (solid) and -0.1 (dashed), mu3 = 0.01 and 0.02; left against the speed "
                          "(ideal source), right against the motor parameter u1 (non-ideal, chi = 1). Dotted: "
                          "unstable; crosses: outside the validity of the first approximation."))
    bar.update(1)

    # --- thresholds and boundaries ----------------------------------------------------------------
    mu3I = IdealInstabilityThreshold(base)
    mu3A = NonIdealInstabilityThreshold(base, "A")
    mu3B = NonIdealInstabilityThreshold(base, "B")
    summary.update(mu3VanishIdeal=mu3I, mu3VanishNonideal=mu3A, mu3VanishNonidealHypothesisB_chi1=mu3B)
    summary.update(ThresholdReadings(model, base, quick))
    figures.append((_BoundaryFigure(base, outDir),
                    f"Boundaries of the instability region in the (W, a) plane for growing mu3 (C3 = 0.1). The ideal "
                    f"region vanishes at mu3 = {mu3I:.5f} (paper 0.03788); the non-ideal one (hypothesis A, W <= 1.5) "
                    f"at {mu3A:.4f} (paper 0.0565); with the implemented det condition and chi = 1 (hypothesis B) "
                    f"at {mu3B:.4f}."))
    bar.update(1)

    # --- passages by three methods ----------------------------------------------------------------
    rate = 1e-3 if quick else 2.5e-4
    sets = {}
    for dirn in ("up", "down"):
        for src in ("nonIdeal", "ideal"):
            sets[(dirn, src)] = PassageSet(model, rate, dirn, src, form="radial", scale=DEFAULT_SCALE)
    for dirn, key in (("up", "passageUp"), ("down", "passageDown")):
        summary[key] = {}
        for src, sk in (("ideal", "ideal"), ("nonIdeal", "nonideal")):
            s = sets[(dirn, src)]
            full = s["summaries"]["full"]
            summary[key][sk] = {"aMax": full["aMax"], "OmegaAtMax": full["OmegaAtMax"], "u1AtJump": full["u1AtJump"],
                                "OmegaAtJump": full["OmegaAtJump"], "byMethod": s["summaries"],
                                "averagedValid": s["averagedValid"], "exudynWallTime_s": s.get("exudynWallTime_s"),
                                "fullWallTime_s": s["fullWallTime_s"], "maxTilt_rad": s.get("maxTilt_rad"),
                                "exudynVsFull_aMaxRelError": s["summaries"]["exudyn"]["aMax"] / full["aMax"] - 1}
    summary["passageSettings"] = {"nu": rate, "range": list(PASSAGE_RANGE), "form": "radial", "scale": DEFAULT_SCALE,
                                  "motorInertiaXEquations": sets[("up", "nonIdeal")]["par"].inertia}
    figures.append((_PassageFigure(sets, outDir, rate),
                    f"Slow passage through the resonance, |nu| = {rate:g}, up (dark) and down (light), non-ideal source "
                    f"(top, DC motor, u1 ramp) and ideal source (bottom, W ramp): Exudyn multibody model (rigid body "
                    f"on a spherical joint, cubic support connector, DC-motor torque; tilt = {DEFAULT_SCALE:g} x the "
                    f"dimensionless amplitude), full dimensionless equations and averaged equations. Radial cubic "
                    f"terms (the per-axis form loses the circular whirl near the peak)."))
    bar.update(1)

    # --- anisotropic passage, critical speeds vs c12, phase trajectories ------------------------------
    figure, summary["anisotropicPassage"] = _AnisotropicFigure(model, rate, (w1, w2), outDir)
    figures.append(figure)
    bar.update(1)

    figure, summary["criticalSpeedsVsC12"] = _CriticalSpeedFigure(model, quick, outDir)
    figures.append(figure)
    bar.update(1)

    figure, summary["phasePlane"] = _PhasePlaneFigure(base, quick, outDir)
    figures.append(figure)
    bar.update(1)

    figures += RotorFigures(model, outDir, quick)
    bar.update(1)
    bar.close()

    summary["quick"] = bool(quick)
    validation = ValidationCases(quick=True, _sets=sets)
    notes = _Notes(summary, d, quick, rate)
    return StudyResult(name=NAME, title=TITLE, summary=summary, figures=figures, validation=validation,
                       provenance=Provenance(model), notes=notes)


def RotorFigures(model, outDir, quick=False):
    """The standard rotor figures (:func:`~exurotor.plots.RotorStudyFigures`: Campbell diagram with
    1X and log decrement, Bode and polar plots, orbits, mode shapes) of the rig's Exudyn hinged
    model linearised upright at each speed (:class:`~exurotor.studies.centrifuge_mbs.CentrifugeLinearSystem`,
    anisotropic support, the rig's unbalance): a second method beside the averaged analysis.

    Returns:
        [(file, caption)].
    """
    from ..analysis.centrifuge import CentrifugeCriticalSpeeds
    from ..plots import RotorStudyFigures
    from .centrifuge_mbs import CentrifugeLinearSystem
    system = CentrifugeLinearSystem(model)
    w2 = CentrifugeCriticalSpeeds(model)[1]
    speeds = np.linspace(0.0, 1.4 * w2, 29 if quick else 57)
    where = (f" Station 0 is the axis at the support height ({model.supportHeight:g} m above the hinge), station 1 "
             f"the disc centre ({model.diskHeight:g} m); Exudyn's linearisation of the hinged rigid body at each "
             f"speed (penalty hinge prestressed by the weight, prescribed spin), the rig's unbalance m e = "
             f"{model.mass * model.eccentricity:.4g} kg m.")
    out = RotorStudyFigures(outDir, system, speeds, probes=[0, 1], nModes=2, prefix="centrifuge_rotor",
                            label="Exudyn hinged model, linearised upright", nShapes=2)
    linear = (" A linear response: the support enters with its tangent at the centre (c11, c12, b1), so near the "
              "critical speeds the whirl grows far beyond the range where the cubic hardening may be neglected; the "
              "nonlinear response is the frequency-response figure of the averaged model.")
    return [(name, caption + where + (linear if any(k in name for k in ("bode", "polar", "orbit")) else ""))
            for name, caption in out]


def ValidationCases(quick=False, _sets=None):
    """Validation rows computed live (about 10-20 s): paper numbers, closed forms, Exudyn vs dimensionless.

    Args:
        quick: shorter Exudyn/full passage (|nu| = 0.002 over u1 in [0.9, 1.3]) instead of 0.001.
        _sets: passages already computed by :func:`Run` (reused instead of a new passage).
    """
    return _Cases(quick, _sets)


def _Cases(quick, sets):
    from ..analysis.averaging import (IdealInstabilityThreshold, KononenkoThresholdClosedForm,
                                      NonIdealInstabilityThreshold, NonIdealThresholdSensitivity)
    from ..analysis.centrifuge import CentrifugeCriticalSpeeds, DimensionlessParameters, IdealThresholdConventions, StationaryStart
    from .centrifuge_mbs import (CentrifugeCriticalSpeedsMbs, CentrifugeEigenvalues, EquivalentParameters,
                                 SimulateCentrifugeMbs)
    V = ValidationCase
    model = _Model()
    d = DimensionlessParameters(model, isotropic=True)
    base = d.Averaged(je=0.0)
    w1, w2 = CentrifugeCriticalSpeeds(model)
    conv = IdealThresholdConventions(model, base)
    rowsA = NonIdealThresholdSensitivity(base)
    bandA = (min(r.mu3Star for r in rowsA), max(r.mu3Star for r in rowsA))
    out = [
        V("omega1 (closed form vs paper)", w1, _PAPER["omega1"], 1e-4, "paper", "1/s", "printed to 4 digits"),
        V("omega2 (closed form vs paper)", w2, _PAPER["omega2"], 1e-4, "paper", "1/s", "printed to 4 digits"),
        V("e/r = m e L / J0", d.q, _PAPER["e_over_r"], 1.5e-3, "paper", "-", "printed to 3 digits"),
        V("JP1 = JP / J0", d.j, _PAPER["JP1"], 0.025, "paper", "-", "paper rounds 0.02143 to 0.021"),
        V("mu3* ideal (region vanishes), this model (gravity in p and in the equations)",
          IdealInstabilityThreshold(base), _PAPER["mu3Ideal"], 0.01, "paper", "-",
          "+0.56 %: the model keeps the gravity moment that the paper's Appendix A drops"),
        V("mu3* ideal, reading of Appendix A (p with gravity, gravity moments neglected in the equations)",
          conv[1].mu3Star, _PAPER["mu3Ideal"], 1e-3, "paper", "-",
          "w0^2 = c1 l0^2 / (c1 l0^2 - m g L) = 1.00416; no fitted parameter (measured -0.03 %)"),
        V("paper's non-ideal 0.0565 inside the hypothesis-A band (W <= 1.5 / 2 / unbounded, lambda = 1 / omega_n): "
          "distance", max(0.0, bandA[0] - _PAPER["mu3Nonideal"], _PAPER["mu3Nonideal"] - bandA[1]), 0.0, 1e-12,
          "paper", "-", f"band {bandA[0]:.4f}-{bandA[1]:.4f}: a match is a choice within it, not a prediction"),
        V("mu3* non-ideal, hypothesis A, unbounded W", NonIdealInstabilityThreshold(base, "A", speedRange=(0.05, math.inf)),
          KononenkoThresholdClosedForm(base.C3), 1e-12, "closed form", "-", "C3 / sqrt(3)"),
    ]
    # Exudyn eigenvalues at rest (undamped support) vs closed form sqrt(k_i / J0), gravity destiffened
    mm = replace(model, damping=0.0, cubicDamping=0.0)
    lam = CentrifugeEigenvalues(mm, 0.0, jointStiffness=1e10)
    J0, g = mm.hingeInertia, mm.mass * mm.gravity * mm.diskHeight
    for k, c in enumerate((mm.stiffnessX, mm.stiffnessY)):
        ref = math.sqrt((c * mm.supportHeight ** 2 - g) / J0)
        out.append(V(f"Exudyn tilt frequency at rest, c1{k + 1}", abs(lam[k]), ref, 1e-6, "closed form", "1/s",
                     "penalty joint 1e10 N/m: compliance error ~1.3e-7"))
    e1, e2 = CentrifugeCriticalSpeedsMbs(mm, jointStiffness=1e10)
    out.append(V("Exudyn critical speed omega1 (eigenfrequency = spin)", e1, w1, 1e-6, "closed form", "1/s",
                 "gyroscopic Rxyz linearisation; joint compliance ~2e-7"))
    out.append(V("Exudyn critical speed omega2", e2, w2, 1e-6, "closed form", "1/s", "as omega1"))
    # Exudyn stationary whirl (radial form: the circular whirl is exact) vs averaged amplitude
    par, _ = EquivalentParameters(model, 0.1, form="radial")
    W = 1.05
    a = StationaryStart(par, W=W)[0]
    r = SimulateCentrifugeMbs(model, 300.0, source="ideal", speedStart=W, form="radial", progress=False)
    aEx = float(np.mean(r.passage.amplitude[-40:]))
    out.append(V("Exudyn stationary whirl amplitude, W = 1.05, radial (vs averaged = exact)", aEx, a, 3e-3,
                 "second method", "-", "geometric nonlinearity of the rig (tilt 0.1 rad) + GA h = 5e-4 s: ~1e-3"))
    # Exudyn vs full equations on a passage
    if sets is not None and ("up", "nonIdeal") in sets:
        s = sets[("up", "nonIdeal")]
        sm = s["summaries"]
        label = "study passage"
    else:
        s = PassageSet(model, 2e-3 if quick else 1e-3, "up", "nonIdeal", form="radial")
        sm = s["summaries"]
        label = f"nu = {2e-3 if quick else 1e-3:g}"
    out.append(V(f"Exudyn vs full equations: non-ideal up-passage aMax ({label})", sm["exudyn"]["aMax"],
                 sm["full"]["aMax"], 1e-2, "second method", "-", "measured 0.3 % (geometric nonlinearity, eps = 0.1)"))
    out.append(V(f"Exudyn vs full equations: u1 at the escape jump ({label})", sm["exudyn"]["u1AtJump"],
                 sm["full"]["u1AtJump"], 3e-3, "second method", "-", "jump located to one revolution"))
    out.append(V(f"averaged vs full equations: u1 at the escape jump ({label})", sm["averaged"]["u1AtJump"],
                 sm["full"]["u1AtJump"], 5e-3, "second method", "-", "first approximation; radial form"))
    return out
