"""Model layer (numpy/scipy only): materials, Timoshenko shaft elements, discs, bearings, the FE
``RotorModel`` and the 4-DOF ``RigidRotorModel``, TOML model files."""

from .._lazy import LazyExports

__getattr__, __dir__, __all__ = LazyExports(__name__, {
    ".base": ["SystemMatrices", "LinearRotorSystem"],
    ".material": ["Material", "STEEL"],
    ".shaft": ["ShaftElement", "LayeredShaftElement"],
    ".components": ["Disc", "PointMass", "LinearBearing", "Unbalance"],
    ".rotor": ["RotorModel"],
    ".rigidrotor": ["RigidRotorModel", "StationMatrix"],
    ".modelio": ["LoadRotorModel", "SaveRotorModel", "RotorModelFromDict", "RotorModelToDict"],
    ".rossio": ["LoadRossRotor"],
    ".reduction": ["ReducedRotorModel", "CraigBampton"],
})
