"""Graphics of exurotor rotors in Exudyn's renderer.

* FE rotor: a ``graphicsDataUserFunction`` of the rotor object draws the shaft as a tube through
  the deflected stations (lateral deflection times ``deflectionScale``; the tube follows the
  station displacements, element by element), the discs as cylinders at their nodes, and the
  bearings as blocks at their stations (on ground). A model without stations (the 4-coordinate
  rigid model) is drawn as one cylinder moved and tilted by its coordinates.
* Rigid rotor: body-fixed graphics: a cylinder of the body's mass and inertias (solid cylinder with
  m, Jp, Jd: r = sqrt(2 Jp/m), length sqrt(12 Jd/m - 3 r^2)) with a stripe that shows the spin,
  and blocks for the bearings on the rotor's ground object.

The builders call :func:`AddRotorGraphics` with their ``show``/``color`` arguments. The deflection
scale can be changed any time with :func:`SetDeflectionScale` (read at every redraw).
"""

import math

import numpy as np

import exudyn as exu

from ..checks import CheckPositive
from ..errors import InputError

__all__ = ["AddRotorGraphics", "SetDeflectionScale", "CheckGraphicsArguments", "ROTOR_COLOR", "DISC_COLOR",
           "BEARING_COLOR"]

ROTOR_COLOR = [0.55, 0.6, 0.7, 1.0]
DISC_COLOR = [0.2, 0.4, 0.8, 1.0]
BEARING_COLOR = [0.85, 0.45, 0.1, 1.0]
_STRIPE_COLOR = [0.9, 0.1, 0.1, 1.0]


def _Color(color, default, where):
    if color is None:
        return list(default)
    c = [float(v) for v in np.asarray(color, dtype=float).ravel()]
    if len(c) != 4 or not all(0.0 <= v <= 1.0 for v in c):
        raise InputError(f"{where}: color = {color!r}: must be 4 values [r, g, b, alpha] in [0, 1]")
    return c


def CheckGraphicsArguments(show, color, where):
    """Check a builder's ``show``/``color`` before it creates any item (InputError naming them)."""
    if not isinstance(show, (bool, int)):
        raise InputError(f"{where}: show = {show!r}: must be True or False")
    _Color(color, ROTOR_COLOR, where)


def SetDeflectionScale(items, deflectionScale):
    """Scale (-) of the drawn lateral deflection of an FE rotor (1: true size), > 0."""
    s = CheckPositive("deflectionScale", deflectionScale, where="SetDeflectionScale")
    items.state.setdefault("graphics", {})["deflectionScale"] = s


def AddRotorGraphics(mbs, items, show=True, color=None, deflectionScale=1.0, nTiles=16):
    """Attach graphics (module docstring) to the items of CreateFlexibleRotor / CreateRigidRotor.

    Args:
        mbs: the MainSystem.
        items: FlexibleRotorItems or RigidRotorItems.
        show: False hides the rotor (Exudyn's ``show``).
        color: [r, g, b, alpha] of the shaft/body (0..1); default ROTOR_COLOR.
        deflectionScale: drawn lateral deflection / true deflection (FE rotor), > 0.
        nTiles: facets around the circumference.

    Example:
        >>> import exudyn as exu
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.builders.rigid import CreateRigidRotor
        >>> b = [LinearBearing(axialPosition=z, kxx=1e6, kyy=1e6) for z in (-0.2, 0.2)]
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> items = CreateRigidRotor(mbs, RigidRotorModel(10.0, 0.05, 0.025, b))
        >>> len(mbs.GetObject(items.body)["VgraphicsData"]) > 0    # attached by default
        True
    """
    w = "AddRotorGraphics"
    c = _Color(color, ROTOR_COLOR, w)
    SetDeflectionScale(items, deflectionScale)
    g = items.state["graphics"]
    g.update(show=bool(show), color=c)
    if hasattr(items, "body"):
        _RigidGraphics(mbs, items, bool(show), c, int(nTiles))
    else:
        _FlexibleGraphics(mbs, items, bool(show), c, int(nTiles))


def _CylinderSize(mass, Jp, Jd, fallbackLength):
    """(radius, length) of the solid cylinder with mass m, polar Jp and diametral Jd (m)."""
    r = math.sqrt(2.0 * Jp / mass) if mass > 0.0 and Jp > 0.0 else 0.05 * fallbackLength
    h2 = 12.0 * Jd / mass - 3.0 * r * r if mass > 0.0 else 0.0
    h = math.sqrt(h2) if h2 > (0.2 * r) ** 2 else 0.2 * r
    return r, h


def _BearingBlocks(positions, radius):
    s = 1.2 * radius
    return [exu.graphics.Brick(centerPoint=[0.0, -radius - 0.5 * s, z], size=[s, s, 0.5 * s],
                               color=BEARING_COLOR) for z in positions]


def _RigidGraphics(mbs, items, show, color, nTiles):
    body = items.body
    inertia = mbs.GetObjectParameter(body, "inertia")
    mass = float(mbs.GetObjectParameter(body, "mass"))
    zBearings = []
    for b in items.bearings:   # marker 1: the axis point on the body (marker 0 may be a pedestal's)
        mk = mbs.GetMarker(mbs.GetObject(b)["markerNumbers"][1])
        if "localPosition" in mk:
            zBearings.append(float(mk["localPosition"][2]) + items.centerOfMass)
    span = (max(zBearings) - min(zBearings)) if len(zBearings) > 1 else 0.5
    r, h = _CylinderSize(mass, float(inertia[2]), float(inertia[0]), span)
    zc = items.centerOfMass
    lo = min([-0.5 * h] + [z - zc for z in zBearings])
    hi = max([0.5 * h] + [z - zc for z in zBearings])
    shaftR = 0.25 * r
    gl = [exu.graphics.Cylinder(pAxis=[0.0, 0.0, lo], vAxis=[0.0, 0.0, hi - lo], radius=shaftR,
                                color=color, nTiles=nTiles),
          exu.graphics.Cylinder(pAxis=[0.0, 0.0, -0.5 * h], vAxis=[0.0, 0.0, h], radius=r, color=color,
                                nTiles=nTiles),
          # a stripe on the disc face shows the spin
          exu.graphics.Brick(centerPoint=[0.5 * r, 0.0, 0.5 * h], size=[r, 0.1 * r, 0.02 * h + 1e-4],
                             color=_STRIPE_COLOR)]
    mbs.SetObjectParameter(body, "VgraphicsData", gl)
    mbs.SetObjectParameter(body, "Vshow", show)
    if zBearings:
        mbs.SetObjectParameter(items.ground, "VgraphicsData", _BearingBlocks(zBearings, shaftR))
    mbs.SetObjectParameter(items.ground, "Vshow", show)


def _HasCoordinates(items, node):
    """True if FE ``node`` has coordinates of its own in Exudyn (every node of a full model; the
    stations of a reduced one)."""
    try:
        items.NodeCoordinates(node)
    except InputError:
        return False
    return True


def _FlexibleGraphics(mbs, items, show, color, nTiles):
    model = getattr(items.rotorModel, "model", items.rotorModel)  # the full model behind a reduced view
    g = items.state["graphics"]
    vis = exu.ConfigurationType.Visualization
    out = exu.OutputVariableType.Coordinates
    obj = items.object
    shaft = list(getattr(model, "shaft", []))
    zNodes = getattr(model, "nodePositions", None)
    if zNodes is not None and shaft:
        zNodes = [float(z) for z in np.asarray(zNodes).ravel()]
        radii = [0.5 * float(e.outerDiameter) for e in shaft]
        discs = [(int(d.node),) + _CylinderSize(d.mass, d.polarInertia, d.diametralInertia, 0.1)
                 for d in getattr(model, "discs", [])]
        bearingNodes = [int(b.node) for b in getattr(model, "bearings", []) if getattr(b, "node", None) is not None]
        rMax = max(radii)

        # a reduced rotor keeps only its stations physical: the tube is drawn through them
        physical = [k for k in range(len(zNodes)) if _HasCoordinates(items, k)]
        where = {k: items.NodeCoordinates(k) for k in physical}
        zPhysical = [zNodes[k] for k in physical]

        def Stations(scale):
            xy = []
            for k in physical:
                nd, (lx, ly) = where[k]
                q = np.atleast_1d(mbs.GetNodeOutput(nd, out, configuration=vis))
                xy.append((scale * float(q[lx]), scale * float(q[ly])))
            if len(physical) == len(zNodes):
                return [[x, y, z] for (x, y), z in zip(xy, zNodes)]
            xs = np.interp(zNodes, zPhysical, [v[0] for v in xy])
            ys = np.interp(zNodes, zPhysical, [v[1] for v in xy])
            return [[float(x), float(y), z] for x, y, z in zip(xs, ys, zNodes)]

        def UFgraphics(mbs, itemNumber):
            p = Stations(g["deflectionScale"])
            gl = [exu.graphics.Cylinder(pAxis=p[k], vAxis=[p[k + 1][i] - p[k][i] for i in range(3)],
                                        radius=radii[k], color=g["color"], nTiles=nTiles)
                  for k in range(len(radii))]
            for node, rd, hd in discs:
                c = p[node]
                gl.append(exu.graphics.Cylinder(pAxis=[c[0], c[1], c[2] - 0.5 * hd], vAxis=[0.0, 0.0, hd],
                                                radius=rd, color=DISC_COLOR, nTiles=nTiles))
            gl += _BearingBlocks([zNodes[n] for n in bearingNodes], rMax)
            return gl
    else:
        # no stations: one rigid cylinder at the reference point, coordinates [x, y, thetaX, thetaY]
        Jp = float(getattr(model, "polarInertia", 0.0))
        Jd = float(getattr(model, "diametralInertia", 0.0))
        mass = float(getattr(model, "mass", 0.0))
        r, h = _CylinderSize(mass, Jp, Jd, 0.5)

        def UFgraphics(mbs, itemNumber):
            q = _ObjectCoordinates(mbs, items, vis, out)
            s = g["deflectionScale"]
            x, y, tx, ty = (s * q[i] for i in range(4))
            return [exu.graphics.Cylinder(pAxis=[x - 0.5 * h * ty, y + 0.5 * h * tx, -0.5 * h],
                                          vAxis=[h * ty, -h * tx, h], radius=r, color=g["color"],
                                          nTiles=nTiles)]
    g["function"] = UFgraphics
    mbs.SetObjectParameter(obj, "VgraphicsDataUserFunction", UFgraphics)
    mbs.SetObjectParameter(obj, "Vshow", show)


def _ObjectCoordinates(mbs, items, configuration, out):
    """The object's model coordinates of an FE rotor in ``configuration`` (ndof of items.rotorModel)."""
    values = {}
    q = []
    for nd, local in items.coordinateLocations:
        if int(nd) not in values:
            values[int(nd)] = np.atleast_1d(mbs.GetNodeOutput(nd, out, configuration=configuration))
        q.append(float(values[int(nd)][local]))
    return q
