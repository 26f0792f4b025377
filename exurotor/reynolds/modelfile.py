"""Read a gas-bearing description from a TOML file (format: models/gas_bearing.toml).

Sections: [bearing] radius, length, clearance (m); [gas] viscosity, ambientPressure,
supplyPressure (absolute, Pa), gasConstant, temperature; [injectorDefaults] keys of
:class:`Injector` used when an [[injectors]] entry omits them; [[injectors]] angleDeg (deg from +x
toward +y) and optional overrides; [actuator] gapPerInput (m per unit input), inputNames, inputMap
(one row per injector); optional [operatingPoint] and [[provenance]] (kept as plain data).
"""

import math
from pathlib import Path

from ..errors import InputError, ModelFileError
from ..io import ReadTomlFile
from .geometry import Gas, GasBearing, Injector

__all__ = ["LoadGasBearing", "ReadGasBearingFile"]

_INJ_KEYS = ("axialPosition", "orificeDiameter", "gap", "feedLength", "dischargeCoefficient")


def _Num(path, data, section, key, default=None):
    if key not in data:
        if default is not None:
            return default
        raise ModelFileError(path, f"{section}.{key}", "missing (required)")
    v = data[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise ModelFileError(path, f"{section}.{key}", f"= {v!r}: must be a finite number")
    return float(v)


def ReadGasBearingFile(path):
    """(GasBearing, raw dict) from a TOML file; raw keeps [operatingPoint] and [[provenance]]."""
    path = Path(path)
    raw = ReadTomlFile(path)
    for sec in ("bearing", "gas"):
        if not isinstance(raw.get(sec), dict):
            raise ModelFileError(path, sec, "missing section")
    b, g = raw["bearing"], raw["gas"]
    try:
        gas = Gas(viscosity=_Num(path, g, "gas", "viscosity"),
                  ambientPressure=_Num(path, g, "gas", "ambientPressure"),
                  supplyPressure=_Num(path, g, "gas", "supplyPressure"),
                  gasConstant=_Num(path, g, "gas", "gasConstant", 287.05),
                  temperature=_Num(path, g, "gas", "temperature", 293.15))
    except InputError as exc:
        if isinstance(exc, ModelFileError):
            raise
        raise ModelFileError(path, "gas", str(exc)) from None
    defaults = raw.get("injectorDefaults", {})
    injectors = []
    for k, entry in enumerate(raw.get("injectors", [])):
        sec = f"injectors[{k}]"
        vals = {}
        for key in _INJ_KEYS:
            src = entry if key in entry else defaults
            vals[key] = _Num(path, src, sec if key in entry else "injectorDefaults", key)
        angle = math.radians(_Num(path, entry, sec, "angleDeg"))
        try:
            injectors.append(Injector(angle=angle, **vals))
        except InputError as exc:
            raise ModelFileError(path, sec, str(exc)) from None
    act = raw.get("actuator", {})
    inputMap = act.get("inputMap")
    kw = {}
    if inputMap is not None:
        kw = {"inputMap": inputMap, "gapPerInput": _Num(path, act, "actuator", "gapPerInput"),
              "inputNames": list(act.get("inputNames", []))}
    try:
        bearing = GasBearing(radius=_Num(path, b, "bearing", "radius"), length=_Num(path, b, "bearing", "length"),
                             clearance=_Num(path, b, "bearing", "clearance"), gas=gas, injectors=injectors,
                             name=str(raw.get("meta", {}).get("name", path.stem)), **kw)
    except ModelFileError:
        raise
    except InputError as exc:
        msg = str(exc)
        key = "actuator" if "input" in msg else ("injectors" if "injectors[" in msg else "bearing")
        raise ModelFileError(path, key, msg) from None
    return bearing, raw


def LoadGasBearing(path):
    """Load a :class:`GasBearing` from a TOML model file.

    Raises:
        ModelFileError: naming the file and the dotted key (e.g. ``injectors[2].gap``).

    Example:
        >>> b = LoadGasBearing("models/gas_bearing.toml")     # doctest: +SKIP
        >>> len(b.injectors)                                   # doctest: +SKIP
        4
    """
    return ReadGasBearingFile(path)[0]
