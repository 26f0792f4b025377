"""The reduced (Craig–Bampton) form of an FE rotor for ``CreateFlexibleRotor(reducedModes=...)``.

The rotor object then holds a :class:`~exurotor.model.reduction.ReducedRotorModel`: its
coordinates are the station nodes' [x, y, thetaX, thetaY] (the stations, with their nodes and
markers, as in the full model), then the model's extra coordinates and the N modal coordinates
(both in the rotor's extra node). Everything else of the builder (spin coordinate, unbalance,
Sommerfeld coupling, station laws, connectors) works on these coordinates unchanged, since the
reduced matrices and the unbalance are the congruent projections of the full ones.

``reducedModes='auto'`` (the default of CreateFlexibleRotor) reduces a model of at least
:data:`AUTO_MIN_COORDINATES` coordinates at a constant prescribed speed, with N by
:func:`~exurotor.model.reduction.AutoModeCount`: the fewest fixed-interface modes whose highest one
reaches AUTO_CUTOFF_FACTOR (15) x the frequency of interest max(spin frequency, ``bandwidth``,
AUTO_MIN_FREQUENCY = 100 Hz). Smaller models, a spin speed that varies in time (its range is not
known when the rotor is built) and models without FE nodes keep the full model.
"""

from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.linalg as sla

from ..checks import CheckInteger
from ..errors import InputError
from ..model.reduction import AUTO_MIN_FREQUENCY, AutoModeCount, ReducedRotorModel
from ..units import TWO_PI
from .linearmodel import NodeLayout
from .stations import StationNodes

__all__ = ["ReducedRotor", "AutoReducedRotor", "NodeLateralDofs", "ReductionReport", "SlopeNodes",
           "AUTO_MIN_COORDINATES", "REDUCED_SLOPES"]

#: ``reducedSlopes`` choices: every station keeps its slopes, or only the disc stations and the
#: nodes asked for in ``stations`` (the others take lateral forces only)
REDUCED_SLOPES = ("all", "discs")

#: the automatic reduction applies from this many model coordinates on. Measured at equal accuracy
#: (benchmarks/bench_reduced_crossover.py, docs/benchmarks.md) the reduced rotor is faster from
#: about 8 elements (36 coordinates) on; the default threshold sits above the 17-element models
#: (72-78 coordinates), whose results then stay those of the full FE model, and below the
#: 34-element shaft (140 coordinates), where the reduced rotor was 1.8-2.9x faster
AUTO_MIN_COORDINATES = 100
#: fixed-interface modes computed first by the automatic rule (doubled until the cut-off is reached)
_AUTO_FIRST_COUNT = 16


@dataclass
class ReductionReport:
    """What the reduced rotor keeps (``FlexibleRotorItems.reduction``).

    Attributes:
        nModes: N fixed-interface modes.
        cutoffFrequency: the highest retained fixed-interface frequency (Hz).
        firstNeglectedFrequency: the first dropped fixed-interface frequency (Hz; inf if none).
        frequencyOfInterest: the frequency the automatic rule covered (Hz); None for a given N.
        errorEstimate: :class:`~exurotor.model.reduction.ReductionErrorEstimate` of the four lowest
            undamped non-rotating modes (relative eigenvalue bound and estimate).
        highestFrequency: the highest undamped non-rotating natural frequency of the reduced model
            (Hz), the stations' interface modes: it bounds the step of explicit solvers (RK44:
            h < 2.8 / (2 pi highestFrequency) without damping).
    """
    nModes: int
    cutoffFrequency: float
    firstNeglectedFrequency: float
    frequencyOfInterest: Any
    errorEstimate: Any
    highestFrequency: float = float("nan")

    @classmethod
    def Of(cls, reduced, frequencyOfInterest=None):
        """The report of a ReducedRotorModel."""
        S = reduced.Matrices(0.0)
        K, M = S.K.toarray(), S.M.toarray()
        n = K.shape[0]
        top = sla.eigh(0.5 * (K + K.T), 0.5 * (M + M.T), eigvals_only=True, subset_by_index=[n - 1, n - 1])
        return cls(nModes=reduced.nModes, cutoffFrequency=reduced.cutoffFrequency,
                   firstNeglectedFrequency=reduced.firstNeglectedFrequency,
                   frequencyOfInterest=frequencyOfInterest,
                   errorEstimate=reduced.ErrorEstimate(min(4, reduced.ndof)),
                   highestFrequency=float(np.sqrt(max(top[0], 0.0))) / TWO_PI)


def _Checked(rotorModel, fullModel, stations, needStations, nModes, varSpeed, where):
    """(station nodes, number of interior coordinates) of ``rotorModel``, checked for a reduction."""
    blocks, nNodes = NodeLayout(rotorModel)
    if blocks is None:
        raise InputError(f"{where}: reducedModes = {nModes!r}: needs an FE rotor model (nNodes, NodeDofs); "
                         f"this model is a {type(rotorModel).__name__}")
    if varSpeed and getattr(rotorModel, "isSpeedDependent", False):
        raise InputError(f"{where}: reducedModes = {nModes!r}: a speed-dependent bearing in the rotor matrices "
                         "with a spin speed that varies in time is not supported; use bearingForm='connector'")
    nodes = StationNodes(fullModel, stations, needStations, nNodes, where)
    return nodes, 4 * (nNodes - len(nodes))


def SlopeNodes(fullModel, stations, slopes):
    """The station nodes whose slopes stay physical for ``reducedSlopes`` = ``slopes``: None (all)
    for 'all'; for 'discs' the disc nodes and the nodes listed in ``stations``."""
    if slopes == "all" or isinstance(stations, str):
        return None
    return {int(d.node) for d in getattr(fullModel, "discs", [])} | {int(k) for k in (stations or ())}


def ReducedRotor(rotorModel, fullModel, stations, needStations, nModes, varSpeed, where, slopes="all"):
    """The ReducedRotorModel of ``rotorModel`` whose physical nodes are the rotor's stations.

    Args:
        rotorModel: the model the rotor object would hold (the FE model, or its view without the
            connector bearings and supports).
        fullModel: the user's model (its discs, bearings, unbalances carry station nodes).
        stations: the ``stations`` argument of CreateFlexibleRotor (None, nodes or 'all').
        needStations: nodes that need a station (sensors, laws, connector bearings).
        nModes: number N of fixed-interface modes.
        varSpeed: True if the spin speed changes in time.
        where: function name for error messages.
        slopes: ``reducedSlopes`` ('all' or 'discs', :func:`SlopeNodes`).
    """
    CheckInteger("reducedModes", nModes, low=0, where=where)
    nodes, nInterior = _Checked(rotorModel, fullModel, stations, needStations, nModes, varSpeed, where)
    slopeNodes = _Slopes(fullModel, stations, slopes, nodes)
    if slopeNodes is not None:
        nInterior += 2 * (len(nodes) - len(slopeNodes))
    if nModes > nInterior:
        raise InputError(f"{where}: reducedModes = {nModes}: allowed range [0, {nInterior}] (the interior "
                         "coordinates: those of the nodes that are not stations and the slopes not kept)")
    return ReducedRotorModel(rotorModel, nodes, nModes, slopeNodes)


def _Slopes(fullModel, stations, slopes, nodes):
    chosen = SlopeNodes(fullModel, stations, slopes)
    return None if chosen is None else sorted(chosen & set(nodes))


def AutoReducedRotor(rotorModel, fullModel, stations, needStations, speed, varSpeed, bandwidth, where, slopes="all"):
    """``reducedModes='auto'``: (ReducedRotorModel, frequency of interest in Hz), or (None, None) where
    the full model stays (module docstring).

    Args:
        speed: the prescribed spin speed (rad/s).
        bandwidth: the highest frequency (Hz) of the laws or controllers acting on the rotor, or None.
        (the others as for :func:`ReducedRotor`)
    """
    if varSpeed or NodeLayout(rotorModel)[0] is None or rotorModel.ndof < AUTO_MIN_COORDINATES:
        return None, None
    f = max(abs(speed) / TWO_PI, AUTO_MIN_FREQUENCY, 0.0 if bandwidth is None else float(bandwidth))
    nodes, nInterior = _Checked(rotorModel, fullModel, stations, needStations, "auto", varSpeed, where)
    if nInterior == 0:
        return None, None
    slopeNodes = _Slopes(fullModel, stations, slopes, nodes)
    if slopeNodes is not None:
        nInterior += 2 * (len(nodes) - len(slopeNodes))
    count = min(_AUTO_FIRST_COUNT, nInterior)
    while True:
        probe = ReducedRotorModel(rotorModel, nodes, count, slopeNodes)
        n = AutoModeCount(np.r_[probe.basis.modeFrequencies, probe.basis.firstNeglectedFrequency] / TWO_PI, f)
        if n is not None and n <= count:
            return (probe if n == count else ReducedRotorModel(rotorModel, nodes, n, slopeNodes)), f
        if count >= nInterior or 2 * (probe.basis.nBoundary + count) >= rotorModel.ndof:
            return None, None   # the cut-off needs half the model's coordinates or more: no gain
        count = min(2 * count, nInterior)


def NodeLateralDofs(model):
    """(nNodes, 2) indices of (x, y) of each FE node among the model's coordinates; -1 for the nodes
    of a reduced model that are not stations. For other models ``model.lateralDofs``."""
    if not isinstance(model, ReducedRotorModel):
        return np.asarray(model.lateralDofs, dtype=int)
    out = -np.ones((model.nNodes, 2), dtype=int)
    for k in model.stationNodes:
        out[k] = model.NodeDofs(k)[:2]
    return out
