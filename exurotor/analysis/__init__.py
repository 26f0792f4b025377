"""Analyses on any linear rotor system (matrix path) and analytic references."""

from .._lazy import LazyExports

__getattr__, __dir__, __all__ = LazyExports(__name__, {
    ".modalanalysis": ["ModalAnalysis", "ModalResult", "ModalAssuranceCriterion"],
    ".campbell": ["Campbell", "CampbellResult"],
    ".criticalspeeds": ["CriticalSpeeds"],
    ".whirl": ["WhirlDirection", "TiltDofs"],
    ".response": ["UnbalanceResponse", "UnbalanceResult", "HarmonicResponse"],
    ".complexmodes": ["ComplexModes", "ModalSdof", "ModalResponseSum"],
    ".statespace": ["StateMatrix", "DampedEigenvalues"],
    ".identification": ["IdentifyDamping"],
})
