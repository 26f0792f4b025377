"""Rotor model files (TOML, SI units): load, validate, save. The schema is in docs/models.md.

Every problem with a file (missing, TOML syntax, missing/unknown key, wrong type, out-of-range
value, unknown material, node out of range) raises :class:`exurotor.errors.ModelFileError` naming
the file, the dotted key (``shaft[2].outerDiameter``; indices count the tables of that kind in the
file from 0) and the allowed range. Saving writes the shortest equivalent file (repeated elements
as ``count``, discs as mass and inertias); load -> save -> load gives identical matrices.
"""

import math
import warnings
from pathlib import Path

import numpy as np

from ..errors import InputError, ModelFileError
from ..io import ReadTomlFile, WriteTextAtomic
from .components import BEARING_COEFFICIENTS, Disc, LinearBearing, PointMass, Support, Unbalance
from .material import Material
from .provenance import ReadProvenance
from .rotor import RotorModel
from .shaft import LayeredShaftElement, ShaftElement

__all__ = ["LoadRotorModel", "RotorModelFromDict", "SaveRotorModel", "RotorModelToDict", "LAW_KINDS"]

_TOP_KEYS = ("name", "axialOffset", "provenance", "shearDeformation", "rotaryInertia", "gyroscopic",
             "materials", "shaft", "disc", "pointMass", "bearing", "unbalance", "support") + ("law", "motor",
                                                                                         "gasBearing")
_MATERIAL_KEYS = ("density", "youngsModulus", "shearModulus", "poissonRatio")
_SHAFT_KEYS = ("length", "outerDiameter", "innerDiameter", "material", "count", "shearDeformation",
               "rotaryInertia", "gyroscopic", "shearCoefficient", "outerDiameterRight",
               "innerDiameterRight", "span")
_DISC_MASS_KEYS = ("mass", "polarInertia", "diametralInertia")
_DISC_GEOMETRY_KEYS = ("outerDiameter", "innerDiameter", "width", "material")
_DISC_KEYS = ("node",) + _DISC_MASS_KEYS + _DISC_GEOMETRY_KEYS
_BEARING_KEYS = ("node", "speeds", "axialPosition", "support", "name") + BEARING_COEFFICIENTS
_SUPPORT_KEYS = ("name", "mass") + BEARING_COEFFICIENTS
_UNBALANCE_KEYS = ("node", "magnitude", "phase")
_POINTMASS_KEYS = ("node", "mass")
_FLAGS = ("shearDeformation", "rotaryInertia", "gyroscopic")
_INF = math.inf

# Physically meaningful ranges of the model-file values (SI). They keep every derived quantity
# (areas, I = pi D^4/64, element stiffness 12EI/L^3, ...) finite and non-zero in float64: a value
# outside is a typo or a unit slip (mm for m), not a rotor.
_LENGTH = (1e-6, 1e3)           # m: element length, disc width
_DIAMETER = (1e-6, 1e2)         # m
_POSITION = 1e4                 # m: |axial positions|
_DENSITY = (1e-3, 1e6)          # kg/m^3
_MODULUS = (1e2, 1e14)          # Pa
_MASS = 1e9                     # kg
_INERTIA = 1e10                 # kg m^2
_STIFFNESS = 1e13               # N/m: |k|
_DAMPING = 1e10                 # N s/m: |c|
_BEARING_SPEED = 1e7            # rad/s: |table speed|
_UNBALANCE = 1e4                # kg m
_PHASE = 1e6                    # rad
_COUNT = 100000                 # equal elements of one [[shaft]] table (400 004 coordinates)


def _Range(low, high, lowOpen, highOpen, unit):
    lb = "(" if lowOpen or low == -_INF else "["
    hb = ")" if highOpen or high == _INF else "]"
    return f"allowed range {lb}{low:g}, {high:g}{hb}" + (f" {unit}" if unit else "")


class _Reader:
    """Typed access to one TOML table, raising ModelFileError with the dotted key."""

    def __init__(self, path, table, prefix, allowed):
        self.path = path
        self.table = table
        self.prefix = prefix
        if not isinstance(table, dict):
            raise ModelFileError(path, prefix, f"must be a table, got {type(table).__name__} {table!r}")
        unknown = [k for k in table if k not in allowed]
        if unknown:
            raise ModelFileError(path, self.Key(unknown[0]),
                                 f"unknown key; allowed keys here: {', '.join(allowed)}")

    def Key(self, k):
        return f"{self.prefix}.{k}" if self.prefix else k

    def Error(self, k, message):
        return ModelFileError(self.path, self.Key(k), message)

    def Has(self, k):
        return k in self.table

    def Float(self, k, default=None, low=-_INF, high=_INF, lowOpen=False, highOpen=False, unit="",
              required=True):
        rng = _Range(low, high, lowOpen, highOpen, unit)
        if k not in self.table:
            if default is None and required:
                raise self.Error(k, f"missing (required; {rng})")
            return default
        return self.Number(k, self.table[k], low, high, lowOpen, highOpen, unit)

    def Number(self, k, v, low=-_INF, high=_INF, lowOpen=False, highOpen=False, unit=""):
        rng = _Range(low, high, lowOpen, highOpen, unit)
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise self.Error(k, f"= {v!r}: must be a number, got {type(v).__name__} ({rng})")
        v = float(v)
        if not math.isfinite(v) or v < low or v > high or (lowOpen and v == low) or (highOpen and v == high):
            raise self.Error(k, f"= {v!r}: {rng}")
        return v

    def Int(self, k, default=None, low=None, high=None):
        rng = f"allowed range [{'-inf' if low is None else low}, {'inf' if high is None else high}]"
        if k not in self.table:
            if default is None:
                raise self.Error(k, f"missing (required integer; {rng})")
            return default
        v = self.table[k]
        if isinstance(v, bool) or not isinstance(v, int):
            raise self.Error(k, f"= {v!r}: must be an integer, got {type(v).__name__} ({rng})")
        if (low is not None and v < low) or (high is not None and v > high):
            raise self.Error(k, f"= {v!r}: {rng}")
        return v

    def Str(self, k, default=None):
        if k not in self.table:
            if default is None:
                raise self.Error(k, "missing (required string)")
            return default
        v = self.table[k]
        if not isinstance(v, str) or not v:
            raise self.Error(k, f"= {v!r}: must be a non-empty string, got {type(v).__name__}")
        return v

    def Bool(self, k, default):
        if k not in self.table:
            return default
        v = self.table[k]
        if not isinstance(v, bool):
            raise self.Error(k, f"= {v!r}: must be true or false, got {type(v).__name__}")
        return v


def _Tables(path, data, key):
    """The array of tables ``data[key]`` (possibly empty) as a list."""
    v = data.get(key, [])
    if not isinstance(v, list):
        raise ModelFileError(path, key, f"must be an array of tables ([[{key}]]), got {type(v).__name__}")
    return v


def _Build(path, key, factory):
    """Call factory(); turn an InputError from a constructor into a ModelFileError at ``key``."""
    try:
        return factory()
    except ModelFileError:
        raise
    except InputError as e:
        raise ModelFileError(path, key, str(e)) from None
    except ArithmeticError as e:  # overflow / division by zero of derived quantities
        raise ModelFileError(path, key, f"the values give a non-finite result ({type(e).__name__}: "
                                        f"{e}); check the units") from None


def _WarnIfNotSupported(path, bearings):
    """Warn for a rotor that no bearing holds: free-free, or held only by cross-coupled stiffness."""
    if not bearings:
        warnings.warn(f"{path}: no [[bearing]]: the rotor is free-free; its rigid-body modes (zero "
                      f"frequency) are left out of modal results", stacklevel=3)
        return
    direct = 0.0
    for b in bearings:
        if isinstance(b, dict):  # a law or a gas bearing holds the rotor
            return
        d = b.AsDict() if hasattr(b, "AsDict") else {}
        direct += sum(float(np.max(np.abs(d.get(k, 0.0)))) for k in ("kxx", "kyy"))
    if direct == 0.0:
        warnings.warn(f"{path}: no bearing has direct stiffness (kxx, kyy all 0): nothing holds the "
                      f"rotor in place (rigid-body or unstable modes)", stacklevel=3)


def _ReadMaterials(path, data):
    mats = data.get("materials", {})
    if not isinstance(mats, dict):
        raise ModelFileError(path, "materials", f"must be a table of tables ([materials.<name>]), "
                                                f"got {type(mats).__name__}")
    out = {}
    for name, tab in mats.items():
        r = _Reader(path, tab, f"materials.{name}", _MATERIAL_KEYS)
        rho = r.Float("density", low=_DENSITY[0], high=_DENSITY[1], unit="kg/m^3")
        E = r.Float("youngsModulus", low=_MODULUS[0], high=_MODULUS[1], unit="Pa")
        G = r.Float("shearModulus", low=_MODULUS[0], high=_MODULUS[1], unit="Pa", required=False)
        nu = r.Float("poissonRatio", low=-1.0, high=0.5, lowOpen=True, highOpen=True, required=False)
        if G is None and nu is None:
            raise r.Error("shearModulus", f"missing: give shearModulus (allowed range [{_MODULUS[0]:g}, {_MODULUS[1]:g}] Pa) "
                                          "or poissonRatio (allowed range (-1, 0.5))")
        out[name] = _Build(path, f"materials.{name}",
                           lambda: Material(name, rho, E, shearModulus=G, poissonRatio=nu))
    return out


def _MaterialRef(path, r, materials):
    name = r.Str("material")
    if name not in materials:
        known = ", ".join(sorted(materials)) or "none defined"
        raise r.Error("material", f"= {name!r}: unknown material; defined in [materials]: {known}")
    return materials[name]


def _ReadShaft(path, data, materials, flags):
    tables = _Tables(path, data, "shaft")
    if not tables:
        raise ModelFileError(path, "shaft", "missing: give at least one [[shaft]] element")
    elements = []
    layers = []  # (key, first span, count, element, reader) of entries that name a span
    for i, tab in enumerate(tables):
        r = _Reader(path, tab, f"shaft[{i}]", _SHAFT_KEYS)
        e, count = _ReadShaftElement(path, r, i, materials, flags)
        if r.Has("span"):
            layers.append((i, r.Int("span", low=0), count, e, r))
        else:
            elements += [e] * count
    if not elements:
        raise ModelFileError(path, "shaft", "every [[shaft]] names a span: give at least one "
                                            "element without span (the spans are built from those)")
    spans = [[e] for e in elements]
    for i, first, count, e, r in layers:
        if first + count > len(spans):
            raise r.Error("span", f"= {first!r} with count = {count}: allowed range "
                                  f"[0, {len(spans) - count}] (the shaft has {len(spans)} spans)")
        for k in range(first, first + count):
            if abs(e.length - spans[k][0].length) > 1e-9 * spans[k][0].length:
                raise r.Error("length", f"= {e.length!r}: a layer must have the length of its span "
                                        f"{k} ({spans[k][0].length!r} m)")
            spans[k].append(e)
    return [s[0] if len(s) == 1 else LayeredShaftElement(s) for s in spans]


def _ReadShaftElement(path, r, i, materials, flags):
    """One [[shaft]] table -> (ShaftElement, count)."""
    L = r.Float("length", low=_LENGTH[0], high=_LENGTH[1], unit="m")
    Do = r.Float("outerDiameter", low=_DIAMETER[0], high=_DIAMETER[1], unit="m")
    Di = r.Float("innerDiameter", 0.0, low=0.0, high=Do, highOpen=True, unit="m")
    DoR = r.Float("outerDiameterRight", low=_DIAMETER[0], high=_DIAMETER[1], unit="m", required=False)
    DiR = r.Float("innerDiameterRight", low=0.0, high=Do if DoR is None else DoR, highOpen=True,
                  unit="m", required=False)
    mat = _MaterialRef(path, r, materials)
    count = r.Int("count", 1, low=1, high=_COUNT)
    f = {k: r.Bool(k, flags[k]) for k in _FLAGS}
    kappa = r.Float("shearCoefficient", low=0.0, high=1.0, lowOpen=True, required=False)
    e = _Build(path, f"shaft[{i}]", lambda: ShaftElement(L, Do, mat, innerDiameter=Di,
                                                          shearCoefficient=kappa,
                                                          outerDiameterRight=DoR,
                                                          innerDiameterRight=DiR, **f))
    return e, count


def _Node(r, nNodes):
    return r.Int("node", low=0, high=nNodes - 1)


def _ReadDiscs(path, data, materials, nNodes):
    discs = []
    for i, tab in enumerate(_Tables(path, data, "disc")):
        key = f"disc[{i}]"
        r = _Reader(path, tab, key, _DISC_KEYS)
        node = _Node(r, nNodes)
        byMass = [k for k in _DISC_MASS_KEYS if r.Has(k)]
        byGeometry = [k for k in _DISC_GEOMETRY_KEYS if r.Has(k)]
        if byMass and byGeometry:
            raise r.Error(byGeometry[0], f"cannot be combined with {byMass[0]}: give either "
                                         f"{', '.join(_DISC_MASS_KEYS)} or {', '.join(_DISC_GEOMETRY_KEYS)}")
        if byGeometry:
            Do = r.Float("outerDiameter", low=_DIAMETER[0], high=_DIAMETER[1], unit="m")
            Di = r.Float("innerDiameter", 0.0, low=0.0, high=Do, highOpen=True, unit="m")
            width = r.Float("width", low=_LENGTH[0], high=_LENGTH[1], unit="m")
            mat = _MaterialRef(path, r, materials)
            discs.append(_Build(path, key, lambda: Disc.FromGeometry(node, Do, width, mat.density, Di)))
        else:
            m = r.Float("mass", low=0.0, high=_MASS, lowOpen=True, unit="kg")
            Jp = r.Float("polarInertia", low=0.0, high=_INERTIA, unit="kg m^2")
            Jd = r.Float("diametralInertia", low=0.0, high=_INERTIA, unit="kg m^2")
            discs.append(_Build(path, key, lambda: Disc(node, m, Jp, Jd)))
    return discs


def _ReadPointMasses(path, data, nNodes):
    out = []
    for i, tab in enumerate(_Tables(path, data, "pointMass")):
        r = _Reader(path, tab, f"pointMass[{i}]", _POINTMASS_KEYS)
        node = _Node(r, nNodes)
        m = r.Float("mass", low=0.0, high=_MASS, lowOpen=True, unit="kg")
        out.append(_Build(path, f"pointMass[{i}]", lambda: PointMass(node, m)))
    return out


def _ReadSupports(path, data):
    out = []
    for i, tab in enumerate(_Tables(path, data, "support")):
        key = f"support[{i}]"
        r = _Reader(path, tab, key, _SUPPORT_KEYS)
        name = r.Str("name")
        if any(s.name == name for s in out):
            raise r.Error("name", f"= {name!r}: support names must be unique")
        m = r.Float("mass", low=0.0, lowOpen=True, unit="kg")
        kw = {c: r.Float(c, 0.0, low=0.0 if c in ("cxx", "cyy") else -_INF,
                         unit="N/m" if c[0] == "k" else "N s/m") for c in BEARING_COEFFICIENTS}
        out.append(_Build(path, key, lambda: Support(name, m, **kw)))
    return out


def _ReadBearings(path, data, nNodes, supportNames=()):
    out = []
    for i, tab in enumerate(_Tables(path, data, "bearing")):
        key = f"bearing[{i}]"
        r = _Reader(path, tab, key, _BEARING_KEYS)
        node = _Node(r, nNodes)
        kw = {}
        speeds = None
        if r.Has("speeds"):
            s = tab["speeds"]
            if not isinstance(s, list) or len(s) < 2:
                raise r.Error("speeds", f"= {s!r}: must be a list of at least 2 speeds (rad/s), "
                                        f"strictly increasing")
            speeds = [r.Number(f"speeds[{j}]", v, -_BEARING_SPEED, _BEARING_SPEED, unit="rad/s")
                      for j, v in enumerate(s)]
            for j in range(1, len(speeds)):
                if speeds[j] <= speeds[j - 1]:
                    raise r.Error(f"speeds[{j}]", f"= {speeds[j]!r}: speeds must be strictly increasing "
                                                  f"(allowed range ({speeds[j - 1]:g}, inf) rad/s)")
        if r.Has("axialPosition"):
            kw["axialPosition"] = r.Float("axialPosition", low=-_POSITION, high=_POSITION, unit="m")
        if r.Has("support"):
            name = r.Str("support")
            if name not in supportNames:
                raise r.Error("support", f"= {name!r}: unknown support; defined in [[support]]: "
                                         f"{', '.join(sorted(supportNames)) or 'none'}")
            kw["support"] = name
        if r.Has("name"):
            kw["name"] = r.Str("name")
        for c in BEARING_COEFFICIENTS:
            if not r.Has(c):
                continue
            high = _STIFFNESS if c[0] == "k" else _DAMPING
            low = 0.0 if c in ("cxx", "cyy") else -high
            unit = "N/m" if c[0] == "k" else "N s/m"
            v = tab[c]
            if isinstance(v, list):
                if speeds is None:
                    raise r.Error(c, "is a list but no speeds are given: a tabulated coefficient needs "
                                     "speeds = [...] (rad/s) in the same [[bearing]]")
                if len(v) != len(speeds):
                    raise r.Error(c, f"has {len(v)} values: must have one per speed ({len(speeds)})")
                kw[c] = [r.Number(f"{c}[{j}]", x, low=low, high=high, unit=unit) for j, x in enumerate(v)]
            else:
                kw[c] = r.Float(c, low=low, high=high, unit=unit)
        out.append(_Build(path, key, lambda: LinearBearing(node=node, speeds=speeds, **kw)))
    return out


def _ReadUnbalances(path, data, nNodes):
    out = []
    for i, tab in enumerate(_Tables(path, data, "unbalance")):
        r = _Reader(path, tab, f"unbalance[{i}]", _UNBALANCE_KEYS)
        node = _Node(r, nNodes)
        U = r.Float("magnitude", low=0.0, high=_UNBALANCE, unit="kg m")
        phase = r.Float("phase", 0.0, low=-_PHASE, high=_PHASE, unit="rad")
        out.append(_Build(path, f"unbalance[{i}]", lambda: Unbalance(node, U, phase)))
    return out


# --------------------------------------------------------------------------- nonlinear laws, motor, gas bearing
# The model layer knows the schema of these entries, not the law classes (exurotor.laws sits above
# it): they are read into plain, checked records (model.laws, model.motor, model.gasBearings).
# exurotor.machines.modellaws builds the law objects and the linearised matrix-path rotor; the
# builders build them as Exudyn connectors.

#: law kinds of [[law]] -> (numeric parameters, text parameters, integer parameters, required)
LAW_KINDS = {
    "cubicSupport": (("stiffnessX", "stiffnessY", "cubicStiffness", "damping", "cubicDamping"), ("form",), (),
                     ("stiffnessX",)),
    "mrf": (("maxCurrent", "coefficientSlope", "zeroCurrentCoefficient", "saturationCurrent"), (), (),
            ("maxCurrent", "coefficientSlope")),
    "sfd": (("radius", "length", "clearance", "viscosity", "centeringStiffness"), ("film",), ("nPoints",),
            ("radius", "length", "clearance", "viscosity")),
}
#: operating point of the linearisation: displacement (m), and the control input (A, mrf)
_LAW_POINT = ("x0", "y0", "current")
_MOTOR_KINDS = {"dc": ("torqueConstant", "backEmfConstant", "resistance", "voltage", "lossTorque", "viscousLoss")}
_LAW_VALUE = 1e15        # |numeric law parameter| (SI); the law classes check their own ranges


def _ReadLaws(path, data, nNodes):
    """[[law]] -> list of dicts {node, kind, parameters, operatingPoint, key}."""
    out = []
    for i, tab in enumerate(_Tables(path, data, "law")):
        key = f"law[{i}]"
        if not isinstance(tab, dict):
            raise ModelFileError(path, key, f"must be a table, got {type(tab).__name__} {tab!r}")
        kind = tab.get("kind")
        if kind not in LAW_KINDS:
            raise ModelFileError(path, f"{key}.kind", f"= {kind!r}: must be one of {sorted(LAW_KINDS)}")
        nums, texts, ints, required = LAW_KINDS[kind]
        point = _LAW_POINT if kind == "mrf" else _LAW_POINT[:2]
        r = _Reader(path, tab, key, ("node", "kind") + nums + texts + ints + point)
        node = _Node(r, nNodes)
        params = {}
        for k in nums:
            if r.Has(k) or k in required:
                params[k] = r.Float(k, low=-_LAW_VALUE, high=_LAW_VALUE)
        for k in texts:
            if r.Has(k):
                params[k] = r.Str(k)
        for k in ints:
            if r.Has(k):
                params[k] = r.Int(k, low=1, high=100000)
        op = {k: r.Float(k, low=-_LAW_VALUE, high=_LAW_VALUE) for k in point if r.Has(k)}
        out.append({"node": node, "kind": kind, "parameters": params, "operatingPoint": op, "key": key})
    return out


def _ReadMotor(path, data):
    """[motor] -> dict {kind, parameters} or None."""
    if "motor" not in data:
        return None
    tab = data["motor"]
    if not isinstance(tab, dict):
        raise ModelFileError(path, "motor", f"must be a table [motor], got {type(tab).__name__}")
    kind = tab.get("kind")
    if kind not in _MOTOR_KINDS:
        raise ModelFileError(path, "motor.kind", f"= {kind!r}: must be one of {sorted(_MOTOR_KINDS)}")
    r = _Reader(path, tab, "motor", ("kind",) + _MOTOR_KINDS[kind])
    params = {k: r.Float(k, low=0.0, high=_LAW_VALUE, required=k not in ("lossTorque", "viscousLoss"))
              for k in _MOTOR_KINDS[kind]}
    return {"kind": kind, "parameters": {k: v for k, v in params.items() if v is not None}}


#: optional keys of [[gasBearing]]: how its Reynolds coefficients are computed (machines.modellaws)
_GAS_BEARING_OPTIONS = ("staticLoad", "grid", "frequenciesHz", "nPoles")


def _ReadGasBearingOptions(r, tab):
    """The optional keys of one [[gasBearing]] table, checked (only those given)."""
    out = {}
    if r.Has("staticLoad"):
        v = tab["staticLoad"]
        if not isinstance(v, list) or len(v) != 2:
            raise r.Error("staticLoad", f"= {v!r}: must be [Wx, Wy] (N)")
        out["staticLoad"] = [r.Number(f"staticLoad[{j}]", x, -_MASS, _MASS, unit="N") for j, x in enumerate(v)]
    if r.Has("grid"):
        v = tab["grid"]
        if not isinstance(v, list) or len(v) != 2 or not all(isinstance(x, int) and not isinstance(x, bool)
                                                             and 8 <= x <= 2000 for x in v):
            raise r.Error("grid", f"= {v!r}: must be [nTheta, nZ], integers in [8, 2000]")
        out["grid"] = [int(x) for x in v]
    if r.Has("frequenciesHz"):
        v = tab["frequenciesHz"]
        ok = isinstance(v, list) and len(v) == 3 and isinstance(v[2], int) and not isinstance(v[2], bool)
        if ok:
            f0 = r.Number("frequenciesHz[0]", v[0], 0.0, 1e6, unit="Hz")
            f1 = r.Number("frequenciesHz[1]", v[1], 0.0, 1e6, lowOpen=True, unit="Hz")
            ok = f1 > f0 and 2 <= v[2] <= 1000
        if not ok:
            raise r.Error("frequenciesHz", f"= {v!r}: must be [start, stop, count] with 0 <= start < stop "
                                           f"<= 1e6 Hz and count an integer in [2, 1000]")
        out["frequenciesHz"] = [f0, f1, int(v[2])]
    if r.Has("nPoles"):
        out["nPoles"] = r.Int("nPoles", low=1, high=12)
    return out


def _ReadGasBearings(path, data, nNodes):
    """[[gasBearing]] -> list of dicts {node, file (absolute), model, and the optional keys given};
    the bearing file must exist."""
    out = []
    here = Path(str(path)).resolve().parent
    for i, tab in enumerate(_Tables(path, data, "gasBearing")):
        key = f"gasBearing[{i}]"
        r = _Reader(path, tab, key, ("node", "file", "model") + _GAS_BEARING_OPTIONS)
        node = _Node(r, nNodes)
        f = Path(r.Str("file"))
        f = f if f.is_absolute() else here / f
        if not f.is_file():
            raise r.Error("file", f"= {tab['file']!r}: no such bearing file (paths are relative to the model file)")
        model = r.Str("model", "frequency")
        if model not in ("frequency", "synchronous"):
            raise r.Error("model", f"= {model!r}: must be one of ['frequency', 'synchronous']")
        out.append({"node": node, "file": str(f), "model": model, **_ReadGasBearingOptions(r, tab)})
    return out


def RotorModelFromDict(data, source="<dict>"):
    """Build a :class:`~exurotor.model.rotor.RotorModel` from the parsed TOML data (a dict).

    Args:
        data: dict in the schema of docs/models.md.
        source: name used in error messages (normally the file path).

    Raises:
        ModelFileError: naming ``source``, the dotted key and the allowed range.

    Example:
        >>> data = {"materials": {"steel": {"density": 7810.0, "youngsModulus": 211e9, "shearModulus": 81.2e9}},
        ...         "shaft": [{"length": 0.25, "outerDiameter": 0.05, "material": "steel", "count": 4}],
        ...         "bearing": [{"node": 0, "kxx": 1e6, "kyy": 1e6}, {"node": 4, "kxx": 1e6, "kyy": 1e6}]}
        >>> RotorModelFromDict(data).ndof
        20
    """
    path = source
    top = _Reader(path, data, "", _TOP_KEYS)
    name = top.Str("name", "rotor")
    offset = top.Float("axialOffset", 0.0, low=-_POSITION, high=_POSITION, unit="m")
    provenance = ReadProvenance(data.get("provenance"), path)
    flags = {k: top.Bool(k, True) for k in _FLAGS}
    materials = _ReadMaterials(path, data)
    shaft = _ReadShaft(path, data, materials, flags)
    nNodes = len(shaft) + 1
    discs = _ReadDiscs(path, data, materials, nNodes)
    pointMasses = _ReadPointMasses(path, data, nNodes)
    supports = _ReadSupports(path, data)
    bearings = _ReadBearings(path, data, nNodes, {s.name for s in supports})
    unbalances = _ReadUnbalances(path, data, nNodes)
    laws = _ReadLaws(path, data, nNodes)
    motor = _ReadMotor(path, data)
    gasBearings = _ReadGasBearings(path, data, nNodes)
    _WarnIfNotSupported(path, bearings + laws + gasBearings)
    model = _Build(path, "", lambda: RotorModel(shaft, discs=discs, bearings=bearings,
                                                unbalances=unbalances, pointMasses=pointMasses,
                                                name=name, materials=materials, axialOffset=offset,
                                                provenance=provenance, supports=supports))
    # plain records of the nonlinear parts (see exurotor.machines.modellaws), kept for saving too
    model.laws, model.motor, model.gasBearings = laws, motor, gasBearings
    return model


def LoadRotorModel(path):
    """Read a rotor model file (TOML, schema in docs/models.md).

    Args:
        path: file path (str or Path).

    Raises:
        ModelFileError: file missing or unreadable, TOML syntax error, or any schema violation.

    Example:
        >>> m = LoadRotorModel("models/example_rotor.toml")  # doctest: +SKIP
        >>> m.nNodes  # doctest: +SKIP
        7
    """
    p = Path(path)
    data = ReadTomlFile(p)
    return RotorModelFromDict(data, source=str(p))


def RotorModelToDict(model):
    """Plain-data form (dict) of a RotorModel in the file schema; inverse of :func:`RotorModelFromDict`.

    Consecutive identical shaft elements are merged with ``count``; discs are written with mass and
    inertias. Hook components (not Disc, PointMass, LinearBearing) cannot be written.

    Example:
        >>> from exurotor.model.material import STEEL
        >>> d = RotorModelToDict(RotorModel([ShaftElement(0.25, 0.05, STEEL)] * 3))
        >>> d["shaft"][0]["count"], sorted(d["materials"])
        (3, ['steel'])
    """
    if not isinstance(model, RotorModel):
        raise InputError(f"RotorModelToDict: model = {model!r}: must be a RotorModel")
    d = {"name": model.name}
    if model.axialOffset != 0.0:
        d["axialOffset"] = model.axialOffset
    if model.provenance:
        d["provenance"] = [dict(r) for r in model.provenance]
    d["materials"] = {k: m.AsDict() for k, m in model.materials.items()}
    shaft = []
    for span, e in enumerate(model.shaft):
        ed = e.layers[0].AsDict()
        if shaft and all(shaft[-1].get(k) == v for k, v in ed.items()) and \
                set(shaft[-1]) - {"count"} == set(ed):
            shaft[-1]["count"] = shaft[-1].get("count", 1) + 1
        else:
            shaft.append(dict(ed))
        shaft += [dict(layer.AsDict(), span=span) for layer in e.layers[1:]]
    d["shaft"] = shaft
    for key, items, cls in (("disc", model.discs, Disc), ("pointMass", model.pointMasses, PointMass),
                            ("bearing", model.bearings, LinearBearing)):
        for i, c in enumerate(items):
            if not isinstance(c, cls):
                raise InputError(f"RotorModelToDict: {key}[{i}] = {c!r} is not a {cls.__name__} and "
                                 f"cannot be written to a model file")
    if model.discs:
        d["disc"] = [{"node": c.node, "mass": c.mass, "polarInertia": c.polarInertia,
                      "diametralInertia": c.diametralInertia} for c in model.discs]
    if model.pointMasses:
        d["pointMass"] = [{"node": c.node, "mass": c.mass} for c in model.pointMasses]
    if model.bearings:
        d["bearing"] = [_Plain(b.AsDict()) for b in model.bearings]
    if model.supports:
        d["support"] = [s.AsDict() for s in model.supports]
    if model.unbalances:
        d["unbalance"] = [{"node": u.node, "magnitude": u.magnitude, "phase": u.phase}
                          for u in model.unbalances]
    for e in getattr(model, "laws", None) or []:
        d.setdefault("law", []).append({"node": e["node"], "kind": e["kind"], **e["parameters"],
                                        **e["operatingPoint"]})
    if getattr(model, "motor", None):
        d["motor"] = {"kind": model.motor["kind"], **model.motor["parameters"]}
    for g in getattr(model, "gasBearings", None) or []:
        d.setdefault("gasBearing", []).append(dict(g))
    return d


def _Plain(d):
    """numpy scalars/arrays -> Python floats/lists (tomli-w writes only plain types)."""
    out = {}
    for k, v in d.items():
        if isinstance(v, np.ndarray):
            v = v.tolist()
        elif isinstance(v, np.generic):
            v = v.item()
        out[k] = v
    return out


def SaveRotorModel(model, path):
    """Write a RotorModel as a TOML model file (atomically: readers see the old or the new file).

    Args:
        model: the RotorModel.
        path: file path; parent folders are created.

    Returns:
        The path written (Path).

    Example:
        >>> SaveRotorModel(LoadRotorModel("models/example_rotor.toml"), "/tmp/copy.toml")  # doctest: +SKIP
    """
    import tomli_w

    text = ("# exurotor rotor model (SI units: m, kg, s, N, rad; speeds in rad/s); "
            "schema: docs/models.md\n" + tomli_w.dumps(RotorModelToDict(model)))
    return WriteTextAtomic(path, text)
