"""Machine components as Exudyn connectors on a rotor station (FE station or rigid-body point).

Every lateral component, a :class:`~exurotor.laws.base.LateralLaw` (MRF damper, cubic rubber
support, squeeze-film damper, linear bearing with full K and C) or a
:class:`~exurotor.model.components.LinearBearing` (constant or speed-tabulated), becomes one
``ObjectConnectorCartesianSpringDamper`` between the support side (marker 0: ground, a pedestal,
any user body or position marker) and the station (marker 1). The connector's displacement is the
station's motion relative to the support; the law's force acts on the station and its opposite on
the support. Its axial stiffness is zero, so the support point may sit at any axial position.

Forms of the force (:func:`CreateStationConnector`):

* built in (C++, no user function): constant, diagonal linear coefficients;
* constant cross-coupled linear coefficients: an ``ObjectGenericODE2`` with the constant 2x2 K and
  C over the station's node and the support's node (all C++, no user function; measured 0.8 us
  per step against 5.6 us for a Python and 1.3 us for a symbolic user function);
  ``userFunction=True`` keeps the user-function connector;
* ``symbolic=True``: the law recorded as an ``exudyn.symbolic`` user function (C++; a control
  input through a named symbolic variable set in the pre-step, the spin speed frozen or a named
  variable);
* otherwise a Python user function calling ``law.Force`` with plain floats (tabulated bearings
  and laws that cannot be recorded).

The gas bearing with frequency-dependent K(w), D(w) (:func:`CreateGasBearingConnector`) is linear:
an ``ObjectGenericODE2`` of its own, over the station (and support) coordinates and a
``NodeGenericODE2`` with its internal rational-fit states, all matrices constant in C++.

Pedestals (:func:`CreateSupport`): a ``NodePoint2D`` with a ``MassPoint2D`` on a connector to ground.
"""

from dataclasses import dataclass
from typing import Any

import numpy as np

import exudyn as exu
from exudyn.itemInterface import (MarkerBodyPosition, MarkerNodePosition, NodeGenericODE2, NodePoint2D,
                                  ObjectConnectorCartesianSpringDamper, ObjectGenericODE2, ObjectGround,
                                  ObjectMassPoint2D)

from ..errors import InputError
from ..laws.base import LateralLaw
from ..laws.linear import LinearBearingLaw
from .controls import ControlSymbol
from .speedbearings import TabulatedBearingLaw
from .stations import StationItems

__all__ = ["SupportItems", "CreateStationConnector", "CreateSupport", "CreateGasBearingConnector",
           "GasBearingMatrices", "GroundMarker", "SupportMarker", "LawOf", "HousingItems", "CreateHousingBody"]

_GROUND_KEY = "exurotor.ground"


@dataclass
class SupportItems:
    """Items of a pedestal made by :func:`CreateSupport`.

    Attributes:
        name: the support's name.
        node: its NodePoint2D (x, y).
        body: its MassPoint2D.
        markerPosition: MarkerNodePosition of the pedestal (support side of its bearings).
        connector: the CartesianSpringDamper pedestal -> ground.
    """
    name: str
    node: Any
    body: Any
    markerPosition: Any
    connector: Any


def _Ground(mbs):
    ground = mbs.variables.get(_GROUND_KEY)
    if ground is None:
        ground = mbs.AddObject(ObjectGround(name="exurotor:ground", referencePosition=[0.0, 0.0, 0.0]))
        mbs.variables[_GROUND_KEY] = ground
    return ground


def GroundMarker(mbs, position=(0.0, 0.0, 0.0)):
    """A MarkerBodyPosition on a ground object (one ground object per mbs, made on first use)."""
    return mbs.AddMarker(MarkerBodyPosition(bodyNumber=_Ground(mbs), localPosition=[float(p) for p in position]))


def LawOf(component, speed=0.0):
    """The LateralLaw of a component: a law itself, or a LinearBearing / Support (constant
    coefficients at ``speed`` as a LinearBearingLaw, a speed table as a TabulatedBearingLaw)."""
    if isinstance(component, LateralLaw):
        return component
    from ..model.components import LinearBearing, Support
    if isinstance(component, LinearBearing):
        if component.isSpeedDependent:
            return TabulatedBearingLaw(component)
        return LinearBearingLaw.FromBearing(component, speed)
    if isinstance(component, Support):
        K, C = component.Coefficients()
        return LinearBearingLaw(kxx=K[0, 0], kxy=K[0, 1], kyx=K[1, 0], kyy=K[1, 1],
                                cxx=C[0, 0], cxy=C[0, 1], cyx=C[1, 0], cyy=C[1, 1])
    raise InputError(f"LawOf: component = {component!r}: must be a LateralLaw, LinearBearing or Support")


def _StationMarker(mbs, station, where):
    """Position marker of the station side."""
    if isinstance(station, StationItems):
        return station.markerPosition
    if isinstance(station, exu.MarkerIndex):
        return station
    raise InputError(f"{where}: station = {station!r}: must be StationItems (FlexibleRotorItems.Station(node)) "
                     "or a position MarkerIndex")


def SupportMarker(mbs, support, localPosition=None, where="SupportMarker"):
    """Position marker of the support side of a connector.

    Args:
        mbs: the MainSystem.
        support: None (ground), SupportItems, HousingItems, a position MarkerIndex, a body
            ObjectIndex or a NodeIndex with a position.
        localPosition: point on ground or on the body (m); default the origin.
        where: function name for error messages.
    """
    if support is None:
        return GroundMarker(mbs, localPosition or (0.0, 0.0, 0.0))
    if isinstance(support, (SupportItems, HousingItems)):
        return support.markerPosition
    if isinstance(support, exu.MarkerIndex):
        return support
    if isinstance(support, exu.ObjectIndex):
        return mbs.AddMarker(MarkerBodyPosition(bodyNumber=support,
                                                localPosition=list(localPosition or (0.0, 0.0, 0.0))))
    if isinstance(support, exu.NodeIndex):
        return mbs.AddMarker(MarkerNodePosition(nodeNumber=support))
    raise InputError(f"{where}: support = {support!r}: must be None (ground), SupportItems, HousingItems, a "
                     "position MarkerIndex, a body ObjectIndex or a NodeIndex")


def _Visualization(show):
    return {"show": bool(show), "drawSize": -1.0, "color": [-1.0, -1.0, -1.0, -1.0]}


def _IsDiagonalLinear(law):
    return (type(law) is LinearBearingLaw and law.kxy == law.kyx == law.cxy == law.cyx == 0.0)


def _PositionNode(mbs, side):
    """The node of a station side or support side whose first two coordinates are its lateral
    displacement (x, y) from a laterally centred reference (StationItems, a MarkerNodePosition, a
    NodeIndex), or None."""
    if isinstance(side, StationItems):
        return side.positionNode
    if isinstance(side, (SupportItems, HousingItems)):
        node = side.node
    elif isinstance(side, exu.NodeIndex):
        node = side
    elif isinstance(side, exu.MarkerIndex):
        marker = mbs.GetMarker(side)
        if marker.get("markerType") != "NodePosition":
            return None
        node = exu.NodeIndex(int(marker["nodeNumber"]))
    else:
        return None
    ref = np.atleast_1d(np.asarray(mbs.GetNode(node)["referenceCoordinates"], dtype=float))
    return node if ref.size >= 2 and ref[0] == 0.0 and ref[1] == 0.0 else None


def _LinearNodes(mbs, station, support, localPosition):
    """[station node] or [station node, support node] of the constant-matrix form of a linear law,
    or None where the sides are not nodes with lateral coordinates (a body point, an offset on ground)."""
    stationNode = _PositionNode(mbs, station)
    if stationNode is None:
        return None
    if support is None:
        offset = localPosition is not None and any(float(p) != 0.0 for p in list(localPosition)[:2])
        return None if offset else [stationNode]
    supportNode = _PositionNode(mbs, support)
    return None if supportNode is None else [stationNode, supportNode]


def _LinearConnector(mbs, nodes, law, name):
    """A constant linear law as an ObjectGenericODE2 over the station (and support) node: force on
    the station -K x_rel - C v_rel, its opposite on the support; K, C in C++ (no user function)."""
    from .linearmodel import Container, ZeroJacobianUF
    K2, C2 = law.Linearization()
    pad = _PaddedNodes(mbs, nodes)
    n = pad["size"]
    T = np.zeros((2, n))
    sel = pad["select"]
    T[:, sel[:2]] = np.eye(2)
    if len(nodes) > 1:
        T[:, sel[2:4]] = -np.eye(2)
    return mbs.AddObject(ObjectGenericODE2(
        name=name, nodeNumbers=list(nodes), massMatrix=Container(np.zeros((n, n)), True),
        stiffnessMatrix=Container(T.T @ K2 @ T, True), dampingMatrix=Container(T.T @ C2 @ T, True),
        forceVector=[0.0] * n, jacobianUserFunction=ZeroJacobianUF(n, True),
        visualization={"show": False, "color": [-1.0, -1.0, -1.0, -1.0], "triangleMesh": [], "showNodes": False,
                       "graphicsDataUserFunction": 0}))


def CreateStationConnector(mbs, station, component, support=None, localPosition=None, speed=0.0,
                           symbolic=False, controlName="u", name="connector", show=False, userFunction=False):
    """Connect a rotor station to ground or to a support with a lateral machine component.

    Args:
        mbs: the MainSystem.
        station: :class:`~exurotor.builders.stations.StationItems` (``items.Station(node)``) or any
            position MarkerIndex (e.g. a MarkerBodyPosition at a bearing point of a rigid rotor).
        component: a LateralLaw (MRFDamper, CubicSupport, SqueezeFilmDamper, LinearBearingLaw, ...)
            or a LinearBearing (constant, or speed-tabulated: Python form only).
        support: None (ground), SupportItems (pedestal), HousingItems, a position MarkerIndex, a body
            ObjectIndex (marker at ``localPosition``) or a NodeIndex with a position.
        localPosition: point of the support body (or of ground) in its frame (m); default origin.
        speed: spin speed (rad/s) seen by speed-dependent laws: a float (frozen), a callable
            ``speed(mbs, t) -> float`` (Python form), or a named symbolic variable (symbolic form).
        symbolic: record the law as an exudyn.symbolic user function (law.symbolic must be True).
        controlName: the control input (``AddControlInput``) read by laws with ``usesControl``.
        name: item name.
        show: Exudyn's visualisation switch of the connector.
        userFunction: True: a user-function connector (symbolic or Python, see ``symbolic``) also
            for constant linear coefficients, which otherwise need no user function (e.g. to
            compare the forms).

    Constant linear coefficients (a constant LinearBearing or a LinearBearingLaw) are all-C++: a
    built-in CartesianSpringDamper when they are diagonal, else (cross-coupling) an
    ObjectGenericODE2 with the constant 2x2 K and C over the station's node and the support's
    node (ground, a pedestal, a housing, a NodePosition marker or a node), whatever ``symbolic``
    says; against a body point or an offset point on ground the user function form is used.

    Returns:
        ObjectIndex of the CartesianSpringDamper (or of the ObjectGenericODE2 of cross-coupled
        constant coefficients).

    Example:
        >>> import exudyn as exu
        >>> from exudyn.itemInterface import MarkerNodePosition, NodePoint2D
        >>> from exurotor.laws.mrf import MRFDamper
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> n = mbs.AddNode(NodePoint2D())
        >>> c = CreateStationConnector(mbs, mbs.AddMarker(MarkerNodePosition(nodeNumber=n)),
        ...                            MRFDamper(maxCurrent=2.0, coefficientSlope=500.0), symbolic=True)
        >>> mbs.GetObject(c)["objectType"]
        'ConnectorCartesianSpringDamper'
    """
    w = "CreateStationConnector"
    law = LawOf(component, speed if isinstance(speed, (int, float)) else 0.0)
    m1 = _StationMarker(mbs, station, w)
    if type(law) is LinearBearingLaw and not userFunction and not _IsDiagonalLinear(law):
        nodes = _LinearNodes(mbs, station, support, localPosition)
        if nodes is not None:
            return _LinearConnector(mbs, nodes, law, name)
    m0 = SupportMarker(mbs, support, localPosition, w)
    if _IsDiagonalLinear(law) and not userFunction:
        return mbs.AddObject(ObjectConnectorCartesianSpringDamper(
            name=name, markerNumbers=[m0, m1], stiffness=[law.kxx, law.kyy, 0.0],
            damping=[law.cxx, law.cyy, 0.0], visualization=_Visualization(show)))
    con = mbs.AddObject(ObjectConnectorCartesianSpringDamper(
        name=name, markerNumbers=[m0, m1], stiffness=[0.0] * 3, damping=[0.0] * 3,
        visualization=_Visualization(show)))
    if symbolic:
        if not getattr(law, "symbolic", False):
            raise InputError(f"{w}: component {type(law).__name__} cannot be recorded symbolically; use symbolic=False")
        if callable(speed):
            raise InputError(f"{w}: speed is a Python callable; the symbolic form takes a float or a named "
                             "symbolic variable")
        from .symbolic import SymbolicLateralForceUF
        uCtl = ControlSymbol(mbs, controlName) if law.usesControl else 0.0
        uf = SymbolicLateralForceUF(mbs, law, con, speed=speed, control=uCtl)
    else:
        uf = _PythonLateralForceUF(mbs, law, speed, controlName)
    mbs.SetObjectParameter(con, "springForceUserFunction", uf)
    return con


def _PythonLateralForceUF(mbs, law, speed, controlName):
    """Python springForceUserFunction of a LateralLaw (plain floats; force on marker 1 = law force)."""
    variables = mbs.variables
    usesControl = law.usesControl
    speedFunction = speed if callable(speed) else None
    frozen = 0.0 if speedFunction is not None else float(speed)
    force = law.Force

    def UFlateralForce(mbs, t, itemNumber, displacement, velocity, stiffness, damping, offset):
        s = speedFunction(mbs, t) if speedFunction is not None else frozen
        u = variables.get(controlName, 0.0) if usesControl else 0.0
        fx, fy = force(displacement[0], displacement[1], velocity[0], velocity[1], speed=s, u=u)
        return [-fx, -fy, 0.0]
    return UFlateralForce


def CreateSupport(mbs, support, symbolic=False, name=None, initialDisplacement=(0.0, 0.0),
                  initialVelocity=(0.0, 0.0)):
    """A pedestal: NodePoint2D + MassPoint2D on a connector (its stiffness and damping) to ground.

    Args:
        mbs: the MainSystem.
        support: a :class:`~exurotor.model.components.Support`.
        symbolic: cross-coupled support coefficients as a symbolic (else Python) user function.
        name: item name prefix (default the support's name).
        initialDisplacement, initialVelocity: initial (x, y) (m) and (x', y') (m/s) of the pedestal.

    Returns:
        SupportItems.
    """
    from ..model.components import Support
    if not isinstance(support, Support):
        raise InputError(f"CreateSupport: support = {support!r}: must be a Support")
    nm = support.name if name is None else str(name)
    node = mbs.AddNode(NodePoint2D(name=f"{nm}:node", referenceCoordinates=[0.0, 0.0],
                                   initialCoordinates=[float(v) for v in initialDisplacement],
                                   initialVelocities=[float(v) for v in initialVelocity]))
    body = mbs.AddObject(ObjectMassPoint2D(name=f"{nm}:mass", nodeNumber=node, mass=support.mass,
                                           visualization={"show": False, "graphicsData": []}))
    marker = mbs.AddMarker(MarkerNodePosition(name=f"{nm}:position", nodeNumber=node))
    con = CreateStationConnector(mbs, marker, support, symbolic=symbolic, name=f"{nm}:ground")
    return SupportItems(name=support.name, node=node, body=body, markerPosition=marker, connector=con)


@dataclass
class HousingItems:
    """Items of a rigid bearing housing made by :func:`CreateHousingBody`.

    Attributes:
        body: the ObjectRigidBody (pass it as ``support`` to CreateStationConnector / bearingSupports).
        node: its NodeRigidBodyRxyz.
        markerPosition: MarkerBodyPosition at the body's centre of mass.
        connector: the RigidBodySpringDamper ground -> body.
    """
    body: Any
    node: Any
    markerPosition: Any
    connector: Any


def CreateHousingBody(mbs, support, position=(0.0, 0.0, 0.0), inertia=None, axialStiffness=None,
                      rotationalStiffness=None, initialDisplacement=(0.0, 0.0), initialVelocity=(0.0, 0.0),
                      name="housing"):
    """A rigid bearing housing: a rigid body on a 6-DOF spring-damper to ground.

    Its lateral stiffness and damping (and mass) are those of a :class:`~exurotor.model.components.Support`;
    the axial and rotational springs hold the other directions (they are uncoupled from the lateral
    motion when the bearings act at the centre of mass, as a support of the matrix path assumes).

    Args:
        mbs: the MainSystem.
        support: a Support (mass, kxx ... cyy).
        position: centre of mass (m), e.g. (0, 0, z of the bearing station).
        inertia: principal inertias (Jx, Jy, Jz) (kg m^2); default those of a 0.1 m cube of that mass.
        axialStiffness: N/m; default the mean of kxx and kyy.
        rotationalStiffness: N m/rad about x, y, z; default axial stiffness * (0.1 m)^2.
        initialDisplacement, initialVelocity: lateral (x, y) of the centre of mass (m, m/s).
        name: item name prefix.

    Returns:
        HousingItems.
    """
    from exudyn.rigidBodyUtilities import RigidBodyInertia
    from ..model.components import Support
    w = "CreateHousingBody"
    if not isinstance(support, Support):
        raise InputError(f"{w}: support = {support!r}: must be a Support")
    m = support.mass
    J = [m * 0.1 ** 2 / 6.0] * 3 if inertia is None else [float(v) for v in inertia]
    K, C = support.Coefficients()
    kz = 0.5 * (K[0, 0] + K[1, 1]) if axialStiffness is None else float(axialStiffness)
    kr = kz * 0.1 ** 2 if rotationalStiffness is None else float(rotationalStiffness)
    S = np.zeros((6, 6))
    D = np.zeros((6, 6))
    S[:2, :2], D[:2, :2] = K, C
    S[2, 2] = kz
    S[3, 3] = S[4, 4] = S[5, 5] = kr
    D[2, 2] = 2 * 0.02 * np.sqrt(kz * m)
    D[3, 3] = D[4, 4] = D[5, 5] = 2 * 0.02 * np.sqrt(kr * min(J))
    pos = [float(p) for p in position]
    d = mbs.CreateRigidBody(name=name, referencePosition=pos, inertia=RigidBodyInertia(m, np.diag(J)),
                            nodeType=exu.NodeType.RotationRxyz, initialVelocity=[float(initialVelocity[0]),
                                                                                 float(initialVelocity[1]), 0.0],
                            returnDict=True, show=False)
    body, node = d["bodyNumber"], d["nodeNumber"]
    mbs.SetNodeParameter(node, "initialCoordinates", [float(initialDisplacement[0]), float(initialDisplacement[1]),
                                                      0.0, 0.0, 0.0, 0.0])
    con = mbs.CreateRigidBodySpringDamper(name=f"{name}:springs", itemNumbers=[_Ground(mbs), body],
                                          localPosition0=pos, stiffness=S, damping=D, show=False)
    marker = mbs.AddMarker(MarkerBodyPosition(name=f"{name}:position", bodyNumber=body, localPosition=[0.0] * 3))
    return HousingItems(body=body, node=node, markerPosition=marker, connector=con)


def CreateGasBearingConnector(mbs, station, bearing, support=None, speed=0.0, name="gasBearing"):
    """A frequency-dependent gas bearing (rational fit) as an ObjectGenericODE2 of its own.

    The film force on the station is ``-Z(s) x_rel`` with ``Z(s) = k0 + sum_m k_m s/(s + a_m)``
    (:class:`~exurotor.machines.gasbearingelement.FrequencyDependentBearing`), realised with the
    fit's second-order blocks: the internal states w_m live in a NodeGenericODE2 of the connector;
    x_rel is the station displacement relative to the support. All matrices are constant (C++).

    Args:
        mbs: the MainSystem.
        station: StationItems (its NodePoint2D carries x, y).
        bearing: a FrequencyDependentBearing.
        support: None (ground), SupportItems, HousingItems, or a NodeIndex whose first two
            coordinates are the support's x, y at the bearing (NodePoint2D, NodePoint, the
            reference point of a rigid body node).
        speed: spin speed (rad/s) of the fit (the fit's speed interpolation is evaluated once).
        name: item name prefix.

    Returns:
        (object, internalNode): the ObjectGenericODE2 and the NodeGenericODE2 of the fit states.
    """
    w = "CreateGasBearingConnector"
    if not isinstance(station, StationItems):
        raise InputError(f"{w}: station = {station!r}: must be StationItems (FlexibleRotorItems.Station(node))")
    if not callable(getattr(bearing, "Blocks", None)):
        raise InputError(f"{w}: bearing = {bearing!r}: must be a FrequencyDependentBearing")
    nodes = _GasBearingNodes(station, support, w)
    M, K, D = GasBearingMatrices(mbs, station, bearing, support, speed)
    nW = 2 * bearing.nPoles
    internal = mbs.AddNode(NodeGenericODE2(name=f"{name}:states", referenceCoordinates=[0.0] * nW,
                                           initialCoordinates=[0.0] * nW, initialCoordinates_t=[0.0] * nW,
                                           numberOfODE2Coordinates=nW))
    obj = mbs.AddObject(ObjectGenericODE2(
        name=name, nodeNumbers=nodes + [internal], massMatrix=M, stiffnessMatrix=K,
        dampingMatrix=D, forceVector=[0.0] * M.shape[0],
        visualization={"show": False, "color": [-1.0, -1.0, -1.0, -1.0], "triangleMesh": [], "showNodes": False,
                       "graphicsDataUserFunction": 0}))
    return obj, internal


def _GasBearingNodes(station, support, where):
    nodes = [station.positionNode]
    if support is not None:
        sNode = support.node if isinstance(support, (SupportItems, HousingItems)) else support
        if not isinstance(sNode, exu.NodeIndex):
            raise InputError(f"{where}: support = {support!r}: must be None, SupportItems, HousingItems or a NodeIndex")
        nodes.append(sNode)
    return nodes


def GasBearingMatrices(mbs, station, bearing, support, speed):
    """(M, K, D) (dense) of the gas-bearing connector over [station, support, states] coordinates.

    With x_rel = T q (T = [I, -I] for a support, I for ground) and the fit's blocks
    (RationalFit.SecondOrderBlocks): K = [[T' Kxx T, T' Kxw], [0, 0]], D = [[0, 0], [Dwx T, Dww]],
    M = blockdiag(0, Mww).
    """
    b = bearing.Blocks(speed)
    nodes = _GasBearingNodes(station, support, "GasBearingMatrices")
    T = np.hstack([np.eye(2)] + ([-np.eye(2)] if support is not None else []))
    pad = _PaddedNodes(mbs, nodes)
    nC = pad["size"]
    Ts = np.zeros((2, nC))
    Ts[:, pad["select"]] = T
    nW = b["Mww"].shape[0]
    n = nC + nW
    M = np.zeros((n, n))
    K = np.zeros((n, n))
    D = np.zeros((n, n))
    iw = slice(nC, n)
    M[iw, iw] = b["Mww"]
    K[:nC, :nC] = Ts.T @ b["Kxx"] @ Ts
    if nW:
        K[:nC, iw] = Ts.T @ b["Kxw"]
        D[iw, iw] = b["Dww"]
        D[iw, :nC] = b["Dwx"] @ Ts
    return M, K, D


def _PaddedNodes(mbs, nodes):
    """The nodes' coordinates in order: size and the indices of each node's first two coordinates."""
    select = []
    offset = 0
    for nd in nodes:
        nc = len(mbs.GetNode(nd)["referenceCoordinates"])
        select += [offset, offset + 1]
        offset += nc
    return {"nodes": list(nodes), "size": offset, "select": select}
