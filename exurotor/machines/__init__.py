"""Machine descriptions of the studied rotors: model-file loaders that combine the model layer's
components with force laws and the Reynolds solver (blower with MRF damper, hinged centrifuge with
cubic support and DC motor, frequency-dependent gas-bearing element, gas-bearing test rig). This layer sits above
``model``, ``laws`` and ``reynolds`` and below ``builders``."""

from .._lazy import LazyExports

__getattr__, __dir__, __all__ = LazyExports(__name__, {
    ".blower": ["BlowerModel", "LoadBlowerModel", "BlowerRotor"],
    ".centrifuge": ["CentrifugeModel", "LoadCentrifugeModel", "ScaledCentrifugeModel"],
    ".gasbearingelement": ["FrequencyDependentBearing"],
    ".gasbearingrig": ["GasBearingRig", "LoadGasBearingRig"],
})
