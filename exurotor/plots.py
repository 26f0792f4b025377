"""Matplotlib figures of the analyses: Campbell diagram, mode shape, Bode, polar, orbit, time history.

Every function returns the Figure; with ``path`` it also writes the file (atomically; the format
from the file name: .png, .pdf, .svg, .eps, .ps) and closes the figure, so that long studies do
not accumulate open figures. The Agg backend is used unless another one is already active, so the
functions work without a display. Units on the axes: ``units="rpm"`` (default) gives speeds in rpm
and frequencies in Hz, ``units="rad/s"`` both in rad/s; displacements in micrometres (0-peak).

:func:`RotorStudyFigures` draws the standard figures of a rotor study in one call: Campbell
diagram with the 1X line, Bode and polar plots at the probes, orbits and mode shapes.
"""

import io
import math

import numpy as np

from .checks import CheckPositive
from .errors import InputError

__all__ = ["PlotCampbell", "PlotModeShape", "PlotBode", "PlotPolar", "PlotOrbit",
           "PlotTimeHistory", "Pyplot", "SaveFigure", "SaveFigureInto", "FinishFigure", "RotorStudyFigures",
           "FIGURE_SUFFIXES", "UNITS", "CheckUnits"]

_TWO_PI = 2.0 * math.pi
#: file endings a figure can be written as (the format follows the ending)
FIGURE_SUFFIXES = (".png", ".pdf", ".svg", ".eps", ".ps")
#: unit conventions of plots, tables and JSON: "rpm" (speeds in rpm, frequencies in Hz) or
#: "rad/s" (speeds and frequencies in rad/s)
UNITS = ("rpm", "rad/s")


def CheckUnits(units, where=""):
    """Return ``units`` if it is one of :data:`UNITS`; else raise InputError."""
    from .checks import CheckChoice
    return CheckChoice("units", units, UNITS, where=where)


def _SpeedScale(units):
    """(speed factor from rad/s, speed label, frequency factor from rad/s, frequency label)."""
    if units == "rpm":
        return 60.0 / _TWO_PI, "rpm", 1.0 / _TWO_PI, "Hz"
    return 1.0, "rad/s", 1.0, "rad/s"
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
    """Write ``fig`` to ``path`` atomically and close it; returns ``path``.

    The format follows the file ending (one of :data:`FIGURE_SUFFIXES`, e.g. ``.pdf``).

    Raises:
        InputError: an ending that is not a figure format (checked before drawing).
    """
    from pathlib import Path
    from .io import WriteBytesAtomic
    suffix = Path(path).suffix.lower()
    if suffix not in FIGURE_SUFFIXES:
        Pyplot().close(fig)
        raise InputError(f"figure path {str(path)!r}: file type {suffix or '(none)'!r} is not "
                         f"supported; use one of {', '.join(FIGURE_SUFFIXES)}")
    buf = io.BytesIO()
    fig.savefig(buf, format=suffix[1:], dpi=dpi, bbox_inches="tight")
    WriteBytesAtomic(path, buf.getvalue())
    Pyplot().close(fig)
    return path


def SaveFigureInto(fig, folder, name, dpi=110):
    """Save ``fig`` as ``folder/name`` (atomic), close it and return ``name`` (for figure lists)."""
    from pathlib import Path
    SaveFigure(fig, Path(folder) / name, dpi=dpi)
    return name


def FinishFigure(fig, path):
    """Save ``fig`` to ``path`` (if given; format from the file ending) and return it."""
    if path is not None:
        SaveFigure(fig, path)
    return fig


def PlotCampbell(campbellResult, path=None, harmonics=(1,), units="rpm", criticalSpeeds=None,
                 title="Campbell diagram", damping="ratio", focus=True):
    """Campbell diagram: damped natural frequencies against speed.

    Forward / backward / mixed whirl are drawn with up / down / round markers and solid / dashed /
    dotted lines; the marker colour is the damping (colour bar: damping ratio, or log decrement
    with ``damping="logdec"``). The lines ``h * speed`` of ``harmonics`` are drawn and their
    crossings (critical speeds) marked.

    Args:
        campbellResult: :class:`exurotor.analysis.campbell.CampbellResult`.
        path: figure file to write (format from the ending), or None.
        harmonics: excitation orders to draw (e.g. (1,) or (0.5, 1, 2)).
        units: "rpm" (speed in rpm, frequency in Hz) or "rad/s" (both in rad/s).
        criticalSpeeds: list from :func:`~exurotor.analysis.criticalspeeds.CriticalSpeeds` for the first
            harmonic; computed from the result if None.
        title: figure title.
        damping: colour scale, "ratio" (damping ratio) or "logdec" (log decrement).
        focus: limit the frequency axis to the region the excitation lines cross (up to 1.2 times
            the highest line at the top speed, but always showing the lowest branch); False shows
            every branch.

    Example:
        >>> import numpy as np
        >>> from exurotor.analysis.campbell import CampbellResult
        >>> s = np.array([0.0, 100.0]); e = np.array([[10j], [10j]])
        >>> cr = CampbellResult(s, e, abs(e), e.imag, 0*s[:, None], 0*s[:, None], [["mixed"]] * 2)
        >>> fig = PlotCampbell(cr)
    """
    from .analysis.campbell import CampbellResult
    from .analysis.criticalspeeds import CriticalSpeeds
    from .checks import CheckChoice
    if not isinstance(campbellResult, CampbellResult):
        raise InputError(f"PlotCampbell: campbellResult = {type(campbellResult).__name__}: "
                         f"must be a CampbellResult")
    CheckUnits(units, where="PlotCampbell")
    CheckChoice("damping", damping, ("ratio", "logdec"), where="PlotCampbell")
    harmonics = [CheckPositive(f"harmonics[{i}]", h, where="PlotCampbell") for i, h in enumerate(harmonics)]
    plt = Pyplot()
    cr = campbellResult
    sScale, sLabel, fScale, fLabel = _SpeedScale(units)
    x = cr.speeds * sScale
    f = cr.dampedFrequencies * fScale
    colour = cr.dampingRatios if damping == "ratio" else cr.logDecrements
    fig, ax = plt.subplots(figsize=(8, 5.5))
    finite = colour[np.isfinite(colour)]
    vmin, vmax = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
    if vmax <= vmin:
        vmax = vmin + 1e-6
    norm = plt.Normalize(vmin, vmax)
    cmap = plt.get_cmap("viridis")
    sc = None
    for j in range(f.shape[1]):
        labels = [cr.whirl[i][j] for i in range(cr.nSpeeds)]
        ax.plot(x, f[:, j], color="0.6", lw=0.8, zorder=1,
                ls=_MARKERS.get(max(set(labels), key=labels.count), ("o", "-"))[1])
        for kind, (marker, _) in _MARKERS.items():
            sel = np.array([lab == kind for lab in labels])
            if np.any(sel):
                sc = ax.scatter(x[sel], f[sel, j], c=colour[sel, j], cmap=cmap, norm=norm,
                                marker=marker, s=22, zorder=2, edgecolors="none")
    xmax = float(np.nanmax(x)) if x.size else 1.0
    ymax = float(np.nanmax(f)) if np.isfinite(f).any() else 1.0
    for h in harmonics:
        ax.plot(x, h * cr.speeds * fScale, color="k", lw=1.0, label=f"{h:g}X", zorder=0)
    if criticalSpeeds is None:
        criticalSpeeds = CriticalSpeeds(cr, harmonic=float(harmonics[0])) if harmonics else []
    if criticalSpeeds:
        ax.plot([c.speed * sScale for c in criticalSpeeds],
                [c.frequencyHz * _TWO_PI * fScale for c in criticalSpeeds], "rx", ms=9, mew=2,
                label="critical speeds", zorder=3)
    for kind, (marker, ls) in _MARKERS.items():
        ax.plot([], [], marker=marker, ls=ls, color="0.3", label=kind)
    if sc is not None:
        fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax,
                     label="damping ratio (-)" if damping == "ratio" else "log decrement (-)")
    ax.set_xlim(float(np.nanmin(x)) if x.size else 0.0, xmax)
    ax.set_ylim(0.0, _FocusTop(f, max(harmonics) * float(np.nanmax(cr.speeds)) * fScale, ymax)
                if focus and harmonics and x.size else 1.05 * ymax)
    ax.set_xlabel(f"speed ({sLabel})")
    ax.set_ylabel(f"damped natural frequency ({fLabel})")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    return FinishFigure(fig, path)


def _FocusTop(f, lineTop, ymax):
    """Upper frequency limit: 1.2 x the highest excitation line, at least the lowest branch."""
    lowest = float(np.nanmin(f)) if np.isfinite(f).any() else lineTop
    top = max(1.2 * lineTop, 1.1 * lowest)
    return min(top, 1.05 * ymax) if ymax > 0 else top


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
    ax.set_title(f"mode {int(modeIndex)}: {f:.2f} Hz, damping ratio "
                 f"{modalResult.dampingRatios[int(modeIndex)]:.4f}, log decrement "
                 f"{modalResult.logDecrements[int(modeIndex)]:.4f}, {modalResult.whirl[int(modeIndex)]}"
                 f" whirl, at {modalResult.speedRpm:.0f} rpm")
    ax.set_xlabel("axial position z (m)" if hasattr(rotor, "nodePositions") else "station")
    ax.set_ylabel("normalised displacement (-)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return FinishFigure(fig, path)


def _Nodes(nodes):
    """A station index or a list of them -> list of int."""
    if isinstance(nodes, (list, tuple, np.ndarray)):
        out = [int(n) for n in nodes]
    else:
        out = [int(nodes)]
    if not out:
        raise InputError("nodes: give at least one station")
    return out


def PlotBode(unbalanceResult, node, path=None, units="rpm"):
    """Amplitude (um, 0-peak) and unwrapped phase (deg) of x and y against speed.

    Args:
        unbalanceResult: :class:`exurotor.analysis.response.UnbalanceResult`.
        node: a station, or a list of stations (all drawn in one figure).
        path: figure file or None.
        units: "rpm" or "rad/s" on the speed axis.

    The phase is ``arg X`` of ``x(t) = |X| cos(speed t + phase)``, unwrapped along the speed
    grid (so a resonance shows its full phase change instead of jumps at +-180 deg).
    """
    CheckUnits(units, where="PlotBode")
    nodes = _Nodes(node)
    plt = Pyplot()
    r = unbalanceResult
    sScale, sLabel, _, _ = _SpeedScale(units)
    x = r.speeds * sScale
    fig, (a1, a2) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    for n in nodes:
        tag = f"node {n} " if len(nodes) > 1 else ""
        a1.semilogy(x, r.AmplitudeX(n) * 1e6, label=f"{tag}x")
        a1.semilogy(x, r.AmplitudeY(n) * 1e6, "--", label=f"{tag}y")
        a2.plot(x, np.unwrap(r.PhaseX(n), period=360.0), label=f"{tag}x")
        a2.plot(x, np.unwrap(r.PhaseY(n), period=360.0), "--", label=f"{tag}y")
    a1.set_ylabel("amplitude (um, 0-pk)")
    a1.grid(True, which="both", alpha=0.3)
    a1.legend(fontsize=8)
    a2.set_ylabel("phase (deg, unwrapped)")
    a2.set_xlabel(f"speed ({sLabel})")
    a2.grid(True, alpha=0.3)
    a1.set_title(f"unbalance response, node{'s' if len(nodes) > 1 else ''} "
                 f"{', '.join(map(str, nodes))}")
    return FinishFigure(fig, path)


def PlotPolar(unbalanceResult, node, path=None):
    """Polar (Nyquist) plot of X and Y (um, 0-peak) at one or more stations over the speed grid;
    the lowest speed is marked with a dot."""
    nodes = _Nodes(node)
    plt = Pyplot()
    r = unbalanceResult
    fig = plt.figure(figsize=(6, 6))
    ax = fig.add_subplot(projection="polar")
    for n in nodes:
        tag = f"node {n} " if len(nodes) > 1 else ""
        for data, lab in ((r.ResponseX(n), "x"), (r.ResponseY(n), "y")):
            line, = ax.plot(np.angle(data), np.abs(data) * 1e6, ".-", ms=3, label=f"{tag}{lab}")
            ax.plot(np.angle(data[:1]), np.abs(data[:1]) * 1e6, "o", color=line.get_color(), ms=5)
    ax.set_title(f"polar plot, node{'s' if len(nodes) > 1 else ''} {', '.join(map(str, nodes))} "
                 f"(um, 0-pk; dot: lowest speed)")
    ax.legend(loc="lower right", fontsize=8)
    return FinishFigure(fig, path)


def PlotOrbit(x, y, path=None, title="orbit", startTime=None):
    """Orbit y(x) in um with equal axes; the start point is marked.

    Args:
        x, y: displacements (m), equal shapes.
        path: figure file or None.
        title: figure title.
        startTime: time (s) of the first point, for its label (``t = 0.8 s``); None labels it
            "start" (e.g. an orbit over one revolution of a steady state, which has no time).
    """
    plt = Pyplot()
    x = np.asarray(x, dtype=float) * 1e6
    y = np.asarray(y, dtype=float) * 1e6
    if x.shape != y.shape or x.size == 0:
        raise InputError(f"PlotOrbit: x has shape {x.shape}, y has shape {y.shape}: must be equal "
                         f"and non-empty")
    fig, ax = plt.subplots(figsize=(5.5, 5.5))
    ax.plot(x, y, "-")
    label = "start" if startTime is None else f"t = {float(startTime):.4g} s"
    ax.plot(x[:1], y[:1], "ko", ms=5, label=label)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (um)")
    ax.set_ylabel("y (um)")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return FinishFigure(fig, path)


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
    return FinishFigure(fig, path)
