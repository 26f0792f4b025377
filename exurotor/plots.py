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

import numpy as np

from .checks import CheckPositive
from .errors import InputError
from .units import TWO_PI

__all__ = ["PlotCampbell", "PlotModeShape", "PlotBode", "PlotPolar", "PlotOrbit",
           "PlotTimeHistory", "Pyplot", "SaveFigure", "SaveFigureInto", "FinishFigure", "RotorStudyFigures",
           "FIGURE_SUFFIXES", "UNITS", "CheckUnits", "SplitFilmStates", "FILM_STATE_DAMPING_RATIO", "BRANCH_MAC"]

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
        return 60.0 / TWO_PI, "rpm", 1.0 / TWO_PI, "Hz"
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
                [c.frequencyHz * TWO_PI * fScale for c in criticalSpeeds], "rx", ms=9, mew=2,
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


def _HasUnbalance(system, speed):
    try:
        F = np.asarray(system.UnbalanceForce(speed))
    except (AttributeError, TypeError):
        return False
    return bool(np.any(F != 0))


class _ReferenceUnbalance:
    """A rotor with a reference unbalance U (kg m) at one station instead of its own (if any):
    force ``U speed^2 (cos, sin)(speed t)`` on the station's x and y (forward, phase 0)."""

    def __init__(self, system, station, magnitude):
        self._system = system
        self._dofs = np.asarray(system.lateralDofs, dtype=int).reshape(-1, 2)[int(station)]
        self._magnitude = float(magnitude)

    def __getattr__(self, name):
        return getattr(self._system, name)

    def UnbalanceForce(self, speed):
        F = np.zeros(self._system.ndof, dtype=complex)
        F[self._dofs[0]] = self._magnitude * speed ** 2
        F[self._dofs[1]] = -1j * self._magnitude * speed ** 2
        return F


#: damping ratio from which a Campbell branch of a rotor with frequency-dependent bearings is taken as a
#: pole of the bearings' extra (rational-fit) coordinates, a "film state", not a vibration mode: the
#: limit of the gas-bearing rig study's Campbell figure (its film states have damping ratios of
#: 0.5-1, its rotor modes below 0.3)
FILM_STATE_DAMPING_RATIO = 0.5


def _Columns(cr, columns):
    """CampbellResult of ``columns`` [(column of cr, boolean mask of the speeds kept)]; empty cells are NaN."""
    from .analysis.campbell import CampbellResult
    nS = cr.speeds.size

    def Pick(A):
        out = np.full((nS, len(columns)) + A.shape[2:], np.nan, dtype=A.dtype) if A.ndim == 2 else \
            np.full((nS, A.shape[1], len(columns)), np.nan, dtype=A.dtype)
        for c, (j, m) in enumerate(columns):
            if A.ndim == 2:
                out[m, c] = A[m, j]
            else:
                out[m, :, c] = A[m, :, j]
        return out
    whirl = [[cr.whirl[i][j] if m[i] else "" for j, m in columns] for i in range(nS)]
    return CampbellResult(cr.speeds, Pick(cr.eigenvalues), Pick(cr.naturalFrequencies), Pick(cr.dampedFrequencies),
                          Pick(cr.dampingRatios), Pick(cr.logDecrements), whirl,
                          None if cr.modeShapes is None else Pick(cr.modeShapes),
                          None if cr.trackingMac is None else Pick(cr.trackingMac), cr.method, dict(cr.info))


#: tracking MAC below which a Campbell column changes branch (a mode that entered the lowest ones
#: took the column of one that left them; the same branch from one speed to the next has MAC near 1)
BRANCH_MAC = 0.1


def _Branches(cr):
    """[(column, boolean mask of speeds)]: each column cut where it changes branch."""
    z = cr.dampingRatios
    mac = cr.trackingMac
    out = []
    for j in range(cr.nModes):
        mask = None
        for k in range(cr.speeds.size):
            if not np.isfinite(z[k, j]):
                mask = None
                continue
            if mask is None or (mac is not None and k > 0 and not mac[k, j] >= BRANCH_MAC):
                mask = np.zeros(cr.speeds.size, dtype=bool)
                out.append((j, mask))
            mask[k] = True
    return out


def SplitFilmStates(cr, maxDampingRatio=FILM_STATE_DAMPING_RATIO, nModes=None):
    """Split a Campbell result into vibration modes and the poles of extra coordinates.

    Each column is first cut into branches where its tracking MAC drops below
    :data:`BRANCH_MAC` (a mode entering the lowest ones at some speed takes the column of one that
    left them). A branch whose median damping ratio is at or above ``maxDampingRatio`` is a film
    state (the rational-fit coordinates of a frequency-dependent bearing); of the other branches,
    the cells at or above the limit are film states too, the rest vibration modes. Each branch is
    a column of its own (empty where it does not exist); both parts are ordered by their lowest
    damped frequency.

    Args:
        cr: a CampbellResult.
        maxDampingRatio: the limit (-), default :data:`FILM_STATE_DAMPING_RATIO`.
        nModes: keep at most this many vibration-mode columns (default all).

    Returns:
        (modes, filmStates): two CampbellResults.

    Example:
        >>> from exurotor.analysis.campbell import CampbellResult
        >>> from exurotor.analysis.modalanalysis import ModalQuantities
        >>> lam = np.array([[-5 + 100j, -80 + 60j, -10 + 300j], [-5 + 99j, -70 + 70j, -10 + 290j],
        ...                 [-5 + 98j, -70 + 70j, -90 + 20j]])
        >>> cr = CampbellResult(np.array([0.0, 50.0, 100.0]), lam, *ModalQuantities(lam), [["forward"] * 3] * 3)
        >>> modes, film = SplitFilmStates(cr)   # the third column holds a film state at 100 rad/s
        >>> modes.dampedFrequencies.tolist()
        [[100.0, 300.0], [99.0, 290.0], [98.0, nan]]
        >>> film.dampedFrequencies.tolist()
        [[nan, 60.0], [nan, 70.0], [20.0, 70.0]]
    """
    z = cr.dampingRatios
    with np.errstate(invalid="ignore"):
        high = np.nan_to_num(z, nan=-1.0) >= maxDampingRatio
    modes, film = [], []
    for j, m in _Branches(cr):
        if np.median(z[m, j]) >= maxDampingRatio:
            film.append((j, m))
            continue
        if (m & ~high[:, j]).any():
            modes.append((j, m & ~high[:, j]))
        if (m & high[:, j]).any():
            film.append((j, m & high[:, j]))

    def Lowest(col):
        j, m = col
        return float(np.min(cr.dampedFrequencies[m, j]))
    modes.sort(key=Lowest)
    film.sort(key=Lowest)
    return _Columns(cr, modes[:nModes] if nModes is not None else modes), _Columns(cr, film)


def RotorStudyFigures(folder, system, speeds, probes, nModes=6, prefix="rotor", label="", units="rpm",
                      nShapes=2, modeSpeed=None, maxDampingRatio=None, referenceUnbalance=None):
    """The standard figures of a rotor study, written into ``folder``; returns ``[(file, caption)]``.

    * Campbell diagram with the 1X line and the critical speeds, coloured by log decrement, the
      frequency axis focused on the region the 1X line crosses;
    * Bode plot (amplitude, unwrapped phase) and polar plot of the unbalance response at the probes
      (on a grid four times finer than ``speeds``, at least 200 points);
    * the orbit at each probe at the speed of the largest response (one revolution of the steady
      state, starting at t = 0, the phase reference of the unbalance);
    * the shapes of the ``nShapes`` lowest modes at ``modeSpeed``.

    The unbalance figures use the system's own unbalance; for a system without one give
    ``referenceUnbalance``, else they are left out.

    Args:
        folder: where the PNG files go (created).
        system: a LinearRotorSystem (RotorModel, RigidRotorModel, ...).
        speeds: speed grid (rad/s).
        probes: stations (rows of ``system.lateralDofs``) for Bode, polar and orbit.
        nModes: modes in the Campbell diagram.
        prefix: start of the file names (``<prefix>_campbell.png``, ...).
        label: name of the configuration in the captions (e.g. "MRF damper off").
        units: "rpm" or "rad/s" on the speed axes.
        nShapes: number of mode shapes drawn.
        modeSpeed: speed (rad/s) of the mode shapes (default: the top of the grid).
        maxDampingRatio: leave out branches whose median damping ratio exceeds this (e.g. 0.3:
            the poles of a frequency-dependent bearing's extra coordinates are not vibration modes).
        referenceUnbalance: (station, magnitude in kg m) of a reference unbalance for the response
            figures of a system that has none (the captions say so).
    """
    from pathlib import Path
    from .analysis.campbell import Campbell
    from .analysis.criticalspeeds import CriticalSpeeds
    from .analysis.modalanalysis import ModalAnalysis
    from .analysis.response import UnbalanceResponse
    CheckUnits(units, where="RotorStudyFigures")
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    speeds = np.asarray(speeds, dtype=float)
    probes = _Nodes(probes)
    sScale, sLabel, _, _ = _SpeedScale(units)
    tag = f" ({label})" if label else ""
    out = []
    method = "dense" if system.ndof <= 200 else "reduced"
    extra = 0 if maxDampingRatio is None else 3 * nModes
    cr = Campbell(system, speeds, nModes=nModes + extra, method=method)
    if maxDampingRatio is not None:
        cr = SplitFilmStates(cr, float(maxDampingRatio), nModes)[0]
    crit = CriticalSpeeds(cr)
    name = f"{prefix}_campbell.png"
    PlotCampbell(cr, path=folder / name, units=units, criticalSpeeds=crit, damping="logdec",
                 title=f"Campbell diagram{tag}")
    where = ", ".join(f"{c.speed * sScale:.0f} {sLabel} ({c.whirl})" for c in crit[:4]) or "none in the range"
    out.append((name, f"Campbell diagram{tag}: damped natural frequencies of the {nModes} lowest modes against "
                      f"speed, colour = log decrement, markers = whirl direction, with the 1X line; 1X critical "
                      f"speeds: {where}."))
    excited = system
    if not _HasUnbalance(system, float(speeds[-1]) or 1.0) and referenceUnbalance is not None:
        excited = _ReferenceUnbalance(system, *referenceUnbalance)
        tag = f" ({label + ', ' if label else ''}reference unbalance {referenceUnbalance[1]:g} kg m at station " \
              f"{int(referenceUnbalance[0])})"
    if _HasUnbalance(excited, float(speeds[-1]) or 1.0):
        # a fine grid for the response (cheap: one banded solve per speed); none at rest
        fine = np.linspace(float(speeds.min()), float(speeds.max()), max(4 * speeds.size, 200))
        ur = UnbalanceResponse(excited, fine[fine > 0], nodes=probes)
        where = ", ".join(map(str, probes))
        name = f"{prefix}_bode.png"
        PlotBode(ur, probes, path=folder / name, units=units)
        out.append((name, f"Unbalance response{tag} at station{'s' if len(probes) > 1 else ''} {where}: "
                          f"amplitude (um, 0-peak) and unwrapped phase (deg) of x and y against speed."))
        name = f"{prefix}_polar.png"
        PlotPolar(ur, probes, path=folder / name)
        out.append((name, f"Polar plot of the unbalance response{tag} at station{'s' if len(probes) > 1 else ''} "
                          f"{where} (um, 0-peak) over the speed range."))
        for p in probes:
            amp = np.maximum(ur.AmplitudeX(p), ur.AmplitudeY(p))
            k = int(np.argmax(amp))
            x, y = ur.Orbit(p, k, 121)
            name = f"{prefix}_orbit_{p}.png"
            PlotOrbit(x, y, path=folder / name, startTime=0.0,
                      title=f"orbit at station {p}, {ur.speeds[k] * sScale:.0f} {sLabel}{tag}")
            out.append((name, f"Steady-state orbit{tag} at station {p} over one revolution at "
                              f"{ur.speeds[k] * sScale:.0f} {sLabel} (the speed of its largest response); the dot "
                              f"is t = 0 s, the phase reference of the unbalance."))
    tag = f" ({label})" if label else ""
    s0 = float(speeds[-1]) if modeSpeed is None else float(modeSpeed)
    modal = ModalAnalysis(system, s0, nModes=nShapes + extra)
    shown = [j for j in range(modal.nModes)
             if maxDampingRatio is None or modal.dampingRatios[j] < maxDampingRatio][:nShapes]
    for n, j in enumerate(shown):
        name = f"{prefix}_mode_{n + 1}.png"
        PlotModeShape(system, modal, j, path=folder / name)
        out.append((name, f"Mode {n + 1}{tag} at {s0 * sScale:.0f} {sLabel}: {modal.dampedFrequenciesHz[j]:.2f} Hz, "
                          f"damping ratio {modal.dampingRatios[j]:.4f}, log decrement "
                          f"{modal.logDecrements[j]:.4f}, {modal.whirl[j]} whirl."))
    return out
