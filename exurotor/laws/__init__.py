"""Force laws (no exudyn import): written once, used as Python user functions, recorded as
exudyn.symbolic expressions, and linearised for eigen-analyses."""

from .._lazy import LazyExports

__getattr__, __dir__, __all__ = LazyExports(__name__, {
    ".base": ["LateralLaw", "TorqueLaw", "FLOAT_OPS", "FloatOps"],
    ".linear": ["LinearBearingLaw"],
    ".cubic": ["CubicSupport"],
    ".mrf": ["MRFDamper", "DirectionalMRFDamper"],
    ".dcmotor": ["DCMotor", "IdealSource", "Schedule"],
    ".sfd": ["SqueezeFilmDamper"],
})
