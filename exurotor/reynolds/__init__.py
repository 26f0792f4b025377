"""Compressible Reynolds solver with injection for hybrid gas journal bearings (numpy/scipy only):
static pressure (Newton), film forces and equilibrium, Lund perturbation coefficients K(w), D(w),
active-force coefficients, coefficient tables with an on-disk cache, rational fits, the transient film
(docs/transient_film.md).
See docs/gas_bearing.md."""

from .._lazy import LazyExports

__getattr__, __dir__, __all__ = LazyExports(__name__, {
    ".geometry": ["Gas", "Injector", "GasBearing", "AnnularFlowFactor"],
    ".grid": ["Grid"],
    ".modelfile": ["LoadGasBearing"],
    ".static": ["StaticSolution", "SolveStatic", "EquilibriumPosition", "EquilibriumResult", "StaticStiffness"],
    ".perturbation": ["DynamicCoefficients", "DynamicCoefficientsResult", "ActiveForceCoefficients"],
    ".tables": ["CoefficientTable", "CacheDirectory", "RichardsonTable"],
    ".rationalfit": ["RationalFit"],
    ".transient": ["TransientFilm", "CoarseGrid"],
    ".transientimpedance": ["HarmonicImpedance"],
    ".closedform": ["SmallEccentricityForce", "SmallEccentricityLoad", "ConcentricImpedance", "OcvirkLoad",
                    "OcvirkCoefficients", "SommerfeldLoad", "HighBearingNumberLoad"],
})
