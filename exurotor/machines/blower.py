"""The rigid overhung blower rotor with an MRF damper in bearing housing 1 (Szolc et al.).

``LoadBlowerModel`` reads ``models/blower_R2.toml`` or ``models/blower_R1.toml`` (layout in
docs/blower.md and in the file headers) and returns a :class:`BlowerModel`: a
:class:`~exurotor.model.rigidrotor.RigidRotorModel` (4 DOF, rotor axis z, q = [x, y, thetaX, thetaY])
plus the MRF damper law and its station. The paper's x-axis model with r = [y, z, theta_z, theta_y]
maps onto exurotor's as (y, z, theta_z, theta_y)_seed -> (x, y, thetaY, thetaX); the bearing stations
a1 = -l1, a2 = -l2 measured from the mass centre become ``axialPosition`` (centre of mass at z = 0).

``exurotor.studies.blower_matrix.CalibrateBlower`` re-derives the reconstructed bearing stiffness
and overhang from the two frequencies the paper prints (1B at 3080 rpm and 1F at 6600 rpm).
"""

import math
from dataclasses import dataclass, field
from pathlib import Path


from ..checks import CheckNonNegative, CheckPositive
from ..errors import InputError, ModelFileError
from ..io import ReadTomlFile
from ..model.components import LinearBearing
from ..model.provenance import ReadProvenance
from ..model.rigidrotor import RigidRotorModel, StationMatrix
from ..units import RPM as _UNITS_RPM
from ..modelfiles import ModelsFolder

__all__ = ["BlowerModel", "LoadBlowerModel", "BlowerRotor", "RPM"]

#: rad/s per rpm
RPM = _UNITS_RPM    # rad/s per rpm: exurotor.units.RPM, kept here for existing imports

_MODELS = ModelsFolder()


@dataclass
class BlowerModel:
    """The blower fixture: rigid rotor data plus the MRF damper.

    Attributes:
        name: 'blower_R2' / 'blower_R1'.
        rotor: RigidRotorModel without the MRF damper (rubber bearings only), unbalance m*e at the
            centre of mass (or ``unbalancePosition``).
        mrf: :class:`exurotor.laws.mrf.MRFDamper`.
        mrfBearing: index of the bearing whose housing holds the MRF damper.
        mrfPosition: its axial position z (m).
        eccentricity: e (m).
        speedRangeRpm: (min, max) rpm.
        span: bearing span (m).
        provenance: provenance rows of the file (:func:`~exurotor.model.provenance.ReadProvenance`).
        data: the parsed TOML.
    """
    name: str
    rotor: RigidRotorModel
    mrf: object
    mrfBearing: int
    mrfPosition: float
    eccentricity: float
    speedRangeRpm: tuple
    span: float
    provenance: list = field(default_factory=list)
    data: dict = field(default_factory=dict)

    @property
    def mrfStation(self):
        """T(a) (2 x 4) of the MRF station: the damper adds c_MR T^T T to C."""
        return StationMatrix(self.rotor.Arm(self.mrfPosition))

    def MrfDampingMatrix(self, coefficient):
        """c_MR T^T T (4 x 4) for an isotropic damper coefficient c_MR (N s/m)."""
        c = CheckNonNegative("coefficient", coefficient, where="BlowerModel.MrfDampingMatrix")
        T = self.mrfStation
        return c * T.T @ T

    def Rotor(self, mrfCoefficient=0.0):
        """RigidRotorModel with the MRF damper acting passively with coefficient c_MR (N s/m)."""
        c = CheckNonNegative("mrfCoefficient", mrfCoefficient, where="BlowerModel.Rotor")
        if c == 0.0:
            return self.rotor
        r = self.rotor
        extra = LinearBearing(axialPosition=self.mrfPosition, cxx=c, cyy=c)
        return RigidRotorModel(mass=r.mass, polarInertia=r.polarInertia, diametralInertia=r.diametralInertia,
                               bearings=list(r.bearings) + [extra], centerOfMass=r.centerOfMass,
                               unbalanceMagnitude=r.unbalanceMagnitude, unbalancePhase=r.unbalancePhase,
                               unbalancePosition=r.unbalancePosition, name=r.name + " + MRF")


def BlowerRotor(mass, polarInertia, diametralInertia, stiffness, overhang, span, damping=0.0,
                eccentricity=0.0, unbalancePosition=0.0, name="blower"):
    """RigidRotorModel of the overhung blower: two identical isotropic bearings at z = -l1 and -l2.

    Args:
        mass: m (kg); polarInertia Jp, diametralInertia Jd about the mass centre (kg m^2).
        stiffness: k per bearing and direction (N/m); damping: c per bearing and direction (N s/m).
        overhang: l1 (m), distance from the mass centre to bearing 1 (the MRF bearing).
        span: l2 - l1 (m).
        eccentricity: e (m) of the static unbalance m*e; unbalancePosition: z (m) where it acts.

    Example:
        >>> r = BlowerRotor(60.13, 0.702, 1.275, 4.07246e5, 0.083704, 0.275)
        >>> round(float(r.Matrices(0.0).K[0, 3]), 3)  # -k (l1 + l2)
        -180168.888
    """
    w = "BlowerRotor"
    k = CheckPositive("stiffness", stiffness, where=w)
    l1 = CheckNonNegative("overhang", overhang, where=w)
    s = CheckPositive("span", span, where=w)
    c = CheckNonNegative("damping", damping, where=w)
    m = CheckPositive("mass", mass, where=w)
    e = CheckNonNegative("eccentricity", eccentricity, where=w)
    bearings = [LinearBearing(axialPosition=-l1, kxx=k, kyy=k, cxx=c, cyy=c),
                LinearBearing(axialPosition=-(l1 + s), kxx=k, kyy=k, cxx=c, cyy=c)]
    return RigidRotorModel(mass=m, polarInertia=polarInertia, diametralInertia=diametralInertia,
                           bearings=bearings, centerOfMass=0.0, unbalanceMagnitude=m * e,
                           unbalancePosition=unbalancePosition, name=name)


def _Get(d, key, path, kind=float, positive=False, nonneg=False, prefix=""):
    """Value at the dotted ``key`` of the parsed TOML ``d``; errors name ``prefix + key`` in the file."""
    name = prefix + key
    cur = d
    for part in key.split("."):
        if not isinstance(cur, dict) or part not in cur:
            raise ModelFileError(path, name, "missing key")
        cur = cur[part]
    if kind is float:
        try:
            v = float(cur)
        except (TypeError, ValueError):
            raise ModelFileError(path, name, f"= {cur!r}: must be a number") from None
        if not math.isfinite(v) or (positive and v <= 0) or (nonneg and v < 0):
            rng = "(0, inf)" if positive else "[0, inf)" if nonneg else "finite"
            raise ModelFileError(path, name, f"= {cur!r}: allowed range {rng}")
        return v
    return cur


def _Resolve(pathOrName):
    p = Path(str(pathOrName))
    if p.suffix == ".toml" or p.exists():
        return p
    name = str(pathOrName)
    for cand in (name, f"blower_{name}"):
        q = _MODELS / f"{cand}.toml"
        if q.exists():
            return q
    raise InputError(f"pathOrName = {pathOrName!r}: no such file and no model "
                     f"'{name}' in {_MODELS} (known: 'R2', 'R1', 'blower_R2', 'blower_R1')")


def LoadBlowerModel(pathOrName="R2"):
    """Read a blower model file; return a :class:`BlowerModel`.

    Args:
        pathOrName: a .toml path, or 'R2' / 'R1' / 'blower_R2' / 'blower_R1' (files in ``models/``).

    Example:
        >>> b = LoadBlowerModel("R2")
        >>> b.rotor.mass, b.span
        (60.13, 0.275)
    """
    from ..laws.mrf import MRFDamper
    path = _Resolve(pathOrName)
    d = ReadTomlFile(path)
    m = _Get(d, "rotor.mass", path, positive=True)
    Jp = _Get(d, "rotor.polarInertia", path, nonneg=True)
    Jd = _Get(d, "rotor.diametralInertia", path, positive=True)
    e = _Get(d, "unbalance.eccentricity", path, nonneg=True)
    zu = _Get(d, "unbalance.axialPosition", path)
    blist = _Get(d, "bearings", path, kind=list)
    if not isinstance(blist, list) or len(blist) < 1:
        raise ModelFileError(path, "bearings", "must be an array of tables [[bearings]] (at least one)")
    bearings = []
    for i, b in enumerate(blist):
        if not isinstance(b, dict):
            raise ModelFileError(path, f"bearings[{i}]", f"= {b!r}: must be a table [[bearings]]")
        where = f"bearings[{i}]."
        z = _Get(b, "axialPosition", path, prefix=where)
        coeff = {nm: _Get(b, nm, path, prefix=where)
                 for nm in ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy") if nm in b}
        try:
            bearings.append(LinearBearing(axialPosition=z, **coeff))
        except InputError as ex:
            raise ModelFileError(path, f"bearings[{i}]", str(ex)) from None
    mrfB = _Get(d, "mrf.bearing", path, kind=int)
    if isinstance(mrfB, bool) or not isinstance(mrfB, int):
        raise ModelFileError(path, "mrf.bearing", f"= {mrfB!r}: must be an integer index into [[bearings]]")
    if not 0 <= mrfB < len(bearings):
        raise ModelFileError(path, "mrf.bearing", f"= {mrfB}: allowed range [0, {len(bearings) - 1}]")
    mrf = MRFDamper(maxCurrent=_Get(d, "mrf.maxCurrent", path, positive=True),
                    coefficientSlope=_Get(d, "mrf.coefficientSlope", path, nonneg=True),
                    zeroCurrentCoefficient=_Get(d, "mrf.zeroCurrentCoefficient", path, nonneg=True),
                    saturationCurrent=(_Get(d, "mrf.saturationCurrent", path, positive=True)
                                       if "saturationCurrent" in d.get("mrf", {}) else None))
    rotor = RigidRotorModel(mass=m, polarInertia=Jp, diametralInertia=Jd, bearings=bearings,
                            centerOfMass=_Get(d, "rotor.centerOfMass", path), unbalanceMagnitude=m * e,
                            unbalancePosition=zu, name=str(d.get("model", {}).get("name", path.stem)))
    zs = sorted(b.axialPosition for b in bearings)
    sr = _Get(d, "operation.speedRangeRpm", path, kind=list)
    if not isinstance(sr, list) or len(sr) != 2 or not all(isinstance(v, (int, float)) for v in sr) or sr[1] <= sr[0]:
        raise ModelFileError(path, "operation.speedRangeRpm", f"= {sr!r}: must be [min, max] rpm with max > min")
    return BlowerModel(name=rotor.name, rotor=rotor, mrf=mrf, mrfBearing=mrfB,
                       mrfPosition=bearings[mrfB].axialPosition, eccentricity=e,
                       speedRangeRpm=(float(sr[0]), float(sr[1])), span=round(zs[-1] - zs[0], 12),
                       provenance=ReadProvenance(d.get("provenance"), path), data=d)
