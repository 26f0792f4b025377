"""The record of the exurotor rotors of an mbs: which coordinates are not lateral.

Builders register the spin, axial and drive coordinates they create, so that
:func:`~exurotor.builders.eigen.ExudynEigenvalues` can drop the eigenvalues that live there.
"""

__all__ = ["ROTORS_KEY", "RegisterRotor", "NonLateralIndices", "UniqueRotorName"]

#: key in ``mbs.variables`` of the list of registered rotors
ROTORS_KEY = "exurotor.rotors"


def RegisterRotor(mbs, items, nonLateral):
    """Record ``items`` with its non-lateral coordinates ``[(nodeIndex, localCoordinate), ...]``."""
    reg = mbs.variables.setdefault(ROTORS_KEY, [])
    reg.append({"items": items, "nonLateral": [(node, int(local)) for node, local in nonLateral]})


def NonLateralIndices(mbs, skipCoupled=False):
    """Global ODE2 indices of all registered non-lateral coordinates (the mbs must be assembled).

    Args:
        skipCoupled: leave out the spin coordinate of a rotor whose spin other items load or
            couple (its torsional modes are physical modes of the system).
    """
    idx = []
    for entry in mbs.variables.get(ROTORS_KEY, []):
        spin = None
        if skipCoupled:
            from .drive import SpinCouplings
            if SpinCouplings(mbs, entry["items"]):
                items = entry["items"]
                spin = (int(items.node), 5) if hasattr(items, "body") else (int(items.spinNode), 0)
        for node, local in entry["nonLateral"]:
            if spin is not None and (int(node), int(local)) == spin:
                continue
            idx.append(int(mbs.GetNodeODE2Index(node)) + int(local))
    return idx


def UniqueRotorName(mbs, name, where):
    """``name`` checked (a non-empty str), or for None the first of 'rotor', 'rotor1', 'rotor2', ...
    that no object or node of ``mbs`` uses yet (so that two rotors in one system do not clash)."""
    if name is not None:
        if not isinstance(name, str) or not name:
            from ..errors import InputError
            raise InputError(f"{where}: name = {name!r}: must be a non-empty str (or None)")
        return name
    sd = mbs.systemData
    used = {str(mbs.GetObject(k).get("name", "")) for k in range(sd.NumberOfObjects())}
    used |= {str(mbs.GetNode(k).get("name", "")) for k in range(sd.NumberOfNodes())}
    k = 0
    while True:
        cand = "rotor" if k == 0 else f"rotor{k}"
        if cand not in used and f"Node:{cand}" not in used:
            return cand
        k += 1
