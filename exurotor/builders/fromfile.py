"""A rotor model file's nonlinear parts built in Exudyn: ``[[law]]`` entries as station connectors,
``[motor]`` as the spin drive, ``[[gasBearing]]`` entries as frequency-dependent bearings.

:func:`CreateRotorFromModel` (also ``mbs.CreateRotorFromModel``) only wires: the law objects come
from :mod:`exurotor.machines.modellaws` (the same ones the matrix path linearises), each becomes a
``CartesianSpringDamper`` on its station (:func:`~exurotor.builders.flexible.CreateFlexibleRotor`
with ``stationLaws``), the motor a connector on the spin coordinate
(:mod:`exurotor.builders.drive`), an MRF damper's coil current a control input held at the
file's ``current`` (:func:`~exurotor.builders.controls.AddControlInput`; change it with your own
control input of the same name). Exudyn's eigen-analysis linearises at the initial state, so by
default each law's node starts at the operating point written in the file (``x0``, ``y0``): the
Exudyn eigenvalues are then those of the matrix path's linearised rotor
(:func:`~exurotor.machines.modellaws.LinearisedRotor`).
"""

import numpy as np

from ..checks import CheckFinite
from ..errors import InputError
from ..machines.modellaws import BuildLaw, BuildMotor, GasBearingComponents
from ..model.rotor import RotorModel
from ..units import RadPerSToRpm

__all__ = ["ModelStationLaws", "CreateRotorFromModel", "OperatingPointDisplacement"]


def _ControlName(name, entry):
    return f"{name}:{entry['key']}.current"


def ModelStationLaws(model, name="rotor", source="<model>"):
    """The ``stationLaws`` of a model's ``[[law]]`` entries: [(node, law, controlName)].

    ``controlName`` is the key of the law's control input in ``mbs.variables``
    (``'<name>:law[i].current'``; read only by laws with a control input, the MRF damper).

    Example:
        >>> from exurotor.model.modelio import RotorModelFromDict
        >>> d = {"materials": {"s": {"density": 7810.0, "youngsModulus": 2.1e11, "shearModulus": 8.1e10}},
        ...      "shaft": [{"length": 0.25, "outerDiameter": 0.05, "material": "s", "count": 2}],
        ...      "law": [{"node": 2, "kind": "mrf", "maxCurrent": 2.0, "coefficientSlope": 500.0}]}
        >>> [(n, type(law).__name__, c) for n, law, c in ModelStationLaws(RotorModelFromDict(d))]
        [(2, 'MRFDamper', 'rotor:law[0].current')]
    """
    return [(e["node"], BuildLaw(e, source), _ControlName(name, e)) for e in getattr(model, "laws", None) or []]


def OperatingPointDisplacement(model, ndof=None):
    """Initial displacement (``ndof``, default model.ndof) with each law's node at its operating
    point (x0, y0) (m), the other coordinates zero."""
    q0 = np.zeros(model.ndof if ndof is None else int(ndof))
    for e in getattr(model, "laws", None) or []:
        ix, iy = model.NodeDofs(e["node"])[:2]
        q0[ix] += e["operatingPoint"].get("x0", 0.0)
        q0[iy] += e["operatingPoint"].get("y0", 0.0)
    return q0


def CreateRotorFromModel(mbs, rotorModel, speed=0.0, drive=None, atOperatingPoint=True,
                         gasBearingSpeeds=None, name=None, **kwargs):
    """Create a rotor model file's rotor with its laws, motor and gas bearings as Exudyn items.

    Args:
        mbs: the MainSystem.
        rotorModel: a RotorModel from :func:`~exurotor.model.modelio.LoadRotorModel` (its
            ``laws``, ``motor``, ``gasBearings`` records); a model without them is built as by
            :func:`~exurotor.builders.flexible.CreateFlexibleRotor`.
        speed: the (initial or prescribed) spin speed (rad/s).
        drive: None: the file's ``[motor]`` (a DCMotor connector; free spin), else
            ``'prescribed'``; any other value as in CreateFlexibleRotor (it replaces the motor).
        atOperatingPoint: start each law's node at the file's operating point (x0, y0), so that
            Exudyn's linearisation is the file's; ignored when ``initialDisplacement`` is given.
        gasBearingSpeeds: speeds (rad/s) of the gas bearings' Reynolds coefficient tables (default
            ``[speed]``; several for a later SetRotorSpeed).
        name: item name prefix (default 'rotor', 'rotor1', ...).
        **kwargs: further arguments of CreateFlexibleRotor (``sensorNodes``, ``bearingForm``,
            ``stationLawForm``, ``symbolic``, ...); ``stationLaws`` adds laws to the file's.

    Returns:
        :class:`~exurotor.builders.flexible.FlexibleRotorItems`; ``items.connectors`` holds
        (law, connector) of each ``[[law]]``, and ``items.state['controls']`` the control names.

    Raises:
        ModelFileError: a bad law or motor parameter; InputError: a bad argument.

    Example:
        >>> import exudyn as exu
        >>> from exurotor.model.modelio import RotorModelFromDict
        >>> d = {"materials": {"s": {"density": 7810.0, "youngsModulus": 2.1e11, "shearModulus": 8.1e10}},
        ...      "shaft": [{"length": 0.25, "outerDiameter": 0.05, "material": "s", "count": 2}],
        ...      "law": [{"node": 0, "kind": "cubicSupport", "stiffnessX": 1e6, "cubicStiffness": 1e12},
        ...              {"node": 2, "kind": "cubicSupport", "stiffnessX": 1e6}]}
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> items = CreateRotorFromModel(mbs, RotorModelFromDict(d), speed=100.0)
        >>> [mbs.GetObject(obj)["objectType"] for _, obj in items.connectors]
        ['ConnectorCartesianSpringDamper', 'ConnectorCartesianSpringDamper']
    """
    from .controls import AddControlInput
    from .flexible import CreateFlexibleRotor
    from .registry import UniqueRotorName
    w = "CreateRotorFromModel"
    if not isinstance(rotorModel, RotorModel):
        raise InputError(f"{w}: rotorModel = {type(rotorModel).__name__}: must be a RotorModel (LoadRotorModel)")
    speed = CheckFinite("speed", speed, where=w)
    name = UniqueRotorName(mbs, name, w)
    laws = ModelStationLaws(rotorModel, name) + list(kwargs.pop("stationLaws", ()))
    if drive is None:
        drive = BuildMotor(getattr(rotorModel, "motor", None)) or "prescribed"
    model = _WithGasBearings(rotorModel, speed if gasBearingSpeeds is None else gasBearingSpeeds, w)
    if kwargs.get("initialDisplacement") is None and atOperatingPoint and getattr(rotorModel, "laws", None):
        kwargs["initialDisplacement"] = OperatingPointDisplacement(rotorModel, model.ndof)
    controls = []
    for e in getattr(rotorModel, "laws", None) or []:
        if e["kind"] == "mrf":
            current = float(e["operatingPoint"].get("current", 0.0))
            AddControlInput(mbs, _ControlName(name, e), lambda mbs, t, c=current: c, initialValue=current)
            controls.append(_ControlName(name, e))
    items = CreateFlexibleRotor(mbs, model, speed=speed, drive=drive, stationLaws=laws, name=name, **kwargs)
    items.state["controls"] = controls
    return items


def _WithGasBearings(model, speeds, where):
    """The model with its [[gasBearing]] entries as bearing components (Reynolds tables at ``speeds``)."""
    if not getattr(model, "gasBearings", None):
        return model
    sp = np.atleast_1d(np.asarray(speeds, dtype=float))
    if sp.size == 0 or not np.all(np.isfinite(sp)):
        raise InputError(f"{where}: gasBearingSpeeds = {speeds!r}: give finite speeds (rad/s)")
    comps = [c for _, c in GasBearingComponents(model, RadPerSToRpm(np.abs(sp)), source=where)]
    return RotorModel(model.shaft, discs=model.discs, bearings=list(model.bearings) + comps,
                      unbalances=model.unbalances, pointMasses=model.pointMasses, name=model.name,
                      materials=model.materials, axialOffset=model.axialOffset, provenance=model.provenance,
                      supports=model.supports)
