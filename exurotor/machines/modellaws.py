"""The nonlinear parts of a rotor model file as law objects, and the rotor linearised about them.

A model file (docs/models.md) may give nonlinear support laws (``[[law]]``: cubic support, MRF
damper, squeeze-film damper), a drive motor (``[motor]``) and gas bearings by reference to their
bearing file (``[[gasBearing]]``). :func:`exurotor.model.modelio.LoadRotorModel` reads them as
checked plain records (``model.laws``, ``model.motor``, ``model.gasBearings``); here they become
:mod:`exurotor.laws` objects, and :func:`LinearisedRotor` adds each law as a linear bearing with
its tangent stiffness and damping at the operating point written in the file (``x0``, ``y0`` in m,
``current`` in A for the MRF damper; default the centred position and zero current), for the
matrix-path analyses (Campbell diagram, unbalance response).
"""

from ..errors import InputError, ModelFileError
from ..model.components import LinearBearing
from ..model.rotor import RotorModel

__all__ = ["BuildLaw", "BuildMotor", "LinearisedRotor"]


def _LawClass(kind):
    if kind == "cubicSupport":
        from ..laws.cubic import CubicSupport
        return CubicSupport
    if kind == "mrf":
        from ..laws.mrf import MRFDamper
        return MRFDamper
    if kind == "sfd":
        from ..laws.sfd import SqueezeFilmDamper
        return SqueezeFilmDamper
    raise InputError(f"law kind = {kind!r}: must be one of ['cubicSupport', 'mrf', 'sfd']")


def BuildLaw(entry, source="<model>"):
    """The law object of one ``model.laws`` record.

    Raises:
        ModelFileError: the law refuses a parameter (naming ``law[i]`` of ``source``).
    """
    try:
        return _LawClass(entry["kind"])(**entry["parameters"])
    except InputError as e:
        raise ModelFileError(source, entry.get("key", "law"), str(e)) from None


def BuildMotor(record, source="<model>"):
    """The :class:`~exurotor.laws.dcmotor.DCMotor` of a ``model.motor`` record (or None)."""
    if record is None:
        return None
    from ..laws.dcmotor import DCMotor
    try:
        return DCMotor(**record["parameters"])
    except InputError as e:
        raise ModelFileError(source, "motor", str(e)) from None


def LinearisedRotor(model, source="<model>"):
    """The rotor with each ``[[law]]`` replaced by its linearisation (a LinearBearing at its node).

    Args:
        model: a RotorModel from :func:`~exurotor.model.modelio.LoadRotorModel`.
        source: the file name for error messages.

    Returns:
        ``model`` itself if it has no laws, else a new RotorModel.

    Raises:
        ModelFileError: a bad law parameter; InputError: the model has gas bearings (their
            speed-dependent coefficients need the Reynolds solver: see
            :func:`exurotor.studies.gas_bearing_rig.LoadGasBearingRig`).

    Example:
        >>> from exurotor.model.modelio import RotorModelFromDict
        >>> d = {"materials": {"s": {"density": 7810.0, "youngsModulus": 2.1e11, "shearModulus": 8.1e10}},
        ...      "shaft": [{"length": 0.25, "outerDiameter": 0.05, "material": "s", "count": 2}],
        ...      "law": [{"node": 0, "kind": "cubicSupport", "stiffnessX": 1e6, "cubicStiffness": 1e12,
        ...               "x0": 1e-3}, {"node": 2, "kind": "mrf", "maxCurrent": 2.0,
        ...               "coefficientSlope": 500.0, "current": 1.0}]}
        >>> r = LinearisedRotor(RotorModelFromDict(d))
        >>> [b.AsDict()["kxx"] for b in r.bearings[:1]], r.bearings[1].AsDict()["cxx"]
        ([4000000.0], 500.0)
    """
    if getattr(model, "gasBearings", None):
        raise InputError(f"{source}: gas bearings ([[gasBearing]]) need the Reynolds solver for their "
                         f"coefficients: build the rotor with exurotor.studies.gas_bearing_rig.LoadGasBearingRig")
    laws = getattr(model, "laws", None) or []
    if not laws:
        return model
    extra = []
    for e in laws:
        law = BuildLaw(e, source)
        op = e["operatingPoint"]
        K, C = law.Linearization(u=op.get("current", 0.0), x0=op.get("x0", 0.0), y0=op.get("y0", 0.0))
        coeff = {f"{t}{a}{b}": float(M[i, j]) for t, M in (("k", K), ("c", C))
                 for i, a in enumerate("xy") for j, b in enumerate("xy")}
        try:
            extra.append(LinearBearing(node=e["node"], **coeff))
        except InputError as err:
            raise ModelFileError(source, e.get("key", "law"), f"linearisation: {err}") from None
    out = RotorModel(model.shaft, discs=model.discs, bearings=list(model.bearings) + extra,
                     unbalances=model.unbalances, pointMasses=model.pointMasses, name=model.name,
                     materials=model.materials, axialOffset=model.axialOffset, provenance=model.provenance)
    out.laws, out.motor, out.gasBearings = [], getattr(model, "motor", None), []
    return out
