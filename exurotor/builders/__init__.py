"""The Exudyn layer (the only modules that import exudyn): builders that create Exudyn items from
exurotor models and laws, plus time-simulation and eigenvalue helpers."""

from .._lazy import LazyExports

__getattr__, __dir__, __all__ = LazyExports(__name__, {
    ".flexible": ["CreateFlexibleRotor", "FlexibleRotorItems"],
    ".fromfile": ["CreateRotorFromModel"],
    ".controls": ["AddControlInput", "ControlSymbol", "SetPreStepUserFunction"],
    ".rigid": ["CreateRigidRotor", "RigidRotorItems"],
    ".hinged": ["CreateHingedRotor", "HingedRotorEigenvalues"],
    ".simulate": ["SimulateTime", "TimeResult", "SteadyStateAmplitude", "HarmonicComponent"],
    ".eigen": ["ExudynEigenvalues", "SetRotorSpeed"],
    ".system": ["NewSystem", "NodeCoordinates"],
    ".drive": ["SpinMarker", "CreateSpinCoupling", "CreateGearStage", "AddSpinTorque"],
    ".static": ["SolveStaticRotor", "AddRotorGravity"],
    ".graphics": ["AddRotorGraphics", "SetDeflectionScale"],
})

# mbs.CreateFlexibleRotor / mbs.CreateRigidRotor on Exudyn's MainSystem (see .mbsextensions)
from . import mbsextensions as _mbsextensions  # noqa: E402,F401
