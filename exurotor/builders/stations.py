"""Stations of an FE rotor: shaft nodes that ordinary Exudyn connectors can attach to.

A station is a shaft node whose lateral coordinates (x, y) live in a ``NodePoint2D`` and whose
slopes (thetaX, thetaY) live in a 2-coordinate ``NodeGenericODE2``; the rotor's
``ObjectGenericODE2`` takes both, in that order, so its coordinates keep the model's order
(docs/conventions.md) and its matrices are unchanged. Because the ``NodePoint2D`` has a position,
a station offers

* ``markerX``, ``markerY``: ``MarkerNodeCoordinate`` of x and y (for coordinate connectors,
  ``LoadCoordinate``, ``CoordinateConstraint``),
* ``markerCoordinates``: one ``MarkerNodeCoordinates`` of (x, y) (for coordinate-vector items),
* ``markerPosition``: ``MarkerNodePosition`` (for position-based items: ``CartesianSpringDamper``,
  ``SpringDamper``, ``LoadForceVector``, sensors). The station position is its lateral
  displacement (x, y, 0): the station lies in the plane z = 0 whatever its axial position
  ``axialPosition``. Attach a body point at any axial position with a connector that acts
  laterally (``CartesianSpringDamper`` with zero axial stiffness, which is what the exurotor
  connectors use); do not use joints that constrain the axial direction on a station.

Nodes that are not stations keep one 4-coordinate ``NodeGenericODE2``.
"""

from dataclasses import dataclass
from typing import Any

from exudyn.itemInterface import (MarkerNodeCoordinate, MarkerNodeCoordinates, MarkerNodePosition,
                                  NodeGenericODE2, NodePoint2D)

from ..checks import CheckInteger
from ..errors import InputError

__all__ = ["StationItems", "StationNodes", "AddStationNodes"]


@dataclass
class StationItems:
    """Exudyn items of one rotor station (see module docstring).

    Attributes:
        node: FE node index.
        axialPosition: z of the node (m), or None if the model gives no node positions.
        positionNode: the NodePoint2D of (x, y).
        slopeNode: the 2-coordinate NodeGenericODE2 of (thetaX, thetaY); None for a station of a
            reduced rotor whose slopes are not kept (``CreateFlexibleRotor(reducedSlopes='discs')``).
        markerX, markerY: MarkerNodeCoordinate of x and y.
        markerCoordinates: MarkerNodeCoordinates of (x, y).
        markerPosition: MarkerNodePosition of the station.
    """
    node: int
    axialPosition: Any
    positionNode: Any
    slopeNode: Any
    markerX: Any = None
    markerY: Any = None
    markerCoordinates: Any = None
    markerPosition: Any = None


def StationNodes(rotorModel, stations, extraNodes, nNodes, where):
    """Sorted FE nodes that become stations.

    Args:
        rotorModel: the model (its discs, point masses, bearings and unbalances carry nodes).
        stations: None (the nodes that carry anything plus ``extraNodes``), an iterable of nodes
            (added to those), or 'all'.
        extraNodes: nodes that need a station anyway (sensor and station-law nodes).
        nNodes: number of FE nodes.
        where: function name for error messages.
    """
    if isinstance(stations, str):
        if stations != "all":
            raise InputError(f"{where}: stations = {stations!r}: must be None, 'all' or a list of nodes")
        return list(range(nNodes))
    chosen = {int(n) for n in extraNodes}
    for attr in ("discs", "pointMasses", "bearings", "unbalances"):
        for c in getattr(rotorModel, attr, []):
            node = getattr(c, "node", None)
            if node is not None:
                chosen.add(int(node))
    for i, n in enumerate(stations or ()):
        chosen.add(CheckInteger(f"stations[{i}]", n, low=0, high=nNodes - 1, where=where))
    return sorted(chosen)


def AddStationNodes(mbs, name, node, q0, v0, axialPosition):
    """Create the nodes and the markers of one station; q0, v0: the node's 4 initial values, or 2
    (x, y) for a station without its slopes (then no slope node)."""
    pos = mbs.AddNode(NodePoint2D(name=f"{name}:station{node}", referenceCoordinates=[0.0, 0.0],
                                  initialCoordinates=[float(q0[0]), float(q0[1])],
                                  initialVelocities=[float(v0[0]), float(v0[1])]))
    slope = None
    if len(q0) == 4:
        slope = mbs.AddNode(NodeGenericODE2(name=f"{name}:slope{node}", referenceCoordinates=[0.0, 0.0],
                                            initialCoordinates=[float(q0[2]), float(q0[3])],
                                            initialCoordinates_t=[float(v0[2]), float(v0[3])],
                                            numberOfODE2Coordinates=2))
    st = StationItems(node=int(node), axialPosition=axialPosition, positionNode=pos, slopeNode=slope)
    st.markerX = mbs.AddMarker(MarkerNodeCoordinate(name=f"{name}:station{node}.x", nodeNumber=pos, coordinate=0))
    st.markerY = mbs.AddMarker(MarkerNodeCoordinate(name=f"{name}:station{node}.y", nodeNumber=pos, coordinate=1))
    st.markerCoordinates = mbs.AddMarker(MarkerNodeCoordinates(name=f"{name}:station{node}.xy", nodeNumber=pos))
    st.markerPosition = mbs.AddMarker(MarkerNodePosition(name=f"{name}:station{node}.position", nodeNumber=pos))
    return st
