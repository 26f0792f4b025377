"""The spin drive of a rotor as an Exudyn connector on the spin coordinate, and couplings of the
spin to other Exudyn items.

The builders take ``drive``:

* ``"prescribed"`` (default): the spin follows the speed exactly. FE rotor: no force acts on the
  spin coordinate (phi_tt = 0, the exact kinematics; no item at all), so nothing may load it
  (:func:`CheckSpinLoads` raises). Rigid rotor: a stiff PD drive (or a velocity constraint).
* ``"ideal"``: the ideal source as a connector: a stiff PD drive to ground on the spin coordinate,
  T = -kp (phi - phi_ref(t)) - dp (omega - Omega), kp = J wc^2, dp = 2 J wc (critically damped,
  bandwidth wc). The spin stays a state, so other items may load it (the drive supplies the
  torque; the tracking error is T/kp).
* ``"none"``: a free spin (no drive item); its initial speed is ``speed``.
* a :class:`~exurotor.laws.base.TorqueLaw` (e.g. :class:`~exurotor.laws.dcmotor.DCMotor`): the
  law as a connector, ``CoordinateSpringDamper`` ground -> spin coordinate (FE) or
  ``TorsionalSpringDamper`` ground -> body (rigid), recorded symbolically when the law allows.
  A DC motor at constant voltage is a built-in damper with a velocity offset (damping -dT/domega,
  offset = no-load speed; :func:`BuiltinMotor`): ``CoordinateSpringDamperExt`` (FE) or the
  ``TorsionalSpringDamper``'s own damping (rigid), no user function at all.

Coupling the spin to other Exudyn items (free spin, DC motor or ideal drive):

* :func:`SpinMarker` gives the ``MarkerNodeCoordinate`` of the spin angle (FE: the spin coordinate;
  rigid: the third Rxyz angle, equal to the spin angle for small tilts). Any Exudyn connector or
  load on a coordinate marker can use it.
* :func:`CreateSpinCoupling`: a torsional spring-damper between the spin and another coordinate
  marker (a second shaft's spin, a :func:`CreateRotationalMass`, ...); :func:`CreateTorsionalSpring`
  is the same between any two coordinate markers.
* :func:`CreateGearStage`: an ideal gear (``ObjectConnectorCoordinate``, q_other = ratio * phi);
  a constraint, so implicit solvers only; Exudyn's eigen-solution projects it out
  (:func:`~exurotor.builders.eigen.ExudynEigenvalues`).
* :func:`AddSpinTorque`: an Exudyn ``LoadCoordinate`` (constant or ``loadUserFunction``) on the spin.

Exudyn has no hook in ``mbs.Assemble()``; :func:`CheckSpinLoads` therefore runs when exurotor adds
a load or coupling and at the start of exurotor's solve, eigenvalue and static helpers.
"""

import exudyn as exu
from exudyn.itemInterface import (LoadCoordinate, MarkerNodeCoordinate, NodePointGround,
                                  ObjectConnectorCoordinate, ObjectConnectorCoordinateSpringDamper,
                                  ObjectConnectorCoordinateSpringDamperExt)

from ..checks import CheckChoice, CheckFinite, CheckNonNegative, CheckPositive
from ..errors import InputError
from ..laws.base import TorqueLaw
from ..laws.dcmotor import DCMotor
from .registry import ROTORS_KEY

__all__ = ["DRIVE_CHOICES", "ResolveDrive", "AddFlexibleSpinDrive", "SpinMarker", "CreateSpinCoupling",
           "CreateGearStage", "AddSpinTorque", "SpinCouplings", "CheckSpinLoads", "WarnSpinSampling",
           "BuiltinMotor", "GroundCoordinateMarker", "HiddenVisualization", "RotorOwnItems",
           "CreateRotationalMass", "CreateTorsionalSpring"]

#: the named drive forms (besides a TorqueLaw)
DRIVE_CHOICES = ("prescribed", "ideal", "none")


def ResolveDrive(drive, driveTorque, where):
    """The checked drive: 'prescribed', 'ideal', 'none' or a TorqueLaw.

    ``driveTorque`` (a TorqueLaw) is the older spelling of ``drive=law``.

    Example:
        >>> ResolveDrive(None, None, "f"), ResolveDrive("none", None, "f")
        ('prescribed', 'none')
    """
    if driveTorque is not None:
        if drive is not None:
            raise InputError(f"{where}: drive = {drive!r} and driveTorque = {driveTorque!r}: give one of them")
        if not isinstance(driveTorque, TorqueLaw):
            raise InputError(f"{where}: driveTorque = {driveTorque!r}: must be None or a TorqueLaw")
        return driveTorque
    if drive is None:
        return "prescribed"
    if isinstance(drive, TorqueLaw):
        return drive
    if not isinstance(drive, str) or drive not in DRIVE_CHOICES:
        raise InputError(f"{where}: drive = {drive!r}: allowed {', '.join(map(repr, DRIVE_CHOICES))} "
                         "or a TorqueLaw (e.g. DCMotor)")
    return drive


def HiddenVisualization():
    """Visualization dict of a connector that is not drawn (Exudyn needs all keys)."""
    return {"show": False, "drawSize": -1.0, "color": [-1.0, -1.0, -1.0, -1.0]}


def GroundCoordinateMarker(mbs):
    """A coordinate marker on a NodePointGround (one per mbs, reused): the ground side of
    coordinate connectors."""
    key = "exurotor.groundCoordinateMarker"
    if key not in mbs.variables:
        ng = mbs.AddNode(NodePointGround(name="exurotor:groundNode", referenceCoordinates=[0.0, 0.0, 0.0]))
        mbs.variables[key] = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=ng, coordinate=0))
    return mbs.variables[key]


def RotorOwnItems(items):
    """The list of a rotor's own items made after its builder (drive, spin holds), which
    :func:`SpinCouplings` does not count as loads on the spin."""
    return items.state.setdefault("ownItems", [])


def BuiltinMotor(law):
    """(damping, velocityOffset) of a TorqueLaw that is an Exudyn built-in damper, else None.

    A :class:`~exurotor.laws.dcmotor.DCMotor` at constant voltage is T = s (omega_0 - omega): the
    built-in damping s = -dT/domega (N m s) with the velocity offset omega_0, its no-load speed
    including the losses (rad/s); no user function is needed.

    Example:
        >>> BuiltinMotor(DCMotor(0.5, 0.5, 1.0, voltage=50.0))
        (0.25, 100.0)
    """
    if isinstance(law, DCMotor) and law.voltage.isConstant:
        return -law.SpeedSlope(0.0, 0.0), law.NoLoadSpeed()
    return None


def AddFlexibleSpinDrive(mbs, items, drive, bandwidth=1e4, form="auto", name="rotor"):
    """The drive connector of an FE rotor (module docstring); sets ``items.state['drive']``.

    Args:
        mbs: the MainSystem.
        items: FlexibleRotorItems (spin marker ``items.markers['spin']``).
        drive: 'prescribed' / 'none' (no item), 'ideal' (PD to ground) or a TorqueLaw.
        bandwidth: wc (rad/s) of the ideal drive, > 0.
        form: 'auto' (built-in for a constant-voltage DCMotor, else symbolic where the law allows,
            else Python), or 'builtin', 'symbolic', 'python' (to compare them).
        name: item name prefix.

    Returns:
        The connector's ObjectIndex, or None.
    """
    st = items.state
    st["drive"] = drive
    if isinstance(drive, str) and drive in ("prescribed", "none"):
        return None
    w = "AddFlexibleSpinDrive"
    wc = CheckPositive("driveBandwidth", bandwidth, where=w)
    form = CheckChoice("form", form, ("auto", "builtin", "symbolic", "python"), where=w)
    builtin = BuiltinMotor(drive)
    builtinOk = builtin is not None
    if form == "builtin" and not builtinOk:
        raise InputError(f"{w}: form = 'builtin' needs a DCMotor at constant voltage (drive = {drive!r})")
    if form == "symbolic" and not (drive == "ideal" or getattr(drive, "symbolic", False)):
        raise InputError(f"{w}: form = 'symbolic': the law {type(drive).__name__} has symbolic = False")
    symbolic = form == "symbolic" or (form == "auto" and (drive == "ideal" or getattr(drive, "symbolic", False)))
    mSpin = items.markers["spin"]
    if form == "builtin" or (form == "auto" and builtinOk):
        # constant voltage: T = s (omega_0 - omega) is the built-in damper with a velocity offset
        # (no user function; s = -dT/domega, omega_0 the no-load speed incl. the losses)
        con = mbs.AddObject(ObjectConnectorCoordinateSpringDamperExt(
            name=f"{name}:drive", markerNumbers=[GroundCoordinateMarker(mbs), mSpin], stiffness=0.0,
            damping=builtin[0], velocityOffset=builtin[1], visualization=HiddenVisualization()))
        st["driveItem"] = con
        RotorOwnItems(items).append(con)
        return con
    con = mbs.AddObject(ObjectConnectorCoordinateSpringDamper(
        name=f"{name}:drive", markerNumbers=[GroundCoordinateMarker(mbs), mSpin], stiffness=0.0, damping=0.0,
        visualization=HiddenVisualization()))
    J = st["spinInertia"]
    if drive == "ideal":
        kp, dp = J * wc * wc, 2.0 * J * wc
        phi0 = float(mbs.GetNodeParameter(items.spinNode, "initialCoordinates")[0])
        if symbolic:
            from .symbolic import RecordUserFunction, SymbolicVariable
            speed = SymbolicVariable(mbs, f"{name}.driveSpeed", st["speedRef"])
            st["driveSpeed"] = speed
        else:
            speed = None

        def UFidealDrive(mbs, t, itemNumber, displacement, velocity, stiffness, damping, offset):
            s = st["speedRef"] if speed is None else speed
            # connector force = minus the torque on the spin
            return kp * (displacement - phi0 - s * t) + dp * (velocity - s)
        uf = RecordUserFunction(mbs, UFidealDrive, "springForceUserFunction", con) if symbolic else UFidealDrive
    else:
        law = drive
        if symbolic:
            from .symbolic import SYMBOLIC_OPS, RecordUserFunction

            def UFtorqueSym(mbs, t, itemNumber, displacement, velocity, stiffness, damping, offset):
                return -law.Torque(t, displacement, velocity, ops=SYMBOLIC_OPS)
            uf = RecordUserFunction(mbs, UFtorqueSym, "springForceUserFunction", con)
        else:
            def UFtorque(mbs, t, itemNumber, displacement, velocity, stiffness, damping, offset):
                return -law.Torque(t, displacement, velocity)
            uf = UFtorque
    mbs.SetObjectParameter(con, "springForceUserFunction", uf)
    st["driveItem"] = con
    RotorOwnItems(items).append(con)
    return con


def _IsRigid(items):
    return hasattr(items, "body") and hasattr(items, "node")


def SpinMarker(mbs, items):
    """The MarkerNodeCoordinate of the rotor's spin angle (created on first use for a rigid rotor).

    FE rotor: the spin coordinate phi. Rigid rotor: the third Rxyz angle of the node (the spin
    angle; its rate is the spin speed to first order in the tilt).

    Example:
        >>> import exudyn as exu
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.builders.rigid import CreateRigidRotor
        >>> b = [LinearBearing(axialPosition=z, kxx=1e6, kyy=1e6) for z in (-0.2, 0.2)]
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> items = CreateRigidRotor(mbs, RigidRotorModel(10.0, 0.05, 0.025, b), drive="none")
        >>> mbs.GetMarker(SpinMarker(mbs, items))["coordinate"]
        5
    """
    if _IsRigid(items):
        if "spinMarker" not in items.state:
            items.state["spinMarker"] = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=items.node, coordinate=5))
        return items.state["spinMarker"]
    if "spin" not in getattr(items, "markers", {}):
        raise InputError(f"SpinMarker: items = {type(items).__name__}: not a rotor created by exurotor")
    return items.markers["spin"]


def _PrescribedFlexible(items):
    return (not _IsRigid(items)) and getattr(items, "prescribedSpin", False)


def _RaisePrescribed(items, what, where):
    raise InputError(f"{where}: {what} loads the spin of a prescribed-speed FE rotor, whose spin follows "
                     "the speed exactly (no force acts on it) and would be silently changed; build the rotor "
                     "with drive='ideal' (stiff ideal-source connector), drive='none' or a TorqueLaw")


def CreateRotationalMass(mbs, inertia, initialAngle=0.0, initialSpeed=0.0, name=None):
    """A second shaft, motor rotor or driven machine as one rotational coordinate.

    An Exudyn ``Node1D`` with an ``ObjectRotationalMass1D``.

    Args:
        mbs: the MainSystem.
        inertia: J (kg m^2), > 0.
        initialAngle: (rad). initialSpeed: (rad/s).
        name: object name (default Exudyn's).

    Returns:
        (node, marker): the NodeIndex and the MarkerNodeCoordinate of its angle.
    """
    from exudyn.itemInterface import Node1D, ObjectRotationalMass1D
    w = "CreateRotationalMass"
    J = CheckPositive("inertia", inertia, where=w)
    a0 = CheckFinite("initialAngle", initialAngle, where=w)
    v0 = CheckFinite("initialSpeed", initialSpeed, where=w)
    n = mbs.AddNode(Node1D(referenceCoordinates=[0.0], initialCoordinates=[a0], initialVelocities=[v0]))
    mbs.AddObject(ObjectRotationalMass1D(name=name or "", nodeNumber=n, inertia=J))
    return n, mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=n, coordinate=0))


def CreateTorsionalSpring(mbs, marker0, marker1, stiffness, damping=0.0, offset=0.0, name=""):
    """Torsional spring-damper between two coordinate markers (``CoordinateSpringDamper``).

    The torque k (q1 - q0 - offset) + d (q1_t - q0_t) acts on coordinate 0 and its negative on 1.

    Args:
        mbs: the MainSystem.
        marker0, marker1: MarkerNodeCoordinate indices.
        stiffness: k (N m/rad), >= 0. damping: d (N m s/rad), >= 0. offset: (rad).
        name: item name.

    Returns:
        ObjectIndex.
    """
    w = "CreateTorsionalSpring"
    k = CheckNonNegative("stiffness", stiffness, where=w)
    d = CheckNonNegative("damping", damping, where=w)
    off = CheckFinite("offset", offset, where=w)
    return mbs.AddObject(ObjectConnectorCoordinateSpringDamper(
        name=name, markerNumbers=[marker0, marker1], stiffness=k, damping=d, offset=off,
        visualization=HiddenVisualization()))


def CreateSpinCoupling(mbs, items, marker, stiffness, damping=0.0, offset=0.0, name=None):
    """Torsional spring-damper between the rotor's spin and another coordinate marker.

    The torque k (phi_other - phi - offset) + d (omega_other - omega) acts on the rotor and its
    negative on the other coordinate (``ObjectConnectorCoordinateSpringDamper``; the other side is
    ``markerNumbers[1]``).

    Args:
        mbs: the MainSystem.
        items: FlexibleRotorItems or RigidRotorItems (not a prescribed-speed FE rotor).
        marker: a coordinate marker (MarkerNodeCoordinate) of the other side: a second rotor's
            :func:`SpinMarker`, a Node1D of an ObjectRotationalMass1D, ...
        stiffness: k (N m/rad), >= 0. damping: d (N m s/rad), >= 0. offset: (rad).
        name: item name (default '<rotor>:coupling<k>').

    Returns:
        ObjectIndex of the connector.

    Example:
        >>> import exudyn as exu
        >>> from exudyn.itemInterface import Node1D, ObjectRotationalMass1D, MarkerNodeCoordinate
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> from exurotor.model.components import LinearBearing
        >>> from exurotor.builders.rigid import CreateRigidRotor
        >>> from exurotor.builders.eigen import ExudynEigenvalues
        >>> b = [LinearBearing(axialPosition=z, kxx=1e6, kyy=1e6) for z in (-0.2, 0.2)]
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> rotor = CreateRigidRotor(mbs, RigidRotorModel(10.0, 0.05, 0.025, b), drive="none")
        >>> n1 = mbs.AddNode(Node1D(referenceCoordinates=[0.0]))
        >>> _ = mbs.AddObject(ObjectRotationalMass1D(nodeNumber=n1, inertia=0.05))
        >>> m1 = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=n1, coordinate=0))
        >>> _ = CreateSpinCoupling(mbs, rotor, m1, stiffness=250.0)
        >>> mbs.Assemble()
        >>> round(float(ExudynEigenvalues(mbs)[0].imag), 6)    # sqrt(k (1/J1 + 1/J2))
        100.0
    """
    w = "CreateSpinCoupling"
    if _PrescribedFlexible(items):
        _RaisePrescribed(items, "a spin coupling", w)
    couplings = items.state.setdefault("couplings", [])
    name = name or f"{_RotorName(mbs, items)}:coupling{len(couplings)}"
    con = CreateTorsionalSpring(mbs, SpinMarker(mbs, items), marker, stiffness, damping, offset, name=name)
    couplings.append(con)
    return con


def CreateGearStage(mbs, items, marker, ratio, name=None):
    """Ideal gear stage: the other coordinate follows ``ratio`` times the spin angle.

    An ``ObjectConnectorCoordinate`` (q_other = ratio * phi); a constraint, so implicit solvers
    only. Its reaction loads the spin (not allowed on a prescribed-speed FE rotor).

    Args:
        mbs: the MainSystem.
        items: FlexibleRotorItems or RigidRotorItems.
        marker: coordinate marker of the driven side.
        ratio: speed ratio omega_other / omega (-), finite and != 0.
        name: item name (default '<rotor>:gear<k>').

    Returns:
        ObjectIndex of the constraint.
    """
    w = "CreateGearStage"
    if _PrescribedFlexible(items):
        _RaisePrescribed(items, "a gear stage", w)
    r = CheckFinite("ratio", ratio, where=w)
    if r == 0.0:
        raise InputError(f"{w}: ratio = {ratio!r}: must be != 0")
    couplings = items.state.setdefault("couplings", [])
    name = name or f"{_RotorName(mbs, items)}:gear{len(couplings)}"
    # ObjectConnectorCoordinate: factor1 * q1 - q0 = offset with markers [q0, q1]
    con = mbs.AddObject(ObjectConnectorCoordinate(name=name, markerNumbers=[marker, SpinMarker(mbs, items)],
                                                  factor1=r, visualization=HiddenVisualization()))
    couplings.append(con)
    return con


def AddSpinTorque(mbs, items, torque=0.0, loadUserFunction=None, name=None):
    """An Exudyn ``LoadCoordinate`` on the spin: a torque (N m) about +z on the rotor.

    Args:
        mbs: the MainSystem.
        items: FlexibleRotorItems or RigidRotorItems (not a prescribed-speed FE rotor: raises).
        torque: constant torque (N m).
        loadUserFunction: optional Exudyn ``loadUserFunction(mbs, t, load) -> float`` (N m); it
            replaces the constant.
        name: load name (default '<rotor>:spinTorque<k>').

    Returns:
        LoadIndex.
    """
    w = "AddSpinTorque"
    if _PrescribedFlexible(items):
        _RaisePrescribed(items, "a spin torque", w)
    T = CheckFinite("torque", torque, where=w)
    if loadUserFunction is not None and not callable(loadUserFunction):
        raise InputError(f"{w}: loadUserFunction = {loadUserFunction!r}: must be callable (mbs, t, load) -> float")
    loads = items.state.setdefault("spinLoads", [])
    name = name or f"{_RotorName(mbs, items)}:spinTorque{len(loads)}"
    ld = mbs.AddLoad(LoadCoordinate(name=name, markerNumber=SpinMarker(mbs, items), load=T,
                                    loadUserFunction=loadUserFunction or 0))
    loads.append(ld)
    return ld


def _RotorName(mbs, items):
    obj = items.body if _IsRigid(items) else items.object
    return str(mbs.GetObject(obj)["name"])


def _Indices(value, out):
    """Collect the int values of Exudyn index types in ``value`` (lists, tuples, dicts)."""
    if isinstance(value, (exu.ObjectIndex, exu.LoadIndex)):
        out.add((type(value).__name__, int(value)))
    elif isinstance(value, (list, tuple, set)):
        for v in value:
            _Indices(v, out)
    elif isinstance(value, dict):
        for v in value.values():
            _Indices(v, out)
    return out


def _OwnSet(items):
    """(type, index) of the rotor's own objects and loads (its drive, bearings, unbalance loads)."""
    out = set()
    for key, value in vars(items).items():
        if key not in ("mbs", "rotorModel", "state"):
            _Indices(value, out)
    _Indices(items.state.get("ownItems", []), out)
    return out


def _Int(index):
    """An Exudyn index (NodeIndex, MarkerIndex, ...; they do not compare equal to int) as int, -1 for None."""
    return -1 if index is None else int(index)


def SpinCouplings(mbs, items):
    """Names of the items (not the rotor's own) that load or couple the rotor's spin.

    FE rotor: objects or loads on a marker of the spin node, objects using the spin node.
    Rigid rotor: objects or loads on a coordinate marker of the spin angle or on a rigid (torque
    carrying) marker of the body or node, and torque loads with a z component or a user function.
    """
    rigid = _IsRigid(items)
    own = _OwnSet(items)
    spinMarkers = set()
    for k in range(mbs.systemData.NumberOfMarkers()):
        mk = mbs.GetMarker(k)
        kind = mk.get("markerType", "")
        if rigid:
            onNode = _Int(mk.get("nodeNumber")) == int(items.node)
            onBody = _Int(mk.get("bodyNumber")) == int(items.body)
            if (onNode and kind == "NodeCoordinate" and mk.get("coordinate") == 5) or \
                    ((onNode or onBody) and "Rigid" in kind):
                spinMarkers.add(k)
        elif _Int(mk.get("nodeNumber")) == int(items.spinNode):
            spinMarkers.add(k)
    found = []
    for k in range(mbs.systemData.NumberOfObjects()):
        if ("ObjectIndex", k) in own:
            continue
        ob = mbs.GetObject(k)
        markers = set(int(m) for m in ob.get("markerNumbers", []))
        nodes = set(int(n) for n in ob.get("nodeNumbers", [])) if not rigid else set()
        if markers & spinMarkers or (not rigid and int(items.spinNode) in nodes):
            found.append(str(ob.get("name", f"object{k}")))
    for k in range(mbs.systemData.NumberOfLoads()):
        if ("LoadIndex", k) in own:
            continue
        ld = mbs.GetLoad(k)
        if _Int(ld.get("markerNumber")) not in spinMarkers:
            continue
        if rigid and ld.get("loadType") == "TorqueVector":
            vec = list(ld.get("loadVector", [0.0, 0.0, 0.0]))
            if vec[2] == 0.0 and not ld.get("loadVectorUserFunction"):
                continue
        elif rigid and ld.get("loadType") not in ("Coordinate",):
            continue
        found.append(str(ld.get("name", f"load{k}")))
    return found


def CheckSpinLoads(mbs):
    """Raise InputError if an item loads the spin of a prescribed-speed FE rotor of ``mbs``.

    Called by exurotor's solve, eigenvalue and static helpers (Exudyn has no hook in Assemble).
    """
    for entry in mbs.variables.get(ROTORS_KEY, []):
        items = entry["items"]
        if _PrescribedFlexible(items):
            found = SpinCouplings(mbs, items)
            if found:
                _RaisePrescribed(items, f"{', '.join(repr(f) for f in found)}", "CheckSpinLoads")


def WarnSpinSampling(items, t, where):
    """Warn (CoarseSamplingWarning) if the samples ``t`` (s) are too coarse for the rotor's spin.

    The spin speed is the largest of the reference speed and the stored spin speed (rad/s).
    """
    from .simulate import WarnCoarseSampling
    speed = abs(float(getattr(items, "speed", 0.0) or 0.0))
    try:
        speed = max(speed, float(abs(items.Spin()[2]).max()))
    except Exception:  # no stored spin data (yet)
        pass
    return WarnCoarseSampling(t, speed, where)
