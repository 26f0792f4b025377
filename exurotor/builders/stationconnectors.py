"""Wire the connector forms of an FE rotor's bearings, supports and station laws
(``CreateFlexibleRotor(bearingForm=..., stationLawForm=...)``) with :mod:`.connectors`.

The spin speed that speed-dependent laws see: for a prescribed constant speed the rotor's
reference speed (changed by ``SetRotorSpeed``), for a speed schedule the schedule, for a free spin
the spin coordinate's velocity (Python form: read per call; symbolic form: a named variable set in
the pre-step, zero-order hold).
"""

import exudyn as exu

from ..errors import InputError
from .connectors import CreateGasBearingConnector, CreateStationConnector, CreateSupport, LawOf
from .controls import PreStepTasks
from .linearmodel import Container

__all__ = ["AddStationConnectors", "SpinSpeedFunction"]


def SpinSpeedFunction(items):
    """Python ``speed(mbs, t) -> float`` (rad/s) of the rotor of FlexibleRotorItems ``items``."""
    st = items.state
    source = st.get("source")
    if source is not None:
        return lambda mbs, t: source.Speed(t)
    if items.prescribedSpin:
        return lambda mbs, t: st["speedRef"]
    spinNode = items.spinNode
    ovt = exu.OutputVariableType.Coordinates_t
    return lambda mbs, t: float(mbs.GetNodeOutput(spinNode, ovt))


def _SymbolicSpeed(mbs, items, name):
    """Named symbolic variable following the spin speed (made once per rotor)."""
    st = items.state
    if "connectorSpeed" in st:
        return st["connectorSpeed"]
    from .symbolic import SymbolicVariable
    var = SymbolicVariable(mbs, f"{name}.connectorSpeed", items.speed)
    st["connectorSpeed"] = var
    st.setdefault("speedUpdates", []).append(lambda s: var.SetValue(s))
    if st.get("source") is not None or not items.prescribedSpin:
        speed = SpinSpeedFunction(items)
        PreStepTasks(mbs).append(lambda mbs, t: var.SetValue(speed(mbs, t)))
    return var


def _Speed(mbs, items, law, symbolic, name):
    """The ``speed`` argument of CreateStationConnector for ``law``."""
    if not getattr(law, "isSpeedDependent", False):
        return 0.0
    if symbolic and getattr(law, "symbolic", False):
        return _SymbolicSpeed(mbs, items, name)
    return SpinSpeedFunction(items)


def AddStationConnectors(mbs, items, model, bearings, laws, symbolic, name, q0=None, v0=None):
    """Supports as mass points, ``bearings`` and station ``laws`` as connectors on their stations.

    Args:
        mbs: the MainSystem.
        items: the FlexibleRotorItems (stations made).
        model: the full RotorModel (its supports).
        bearings: the model bearings realised as connectors.
        laws: [(node, law, controlName)] of the station laws realised as connectors.
        symbolic: symbolic user functions where the law allows it.
        name: item name prefix.
        q0, v0: initial values of the full model's coordinates (the supports' are used), or None.
    """
    for sup in getattr(model, "supports", []) if items.rotorModel is not model else []:
        d = model.SupportDofs(sup.name)
        items.supports[sup.name] = CreateSupport(
            mbs, sup, symbolic=symbolic, name=f"{name}:{sup.name}",
            initialDisplacement=(0.0, 0.0) if q0 is None else q0[d], initialVelocity=(0.0, 0.0) if v0 is None else v0[d])
    for k, b in enumerate(bearings):
        station = items.Station(int(b.node))
        support = items.supports.get(getattr(b, "support", None))
        cname = f"{name}:bearing{k}"
        if callable(getattr(b, "Blocks", None)):
            obj = _GasBearing(mbs, items, station, b, support, cname)
        else:
            law = LawOf(b, items.speed)
            useSymbolic = symbolic and getattr(law, "symbolic", False)
            obj = CreateStationConnector(mbs, station, b, support=support, speed=_Speed(mbs, items, law, useSymbolic, name),
                                         symbolic=useSymbolic, name=cname)
        items.connectors.append((b, obj))
    for k, (node, law, control) in enumerate(laws):
        useSymbolic = symbolic and getattr(law, "symbolic", False)
        obj = CreateStationConnector(mbs, items.Station(node), law, speed=_Speed(mbs, items, law, useSymbolic, name),
                                     symbolic=useSymbolic, controlName=control, name=f"{name}:law{k}")
        items.connectors.append((law, obj))


def _GasBearing(mbs, items, station, bearing, support, name):
    """Gas-bearing connector; its matrices follow SetRotorSpeed (fits tabulated in speed)."""
    st = items.state
    if bearing.isSpeedDependent and (st.get("source") is not None or not items.prescribedSpin):
        raise InputError(f"CreateFlexibleRotor: gas bearing at node {bearing.node} has fits at several speeds and the "
                         "spin speed varies in time: its connector holds one fit; use bearingForm='matrix'")
    obj, node = CreateGasBearingConnector(mbs, station, bearing, support=support, speed=items.speed, name=name)
    if bearing.isSpeedDependent:
        from .connectors import GasBearingMatrices

        def Update(speed):
            M, K, D = GasBearingMatrices(mbs, station, bearing, support, speed)
            mbs.SetObjectParameter(obj, "stiffnessMatrix", Container(K, False))
            mbs.SetObjectParameter(obj, "dampingMatrix", Container(D, False))
        st.setdefault("speedUpdates", []).append(Update)
    return obj
