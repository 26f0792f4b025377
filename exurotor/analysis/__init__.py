"""Analyses on any linear rotor system (matrix path) and analytic references."""

from .._lazy import LazyExports

__getattr__, __dir__, __all__ = LazyExports(__name__, {
    ".modal": ["ModalAnalysis", "ModalResult", "Campbell", "CampbellResult", "CriticalSpeeds"],
    ".response": ["UnbalanceResponse", "UnbalanceResult", "HarmonicResponse"],
    ".complexmodes": ["ComplexModes", "ModalSdof", "ModalResponseSum"],
    ".statespace": ["StateMatrix", "DampedEigenvalues"],
    ".identification": ["IdentifyDamping"],
})
