"""Sparse paths of the matrix analyses against the dense LAPACK references, where both run.

Model: the 17-element benchmark rotor (models/fe17_benchmark.toml: 1 m, 40 mm steel shaft, 8 kg
disc, anisotropic bearings, the second cross-coupled) with every element split into four: 68
elements, 276 coordinates, above both automatic crossovers (sparse undamped basis above 256
coordinates, sparse damped modes above 96), and small enough for the dense state space.
The sparse solvers iterate to machine precision, so the tolerances (1e-8) only leave room for the
round-off of either path (cond(K) ~ 1e9 here); the reduced Campbell is held to its own tolerance.
"""

import numpy as np

from ..base import ValidationCase

__all__ = ["TITLE", "ValidationCases"]

TITLE = "Sparse eigen-solutions and solves against the dense references (68-element rotor)"

_SPLIT = 4
_SPEED = 2000.0     # rad/s


def _Model(split=_SPLIT):
    """The benchmark rotor with every shaft element split into ``split`` equal parts."""
    from ...io import ReadTomlFile
    from ...model.modelio import RotorModelFromDict
    from ...modelfiles import ModelFile
    data = ReadTomlFile(ModelFile("fe17_benchmark.toml"))
    for tab in data["shaft"]:
        tab["length"] /= split
        tab["count"] = tab.get("count", 1) * split
    for kind in ("disc", "bearing", "unbalance", "pointMass"):
        for tab in data.get(kind, []):
            tab["node"] *= split
    data["name"] = f"{data.get('name', 'rotor')}, elements split into {split}"
    return RotorModelFromDict(data, source=f"fe17_benchmark.toml split into {split}")


def ValidationCases(quick=False):
    """Rows: sparse Lanczos, Arnoldi, reduced Campbell, critical speed and unbalance vs dense."""
    import scipy.linalg as sla

    from ...analysis.campbell import Campbell
    from ...analysis.criticalspeeds import CriticalSpeeds
    from ...analysis.modalanalysis import ModalAnalysis
    from ...analysis.response import UnbalanceResponse
    from ...analysis.sparseeigen import UndampedModes
    rotor = _Model()
    m = rotor.Matrices(0.0)
    d = m.Dense()
    note = f"{rotor.ndof} coordinates; second method: dense LAPACK on the same matrices"
    rows = []

    w2, _ = UndampedModes(m.M, m.K, 12)
    ref = sla.eigh(0.5 * (d.K + d.K.T), d.M, eigvals_only=True)[:12]
    rows.append(ValidationCase("12th undamped frequency, sparse Lanczos vs dense eigh",
                               float(np.sqrt(w2[11])), float(np.sqrt(ref[11])), 1e-8,
                               "second method", "rad/s", note))

    sp = ModalAnalysis(rotor, _SPEED, nModes=12, method="sparse")
    de = ModalAnalysis(rotor, _SPEED, nModes=12, method="dense")
    rows.append(ValidationCase(f"12th damped frequency at {_SPEED:g} rad/s, sparse Arnoldi vs dense",
                               float(sp.dampedFrequencies[11]), float(de.dampedFrequencies[11]), 1e-8,
                               "second method", "rad/s", note))
    j = int(np.argmin(de.dampingRatios))
    rows.append(ValidationCase(f"smallest damping ratio at {_SPEED:g} rad/s, sparse vs dense",
                               float(sp.dampingRatios[j]), float(de.dampingRatios[j]), 1e-6,
                               "second method", "-", note + f"; mode {j + 1} ({de.whirl[j]} whirl)"))

    speeds = np.array([0.0, 3000.0])
    red = Campbell(rotor, speeds, nModes=12, tolerance=1e-8, track=False)
    ref = Campbell(rotor, speeds, nModes=12, method="dense", track=False)
    a = np.sort(red.naturalFrequencies[-1])[11]
    b = np.sort(ref.naturalFrequencies[-1])[11]
    rows.append(ValidationCase("Campbell, 12th natural frequency at 3000 rad/s: reduced (sparse basis) "
                               "vs dense state space", float(a), float(b), 1e-6, "second method",
                               "rad/s", note + "; reduced tolerance 1e-8"))

    crit = CriticalSpeeds(Campbell(rotor, np.linspace(0.0, 2000.0, 9), nModes=4), system=rotor,
                          refine=True)
    lowest = crit[0]
    de = ModalAnalysis(rotor, lowest.speed, nModes=4, method="dense")
    k = int(np.argmin(np.abs(de.dampedFrequencies - lowest.speed)))
    rows.append(ValidationCase("first critical speed (1X), refined on the sparse path: damped "
                               "frequency of the dense modes at that speed", lowest.speed,
                               float(de.dampedFrequencies[k]), 1e-8, "second method", "rad/s",
                               note + "; at a critical speed the damped frequency equals the speed"))

    us = np.linspace(200.0, 400.0, 5 if quick else 11)      # around the first critical speed
    node = rotor.discs[0].node
    fast = UnbalanceResponse(rotor, us, nodes=[node])
    dense = UnbalanceResponse(rotor, us, nodes=[node], method="dense")
    rows.append(ValidationCase("peak disc unbalance amplitude near the first critical speed, banded "
                               "LU vs dense LU",
                               float(fast.AmplitudeX(node).max()), float(dense.AmplitudeX(node).max()),
                               1e-9, "second method", "m", note))
    return rows
