"""The reduced (Craig–Bampton) form of an FE rotor for ``CreateFlexibleRotor(reducedModes=N)``.

The rotor object then holds a :class:`~exurotor.model.reduction.ReducedRotorModel`: its
coordinates are the station nodes' [x, y, thetaX, thetaY] (the stations, with their nodes and
markers, as in the full model), then the model's extra coordinates and the N modal coordinates
(both in the rotor's extra node). Everything else of the builder (spin coordinate, unbalance,
Sommerfeld coupling, station laws, connectors) works on these coordinates unchanged, since the
reduced matrices and the unbalance are the congruent projections of the full ones.
"""

import numpy as np

from ..checks import CheckInteger
from ..errors import InputError
from ..model.reduction import ReducedRotorModel
from .linearmodel import NodeLayout
from .stations import StationNodes

__all__ = ["ReducedRotor", "NodeLateralDofs"]


def ReducedRotor(rotorModel, fullModel, stations, needStations, nModes, varSpeed, where):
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
    """
    blocks, nNodes = NodeLayout(rotorModel)
    if blocks is None:
        raise InputError(f"{where}: reducedModes = {nModes!r}: needs an FE rotor model (nNodes, NodeDofs); "
                         f"this model is a {type(rotorModel).__name__}")
    nModes = CheckInteger("reducedModes", nModes, low=0, where=where)
    if varSpeed and getattr(rotorModel, "isSpeedDependent", False):
        raise InputError(f"{where}: reducedModes = {nModes}: a speed-dependent bearing in the rotor matrices "
                         "with a spin speed that varies in time is not supported; use bearingForm='connector'")
    nodes = StationNodes(fullModel, stations, needStations, nNodes, where)
    nInterior = 4 * (nNodes - len(nodes))
    if nModes > nInterior:
        raise InputError(f"{where}: reducedModes = {nModes}: allowed range [0, {nInterior}] (interior coordinates "
                         f"of the {nNodes - len(nodes)} nodes that are not stations)")
    return ReducedRotorModel(rotorModel, nodes, nModes)


def NodeLateralDofs(model):
    """(nNodes, 2) indices of (x, y) of each FE node among the model's coordinates; -1 for the nodes
    of a reduced model that are not stations. For other models ``model.lateralDofs``."""
    if not isinstance(model, ReducedRotorModel):
        return np.asarray(model.lateralDofs, dtype=int)
    out = -np.ones((model.nNodes, 2), dtype=int)
    for k in model.stationNodes:
        out[k] = model.NodeDofs(k)[:2]
    return out
