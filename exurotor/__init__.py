"""exurotor: rotordynamics for the Exudyn multibody library.

Physics (``model``, ``laws``, ``reynolds``) is pure numpy/scipy; ``builders`` wires it into Exudyn
items; ``analysis`` and ``control`` work on either. See docs/architecture.md.
"""

__version__ = "0.1.0"
