"""Build a rigid rotor as an Exudyn rigid body spinning about its body z axis.

* Body: ``mbs.CreateRigidBody`` on a ``NodeRigidBodyRxyz`` (the third Tait-Bryan angle is the
  spin; the only parametrisation whose linearisation has the right gyroscopic terms, so that
  ``ComputeODE2Eigenvalues`` gives the Campbell diagram). The node sits on the rotor axis at the
  axial position z_c of the centre of mass.
* Unbalance: part of the body's mass distribution, so that it is exact for any spin law (forcing,
  reaction on the spin: the Sommerfeld effect, gyroscopic terms). A static unbalance U = m e (kg m)
  at phase phi and axial station z_u (arm a = z_u - z_c) is the mass redistribution with first
  radial moment int (x, y) dm = U (cos phi, sin phi) and, about the centre of mass, first axial-radial
  moment int (z - z_c)(x, y) dm = U a (cos phi, sin phi), at unchanged total mass, axial centre of
  mass and Jd, Jp at the centre of mass. In Exudyn's inertia terms (J_ij = int (r.r delta_ij - r_i r_j) dm)
  that is the centre-of-mass offset ``com = [e cos phi, e sin phi, 0]``, e = U/m, and the products of
  inertia J_xz = -U a cos phi, J_yz = -U a sin phi (the same about the centre of mass and about the
  node, the offset being radial). At a prescribed speed Omega the body-fixed products give the
  angular momentum H = -U a Omega (cos, sin)(Omega t + phi) across the axis, whose rate is the
  moment (-a Fy, a Fx) of the rotating force F = U Omega^2 e^{i(Omega t + phi)} at the axis point
  z_u: to first order these are the equations of the matrix path
  (``RigidRotorModel(..., unbalancePosition=z_u)``). Only the parallel-axis terms m e^2 = U^2/m of
  the offset itself change the inertia about the axis (as for z_u = z_c); a point mass m_u at radius
  e would add m_u e^2 and m_u a^2 as well, which the redistribution leaves out by construction.
* Bearings: one ``CartesianSpringDamper`` (ground -> axis point) per ``(axialPosition, law)``, the
  law wired in as ``springForceUserFunction`` (Python, or recorded symbolically). The first bearing
  also carries a linear axial spring (the axial mode is dropped from eigen-analyses).
* Spin: prescribed (ideal source) by a stiff PD drive on the spin angle, T = kp (phi - Omega t) +
  dp (omega - Omega) with kp = J wc^2, dp = 2 J wc (critically damped, bandwidth wc): no algebraic
  equation, so explicit solvers work, and the tracking error is T_reaction/kp (about 1e-8 rad for
  wc = 1e4 rad/s); or a velocity-level coordinate constraint (exact, implicit solvers only); or
  free under a TorqueLaw (``TorsionalSpringDamper`` with a torque user function).
* Optional spherical joint at one axial position (hinged vertical rotor; ideal joint or a stiff
  penalty spring for explicit solvers) and gravity (``LoadMassProportional``).
"""

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import exudyn as exu
from exudyn.itemInterface import (MarkerBodyPosition, ObjectConnectorCartesianSpringDamper, ObjectGround,
                                  SensorBody, SensorNode)
from exudyn.rigidBodyUtilities import RigidBodyInertia

from ..checks import CheckChoice, CheckFinite, CheckNonNegative, CheckPositive
from ..errors import InputError
from ..laws.base import LateralLaw, TorqueLaw
from ..laws.linear import LinearBearingLaw
from .connectors import CreateSupport, SupportMarker
from .controls import ControlSymbol, PreStepTasks
from .drive import BuiltinMotor, ResolveDrive, WarnSpinSampling
from .graphics import AddRotorGraphics, CheckGraphicsArguments
from .linearmodel import IsIdealSource
from .registry import RegisterRotor, UniqueRotorName
from .speedbearings import TabulatedBearingLaw

__all__ = ["RigidRotorItems", "CreateRigidRotor", "UnbalancedInertia"]


def UnbalancedInertia(mass, polarInertia, diametralInertia, unbalanceMagnitude=0.0, unbalancePhase=0.0,
                      unbalanceArm=0.0, where="UnbalancedInertia"):
    """Exudyn ``RigidBodyInertia`` of a rotor with a static unbalance at an axial station.

    The unbalance is a mass redistribution (module docstring): total mass, axial centre of mass and
    the inertias at the centre of mass stay; the centre of mass moves radially by e = U/m and the
    products of inertia become J_xz = -U a cos(phase), J_yz = -U a sin(phase). The reference point
    is the axis point at the axial centre of mass.

    Args:
        mass: m (kg), > 0.
        polarInertia: Jp about the spin axis through the centre of mass (kg m^2), > 0.
        diametralInertia: Jd about a transverse axis through the centre of mass (kg m^2), > 0.
        unbalanceMagnitude: U = m e (kg m), >= 0.
        unbalancePhase: angle of the unbalance in the body (rad).
        unbalanceArm: a = z_u - z_c (m), axial station of the unbalance from the centre of mass.
        where: function name for error messages.

    Raises:
        InputError: the products make the inertia tensor indefinite (U a too large for Jd, Jp).

    Example:
        >>> i = UnbalancedInertia(10.0, 0.05, 0.025, 1e-3, 0.0, 0.2)
        >>> round(float(i.inertiaTensor[0, 2]), 12), round(float(i.com[0]), 12)
        (-0.0002, 0.0001)
    """
    m = CheckPositive("mass", mass, where=where)
    Jp = CheckPositive("polarInertia", polarInertia, where=where)
    Jd = CheckPositive("diametralInertia", diametralInertia, where=where)
    U = CheckNonNegative("unbalanceMagnitude", unbalanceMagnitude, where=where)
    phase = CheckFinite("unbalancePhase", unbalancePhase, where=where)
    a = CheckFinite("unbalanceArm", unbalanceArm, where=where)
    c, s = math.cos(phase), math.sin(phase)
    pxz, pyz = -U * a * c, -U * a * s
    J = np.array([[Jd, 0.0, pxz], [0.0, Jd, pyz], [pxz, pyz, Jp]])
    if not np.all(np.linalg.eigvalsh(J) > 0.0):
        raise InputError(f"{where}: unbalance U*a = {U * a!r} kg m^2 (U = {U!r} kg m, arm {a!r} m): products of "
                         f"inertia make the tensor indefinite; allowed range (U a)^2 < Jd*Jp = {Jd * Jp!r} kg^2 m^4")
    e = U / m
    return RigidBodyInertia(mass=m, inertiaTensor=J, com=[e * c, e * s, 0.0], inertiaTensorAtCOM=True)


def _AxialDamping(stiffness, mass):
    """Axial damping (N s/m): 5 % of critical for the rotor mass (kg) on the axial stiffness (N/m)."""
    return 2 * 0.05 * math.sqrt(stiffness * mass)


def _AxialSpring(mbs, name, ground, body, z, centerOfMass, stiffness, damping):
    """Axial spring-damper (N/m, N s/m) from ground to the rotor axis point at z (m)."""
    return mbs.CreateCartesianSpringDamper(
        name=f"{name}:axial", itemNumbers=[ground, body], localPosition0=[0.0, 0.0, z],
        localPosition1=[0.0, 0.0, z - centerOfMass], stiffness=[0.0, 0.0, stiffness], damping=[0.0, 0.0, damping],
        show=False)


def _BearingEntries(bearings, rotorModel, varSpeed, symbolic, omega0, where):
    """Checked [(z, law, controlName, bearing or None)] of the ``bearings`` argument; for None the
    model's LinearBearings: a law at ``omega0`` (re-evaluated by SetSpeed), or, if the speed varies
    in time and the bearing has speed tables, a law that follows the spin speed."""
    w = where
    if bearings is None:
        if rotorModel is None:
            raise InputError(f"{w}: bearings is None and no rotorModel: give bearings=[(z, law), ...]")
        bearings = []
        for b in rotorModel.bearings:
            if b.isSpeedDependent and varSpeed:
                if symbolic:
                    raise InputError(f"{w}: bearing at z = {b.axialPosition!r} has speed tables and the "
                                     "spin speed varies: only the Python form follows it; use symbolic=False")
                bearings.append((b.axialPosition, TabulatedBearingLaw(b), None, b))
            else:
                bearings.append((b.axialPosition, LinearBearingLaw.FromBearing(b, omega0), None, b))
    entries = []
    for i, entry in enumerate(bearings):
        if not isinstance(entry, (tuple, list)) or len(entry) not in (2, 3, 4):
            raise InputError(f"{w}: bearings[{i}] = {entry!r}: must be (axialPosition, law[, controlName])")
        z = CheckFinite(f"bearings[{i}] axialPosition", entry[0], where=w)
        law = entry[1]
        if not isinstance(law, LateralLaw):
            raise InputError(f"{w}: bearings[{i}] law = {law!r}: must be a LateralLaw")
        control = entry[2] if len(entry) > 2 and entry[2] is not None else "u"
        table = entry[3] if len(entry) > 3 else None
        if symbolic and not getattr(law, "symbolic", False):
            raise InputError(f"{w}: bearings[{i}] law {type(law).__name__} has symbolic = False; "
                             "use symbolic=False")
        # a tuple of names gives a law with several control inputs (one value per name)
        control = tuple(str(c) for c in control) if isinstance(control, (tuple, list)) else str(control)
        entries.append((z, law, control, table))
    return entries


def _AddDrive(mbs, items, prescribedSpin, driveTorque, Jspin, wc, speedSymbol, name):
    """The spin drive: velocity constraint, stiff PD drive (prescribed spin) or the torque law (free
    spin) as a TorsionalSpringDamper ground -> body about the global z axis.

    Args:
        Jspin: inertia about the spin axis through the node (kg m^2), Jp + m e^2; scales the PD gains.
        wc: PD bandwidth (rad/s).
        speedSymbol: the named symbolic speed variable (symbolic laws) or None (Python laws).
    """
    st = items.state
    source, omega0, node, zc = st["source"], items.speed, items.node, items.centerOfMass
    ground, body = items.ground, items.body
    prescribed = driveTorque is None
    symbolic = speedSymbol is not None
    if prescribed and prescribedSpin == "constraint":
        items.drive = mbs.CreateCoordinateConstraint(name=f"{name}:drive", itemNumbers=[None, node],
                                                     coordinates=[None, 5], offset=omega0,
                                                     velocityLevel=True, show=False)
        st["constraint"] = True
    elif BuiltinMotor(driveTorque) is not None:   # DC motor at constant voltage: the built-in damper
        damping, velocityOffset = BuiltinMotor(driveTorque)
        items.drive = mbs.CreateTorsionalSpringDamper(
            name=f"{name}:drive", itemNumbers=[ground, body], position=[0.0, 0.0, zc], axis=[0.0, 0.0, 1.0],
            damping=damping, velocityOffset=velocityOffset, show=False)
    else:
        if prescribed:
            kp, dp = Jspin * wc * wc, 2.0 * Jspin * wc
            if source is None:
                def UFdrive(mbs, t, itemNumber, rotation, angularVelocity, stiffness, damping, offset):
                    s = st["speed"]
                    return kp * (rotation - s * t) + dp * (angularVelocity - s)
            else:
                a0 = float(source.Angle(0.0))

                def UFdrive(mbs, t, itemNumber, rotation, angularVelocity, stiffness, damping, offset):
                    return (kp * (rotation - (source.Angle(t) - a0))
                            + dp * (angularVelocity - source.Speed(t)))
        else:
            law = driveTorque

            def UFdrive(mbs, t, itemNumber, rotation, angularVelocity, stiffness, damping, offset):
                return -law.Torque(t, rotation, angularVelocity)
        items.drive = mbs.CreateTorsionalSpringDamper(
            name=f"{name}:drive", itemNumbers=[ground, body], position=[0.0, 0.0, zc], axis=[0.0, 0.0, 1.0],
            springTorqueUserFunction=0 if symbolic else UFdrive, show=False)
        if symbolic:
            from .symbolic import SYMBOLIC_OPS, RecordUserFunction, SymbolicTorqueUF
            if prescribed:
                a0 = float(source.Angle(0.0)) if source is not None else 0.0

                def UFdriveSym(mbs, t, itemNumber, rotation, angularVelocity, stiffness, damping, offset):
                    if source is None:
                        ang, spd = speedSymbol * t, speedSymbol
                    else:
                        ang = source.Angle(t, SYMBOLIC_OPS) - a0
                        spd = source.Speed(t, SYMBOLIC_OPS)
                    return kp * (rotation - ang) + dp * (angularVelocity - spd)
                tf = RecordUserFunction(mbs, UFdriveSym, "springTorqueUserFunction", items.drive)
            else:
                tf = SymbolicTorqueUF(mbs, driveTorque, items.drive)
            items.symbolicFunctions.append(tf)
            mbs.SetObjectParameter(items.drive, "springTorqueUserFunction", tf)


@dataclass
class RigidRotorItems:
    """Item indices created by :func:`CreateRigidRotor`.

    Attributes:
        node: the NodeRigidBodyRxyz.
        body: the ObjectRigidBody.
        ground: the ground object used by the connectors.
        bearings: CartesianSpringDamper per bearing (same order as the ``bearings`` argument).
        drive: TorsionalSpringDamper (PD drive or torque law) or CoordinateConstraint, or None.
        joint: spherical joint / penalty spring, or None.
        sensors: dict axial position z (m) -> SensorBody (displacement of that axis point).
        spinSensors: (node coordinates sensor, angular velocity sensor).
        centerOfMass: z of the node (m).
        speed: prescribed (or initial) spin speed (rad/s).
        prescribedSpin: True for an ideal source.
        symbolicFunctions: recorded symbolic user functions (kept alive here and in mbs.variables).
        supports: dict support name -> :class:`~exurotor.builders.connectors.SupportItems` (the
            pedestals of the model, mass points on their connectors to ground).
        axialSpring: the axial spring to ground when the first bearing sits on a support or there is no
            bearing, else None.
        spinCoordinate: (node, local index) of the spin angle (the third Rxyz angle).
    """
    mbs: Any = field(repr=False)
    node: Any
    body: Any
    ground: Any
    bearings: list
    drive: Any
    joint: Any
    sensors: dict
    spinSensors: tuple
    centerOfMass: float
    speed: float
    prescribedSpin: bool
    symbolicFunctions: list = field(default_factory=list, repr=False)
    state: dict = field(default_factory=dict, repr=False)
    supports: dict = field(default_factory=dict)
    axialSpring: Any = None
    spinCoordinate: tuple = ()

    def Displacement(self, z):
        """Stored (t, x, y) arrays (s, m, m) of the axis point at axial position ``z`` after a run."""
        key = min(self.sensors, key=lambda k: abs(k - z)) if self.sensors else None
        if key is None or abs(key - z) > 1e-12 * max(1.0, abs(z)):
            raise InputError(f"RigidRotorItems.Displacement: z = {z!r}: no sensor; sensor positions "
                             f"are {sorted(self.sensors)}")
        d = self.mbs.GetSensorStoredData(self.sensors[key])
        WarnSpinSampling(self, d[:, 0], "RigidRotorItems.Displacement")
        return d[:, 0], d[:, 1], d[:, 2]

    def Spin(self):
        """Stored (t, angle, speed) arrays (s, rad, rad/s): third Rxyz angle and global omega_z."""
        a = self.mbs.GetSensorStoredData(self.spinSensors[0])
        w = self.mbs.GetSensorStoredData(self.spinSensors[1])
        return a[:, 0], a[:, 6], w[:, 3]

    def SetSpeed(self, speed):
        """Set the prescribed/initial speed (rad/s); call ``mbs.Assemble()`` afterwards
        (:func:`exurotor.builders.eigen.SetRotorSpeed` does both)."""
        speed = CheckFinite("speed", speed, where="RigidRotorItems.SetSpeed")
        if self.state.get("source") is not None:
            raise InputError("RigidRotorItems.SetSpeed: the spin follows an IdealSource schedule; "
                             "build a new model for another schedule")
        self.speed = speed
        self.state["speed"] = speed
        sym = self.state.get("speedSymbol")
        if sym is not None:
            sym.SetValue(speed)
        v = list(self.mbs.GetNodeParameter(self.node, "initialVelocities"))
        v[5] = speed
        self.mbs.SetNodeParameter(self.node, "initialVelocities", v)
        if self.state.get("constraint"):
            self.mbs.SetObjectParameter(self.drive, "offset", speed)
        for update in self.state.get("speedUpdates", []):
            update(speed)


def CreateRigidRotor(mbs, rotorModel=None, mass=None, polarInertia=None, diametralInertia=None,
                     centerOfMass=None, bearings=None, speed=0.0, driveTorque=None,
                     unbalanceMagnitude=None, unbalancePhase=None, unbalancePosition=None, axialStiffness=None,
                     axialDamping=None, sphericalJoint=None, jointStiffness=None,
                     gravity=None, sensorPositions=(), initialDisplacement=None,
                     initialVelocity=None, prescribedSpin="pd", driveBandwidth=1e4,
                     symbolic=False, name=None, bearingSupports=None, drive=None, show=True, color=None):
    """Create a rigid rotor (see module docstring) and return its item indices.

    Args:
        mbs: the MainSystem.
        rotorModel: a :class:`~exurotor.model.rigidrotor.RigidRotorModel` giving mass, inertias,
            centre of mass, unbalance (magnitude, phase, station) and bearings (explicit arguments
            override it, each on its own).
        mass: m (kg). polarInertia: Jp (kg m^2). diametralInertia: Jd about the centre of mass (kg m^2).
        centerOfMass: axial position of the centre of mass z_c (m); default 0.
        bearings: list of ``(axialPosition, law)`` or ``(axialPosition, law, controlName)`` with a
            LateralLaw (e.g. :class:`~exurotor.laws.linear.LinearBearingLaw`); default the model's
            LinearBearings (coefficients at ``speed``). ``controlName`` may be a tuple of names for a
            law with several inputs (e.g. :class:`~exurotor.laws.mrf.DirectionalMRFDamper`, one
            current per direction): the law then receives ``u`` as the tuple of their values.
        speed: prescribed speed (rad/s; a float or an IdealSource) or, with ``driveTorque``, the
            initial speed.
        driveTorque: None or a TorqueLaw: the older spelling of ``drive=law``.
        unbalanceMagnitude: U = m e (kg m). unbalancePhase: phase (rad) at t = 0.
        unbalancePosition: axial station z_u (m) of the static unbalance; default the centre of
            mass (see the module docstring: centre-of-mass offset plus products of inertia).
        axialStiffness, axialDamping: axial spring of the first bearing (N/m, N s/m); default the
            largest lateral stiffness of that bearing and 5 % damping. With ``bearings=[]`` (the rotor
            carried by connectors of the user's own, e.g. transient gas bearings) axialStiffness is
            required and the spring sits at the centre of mass.
        sphericalJoint: axial position (m) of a spherical joint to ground, or None.
        jointStiffness: None for an ideal joint (implicit solvers only) or a penalty
            stiffness (N/m, with 1 % damping) that explicit solvers can integrate.
        gravity: gravity vector (m/s^2), e.g. [0, 0, -9.81] for a vertical rotor; None: none.
        sensorPositions: axial positions (m) of stored displacement sensors.
        initialDisplacement, initialVelocity: [x, y, thetaX, thetaY] of the node (m, rad) and rates.
        prescribedSpin: 'pd' (stiff PD drive, any solver) or 'constraint' (velocity constraint,
            implicit solvers, constant speed only).
        driveBandwidth: wc (rad/s) of the PD drive.
        symbolic: record the bearing and drive laws as exudyn.symbolic user functions.
        name: item name prefix; default 'rotor', 'rotor1', ... (the first one free in ``mbs``).
        bearingSupports: dict bearing index -> support side of that bearing instead of ground:
            SupportItems, a position MarkerIndex, a body ObjectIndex (its origin) or a NodeIndex
            (e.g. a housing body of the user's). Bearings of the model with ``support = name`` sit
            on the mass point made for that support of the model.
        drive: the spin drive (:mod:`exurotor.builders.drive`): 'prescribed' (default) or 'ideal'
            (both the PD drive / constraint of ``prescribedSpin``), 'none' (free spin, no drive
            item) or a TorqueLaw (e.g. DCMotor) as a TorsionalSpringDamper.
        show, color: graphics in Exudyn's renderer (:mod:`exurotor.builders.graphics`): False hides
            the rotor; color [r, g, b, alpha] of the shaft/body.

    Returns:
        RigidRotorItems.

    Example:
        >>> import exudyn as exu
        >>> from exurotor.laws.linear import LinearBearingLaw
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> law = LinearBearingLaw(kxx=1e6, kyy=1.5e6, cxx=200.0, cyy=200.0)
        >>> items = CreateRigidRotor(mbs, mass=10.0, polarInertia=0.05, diametralInertia=0.025,
        ...                          bearings=[(-0.2, law), (0.2, law)], speed=300.0,
        ...                          unbalanceMagnitude=1e-4, sensorPositions=[0.0])
        >>> mbs.Assemble()
        >>> from exurotor.builders.simulate import SimulateTime
        >>> r = SimulateTime(mbs, 0.02, stepSize=1e-4, progress=False)
        >>> t, x, y = items.Displacement(0.0)
        >>> bool(abs(x).max() > 0)
        True
    """
    w = "CreateRigidRotor"
    name = UniqueRotorName(mbs, name, w)
    drive = ResolveDrive(drive, driveTorque, w)
    CheckGraphicsArguments(show, color, w)
    driveTorque = drive if isinstance(drive, TorqueLaw) else None
    if rotorModel is not None:
        mass = rotorModel.mass if mass is None else mass
        polarInertia = rotorModel.polarInertia if polarInertia is None else polarInertia
        diametralInertia = rotorModel.diametralInertia if diametralInertia is None else diametralInertia
        centerOfMass = rotorModel.centerOfMass if centerOfMass is None else centerOfMass
        unbalanceMagnitude = rotorModel.unbalanceMagnitude if unbalanceMagnitude is None else unbalanceMagnitude
        unbalancePhase = rotorModel.unbalancePhase if unbalancePhase is None else unbalancePhase
        unbalancePosition = rotorModel.unbalancePosition if unbalancePosition is None else unbalancePosition
    if mass is None or polarInertia is None or diametralInertia is None:
        raise InputError(f"{w}: give rotorModel or all of mass, polarInertia, diametralInertia")
    m = CheckPositive("mass", mass, where=w)
    Jp = CheckPositive("polarInertia", polarInertia, where=w)
    Jd = CheckPositive("diametralInertia", diametralInertia, where=w)
    zc = CheckFinite("centerOfMass", 0.0 if centerOfMass is None else centerOfMass, where=w)
    U = CheckNonNegative("unbalanceMagnitude", 0.0 if unbalanceMagnitude is None else unbalanceMagnitude, where=w)
    phase = CheckFinite("unbalancePhase", 0.0 if unbalancePhase is None else unbalancePhase, where=w)
    zu = zc if unbalancePosition is None else CheckFinite("unbalancePosition", unbalancePosition, where=w)
    inertia = UnbalancedInertia(m, Jp, Jd, U, phase, zu - zc, where=w)
    prescribedSpin = CheckChoice("prescribedSpin", prescribedSpin, ("pd", "constraint"), where=w)
    wc = CheckPositive("driveBandwidth", driveBandwidth, where=w)
    prescribed = drive in ("prescribed", "ideal")
    source = speed if IsIdealSource(speed) else None
    omega0 = float(source.Speed(0.0)) if source is not None else CheckFinite("speed", speed, where=w)
    if source is not None and prescribedSpin == "constraint":
        raise InputError(f"{w}: prescribedSpin = 'constraint' needs a constant speed; use 'pd' for an IdealSource")

    entries = _BearingEntries(bearings, rotorModel, (not prescribed) or source is not None, symbolic, omega0, w)
    if not entries and sphericalJoint is None and axialStiffness is None:
        raise InputError(f"{w}: bearings is empty, no sphericalJoint and no axialStiffness: the rotor would be free "
                         "(with bearings=[] give axialStiffness and carry the rotor by connectors of your own)")

    x0 = [0.0] * 4 if initialDisplacement is None else [CheckFinite("initialDisplacement", v, where=w)
                                                        for v in initialDisplacement]
    v0 = [0.0] * 4 if initialVelocity is None else [CheckFinite("initialVelocity", v, where=w)
                                                    for v in initialVelocity]
    if len(x0) != 4 or len(v0) != 4:
        raise InputError(f"{w}: initialDisplacement/initialVelocity must have 4 values [x, y, thetaX, thetaY]")
    zj = None if sphericalJoint is None else CheckFinite("sphericalJoint", sphericalJoint, where=w)
    kj = None if jointStiffness is None else CheckPositive("jointStiffness", jointStiffness, where=w)
    kzGiven = None if axialStiffness is None else CheckNonNegative("axialStiffness", axialStiffness, where=w)
    dzGiven = None if axialDamping is None else CheckNonNegative("axialDamping", axialDamping, where=w)
    sensorPositions = [CheckFinite(f"sensorPositions[{i}]", z, where=w) for i, z in enumerate(sensorPositions)]

    ground = mbs.AddObject(ObjectGround(referencePosition=[0.0, 0.0, 0.0]))
    d = mbs.CreateRigidBody(name=name, referencePosition=[0.0, 0.0, zc], inertia=inertia,
                            nodeType=exu.NodeType.RotationRxyz,
                            gravity=[0.0, 0.0, 0.0] if gravity is None else [float(g) for g in gravity],
                            initialAngularVelocity=[0.0, 0.0, omega0], returnDict=True, show=False)
    body, node = d["bodyNumber"], d["nodeNumber"]
    mbs.SetNodeParameter(node, "initialCoordinates", [x0[0], x0[1], 0.0, x0[2], x0[3], 0.0])
    mbs.SetNodeParameter(node, "initialVelocities", [v0[0], v0[1], 0.0, v0[2], v0[3], omega0])

    items = RigidRotorItems(mbs=mbs, node=node, body=body, ground=ground, bearings=[], drive=None,
                            joint=None, sensors={}, spinSensors=(), centerOfMass=zc, speed=omega0,
                            prescribedSpin=prescribed)
    st = items.state
    st.update(speed=omega0, source=source, speedUpdates=[])
    variables = mbs.variables
    nodeOut = exu.OutputVariableType.AngularVelocity

    def SpinSpeed():
        return mbs.GetNodeOutput(node, nodeOut)[2]

    speedSymbol = None
    if symbolic:
        from .symbolic import SymbolicLateralForceUF, SymbolicVariable
        speedSymbol = SymbolicVariable(mbs, f"{name}.speed", omega0)
        st["speedSymbol"] = speedSymbol
        if not prescribed or source is not None:
            def UpdateSpeed(mbs, t):
                speedSymbol.SetValue(SpinSpeed() if source is None else source.Speed(t))
            PreStepTasks(mbs).append(UpdateSpeed)

    # pedestals of the model that carry a bearing: a mass point each, on its connector to ground
    used = {getattr(table, "support", None) for _, _, _, table in entries}
    for sup in getattr(rotorModel, "supports", []) if rotorModel is not None else []:
        if sup.name in used:
            items.supports[sup.name] = CreateSupport(mbs, sup, symbolic=symbolic, name=f"{name}:{sup.name}")
    bearingSupports = dict(bearingSupports or {})
    for k in bearingSupports:
        if not isinstance(k, int) or not 0 <= k < len(entries):
            raise InputError(f"{w}: bearingSupports key {k!r}: must be a bearing index in [0, {len(entries) - 1}]")

    # bearings
    for k, (z, law, control, table) in enumerate(entries):
        supportSide = bearingSupports.get(k)
        if supportSide is None and getattr(table, "support", None) is not None:
            supportSide = items.supports[table.support]
        if k == 0 and zj is None:
            try:
                Kl = law.Linearization(speed=omega0)[0]
            except Exception:  # a law without a usable linearisation: fall back to 1e6 N/m
                Kl = np.zeros((2, 2))
            kz = (float(np.max(np.abs(Kl))) or 1e6) if kzGiven is None else kzGiven
            dz = _AxialDamping(kz, m) if dzGiven is None else dzGiven
        else:
            kz = dz = 0.0
        usesSpeed = bool(getattr(law, "isSpeedDependent", False))

        def MakeUF(law=law, control=control, usesSpeed=usesSpeed):
            def UFbearing(mbs, t, itemNumber, displacement, velocity, stiffness, damping, offset):
                if usesSpeed:
                    s = SpinSpeed() if not prescribed else (st["speed"] if source is None else source.Speed(t))
                else:
                    s = st["speed"]
                if not law.usesControl:
                    u = 0.0
                elif isinstance(control, tuple):
                    u = tuple(variables.get(c, 0.0) for c in control)
                else:
                    u = variables.get(control, 0.0)
                fx, fy = law.Force(displacement[0], displacement[1], velocity[0], velocity[1], speed=s, u=u)
                return [-fx, -fy, stiffness[2] * displacement[2] + damping[2] * velocity[2]]
            return UFbearing

        if supportSide is None:
            con = mbs.CreateCartesianSpringDamper(
                name=f"{name}:bearing{k}", itemNumbers=[ground, body], localPosition0=[0.0, 0.0, z],
                localPosition1=[0.0, 0.0, z - zc], stiffness=[0.0, 0.0, kz], damping=[0.0, 0.0, dz],
                springForceUserFunction=0 if symbolic else MakeUF(), show=False)
        else:
            if kz or dz:
                # the axial spring stays on ground (the support side has no axial coordinate)
                items.axialSpring = _AxialSpring(mbs, name, ground, body, z, zc, kz, dz)
            m0 = SupportMarker(mbs, supportSide, None, w)
            m1 = mbs.AddMarker(MarkerBodyPosition(bodyNumber=body, localPosition=[0.0, 0.0, z - zc]))
            con = mbs.AddObject(ObjectConnectorCartesianSpringDamper(
                name=f"{name}:bearing{k}", markerNumbers=[m0, m1], stiffness=[0.0] * 3, damping=[0.0] * 3,
                springForceUserFunction=0 if symbolic else MakeUF(),
                visualization={"show": False, "drawSize": -1.0, "color": [-1.0] * 4}))
        if symbolic:
            if not law.usesControl:
                uCtl = 0.0
            elif isinstance(control, tuple):
                uCtl = tuple(ControlSymbol(mbs, c) for c in control)
            else:
                uCtl = ControlSymbol(mbs, control)
            sf = SymbolicLateralForceUF(mbs, law, con, speed=speedSymbol, control=uCtl)
            items.symbolicFunctions.append(sf)
            mbs.SetObjectParameter(con, "springForceUserFunction", sf)
        items.bearings.append(con)
        if (table is not None and getattr(table, "isSpeedDependent", False)
                and not isinstance(law, TabulatedBearingLaw)):
            def Update(s, law=law, table=table, con=con):
                new = LinearBearingLaw.FromBearing(table, s)
                law.__dict__.update(new.__dict__)
                if symbolic:
                    sf2 = SymbolicLateralForceUF(mbs, law, con, speed=speedSymbol)
                    items.symbolicFunctions.append(sf2)
                    mbs.SetObjectParameter(con, "springForceUserFunction", sf2)
            st["speedUpdates"].append(Update)

    if not entries and zj is None:
        # no bearing: the lateral forces come from the user's own connectors, the axial spring sits at the
        # centre of mass (a force along the axis: no moment wherever it acts)
        dz = _AxialDamping(kzGiven, m) if dzGiven is None else dzGiven
        items.axialSpring = _AxialSpring(mbs, name, ground, body, zc, zc, kzGiven, dz)

    # spherical joint at one end
    if zj is not None:
        if kj is None:
            items.joint = mbs.CreateSphericalJoint(name=f"{name}:joint", itemNumbers=[ground, body],
                                                   position=[0.0, 0.0, zj], show=False)
        else:
            dj = 2 * 0.01 * math.sqrt(kj * m)  # 1 % of critical
            items.joint = mbs.CreateCartesianSpringDamper(
                name=f"{name}:joint", itemNumbers=[ground, body], localPosition0=[0.0, 0.0, zj],
                localPosition1=[0.0, 0.0, zj - zc], stiffness=[kj] * 3, damping=[dj] * 3, show=False)

    if drive != "none":
        _AddDrive(mbs, items, prescribedSpin, driveTorque, float(inertia.inertiaTensor[2, 2]), wc, speedSymbol, name)
    for z in sensorPositions:
        items.sensors[z] = mbs.AddSensor(SensorBody(
            name=f"{name}:sensor{z:g}", bodyNumber=body, localPosition=[0.0, 0.0, z - zc],
            storeInternal=True, writeToFile=False, outputVariableType=exu.OutputVariableType.Displacement))
    items.spinSensors = (
        mbs.AddSensor(SensorNode(name=f"{name}:spinAngle", nodeNumber=node, storeInternal=True,
                                 writeToFile=False, outputVariableType=exu.OutputVariableType.Coordinates)),
        mbs.AddSensor(SensorNode(name=f"{name}:spinSpeed", nodeNumber=node, storeInternal=True,
                                 writeToFile=False, outputVariableType=exu.OutputVariableType.AngularVelocity)))
    items.spinCoordinate = (node, 5)
    RegisterRotor(mbs, items, [(node, 2), (node, 5)])
    AddRotorGraphics(mbs, items, show=show, color=color)
    return items
