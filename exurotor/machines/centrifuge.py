"""The vertical gyroscopic centrifuge rotor of Iskakov et al. 2022 (model data and its TOML loader).

``LoadCentrifugeModel`` reads ``models/centrifuge.toml`` (layout in docs/centrifuge.md and in the file
header) and returns a :class:`CentrifugeModel`: the dimensional data of the rigid rotor on a lower
spherical hinge, the rubber support (:class:`~exurotor.laws.cubic.CubicSupport`) and the DC motor
(:class:`~exurotor.laws.dcmotor.DCMotor`), plus the study's dimensionless target values and the
provenance table. :func:`ScaledCentrifugeModel` gives the rig with tilt angles scaled by eps (the
Exudyn model's rig, docs/centrifuge.md §6). Conversions to dimensionless parameters and the critical
speeds live in :mod:`exurotor.analysis.centrifuge`.
"""

import math
from dataclasses import dataclass, field, replace
from pathlib import Path

from ..checks import CheckPositive
from ..errors import InputError, ModelFileError
from ..io import ReadTomlFile
from ..laws.cubic import SUPPORT_FORMS, CubicSupport
from ..laws.dcmotor import DCMotor
from ..model.provenance import ReadProvenance
from ..modelfiles import ModelsFolder

__all__ = ["CentrifugeModel", "LoadCentrifugeModel", "ScaledCentrifugeModel", "DEFAULT_SCALE"]

#: default amplitude scale eps of the scaled rig (tilt = eps * dimensionless amplitude, docs/centrifuge.md §6)
DEFAULT_SCALE = 0.1

_MODELS = ModelsFolder()


@dataclass
class CentrifugeModel:
    """Dimensional data of the centrifuge (SI units).

    Attributes:
        name: model name.
        diskHeight: L (m), hinge to disc.
        supportHeight: l0 (m), hinge to rubber support.
        mass: m (kg).
        transverseInertia: JT (kg m^2) about the disc centre.
        polarInertia: JP (kg m^2).
        eccentricity: e (m).
        stiffnessX, stiffnessY: c11, c12 (N/m).
        cubicStiffness: c3 (N/m^3).
        damping: b1 (N s/m).
        cubicDamping: b3 (N s^3/m^3).
        supportForm: 'perAxis' or 'radial'.
        torqueConstant: c_m (N m/A).
        backEmfConstant: c_e (V s/rad).
        resistance: R (Ohm).
        lossTorque: h0 (N m).
        gravity: g (m/s^2).
        targets: the [dimensionless] table (dict).
        provenance: provenance rows of the file (:func:`~exurotor.model.provenance.ReadProvenance`).
        path: the file read.
    """
    name: str
    diskHeight: float
    supportHeight: float
    mass: float
    transverseInertia: float
    polarInertia: float
    eccentricity: float
    stiffnessX: float
    stiffnessY: float
    cubicStiffness: float
    damping: float
    cubicDamping: float
    supportForm: str
    torqueConstant: float
    backEmfConstant: float
    resistance: float
    lossTorque: float
    gravity: float
    targets: dict = field(default_factory=dict)
    provenance: list = field(default_factory=list)
    path: str = ""

    @property
    def hingeInertia(self):
        """J0 = JT + m L^2 (kg m^2), transverse inertia about the hinge."""
        return self.transverseInertia + self.mass * self.diskHeight ** 2

    def Support(self, form=None, isotropic=False):
        """The rubber support law (forces at the support point, N)."""
        return CubicSupport(stiffnessX=self.stiffnessX,
                            stiffnessY=self.stiffnessX if isotropic else self.stiffnessY,
                            cubicStiffness=self.cubicStiffness, damping=self.damping,
                            cubicDamping=self.cubicDamping, form=form or self.supportForm)

    def Motor(self, voltage):
        """The DC motor with the given voltage (V, float, Schedule or (times, voltages))."""
        return DCMotor(torqueConstant=self.torqueConstant, backEmfConstant=self.backEmfConstant,
                       resistance=self.resistance, voltage=voltage, lossTorque=self.lossTorque)


def ScaledCentrifugeModel(model, scale=DEFAULT_SCALE):
    """The rig whose tilt angles are ``scale`` times the dimensionless amplitudes (docs/centrifuge.md §6).

    Args:
        model: :class:`CentrifugeModel` (the paper's data).
        scale: eps in (0, 1].

    Returns:
        a copy with e * eps, c3 / eps^2, b3 / eps^2 and R / eps^2.

    Example:
        >>> m = ScaledCentrifugeModel(LoadCentrifugeModel("centrifuge"), 0.1)
        >>> round(m.eccentricity, 5), round(m.cubicStiffness)
        (0.00193, 1828937)
    """
    eps = CheckPositive("scale", scale, where="ScaledCentrifugeModel")
    if eps > 1.0:
        raise InputError(f"ScaledCentrifugeModel: scale = {scale!r}: allowed range (0, 1]")
    return replace(model, eccentricity=model.eccentricity * eps, cubicStiffness=model.cubicStiffness / eps ** 2,
                   cubicDamping=model.cubicDamping / eps ** 2, resistance=model.resistance / eps ** 2)


def _Resolve(pathOrName):
    p = Path(pathOrName)
    if p.suffix == ".toml" or p.exists() or len(p.parts) > 1:
        return p
    return _MODELS / f"{pathOrName}.toml"


def _Get(data, path, key, kind="positive"):
    sec, _, name = key.partition(".")
    if sec not in data or not isinstance(data[sec], dict):
        raise ModelFileError(path, sec, "missing table")
    if name not in data[sec]:
        raise ModelFileError(path, key, "missing key")
    v = data[sec][name]
    if kind == "str":
        if not isinstance(v, str):
            raise ModelFileError(path, key, f"{v!r}: must be a string")
        return v
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise ModelFileError(path, key, f"{v!r}: must be a finite number")
    v = float(v)
    if kind == "positive" and v <= 0.0:
        raise ModelFileError(path, key, f"{v!r}: must be > 0 (allowed range (0, inf))")
    if kind == "nonnegative" and v < 0.0:
        raise ModelFileError(path, key, f"{v!r}: must be >= 0 (allowed range [0, inf))")
    return v


def LoadCentrifugeModel(pathOrName="centrifuge"):
    """Read a centrifuge model file.

    Args:
        pathOrName: a path to a TOML file, or a name in ``models/`` (e.g. 'centrifuge').

    Returns:
        :class:`CentrifugeModel`.

    Raises:
        ModelFileError: naming the file and the key, if the file is missing, unreadable, or a key is
            missing or out of range.

    Example:
        >>> m = LoadCentrifugeModel("centrifuge")
        >>> round(m.hingeInertia, 4)
        0.5132
    """
    path = _Resolve(pathOrName)
    data = ReadTomlFile(path)
    form = _Get(data, path, "support.form", "str")
    if form not in SUPPORT_FORMS:
        raise ModelFileError(path, "support.form", f"{form!r}: must be one of {list(SUPPORT_FORMS)}")
    model = CentrifugeModel(
        name=str(data.get("model", {}).get("name", path.stem)),
        diskHeight=_Get(data, path, "geometry.diskHeight"),
        supportHeight=_Get(data, path, "geometry.supportHeight"),
        mass=_Get(data, path, "inertia.mass"),
        transverseInertia=_Get(data, path, "inertia.transverseInertia"),
        polarInertia=_Get(data, path, "inertia.polarInertia", "nonnegative"),
        eccentricity=_Get(data, path, "inertia.eccentricity", "nonnegative"),
        stiffnessX=_Get(data, path, "support.stiffnessX"),
        stiffnessY=_Get(data, path, "support.stiffnessY"),
        cubicStiffness=_Get(data, path, "support.cubicStiffness", "any"),
        damping=_Get(data, path, "support.damping", "nonnegative"),
        cubicDamping=_Get(data, path, "support.cubicDamping", "nonnegative"),
        supportForm=form,
        torqueConstant=_Get(data, path, "motor.torqueConstant"),
        backEmfConstant=_Get(data, path, "motor.backEmfConstant"),
        resistance=_Get(data, path, "motor.resistance"),
        lossTorque=_Get(data, path, "motor.lossTorque", "nonnegative") if "lossTorque" in data.get(
            "motor", {}) else 0.0,
        gravity=_Get(data, path, "environment.gravity", "nonnegative"),
        targets=dict(data.get("dimensionless", {})),
        provenance=ReadProvenance(data.get("provenance"), path),
        path=str(path),
    )
    if model.polarInertia >= model.hingeInertia:
        raise ModelFileError(path, "inertia.polarInertia",
                             f"{model.polarInertia!r}: must be < J0 = JT + m L^2 = {model.hingeInertia:.6g}")
    k1 = model.stiffnessX * model.supportHeight ** 2 - model.mass * model.gravity * model.diskHeight
    if k1 <= 0.0:
        raise ModelFileError(path, "support.stiffnessX",
                             f"{model.stiffnessX!r}: c11 l0^2 - m g L = {k1:.6g} <= 0 (the rotor falls over)")
    return model
