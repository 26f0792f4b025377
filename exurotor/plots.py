"""Matplotlib figures of the analyses: Campbell diagram, mode shape, Bode, polar, orbit, time history.

Every function returns the Figure; with ``path`` it also writes a PNG (atomically) and closes the
figure, so that long studies do not accumulate open figures. The Agg backend is used unless
another one is already active, so the functions work without a display. Units on the axes:
speeds in rpm, frequencies in Hz, displacements in micrometres (0-peak).
"""

import io
import math

import numpy as np

from .checks import CheckPositive
from .errors import InputError

__all__ = ["PlotCampbell", "PlotModeShape", "PlotBode", "PlotPolar", "PlotOrbit",
           "PlotTimeHistory", "Pyplot", "SaveFigure", "SaveFigureInto"]

_TWO_PI = 2.0 * math.pi
_MARKERS = {"forward": ("^", "-"), "backward": ("v", "--"), "mixed": ("o", ":")}


def Pyplot():
    """matplotlib.pyplot, switched to the Agg backend when there is no display (headless runs)."""
    import os
    import sys
    import matplotlib
    # headless without a chosen backend: Agg (a running GUI session keeps its own backend)
    if ("matplotlib.pyplot" not in sys.modules and not os.environ.get("MPLBACKEND")
            and not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY")):
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def SaveFigure(fig, path, dpi=110):
    """Write ``fig`` as PNG to ``path`` atomically and close it; returns ``path``."""
    from .io import WriteBytesAtomic
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    WriteBytesAtomic(path, buf.getvalue())
    Pyplot().close(fig)
    return path


def SaveFigureInto(fig, folder, name, dpi=110):
    """Save ``fig`` as ``folder/name`` (PNG, atomic), close it and return ``name`` (for figure lists)."""
    from pathlib import Path
    SaveFigure(fig, Path(folder) / name, dpi=dpi)
    return name


def _Finish(fig, path):
    if path is not None:
        SaveFigure(fig, path)
    return fig


def PlotCampbell(campbellResult, path=None, harmonics=(1,), units="rpm", criticalSpeeds=None,
                 title="Campbell diagram"):
    """Campbell diagram: damped natural frequencies (Hz) against speed.

    Forward / backward / mixed whirl are drawn with up / down / round markers and solid / dashed /
    dotted lines; the marker colour is the damping ratio (colour bar). The lines
    ``h * speed`` of ``harmonics`` are drawn and their crossings (critical speeds) marked.

    Args:
        campbellResult: :class:`exurotor.analysis.campbell.CampbellResult`.
        path: PNG file to write, or None.
        harmonics: excitation orders to draw (e.g. (1,) or (0.5, 1, 2)).
        units: "rpm" or "rad/s" on the speed axis.
        criticalSpeeds: list from :func:`~exurotor.analysis.criticalspeeds.CriticalSpeeds` for the first
            harmonic; computed from the result if None.
        title: figure title.

    Example:
        >>> import numpy as np
        >>> from exurotor.analysis.campbell import CampbellResult
        >>> s = np.array([0.0, 100.0]); e = np.array([[10j], [10j]])
        >>> cr = CampbellResult(s, e, abs(e), e.imag, 0*s[:, None], 0*s[:, None], [["mixed"]] * 2)
        >>> fig = PlotCampbell(cr)
    """
    from .analysis.campbell import CampbellResult
    from .analysis.criticalspeeds import CriticalSpeeds
    if not isinstance(campbellResult, CampbellResult):
        raise InputError(f"PlotCampbell: campbellResult = {type(campbellResult).__name__}: "
                         f"must be a CampbellResult")
    if units not in ("rpm", "rad/s"):
        raise InputError(f"PlotCampbell: units = {units!r}: must be one of ['rad/s', 'rpm']")
    harmonics = [CheckPositive(f"harmonics[{i}]", h, where="PlotCampbell") for i, h in enumerate(harmonics)]
    plt = Pyplot()
    cr = campbellResult
    scale = 60.0 / _TWO_PI if units == "rpm" else 1.0
    x = cr.speeds * scale
    fHz = cr.dampedFrequencies / _TWO_PI
    zeta = cr.dampingRatios
    fig, ax = plt.subplots(figsize=(8, 5.5))
    finite = zeta[np.isfinite(zeta)]
    vmin, vmax = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
    if vmax <= vmin:
        vmax = vmin + 1e-6
    norm = plt.Normalize(vmin, vmax)
    cmap = plt.get_cmap("viridis")
    sc = None
    for j in range(fHz.shape[1]):
        labels = [cr.whirl[i][j] for i in range(cr.nSpeeds)]
        ax.plot(x, fHz[:, j], color="0.6", lw=0.8, zorder=1,
                ls=_MARKERS.get(max(set(labels), key=labels.count), ("o", "-"))[1])
        for kind, (marker, _) in _MARKERS.items():
            sel = np.array([lab == kind for lab in labels])
            if np.any(sel):
                sc = ax.scatter(x[sel], fHz[sel, j], c=zeta[sel, j], cmap=cmap, norm=norm,
                                marker=marker, s=22, zorder=2, edgecolors="none")
    xmax = float(np.nanmax(x)) if x.size else 1.0
    ymax = float(np.nanmax(fHz)) if np.isfinite(fHz).any() else 1.0
    for h in harmonics:
        ax.plot(x, h * cr.speeds / _TWO_PI, color="k", lw=1.0,
                label=f"{h:g}X", zorder=0)
    if criticalSpeeds is None:
        criticalSpeeds = CriticalSpeeds(cr, harmonic=float(harmonics[0])) if harmonics else []
    if criticalSpeeds:
        ax.plot([c.speed * scale for c in criticalSpeeds],
                [c.frequencyHz for c in criticalSpeeds], "rx", ms=9, mew=2,
                label="critical speeds", zorder=3)
    for kind, (marker, ls) in _MARKERS.items():
        ax.plot([], [], marker=marker, ls=ls, color="0.3", label=kind)
    if sc is not None:
        fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, label="damping ratio (-)")
    ax.set_xlim(float(np.nanmin(x)) if x.size else 0.0, xmax)
    ax.set_ylim(0.0, 1.05 * ymax)
    ax.set_xlabel(f"speed ({units})")
    ax.set_ylabel("damped natural frequency (Hz)")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    return _Finish(fig, path)


def PlotModeShape(rotor, modalResult, modeIndex, path=None):
    """Mode shape along the rotor: x and y parts (real, imaginary) and the whirl orbit size.

    Args:
        rotor: the model; ``rotor.nodePositions`` (m) gives the axial stations if present,
            else the station index is used.
        modalResult: :class:`exurotor.analysis.modalanalysis.ModalResult`.
        modeIndex: mode number in ``modalResult``.
        path: PNG file or None.
    """
    plt = Pyplot()
    if not 0 <= int(modeIndex) < modalResult.nModes:
        raise InputError(f"PlotModeShape: modeIndex = {modeIndex!r}: allowed range "
                         f"[0, {modalResult.nModes - 1}]")
    ld = np.asarray(rotor.lateralDofs, dtype=int).reshape(-1, 2)
    phi = modalResult.modeShapes[:, int(modeIndex)]
    z = np.asarray(getattr(rotor, "nodePositions", np.arange(len(ld))), dtype=float)
    if z.shape != (len(ld),):
        z = np.arange(len(ld), dtype=float)
    X, Y = phi[ld[:, 0]], phi[ld[:, 1]]
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(z, X.real, "-o", ms=3, label="Re x")
    ax.plot(z, Y.real, "-s", ms=3, label="Re y")
    ax.plot(z, X.imag, "--", label="Im x")
    ax.plot(z, Y.imag, "--", label="Im y")
    major = 0.5 * (np.abs(X + 1j * Y) + np.abs(X - 1j * Y))
    ax.fill_between(z, -major, major, color="0.85", zorder=0, label="orbit major semi-axis")
    f = modalResult.dampedFrequenciesHz[int(modeIndex)]
    ax.set_title(f"mode {int(modeIndex)}: {f:.2f} Hz, zeta = "
                 f"{modalResult.dampingRatios[int(modeIndex)]:.4f}, {modalResult.whirl[int(modeIndex)]}"
                 f" at {modalResult.speedRpm:.0f} rpm")
    ax.set_xlabel("axial position z (m)" if hasattr(rotor, "nodePositions") else "station")
    ax.set_ylabel("normalised displacement (-)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return _Finish(fig, path)


def PlotBode(unbalanceResult, node, path=None):
    """Amplitude (um, 0-peak) and phase (deg) of x and y at one station against speed (rpm)."""
    plt = Pyplot()
    r = unbalanceResult
    x = r.speedsRpm
    fig, (a1, a2) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    a1.semilogy(x, r.AmplitudeX(node) * 1e6, label="x")
    a1.semilogy(x, r.AmplitudeY(node) * 1e6, "--", label="y")
    a1.set_ylabel("amplitude (um, 0-pk)")
    a1.grid(True, which="both", alpha=0.3)
    a1.legend()
    a2.plot(x, r.PhaseX(node), label="x")
    a2.plot(x, r.PhaseY(node), "--", label="y")
    a2.set_ylabel("phase (deg)")
    a2.set_ylim(-185, 185)
    a2.set_yticks([-180, -90, 0, 90, 180])
    a2.set_xlabel("speed (rpm)")
    a2.grid(True, alpha=0.3)
    a1.set_title(f"unbalance response, node {node}")
    return _Finish(fig, path)


def PlotPolar(unbalanceResult, node, path=None):
    """Polar (Nyquist) plot of X and Y (um) at one station over the speed grid."""
    plt = Pyplot()
    r = unbalanceResult
    fig = plt.figure(figsize=(6, 6))
    ax = fig.add_subplot(projection="polar")
    for data, lab in ((r.ResponseX(node), "x"), (r.ResponseY(node), "y")):
        ax.plot(np.angle(data), np.abs(data) * 1e6, ".-", ms=3, label=lab)
    ax.set_title(f"polar plot, node {node} (um, 0-pk)")
    ax.legend(loc="lower right")
    return _Finish(fig, path)


def PlotOrbit(x, y, path=None, title="orbit"):
    """Orbit y(x) in um with equal axes; the start point is marked."""
    plt = Pyplot()
    x = np.asarray(x, dtype=float) * 1e6
    y = np.asarray(y, dtype=float) * 1e6
    if x.shape != y.shape or x.size == 0:
        raise InputError(f"PlotOrbit: x has shape {x.shape}, y has shape {y.shape}: must be equal "
                         f"and non-empty")
    fig, ax = plt.subplots(figsize=(5.5, 5.5))
    ax.plot(x, y, "-")
    ax.plot(x[:1], y[:1], "ko", ms=5, label="t = 0")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (um)")
    ax.set_ylabel("y (um)")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return _Finish(fig, path)


def PlotTimeHistory(t, signals, path=None, ylabel="", title="time history"):
    """Several signals against time; ``signals`` maps label -> array of len(t)."""
    plt = Pyplot()
    t = np.asarray(t, dtype=float)
    if not isinstance(signals, dict) or not signals:
        raise InputError("PlotTimeHistory: signals must be a non-empty dict label -> array")
    fig, ax = plt.subplots(figsize=(8, 4))
    for lab, v in signals.items():
        v = np.asarray(v, dtype=float)
        if v.shape != t.shape:
            raise InputError(f"PlotTimeHistory: signals[{lab!r}] has shape {v.shape}: must be "
                             f"{t.shape} (the shape of t)")
        ax.plot(t, v, label=str(lab))
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return _Finish(fig, path)
