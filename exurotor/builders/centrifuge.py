"""The Exudyn model of the hinged centrifuge rig: a scaled
:class:`~exurotor.machines.centrifuge.ScaledCentrifugeModel` mapped onto
:func:`~exurotor.builders.hinged.CreateHingedRotor`.

One rigid body (``NodeRigidBodyRxyz``, spin = body z) with the rig's mass, transverse inertia about
the disc centre and polar inertia, its node at the disc height; the unbalance is the centre-of-mass
offset (the spin feels the whirl: Sommerfeld effect); a spherical joint at z = 0 (ideal, or a
penalty spring for explicit solvers); the rubber support at the support height as a connector
carrying the rig's :class:`~exurotor.laws.cubic.CubicSupport`; gravity along -z; the spin driven by
a torque law (the DC motor) or prescribed (float or IdealSource). The dimensionless mapping of the
study (ramps, initial whirl) is in :mod:`exurotor.studies.centrifuge_mbs`.
"""

from ..checks import CheckChoice
from ..errors import InputError
from .hinged import CreateHingedRotor

__all__ = ["CreateCentrifugeRotor"]


def CreateCentrifugeRotor(mbs, rig, speed=0.0, driveTorque=None, isotropic=True, initialTilt=None,
                          initialTiltRate=None, jointStiffness=None, symbolic=True, driveBandwidth=2000.0,
                          gravityAt="axis", name="centrifuge"):
    """Add the centrifuge rig ``rig`` (module docstring) to ``mbs``; the caller assembles.

    Args:
        mbs: the MainSystem.
        rig: a :class:`~exurotor.machines.centrifuge.ScaledCentrifugeModel` (or the unscaled model).
        speed: prescribed spin speed (rad/s, float or IdealSource), or the initial speed with ``driveTorque``.
        driveTorque: None (prescribed spin) or a TorqueLaw (e.g. ``rig.Motor(voltage)``).
        isotropic: support with c12 = c11 (``rig.Support(isotropic=...)``).
        initialTilt, initialTiltRate: (alpha, beta) (rad) and rates (rad/s) at t = 0.
        jointStiffness: None (ideal spherical joint) or a penalty stiffness (N/m).
        symbolic: record the support law and the drive as exudyn.symbolic user functions.
        driveBandwidth: PD bandwidth (rad/s) of a prescribed spin.
        gravityAt: 'axis' (the weight at the disc centre on the axis, the reconstruction's -m g L) or
            'centerOfMass' (at the eccentric centre of mass).
        name: item name prefix.

    Returns:
        :class:`~exurotor.builders.rigid.RigidRotorItems` (sensor at the support height).
    """
    w = "CreateCentrifugeRotor"
    if not all(hasattr(rig, a) for a in ("mass", "polarInertia", "transverseInertia", "Support", "gravity")):
        raise InputError(f"{w}: rig = {rig!r}: must be a CentrifugeModel / ScaledCentrifugeModel")
    CheckChoice("gravityAt", gravityAt, ("axis", "centerOfMass"), where=w)
    return CreateHingedRotor(mbs, rig.mass, rig.polarInertia, rig.transverseInertia, centerOfMass=rig.diskHeight,
                             supportPosition=rig.supportHeight, support=rig.Support(isotropic=isotropic),
                             speed=speed, driveTorque=driveTorque, unbalanceMagnitude=rig.mass * rig.eccentricity,
                             gravity=[0.0, 0.0, -float(rig.gravity)], gravityAt=gravityAt,
                             jointStiffness=jointStiffness, initialTilt=initialTilt, initialTiltRate=initialTiltRate,
                             sensorPositions=[rig.supportHeight], symbolic=symbolic, driveBandwidth=driveBandwidth,
                             name=name)
