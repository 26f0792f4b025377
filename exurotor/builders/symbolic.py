"""Record exurotor force laws as Exudyn symbolic user functions.

A :class:`~exurotor.laws.base.LateralLaw` or :class:`~exurotor.laws.base.TorqueLaw` is written
once with plain arithmetic and the functions of an ``ops`` argument. Passing :data:`SYMBOLIC_OPS`
and symbolic arguments records that same code into an ``exudyn.symbolic`` expression tree, which
C++ evaluates without calling Python (0.14-0.34 us per call instead of about 0.8 us).

Values that change during a run (control input ``u``, spin speed of a free rotor) are *named*
symbolic variables (:func:`SymbolicVariable`); a pre-step user function sets them (zero-order hold).
Everything else a law captures is frozen at recording time.

The returned symbolic function objects hold the expression tree and must live as long as the mbs;
:func:`KeepAlive` stores them in ``mbs.variables``.
"""

import exudyn as exu
from exudyn.advancedUtilities import CreateSymbolicUserFunction

__all__ = ["SymbolicOps", "SYMBOLIC_OPS", "SymbolicVariable", "KeepAlive", "RecordUserFunction",
           "SymbolicLateralForceUF", "SymbolicTorqueUF"]

esym = exu.symbolic

#: key in ``mbs.variables`` of the list that keeps symbolic objects alive
KEEP_ALIVE_KEY = "exurotor.keepAlive"


class SymbolicOps:
    """Math functions for ``exudyn.symbolic.Real`` values, mirroring :class:`~exurotor.laws.base.FloatOps`."""
    sqrt = staticmethod(esym.sqrt)
    tanh = staticmethod(esym.tanh)
    exp = staticmethod(esym.exp)
    sin = staticmethod(esym.sin)
    cos = staticmethod(esym.cos)
    abs = staticmethod(esym.abs)
    min = staticmethod(esym.min)
    max = staticmethod(esym.max)
    sign = staticmethod(esym.sign)


SYMBOLIC_OPS = SymbolicOps()


def KeepAlive(mbs, *objects):
    """Store ``objects`` in ``mbs.variables`` so that they live as long as the mbs; return the first."""
    mbs.variables.setdefault(KEEP_ALIVE_KEY, []).extend(objects)
    return objects[0] if objects else None


def SymbolicVariable(mbs, name, value=0.0):
    """A named symbolic variable (changed with ``.SetValue``), kept alive in ``mbs``.

    Example:
        >>> import exudyn as exu
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> u = SymbolicVariable(mbs, "u", 0.5)
        >>> u.Evaluate()
        0.5
    """
    var = esym.Real(str(name), float(value))
    KeepAlive(mbs, var)
    return var


def RecordUserFunction(mbs, function, userFunctionName, itemIndex):
    """Record a Python user function (Exudyn's exact argument list) as a symbolic one, kept alive.

    Args:
        mbs: the MainSystem.
        function: Python function written with symbolic-compatible arithmetic (ops functions).
        userFunctionName: e.g. 'springForceUserFunction', 'loadUserFunction'.
        itemIndex: ObjectIndex or LoadIndex the function is meant for.

    Returns:
        The symbolic user function; set it with ``mbs.SetObjectParameter``/``SetLoadParameter``.
    """
    rec = esym.GetRecording()
    try:
        uf = CreateSymbolicUserFunction(mbs, function, userFunctionName, itemIndex)
    finally:
        esym.SetRecording(rec)
    return KeepAlive(mbs, uf)


def SymbolicLateralForceUF(mbs, law, itemIndex, speed=0.0, control=0.0):
    """Record ``law`` as the ``springForceUserFunction`` of a CartesianSpringDamper.

    The connector is ground (marker 0) -> rotor (marker 1); its force is minus the force on the
    rotor. The axial component keeps the built-in linear form ``stiffness[2]*dz + damping[2]*vz``.

    Args:
        mbs: the MainSystem.
        law: a LateralLaw with ``symbolic = True``.
        itemIndex: the ObjectIndex of the CartesianSpringDamper.
        speed: spin speed (rad/s): a float (frozen) or a named symbolic variable.
        control: control input: a float (frozen) or a named symbolic variable.

    Returns:
        The symbolic user function (already kept alive); set it with
        ``mbs.SetObjectParameter(itemIndex, 'springForceUserFunction', uf)``.
    """
    ops = SYMBOLIC_OPS

    def UFlateralForce(mbs, t, itemNumber, displacement, velocity, stiffness, damping, offset):
        fx, fy = law.Force(displacement[0], displacement[1], velocity[0], velocity[1],
                           speed=speed, u=control, ops=ops)
        return [-fx, -fy, stiffness[2] * displacement[2] + damping[2] * velocity[2]]

    return RecordUserFunction(mbs, UFlateralForce, "springForceUserFunction", itemIndex)


def SymbolicTorqueUF(mbs, law, itemIndex):
    """Record a TorqueLaw as the ``springTorqueUserFunction`` of a TorsionalSpringDamper (ground -> rotor).

    The connector torque is minus the drive torque on the rotor (body 1 receives its negative).
    """
    ops = SYMBOLIC_OPS

    def UFdriveTorque(mbs, t, itemNumber, rotation, angularVelocity, stiffness, damping, offset):
        return -law.Torque(t, rotation, angularVelocity, ops=ops)

    return RecordUserFunction(mbs, UFdriveTorque, "springTorqueUserFunction", itemIndex)
