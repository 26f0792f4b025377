"""Read rotor files written by ROSS (``ross.Rotor.save``, ROSS 1.x-3.x TOML) into a RotorModel.

A ROSS rotor file is a TOML file with ``ross_version``, a ``[parameters]`` table and one table per
element, keyed ``<Class>_<tag>``: ``ShaftElement_*`` (L, idl, odl, idr, odr, n, flags, inline
``material`` with rho, E, G_s), ``DiskElement_*`` (n, m, Id, Ip), ``BearingElement_*`` and
``SealElement_*`` (n, kxx ... cyy, mxx ... myy, kzz, czz, mzz, speed / frequency tables, n_link),
``PointMass_*`` (n, m, mx, my, mz). What is mapped (docs/ross.md has the table):

* shaft elements -> :class:`~exurotor.model.shaft.ShaftElement` (tapered when the left and right
  diameters differ); several elements with the same ``n`` lie over one node span and become a
  :class:`~exurotor.model.shaft.LayeredShaftElement` (matrices summed, as in ROSS);
* discs -> :class:`~exurotor.model.components.Disc` (mass and inertias);
* bearings and seals -> :class:`~exurotor.model.components.LinearBearing` named by their tag; a
  coefficient table against the rotor speed (``speed`` in ROSS 3.x, ``frequency`` in 1.x-2.x)
  becomes a speed table (PCHIP, as ROSS 3.x); a table against the whirl frequency only (ROSS 3.x
  ``frequency`` without ``speed``) is evaluated at whirl = rotor speed (synchronous), a 2-D
  (speed, frequency) table on its diagonal frequency = speed;
* constant, isotropic bearing mass coefficients (mxx = myy, no cross terms) -> a point mass at the node;
* a bearing with ``n_link`` (to a ``PointMass`` node off the shaft, a pedestal or housing) -> a
  pedestal: the point mass with two coordinates of its own, joined to the shaft node by that
  bearing and to ground by the bearings whose ``n`` is the pedestal node;
* point masses on shaft nodes -> :class:`~exurotor.model.components.PointMass`.

exurotor models lateral dynamics: axial and torsional entries (kzz, czz, mzz, mz, shaft
axial_force and torque) and proportional damping (alpha, beta, modal damping) are read and
reported as ignored in one warning line (:class:`RossImportWarning`), never dropped silently.
"""

import math
import re
import warnings
from pathlib import Path

import numpy as np

from ..errors import InputError, ModelFileError
from ..io import ReadTomlFile
from .components import BEARING_COEFFICIENTS, Disc, LinearBearing, PointMass
from .material import Material
from .rotor import RotorModel
from .shaft import LayeredShaftElement, ShaftElement

__all__ = ["LoadRossRotor", "LoadRotorFile", "RossRotorFromDict", "IsRossRotorData", "RossImportWarning",
           "RossPedestal", "HutchinsonShearCoefficient"]

_ELEMENT_KEY = re.compile(r"^(ShaftElement|DiskElement|BearingElement|SealElement|PointMass)\w*?_")
_KINDS = ("ShaftElement", "DiskElement", "BearingElement", "SealElement", "PointMass")
_MASS_COEFFICIENTS = ("mxx", "mxy", "myx", "myy")
_AXIAL_COEFFICIENTS = ("kzz", "czz", "mzz")


class RossImportWarning(UserWarning):
    """What a ROSS file holds that exurotor's lateral model does not use (one line)."""


def HutchinsonShearCoefficient(poissonRatio, diameterRatio=0.0):
    """Shear coefficient of a hollow circular section after Hutchinson (2001).

    kappa = 6 (1 + nu)^2 (1 + m^2)^2 / ((7 + 12 nu + 4 nu^2)(1 + m^2)^2 + 4 m^2 (5 + 6 nu + 2 nu^2)),
    m = Di/Do (J. R. Hutchinson, "Shear coefficients for Timoshenko beam theory", J. Appl. Mech.
    68 (2001) 87-92). Solid section: 6 (1 + nu)^2 / (7 + 12 nu + 4 nu^2).

    Example:
        >>> round(HutchinsonShearCoefficient(0.3), 4)
        0.9252
    """
    nu, m2 = float(poissonRatio), float(diameterRatio) ** 2
    a = (1.0 + m2) ** 2
    return 6.0 * (1.0 + nu) ** 2 * a / ((7.0 + 12.0 * nu + 4.0 * nu * nu) * a
                                        + 4.0 * m2 * (5.0 + 6.0 * nu + 2.0 * nu * nu))


def IsRossRotorData(data):
    """True if parsed TOML data look like a ROSS rotor file (``ross_version`` or ROSS element tables)."""
    if not isinstance(data, dict):
        return False
    if "ross_version" in data:
        return True
    return any(isinstance(v, dict) and _ELEMENT_KEY.match(str(k)) for k, v in data.items())


class RossPedestal:
    """A pedestal (support mass) from a ROSS file: shaft node -- bearing -- mass -- supports -- ground.

    A rotor component of the extension hook of :mod:`exurotor.model.rotor`: it adds two
    coordinates (``pedestal_x``, ``pedestal_y``, the mass's lateral displacements, m) after the
    shaft coordinates and is listed among the bearings of the model.

    Args:
        node: shaft node of the bearing.
        bearing: :class:`LinearBearing` between the shaft node and the mass (its ``node`` is ignored).
        massX, massY: pedestal mass in x and y (kg), > 0.
        supports: LinearBearings between the mass and ground.
        name: label (the ROSS tag of the point mass).
    """

    def __init__(self, node, bearing, massX, massY, supports, name="pedestal"):
        self.node = int(node)
        self.bearing = bearing
        self.massX, self.massY = float(massX), float(massY)
        if not (self.massX > 0.0 and self.massY > 0.0):
            raise InputError(f"RossPedestal {name!r}: mass = ({massX!r}, {massY!r}) kg: allowed "
                             f"range (0, inf) kg in x and y")
        self.supports = list(supports)
        self.name = name

    def ExtraCoordinates(self):
        """Names of the two coordinates of the mass."""
        return ["pedestal_x", "pedestal_y"]

    @property
    def isSpeedDependent(self):
        """True if a bearing or support has speed tables."""
        return any(b.isSpeedDependent for b in [self.bearing] + self.supports)

    def AddToMatrices(self, add, nodeDofs, extraDofs, speed):
        """Mass of the pedestal, bearing between node and pedestal, supports to ground."""
        r = list(nodeDofs[:2])
        p = list(extraDofs[:2])
        add("M", p, p, np.diag([self.massX, self.massY]))
        K, C = self.bearing.Coefficients(speed)
        for name, A in (("K", K), ("C", C)):
            add(name, r, r, A)
            add(name, r, p, -A)
            add(name, p, r, -A)
            add(name, p, p, A)
        for s in self.supports:
            Ks, Cs = s.Coefficients(speed)
            add("K", p, p, Ks)
            add("C", p, p, Cs)

    def __repr__(self):
        return (f"RossPedestal({self.name!r}: node {self.node}, mass ({self.massX:g}, "
                f"{self.massY:g}) kg, {len(self.supports)} supports)")


class _Reader:
    """One ROSS file: the element tables by kind, the notes of what is ignored."""

    def __init__(self, data, source):
        self.data = data
        self.source = source
        version = str(data.get("ross_version", "unknown"))
        self.version = version
        m = re.match(r"(\d+)", version)
        # before 3.0, "frequency" of a bearing meant the rotor speed (ROSS PR #1371 split the two)
        self.major = int(m.group(1)) if m else 2
        self.ignored = []
        self.elements = {k: [] for k in _KINDS}
        for key, value in data.items():
            if key in ("ross_version", "parameters") or str(key).startswith("_"):
                continue
            m = _ELEMENT_KEY.match(str(key))
            if not m or not isinstance(value, dict):
                raise ModelFileError(source, str(key), "not a ROSS element table: expected one of "
                                     + ", ".join(f"{k}_<tag>" for k in _KINDS))
            self.elements[m.group(1)].append((str(key), value))

    def Error(self, key, message):
        return ModelFileError(self.source, key, message)

    def Ignore(self, what):
        if what not in self.ignored:
            self.ignored.append(what)

    def Number(self, key, table, name, default=None, low=-math.inf, lowOpen=False, unit=""):
        if name not in table:
            if default is None:
                raise self.Error(f"{key}.{name}", "missing (required number)")
            return default
        v = table[name]
        if isinstance(v, list) and len(v) == 1:
            v = v[0]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) \
                or v < low or (lowOpen and v == low):
            lb = "(" if lowOpen or low == -math.inf else "["
            raise self.Error(f"{key}.{name}", f"= {v!r}: allowed range {lb}{low:g}, inf) {unit}".rstrip())
        return float(v)

    def Node(self, key, table, name="n"):
        v = table.get(name)
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            raise self.Error(f"{key}.{name}", f"= {v!r}: must be an integer node number >= 0")
        return v


def _ReadMaterial(rd, key, table, materials):
    mat = table.get("material")
    if not isinstance(mat, dict):
        raise rd.Error(f"{key}.material", f"= {mat!r}: must be an inline table with name, rho, E and "
                                          f"G_s (or Poisson), as ROSS writes it")
    name = str(mat.get("name") or "material")
    rho = rd.Number(f"{key}.material", mat, "rho", low=0.0, lowOpen=True, unit="kg/m^3")
    E = rd.Number(f"{key}.material", mat, "E", low=0.0, lowOpen=True, unit="Pa")
    G = mat.get("G_s")
    nu = mat.get("Poisson") if G is None else None
    if G is None and nu is None:
        raise rd.Error(f"{key}.material.G_s", "missing: give G_s (Pa) or Poisson")
    try:
        m = Material(name, rho, E, shearModulus=None if G is None else float(G),
                     poissonRatio=None if nu is None else float(nu))
    except InputError as e:
        raise rd.Error(f"{key}.material", str(e)) from None
    # ROSS allows equal names with different values; exurotor keeps names unique
    base, k = name, 2
    while name in materials and materials[name] != m:
        name = f"{base}_{k}"
        k += 1
        m = Material(name, m.density, m.youngsModulus, shearModulus=m.shearModulus)
    materials.setdefault(name, m)
    return materials[name]


def _ReadShaft(rd):
    if not rd.elements["ShaftElement"]:
        raise rd.Error("ShaftElement_*", "missing: a ROSS rotor file has at least one shaft element")
    materials = {}
    bySpan = {}
    flagged = {"axial": [], "damping": []}
    for key, t in rd.elements["ShaftElement"]:
        L = rd.Number(key, t, "L", low=0.0, lowOpen=True, unit="m")
        odl = rd.Number(key, t, "odl", low=0.0, lowOpen=True, unit="m")
        idl = rd.Number(key, t, "idl", 0.0, low=0.0, unit="m")
        odr = rd.Number(key, t, "odr", odl, low=0.0, lowOpen=True, unit="m")
        idr = rd.Number(key, t, "idr", idl, low=0.0, unit="m")
        n = rd.Node(key, t)
        mat = _ReadMaterial(rd, key, t, materials)
        shear = bool(t.get("shear_effects", True))
        method = str(t.get("shear_method_calc", "cowper"))
        if method not in ("cowper", "hutchinson"):
            raise rd.Error(f"{key}.shear_method_calc", f"= {method!r}: must be 'cowper' or 'hutchinson'")
        kappa = None
        if shear and method == "hutchinson":
            kappa = HutchinsonShearCoefficient(mat.poissonRatio, 0.5 * (idl + idr) / (0.5 * (odl + odr)))
        if any(float(t.get(k, 0.0) or 0.0) != 0.0 for k in ("axial_force", "torque")):
            flagged["axial"].append(key)
        if any(float(t.get(k, 0.0) or 0.0) != 0.0 for k in ("alpha", "beta")):
            flagged["damping"].append(key)
        try:
            e = ShaftElement(L, odl, mat, innerDiameter=idl, shearDeformation=shear,
                             rotaryInertia=bool(t.get("rotary_inertia", True)),
                             gyroscopic=bool(t.get("gyroscopic", True)), shearCoefficient=kappa,
                             outerDiameterRight=odr, innerDiameterRight=idr)
        except InputError as err:
            raise rd.Error(key, str(err)) from None
        bySpan.setdefault(n, []).append((key, e))
    spans = sorted(bySpan)
    if spans != list(range(len(spans))):
        missing = sorted(set(range(spans[-1] + 1)) - set(spans))
        raise rd.Error("ShaftElement_*.n", f"spans {missing} have no shaft element: n must run "
                                           f"0..{spans[-1]} without gaps")
    shaft = []
    for n in spans:
        layers = bySpan[n]
        k0, e0 = layers[0]
        for k, e in layers[1:]:
            if abs(e.length - e0.length) > 1e-9 * e0.length:
                raise rd.Error(f"{k}.L", f"= {e.length!r}: elements with n = {n} lie over one span "
                                         f"and must have its length ({e0.length!r} m, {k0})")
        shaft.append(e0 if len(layers) == 1 else LayeredShaftElement([e for _, e in layers]))
    if flagged["axial"]:
        rd.Ignore(f"axial force/torque of {len(flagged['axial'])} shaft element(s)")
    if flagged["damping"]:
        rd.Ignore(f"proportional damping alpha/beta of {len(flagged['damping'])} shaft element(s)")
    return shaft, materials


def _ReadDiscs(rd, nNodes):
    discs = []
    for key, t in rd.elements["DiskElement"]:
        n = rd.Node(key, t)
        if n >= nNodes:
            raise rd.Error(f"{key}.n", f"= {n}: allowed range [0, {nNodes - 1}] (shaft nodes)")
        m = rd.Number(key, t, "m", low=0.0, lowOpen=True, unit="kg")
        discs.append(Disc(n, m, rd.Number(key, t, "Ip", low=0.0, unit="kg m^2"),
                          rd.Number(key, t, "Id", low=0.0, unit="kg m^2")))
    return discs


def _Table(rd, key, t, name, axis):
    """A coefficient as a float (constant) or an array over ``axis`` (rotor speeds or frequencies)."""
    v = t.get(name, 0.0)
    if v is None:
        v = 0.0
    a = np.asarray(v, dtype=float)
    if not np.all(np.isfinite(a)):
        raise rd.Error(f"{key}.{name}", "contains non-finite values")
    if a.ndim == 0 or a.size == 1:
        return float(a.ravel()[0])
    if axis is None:
        raise rd.Error(f"{key}.{name}", f"has {a.size} values but the element gives no speed or "
                                        f"frequency table")
    return a


def _SynchronousTables(rd, key, t):
    """(speeds or None, {coefficient: value}) of one bearing or seal, at whirl frequency = speed."""
    speed = t.get("speed") if rd.major >= 3 else t.get("frequency")
    frequency = t.get("frequency") if rd.major >= 3 else None
    speed = None if speed is None or np.size(speed) <= 1 else np.asarray(speed, dtype=float)
    frequency = None if frequency is None or np.size(frequency) <= 1 else np.asarray(frequency, dtype=float)
    names = BEARING_COEFFICIENTS + _MASS_COEFFICIENTS + _AXIAL_COEFFICIENTS
    t = dict(t)
    for yy, xx in (("kyy", "kxx"), ("cyy", "cxx"), ("myy", "mxx")):
        if t.get(yy) is None and xx in t:      # ROSS: kyy, cyy, myy default to kxx, cxx, mxx
            t[yy] = t[xx]
    if speed is not None and frequency is not None:
        out = {}
        for c in names:
            a = _Table(rd, key, t, c, speed)
            if np.ndim(a) == 2:
                if a.shape != (len(speed), len(frequency)):
                    raise rd.Error(f"{key}.{c}", f"has shape {a.shape}: a (speed, frequency) table "
                                                 f"must have shape ({len(speed)}, {len(frequency)})")
                a = np.array([np.interp(s, frequency, row) for s, row in zip(speed, a)])
            out[c] = a
        rd.Ignore(f"whirl-frequency dependence of {key} (taken at whirl frequency = rotor speed)")
        return speed, out
    if frequency is not None:
        rd.Ignore(f"whirl-frequency dependence of {key} (taken at whirl frequency = rotor speed)")
        speed = frequency
    out = {}
    for c in names:
        a = _Table(rd, key, t, c, speed)
        if np.ndim(a) == 1 and len(a) != len(speed):
            raise rd.Error(f"{key}.{c}", f"has {len(a)} values: must have one per table speed "
                                         f"({len(speed)})")
        out[c] = a
    return speed, out


def _ReadBearing(rd, key, t):
    """(node, n_link, LinearBearing, added mass or 0) of one BearingElement/SealElement table."""
    n = rd.Node(key, t)
    link = t.get("n_link")
    if link is not None:
        link = rd.Node(key, t, "n_link")
    speeds, v = _SynchronousTables(rd, key, t)
    if any(np.any(np.asarray(v[c]) != 0.0) for c in _AXIAL_COEFFICIENTS):
        rd.Ignore("axial kzz/czz/mzz of bearings and seals")
    mass = {c: v[c] for c in _MASS_COEFFICIENTS}
    added = 0.0
    if any(np.any(np.asarray(m) != 0.0) for m in mass.values()):
        constant = all(np.ndim(m) == 0 or np.ptp(m) == 0.0 for m in mass.values())
        m = {c: float(np.ravel(x)[0]) for c, x in mass.items()}
        if not constant or m["mxy"] != 0.0 or m["myx"] != 0.0 or m["mxx"] != m["myy"]:
            raise rd.Error(f"{key}.mxx", "bearing mass coefficients are supported when constant and "
                                         "isotropic (mxx = myy, mxy = myx = 0): they are then a point "
                                         "mass at the node")
        added = m["mxx"]
    coefficients = {c: v[c] for c in BEARING_COEFFICIENTS}
    if speeds is not None and all(np.ndim(x) == 0 for x in coefficients.values()):
        speeds = None
    if speeds is not None and (np.any(np.diff(speeds) <= 0.0) or len(speeds) < 2):
        raise rd.Error(f"{key}.speed", f"= {speeds.tolist()}: must be at least 2 strictly "
                                       f"increasing speeds (rad/s)")
    tag = str(t.get("tag") or key.split("_", 1)[-1])
    try:
        b = LinearBearing(node=n, speeds=speeds, name=tag, **coefficients)
    except InputError as err:
        raise rd.Error(key, str(err)) from None
    return n, link, b, added


def _ReadPointMasses(rd):
    """{node: (key, tag, mx, my)} of the PointMass tables."""
    out = {}
    for key, t in rd.elements["PointMass"]:
        n = rd.Node(key, t)
        m = t.get("m")
        mx = rd.Number(key, t, "mx", None if m is None else float(m), low=0.0, lowOpen=True, unit="kg")
        my = rd.Number(key, t, "my", None if m is None else float(m), low=0.0, lowOpen=True, unit="kg")
        if float(t.get("mz", 0.0) or 0.0) != 0.0:
            rd.Ignore("axial mass mz of point masses")
        if n in out:
            k0, tag0, mx0, my0 = out[n]
            out[n] = (k0, tag0, mx0 + mx, my0 + my)
        else:
            out[n] = (key, str(t.get("tag") or key.split("_", 1)[-1]), mx, my)
    return out


def _ReadSupports(rd, nNodes):
    """Bearings, seals, pedestals and point masses -> (bearings, pointMasses, counts)."""
    points = _ReadPointMasses(rd)
    onShaft, toLink, atLink = [], {}, {}
    nSeals = len(rd.elements["SealElement"])
    pointMasses = []
    for kind in ("BearingElement", "SealElement"):
        for key, t in rd.elements[kind]:
            n, link, b, added = _ReadBearing(rd, key, t)
            if n >= nNodes and n not in points:
                raise rd.Error(f"{key}.n", f"= {n}: neither a shaft node [0, {nNodes - 1}] nor a "
                                           f"PointMass node")
            if added:
                if n >= nNodes:
                    raise rd.Error(f"{key}.mxx", "mass coefficients of a bearing at a pedestal node "
                                                 "are not supported")
                pointMasses.append(PointMass(n, added))
            if link is not None:
                if link < nNodes:
                    raise rd.Error(f"{key}.n_link", f"= {link}: a link between two shaft nodes is not "
                                                    f"supported (n_link must be a PointMass node)")
                if link not in points:
                    raise rd.Error(f"{key}.n_link", f"= {link}: no PointMass has this node")
                if n >= nNodes:
                    raise rd.Error(f"{key}.n_link", "chained pedestals (a pedestal linked to another "
                                                    "pedestal) are not supported")
                if link in toLink:
                    raise rd.Error(f"{key}.n_link", f"= {link}: a second bearing linked to the same "
                                                    f"pedestal is not supported")
                toLink[link] = (n, b)
            elif n >= nNodes:
                atLink.setdefault(n, []).append(b)
            else:
                onShaft.append(b)
    bearings = list(onShaft)
    for p, (key, tag, mx, my) in sorted(points.items()):
        if p < nNodes:
            if mx != my:
                raise rd.Error(f"{key}.mx", f"= {mx!r} differs from my = {my!r}: a point mass on a "
                                            f"shaft node must be the same in x and y")
            pointMasses.append(PointMass(p, mx))
            continue
        if p not in toLink:
            raise rd.Error(f"{key}.n", f"= {p}: not a shaft node and no bearing links to it (n_link)")
        node, b = toLink[p]
        bearings.append(RossPedestal(node, b, mx, my, atLink.get(p, []), name=tag))
    counts = {"bearings": len(rd.elements["BearingElement"]), "seals": nSeals,
              "pedestals": len(toLink)}
    return bearings, pointMasses, counts


def _ReadParameters(rd):
    par = rd.data.get("parameters", {})
    if not isinstance(par, dict):
        raise rd.Error("parameters", f"must be a table, got {type(par).__name__}")
    for k in ("alpha", "beta", "default_damping_ratio", "modal_damping_ratio"):
        v = par.get(k)
        if v not in (None, 0, 0.0) and np.any(np.asarray(v, dtype=float) != 0.0):
            rd.Ignore(f"rotor proportional/modal damping {k} = {v!r}")


def RossRotorFromDict(data, source="<ROSS data>", name=None):
    """RotorModel of parsed ROSS rotor-file data (see the module docstring for the mapping).

    Args:
        data: dict from the TOML file.
        source: name for messages (the file path).
        name: model name (default: the file's stem).

    Returns:
        (RotorModel, ignored): ``ignored`` lists what the lateral model does not use.

    Raises:
        ModelFileError: naming the file, the element table and the key.
    """
    rd = _Reader(data, source)
    _ReadParameters(rd)
    shaft, materials = _ReadShaft(rd)
    nNodes = len(shaft) + 1
    discs = _ReadDiscs(rd, nNodes)
    bearings, pointMasses, _ = _ReadSupports(rd, nNodes)
    model = RotorModel(shaft, discs=discs, bearings=bearings, pointMasses=pointMasses,
                       name=name or Path(str(source)).stem, materials=materials)
    return model, list(rd.ignored)


def LoadRossRotor(path):
    """Read a rotor file saved by ROSS (``ross.Rotor.save``, ROSS 1.x-3.x, TOML) as a RotorModel.

    What the file holds beyond exurotor's lateral model (axial and torsional entries,
    proportional damping, whirl-frequency dependence) is reported in one
    :class:`RossImportWarning` line. Bearings and seals keep their ROSS tags as names, so a
    speed outside a coefficient table is reported with the element's name and table range.

    Args:
        path: the .toml file.

    Returns:
        :class:`~exurotor.model.rotor.RotorModel` (node numbers as in ROSS; pedestals add two
        coordinates each after the shaft coordinates).

    Raises:
        ModelFileError: the file is missing, not TOML, not a ROSS rotor file, or an element
            cannot be mapped (the message names the element table and key).

    Example:
        >>> rotor = LoadRossRotor("tests/model/data/ross_compressor.toml")  # doctest: +SKIP
    """
    p = Path(path)
    data = ReadTomlFile(p)
    if not IsRossRotorData(data):
        raise ModelFileError(str(p), "", "not a ROSS rotor file: no ross_version and no "
                                         "ShaftElement_* table")
    model, ignored = RossRotorFromDict(data, source=str(p))
    if ignored:
        warnings.warn(f"{p.name}: ignored (exurotor models lateral dynamics): " + "; ".join(ignored),
                      RossImportWarning, stacklevel=2)
    return model


def LoadRotorFile(path):
    """A rotor model file in either format, told apart by its content: exurotor's own
    (docs/models.md, :func:`~exurotor.model.modelio.LoadRotorModel`) or a ROSS-saved one
    (:func:`LoadRossRotor`).

    Raises:
        ModelFileError: as the reader of the detected format.
    """
    from .modelio import RotorModelFromDict
    p = Path(path)
    data = ReadTomlFile(p)
    if IsRossRotorData(data):
        return LoadRossRotor(p)
    return RotorModelFromDict(data, source=str(p))
