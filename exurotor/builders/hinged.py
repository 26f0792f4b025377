"""Build a hinged vertical rigid rotor: a spherical joint on the axis, one lateral support, gravity.

The rotor is :func:`~exurotor.builders.rigid.CreateRigidRotor`'s rigid body (``NodeRigidBodyRxyz``,
spin = body z, node at the disc centre z_c, unbalance as a centre-of-mass offset) with

* a spherical joint at z_h on the axis (ideal, for implicit solvers; or a stiff penalty spring with
  1 % damping for explicit solvers and eigen-analyses);
* one lateral support at z_s carrying any :class:`~exurotor.laws.base.LateralLaw` (no axial
  stiffness: the joint carries the axial load);
* gravity g along -z, either as the weight m g at the disc centre on the geometric axis
  (``gravityAt='axis'``: the linear destiffening -m g (z_c - z_h) of the tilt and nothing else) or at
  the eccentric centre of mass (``'centerOfMass'``, the true rig: adds the rotating moment m g e);
* the spin prescribed (float or :class:`~exurotor.laws.dcmotor.IdealSource`, stiff PD drive) or
  driven by a :class:`~exurotor.laws.base.TorqueLaw` (e.g. :class:`~exurotor.laws.dcmotor.DCMotor`).

A penalty joint starts compressed by its static load m g / kj: no axial ringing, and the prestress
gives the linearisation its gravity destiffening (an uncompressed spring linearises without it).

The initial state is given as tilt angles (alpha about y, beta about -x: alpha tilts the axis
towards +x, beta towards +y; docs/conventions.md) and their rates. The node starts at
(z_c - z_h) (sin alpha, sin beta) from the axis with velocity (z_c - z_h) (alpha', beta'), which
matches the joint to first order in the tilt.

:func:`HingedRotorEigenvalues` linearises the upright rotor (penalty joint) and returns its two tilt
modes: at rest sqrt((k (z_s - z_h)^2 - m g (z_c - z_h)) / J_h) for a linear support of stiffness k,
J_h = Jd + m (z_c - z_h)^2 the transverse inertia about the hinge; at spin Omega the gyroscopic
split (J_h w^2 - K)^2 = (Jp Omega w)^2 for an isotropic K.
"""

import math

import numpy as np

from ..checks import CheckChoice, CheckFinite, CheckPositive
from ..errors import InputError
from .rigid import CreateRigidRotor

__all__ = ["CreateHingedRotor", "HingedRotorEigenvalues"]


def _GravityVector(gravity, where):
    """Checked gravity vector (3 finite values, m/s^2); None: zero. Lateral parts are refused: the
    prestress of the penalty joint and the 'axis' weight assume gravity along the rotor axis."""
    if gravity is None:
        return [0.0, 0.0, 0.0]
    v = list(gravity) if isinstance(gravity, (list, tuple)) or hasattr(gravity, "__len__") else None
    if v is None or len(v) != 3:
        raise InputError(f"{where}: gravity = {gravity!r}: must be a vector [gx, gy, gz] (m/s^2) or None")
    v = [CheckFinite(f"gravity[{i}]", x, where=where) for i, x in enumerate(v)]
    if v[0] != 0.0 or v[1] != 0.0:
        raise InputError(f"{where}: gravity = {gravity!r}: a hinged vertical rotor takes gravity along its "
                         "axis only: [0, 0, gz]")
    return v


def _Pair(name, value, where):
    """Checked (a, b) of a two-value argument."""
    v = [0.0, 0.0] if value is None else list(value)
    if len(v) != 2:
        raise InputError(f"{where}: {name} = {value!r}: must have 2 values (alpha, beta)")
    return [CheckFinite(f"{name}[{i}]", x, where=where) for i, x in enumerate(v)]


def CreateHingedRotor(mbs, mass, polarInertia, diametralInertia, centerOfMass, supportPosition, support,
                      hingePosition=0.0, speed=0.0, driveTorque=None, unbalanceMagnitude=0.0, gravity=None,
                      gravityAt="axis", jointStiffness=None, initialTilt=None, initialTiltRate=None,
                      sensorPositions=(), symbolic=False, driveBandwidth=1e4, name="hinged"):
    """Add a hinged vertical rigid rotor (module docstring) to ``mbs``; the caller assembles.

    Args:
        mbs: the MainSystem.
        mass: m (kg), > 0.
        polarInertia: Jp about the spin axis (kg m^2), > 0.
        diametralInertia: Jd about a transverse axis through the centre of mass (kg m^2), > 0.
        centerOfMass: axial position z_c of the disc centre / centre of mass (m), != hingePosition.
        supportPosition: axial position z_s of the lateral support (m), != hingePosition.
        support: the support's :class:`~exurotor.laws.base.LateralLaw` (x, y of the axis point at z_s).
        hingePosition: axial position z_h of the spherical joint (m).
        speed: prescribed spin speed (rad/s, float or IdealSource) or, with ``driveTorque``, the
            initial speed.
        driveTorque: None (prescribed spin) or a TorqueLaw (free spin).
        unbalanceMagnitude: U = m e (kg m), >= 0, at the centre of mass, phase 0 along body x.
        gravity: gravity vector (m/s^2), e.g. [0, 0, -9.81]; None: no gravity.
        gravityAt: 'axis' (weight at the disc centre on the geometric axis) or 'centerOfMass'.
        jointStiffness: None (ideal spherical joint) or the penalty stiffness kj (N/m), > 0.
        initialTilt: (alpha, beta) at t = 0 (rad); default upright.
        initialTiltRate: (alpha', beta') at t = 0 (rad/s).
        sensorPositions: axial positions (m) of stored displacement sensors.
        symbolic: record the support law and the drive as exudyn.symbolic user functions.
        driveBandwidth: bandwidth (rad/s) of the PD drive of a prescribed spin, > 0.
        name: item name prefix (the weight load is ``f"{name}:weight"``).

    Returns:
        :class:`~exurotor.builders.rigid.RigidRotorItems`.

    Raises:
        InputError: bad arguments (before any item is created).

    Example:
        >>> import exudyn as exu
        >>> from exurotor.laws.linear import LinearBearingLaw
        >>> from exurotor.builders.eigen import ExudynEigenvalues
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> law = LinearBearingLaw(kxx=2e4, kyy=2e4)
        >>> items = CreateHingedRotor(mbs, 10.0, 0.02, 0.1, centerOfMass=0.5, supportPosition=0.3,
        ...                           support=law, gravity=[0, 0, -9.81], jointStiffness=1e9)
        >>> mbs.Assemble()
        >>> round(float(ExudynEigenvalues(mbs)[0].imag), 2)    # sqrt((2e4 0.09 - 49.05) / 2.6)
        25.95
    """
    w = "CreateHingedRotor"
    m = CheckPositive("mass", mass, where=w)
    zc = CheckFinite("centerOfMass", centerOfMass, where=w)
    zs = CheckFinite("supportPosition", supportPosition, where=w)
    zh = CheckFinite("hingePosition", hingePosition, where=w)
    for arg, z in (("centerOfMass", zc), ("supportPosition", zs)):
        if z == zh:
            raise InputError(f"{w}: {arg} = {z!r} m equals hingePosition: allowed any other axial position")
    gvec = _GravityVector(gravity, w)
    g = math.sqrt(sum(v * v for v in gvec))
    gravityAt = CheckChoice("gravityAt", gravityAt, ("axis", "centerOfMass"), where=w)
    kj = None if jointStiffness is None else CheckPositive("jointStiffness", jointStiffness, where=w)
    alpha, beta = _Pair("initialTilt", initialTilt, w)
    rateA, rateB = _Pair("initialTiltRate", initialTiltRate, w)
    arm = zc - zh
    # Rxyz node at the disc centre: alpha = thetaY, beta = -thetaX (docs/conventions.md)
    disp = [arm * math.sin(alpha), arm * math.sin(beta), -beta, alpha]
    vel = [arm * rateA, arm * rateB, -rateB, rateA]
    items = CreateRigidRotor(mbs, mass=m, polarInertia=polarInertia, diametralInertia=diametralInertia,
                             centerOfMass=zc, bearings=[(zs, support)], speed=speed, driveTorque=driveTorque,
                             unbalanceMagnitude=unbalanceMagnitude, sphericalJoint=zh,
                             jointStiffness=kj,
                             gravity=gvec if g > 0.0 and gravityAt == "centerOfMass" else None,
                             sensorPositions=sensorPositions, initialDisplacement=disp, initialVelocity=vel,
                             symbolic=symbolic, driveBandwidth=driveBandwidth, name=name)
    if g > 0.0 and gravityAt == "axis":   # at the body reference point: the disc centre on the axis
        mbs.CreateForce(name=f"{name}:weight", itemNumber=items.body, localPosition=[0.0, 0.0, 0.0],
                        loadVector=[m * v for v in gvec], show=False)
    if g > 0.0 and kj is not None:   # penalty joint deflected by its static load m g / kj
        q0 = list(mbs.GetNodeParameter(items.node, "initialCoordinates"))
        q0[2] = m * gvec[2] / kj
        mbs.SetNodeParameter(items.node, "initialCoordinates", q0)
    return items


def HingedRotorEigenvalues(mass, polarInertia, diametralInertia, centerOfMass, supportPosition, support,
                           speed=0.0, hingePosition=0.0, gravity=None, jointStiffness=1e9):
    """The two tilt eigenvalues (1/s) of a hinged rotor linearised upright at spin ``speed`` (rad/s).

    Built in a new system with a penalty joint (prestressed by m g, module docstring) and no
    unbalance; the joint's own modes (|lambda| >= 0.1 sqrt(kj / m)) are dropped. Arguments as in
    :func:`CreateHingedRotor`; ``jointStiffness`` (N/m) > 0: its compliance lowers the tilt
    frequencies in proportion to 1/kj (measured 1.5e-7 at 1e10 N/m for a 12 kg rotor).

    Returns:
        ndarray of complex eigenvalues with Im > 0, sorted by Im(lambda).

    Example:
        >>> from exurotor.laws.linear import LinearBearingLaw
        >>> lam = HingedRotorEigenvalues(10.0, 0.02, 0.1, 0.5, 0.3, LinearBearingLaw(kxx=2e4, kyy=2e4),
        ...                              gravity=[0, 0, -9.81])
        >>> [round(float(v.imag), 2) for v in lam]
        [25.95, 25.95]
    """
    from .eigen import ExudynEigenvalues
    from .system import NewSystem
    w = "HingedRotorEigenvalues"
    speed = CheckFinite("speed", speed, where=w)
    kj = CheckPositive("jointStiffness", jointStiffness, where=w)
    SC, mbs = NewSystem()
    # no unbalance: the centre of mass is on the axis and both gravityAt forms are the same load
    CreateHingedRotor(mbs, mass, polarInertia, diametralInertia, centerOfMass, supportPosition, support,
                      hingePosition=hingePosition, speed=speed, gravity=gravity, gravityAt="centerOfMass",
                      jointStiffness=kj, name="hinged")
    mbs.Assemble()
    lam = ExudynEigenvalues(mbs)
    lam = lam[np.abs(lam) < 0.1 * math.sqrt(kj / float(mass))]
    return lam[np.argsort(lam.imag)]
