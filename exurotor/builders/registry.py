"""The record of the exurotor rotors of an mbs: which coordinates are not lateral.

Builders register the spin, axial and drive coordinates they create, so that
:func:`~exurotor.builders.eigen.ExudynEigenvalues` can drop the eigenvalues that live there.
"""

__all__ = ["ROTORS_KEY", "RegisterRotor", "NonLateralIndices"]

#: key in ``mbs.variables`` of the list of registered rotors
ROTORS_KEY = "exurotor.rotors"


def RegisterRotor(mbs, items, nonLateral):
    """Record ``items`` with its non-lateral coordinates ``[(nodeIndex, localCoordinate), ...]``."""
    reg = mbs.variables.setdefault(ROTORS_KEY, [])
    reg.append({"items": items, "nonLateral": [(node, int(local)) for node, local in nonLateral]})


def NonLateralIndices(mbs):
    """Global ODE2 indices of all registered non-lateral coordinates (the mbs must be assembled)."""
    idx = []
    for entry in mbs.variables.get(ROTORS_KEY, []):
        for node, local in entry["nonLateral"]:
            idx.append(int(mbs.GetNodeODE2Index(node)) + int(local))
    return idx
