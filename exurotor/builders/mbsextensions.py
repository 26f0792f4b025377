"""``mbs.CreateFlexibleRotor(...)``, ``mbs.CreateRigidRotor(...)`` and ``mbs.CreateRotorFromModel(...)``
(a model file's rotor with its laws, motor and gas bearings) on Exudyn's MainSystem.

Bound the way Exudyn binds its own ``mbs.CreateRigidBody``: functions named ``MainSystem<Name>``
marked with ``exudyn.misc.extensionRegistry.extends(exudyn.MainSystem)`` and bound by its
``install()`` (which refuses to overwrite an existing MainSystem method). They are thin: each
calls the free function of the same name (:func:`~exurotor.builders.flexible.CreateFlexibleRotor`,
:func:`~exurotor.builders.rigid.CreateRigidRotor`), imported on first call, and returns its item
object. The binding happens on the first import of :mod:`exurotor.builders` (any builder); a plain
``import exurotor`` stays light and below the Exudyn layer. An Exudyn script reads::

    import exudyn as exu
    import exurotor, exurotor.builders
    mbs = exu.SystemContainer().AddSystem()
    rotor = mbs.CreateFlexibleRotor(exurotor.LoadRotorModel("fe17_benchmark.toml"), speed=300.0)
"""

import warnings

import exudyn
from exudyn.misc.extensionRegistry import extends, install

__all__ = ["MainSystemCreateFlexibleRotor", "MainSystemCreateRigidRotor", "MainSystemCreateRotorFromModel", "Install"]


@extends(exudyn.MainSystem)
def MainSystemCreateFlexibleRotor(mbs, rotorModel, **kwargs):
    """Create an FE (or any linear) rotor model as one ObjectGenericODE2 with its drive, station
    markers, sensors and graphics: ``exurotor.builders.flexible.CreateFlexibleRotor(mbs, ...)``
    (same arguments, see there).

    Returns:
        :class:`~exurotor.builders.flexible.FlexibleRotorItems` (node, object, marker and sensor indices).

    Example:
        >>> import exudyn as exu
        >>> import exurotor.builders
        >>> from exurotor.model.rigidrotor import RigidRotorModel
        >>> from exurotor.model.components import LinearBearing
        >>> b = [LinearBearing(axialPosition=z, kxx=1e6, kyy=1e6) for z in (-0.2, 0.2)]
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> rotor = mbs.CreateFlexibleRotor(RigidRotorModel(10.0, 0.05, 0.025, b), speed=100.0)
        >>> mbs.GetObject(rotor.object)["objectType"]
        'GenericODE2'
    """
    from .flexible import CreateFlexibleRotor
    return CreateFlexibleRotor(mbs, rotorModel, **kwargs)


@extends(exudyn.MainSystem)
def MainSystemCreateTransientGasBearing(mbs, station, bearing, speed, **kwargs):
    """Create a gas bearing whose force is the transient Reynolds film:
    ``exurotor.builders.transientfilm.CreateTransientGasBearing(mbs, ...)`` (same arguments, see there).

    Returns:
        :class:`~exurotor.builders.transientfilm.TransientBearingItems` (connector, markers, film).
    """
    from .transientfilm import CreateTransientGasBearing
    return CreateTransientGasBearing(mbs, station, bearing, speed, **kwargs)


__all__ += ["MainSystemCreateTransientGasBearing"]


@extends(exudyn.MainSystem)
def MainSystemCreateRigidRotor(mbs, rotorModel=None, **kwargs):
    """Create a rigid rotor (rigid body on an Rxyz node spinning about body z, bearings as
    connectors, drive, sensors, graphics): ``exurotor.builders.rigid.CreateRigidRotor(mbs, ...)``
    (same arguments, see there).

    Returns:
        :class:`~exurotor.builders.rigid.RigidRotorItems` (node, body, connector and sensor indices).

    Example:
        >>> import exudyn as exu
        >>> import exurotor.builders
        >>> from exurotor.laws.linear import LinearBearingLaw
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> law = LinearBearingLaw(kxx=1e6, kyy=1e6)
        >>> rotor = mbs.CreateRigidRotor(mass=10.0, polarInertia=0.05, diametralInertia=0.025,
        ...                              bearings=[(-0.2, law), (0.2, law)], speed=100.0)
        >>> mbs.GetObject(rotor.body)["objectType"]
        'RigidBody'
    """
    from .rigid import CreateRigidRotor
    return CreateRigidRotor(mbs, rotorModel, **kwargs)


@extends(exudyn.MainSystem)
def MainSystemCreateRotorFromModel(mbs, rotorModel, **kwargs):
    """Create a rotor model file's rotor with its ``[[law]]`` entries as station connectors, its
    ``[motor]`` as the drive and its ``[[gasBearing]]`` entries as gas bearings:
    ``exurotor.builders.fromfile.CreateRotorFromModel(mbs, ...)`` (same arguments, see there).

    Returns:
        :class:`~exurotor.builders.flexible.FlexibleRotorItems`.
    """
    from .fromfile import CreateRotorFromModel
    return CreateRotorFromModel(mbs, rotorModel, **kwargs)


def Install():
    """Bind the functions above to exudyn.MainSystem (again harmless; a clash warns and skips)."""
    try:
        install()
    except AttributeError as err:  # a MainSystem method of that name exists already (newer Exudyn)
        warnings.warn(f"exurotor: mbs.CreateFlexibleRotor / mbs.CreateRigidRotor not bound: {err}",
                      RuntimeWarning, stacklevel=2)


Install()
