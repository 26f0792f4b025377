"""Figures of the analyses an API 617/684 report needs: static loads, undamped critical speed map,
Bode plot with the API 684 table, level I stability, Campbell diagram coloured by log decrement.

Like :mod:`exurotor.plots`: every function returns the Figure and with ``path`` writes a PNG
(atomically) and closes it; headless runs use Agg. Speeds in rpm, frequencies in Hz.
"""

import math

import numpy as np

from .errors import InputError
from .plots import Pyplot, PlotBode, FinishFigure

__all__ = ["PlotStatic", "PlotUcs", "PlotBodeApi684", "PlotLevelOne", "PlotCampbellLogDec"]

_RPM = 30.0 / math.pi
_TWO_PI = 2.0 * math.pi


def PlotStatic(staticResult, path=None, title="static analysis under gravity"):
    """Deflection (um), shear force (N) and bending moment (N m) along the shaft, x and y.

    Bearing reactions are marked at their nodes with their value.
    """
    plt = Pyplot()
    r = staticResult
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 8))
    z = r.stations
    for d, lab, ls in ((0, "x", "-"), (1, "y", "--")):
        axes[0].plot(z, r.deflection[:, d] * 1e6, ls, label=lab)
        axes[1].plot(z, r.shear[:, d], ls, label=lab)
        axes[2].plot(z, r.moment[:, d], ls, label=lab)
    for rec in r.reactions:
        zb = r.nodePositions[rec["node"]]
        f = rec["force_N"]
        for ax in axes:
            ax.axvline(zb, color="0.6", lw=0.8, zorder=0)
        axes[1].annotate(f"{rec['name']}\nF = ({f[0]:.4g}, {f[1]:.4g}) N", (zb, 0.0), fontsize=7,
                         xytext=(3, 5), textcoords="offset points")
    axes[0].set_ylabel("deflection (um)")
    axes[1].set_ylabel("shear force (N)")
    axes[2].set_ylabel("bending moment (N m)")
    axes[2].set_xlabel("axial position z (m)")
    g = r.gravity
    axes[0].set_title(f"{title}: g = ({g[0]:g}, {g[1]:g}, {g[2]:g}) m/s^2")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    return FinishFigure(fig, path)


def PlotUcs(ucsResult, path=None, title="undamped critical speed map"):
    """Critical speeds (rpm) against bearing stiffness (N/m), log-log, with the bearings' K(speed)."""
    plt = Pyplot()
    u = ucsResult
    fig, ax = plt.subplots(figsize=(8, 6))
    for m in range(u.frequencies.shape[1]):
        ax.loglog(u.stiffnesses, u.frequencies[:, m] * _RPM, "-", lw=1.5, label=f"mode {m + 1}")
    styles = {"kxx": "--", "kyy": ":"}
    for c in u.bearingCurves:
        k = np.asarray(c["stiffness"])
        s = np.asarray(c["speeds"]) * _RPM
        ok = (k > 0) & (s > 0)
        if ok.sum() >= 2:
            ax.loglog(k[ok], s[ok], styles.get(c["coefficient"], "--"), color="k", lw=1.0,
                      label=f"{c['name']} {c['coefficient']}")
    if u.intersections:
        ax.plot([i["stiffness"] for i in u.intersections], [i["speed"] * _RPM for i in u.intersections],
                "ro", ms=5, label="intersections")
    ax.set_xlabel("bearing stiffness (N/m)")
    ax.set_ylabel("critical speed (rpm)")
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    return FinishFigure(fig, path)


def PlotBodeApi684(unbalanceResult, node, api684Result, path=None):
    """Bode plot of one station with the API 684 evaluation drawn on it.

    Each peak gets its critical speed, half-power band, amplification factor and separation
    margin (actual / required, verdict); the operating range is shaded.
    """
    fig = PlotBode(unbalanceResult, node)
    a1, a2 = fig.axes[:2]
    r = api684Result
    for ax in (a1, a2):
        ax.axvspan(r.minimumOperatingSpeed * _RPM, r.maximumContinuousSpeed * _RPM, color="tab:green",
                   alpha=0.12, zorder=0)
    a1.text(r.minimumOperatingSpeed * _RPM, a1.get_ylim()[0], " operating range", fontsize=7,
            va="bottom", color="tab:green")
    for p in r.peaks:
        nc = p["criticalSpeed"] * _RPM
        a1.axvline(nc, color="tab:red", lw=0.8)
        n1, n2 = p["halfPowerSpeeds"]
        if n1 is not None and n2 is not None:
            a1.axvspan(n1 * _RPM, n2 * _RPM, color="tab:red", alpha=0.12)
        af = p["amplificationFactor"]
        req = p["requiredMargin"]
        text = (f"Nc = {nc:.0f} rpm\nAF = {'n/a' if af is None else f'{af:.2f}'}\n"
                f"SM = {p['separationMargin']:.1f} %"
                + ("" if req is None else f" (req. {req:.1f} %)") + f"\n{p['verdict'].upper()}")
        a1.annotate(text, (nc, p["peakAmplitude"] * 1e6), fontsize=7, xytext=(4, -4),
                    textcoords="offset points", va="top",
                    color="tab:red" if p["verdict"] == "fail" else "0.2")
    a1.set_title(f"unbalance response, node {node}: API 684 "
                 f"({'pass' if r.passed else 'FAIL'}; amplitude: {r.amplitudeKind})")
    return FinishFigure(fig, path)


def PlotLevelOne(levelOneResult, path=None, title="API 617 level I stability"):
    """Log decrement of the first forward mode against cross-coupling Q, with Q0 and QA marked."""
    plt = Pyplot()
    r = levelOneResult
    fig, ax = plt.subplots(figsize=(8, 5))
    ax.plot(r.crossCouplings / 1e3, r.logDecrements, "o-", ms=3, label="first forward mode")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.axhline(0.1, color="tab:orange", lw=0.8, ls="--", label="log dec 0.1 (API 617)")
    if r.q0 is not None:
        ax.plot([r.q0 / 1e3], [0.0], "rx", ms=10, mew=2, label=f"Q0 = {r.q0 / 1e3:.4g} kN/m")
    if r.qA is not None:
        ax.axvline(r.qA / 1e3, color="tab:purple", lw=1.0,
                   label=f"QA = {r.qA / 1e3:.4g} kN/m, log dec {r.logDecAtQA:.3f}")
        if r.ratio is not None:
            ax.text(0.98, 0.95, f"Q0/QA = {r.ratio:.2f}\n"
                    f"{'level II required' if r.levelTwoRequired else 'level I passed'}",
                    transform=ax.transAxes, ha="right", va="top", fontsize=9)
    ax.set_xlabel("cross-coupled stiffness Q (kN/m)")
    ax.set_ylabel("log decrement (-)")
    ax.set_title(f"{title} at {r.speed * _RPM:.0f} rpm, stations {r.stations}")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    return FinishFigure(fig, path)


def PlotCampbellLogDec(campbellResult, path=None, harmonics=(1,), title="Campbell diagram"):
    """Campbell diagram coloured by log decrement; unstable points circled and labelled UNSTABLE.

    The colour scale is diverging around 0 (red: negative damping). Forward / backward / mixed
    whirl: up / down / round markers.
    """
    from .analysis.campbell import CampbellResult
    if not isinstance(campbellResult, CampbellResult):
        raise InputError(f"PlotCampbellLogDec: campbellResult = {type(campbellResult).__name__}: "
                         f"must be a CampbellResult")
    plt = Pyplot()
    cr = campbellResult
    x = cr.speeds * _RPM
    f = cr.dampedFrequencies / _TWO_PI
    ld = cr.logDecrements
    fin = ld[np.isfinite(ld)]
    # colour range: the lightly damped modes matter; heavily damped ones saturate (log dec > 2)
    top = float(np.clip(np.percentile(fin, 75), 0.2, 2.0)) if fin.size else 1.0
    low = float(np.clip(fin.min(), -1.0, -0.05)) if fin.size else -0.05
    from matplotlib.colors import TwoSlopeNorm
    norm = TwoSlopeNorm(vmin=low, vcenter=0.0, vmax=top)
    cmap = plt.get_cmap("RdYlGn")
    fig, ax = plt.subplots(figsize=(8, 5.5))
    markers = {"forward": "^", "backward": "v", "mixed": "o"}
    for j in range(f.shape[1]):
        ax.plot(x, f[:, j], color="0.7", lw=0.8, zorder=1)
        for kind, mk in markers.items():
            sel = np.array([cr.whirl[i][j] == kind for i in range(cr.nSpeeds)])
            if sel.any():
                ax.scatter(x[sel], f[sel, j], c=ld[sel, j], cmap=cmap, norm=norm, marker=mk, s=24,
                           zorder=2, edgecolors="none")
    bad = np.isfinite(ld) & (ld < 0.0)
    if bad.any():
        i, j = np.nonzero(bad)
        ax.scatter(x[i], f[i, j], s=90, facecolors="none", edgecolors="red", lw=1.5, zorder=3,
                   label="UNSTABLE (log dec < 0)")
        k = int(np.argmin(np.where(bad, ld, np.inf).ravel()))
        ki, kj = np.unravel_index(k, ld.shape)
        ax.annotate("UNSTABLE", (x[ki], f[ki, kj]), color="red", fontsize=9, fontweight="bold",
                    xytext=(-70, 10), textcoords="offset points")
    for h in harmonics:
        ax.plot(x, h * cr.speeds / _TWO_PI, color="k", lw=1.0, label=f"{h:g}X")
    fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, extend="both",
                 label="log decrement (-)")
    ax.set_xlabel("speed (rpm)")
    ax.set_ylabel("damped natural frequency (Hz)")
    ax.set_ylim(0.0, 1.05 * float(np.nanmax(f)) if np.isfinite(f).any() else 1.0)
    ax.set_title(title + " (colour: log decrement)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    return FinishFigure(fig, path)
