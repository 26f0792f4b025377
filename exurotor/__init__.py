"""exurotor: rotordynamics for the Exudyn multibody library.

Physics (``model``, ``laws``, ``reynolds``) is pure numpy/scipy; ``builders`` wires it into Exudyn
items; ``analysis`` and ``control`` work on either. See docs/architecture.md. The most used names
are available at the top level (imported on first use, so ``import exurotor`` stays light)::

    import exurotor as xr
    rotor = xr.LoadRotorModel("models/fe17_benchmark.toml")
    campbell = xr.Campbell(rotor, speeds, nModes=8)
"""

from ._lazy import LazyExports

__version__ = "0.1.0"

__getattr__, __dir__, __all__ = LazyExports(__name__, {
    ".model.material": ["Material", "STEEL"],
    ".model.shaft": ["ShaftElement"],
    ".model.components": ["Disc", "PointMass", "LinearBearing", "Unbalance"],
    ".model.rotor": ["RotorModel"],
    ".model.rigidrotor": ["RigidRotorModel"],
    ".model.modelio": ["LoadRotorModel", "SaveRotorModel"],
    ".model.rossio": ["LoadRossRotor"],
    ".analysis.modalanalysis": ["ModalAnalysis"],
    ".analysis.campbell": ["Campbell"],
    ".analysis.criticalspeeds": ["CriticalSpeeds"],
    ".analysis.response": ["UnbalanceResponse"],
    ".builders.flexible": ["CreateFlexibleRotor"],
    ".builders.controls": ["AddControlInput"],
    ".builders.rigid": ["CreateRigidRotor"],
    ".builders.simulate": ["SimulateTime"],
    ".builders.eigen": ["ExudynEigenvalues", "SetRotorSpeed"],
    ".laws.linear": ["LinearBearingLaw"],
    ".errors": ["ExurotorError", "InputError", "ModelFileError", "ConvergenceError", "NumericalError"],
})
