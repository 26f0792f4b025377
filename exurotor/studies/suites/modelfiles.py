"""Validation of the model-file entries for nonlinear laws, the motor and gas bearings, each built
by a second path:

* ``models/example_rotor_laws.toml`` (cubic support, MRF damper, DC motor) built in Exudyn by
  :func:`~exurotor.builders.fromfile.CreateRotorFromModel`: Exudyn's eigenvalues (its numerical
  linearisation of the law connectors at the operating point) against the matrix path of the same
  rotor with the tangent coefficients written out by hand (k = k1 + 3 k3 x0^2, c = c0 + s I), and
  the motor's spin-up in time against its closed form;
* the gas-bearing rig written as a plain rotor file with a ``[[gasBearing]]`` entry (Reynolds
  coefficients solved per speed, as ``exurotor campbell`` does) against the rig study's loader
  :func:`~exurotor.machines.gasbearingrig.LoadGasBearingRig` on the same rig.
"""

import tempfile
from pathlib import Path

import numpy as np

from ..base import ValidationCase

TITLE = "Model-file laws, motor and gas bearings (Exudyn and per-speed Reynolds vs the matrix path)"

__all__ = ["TITLE", "ValidationCases", "HandWrittenTangents", "WriteRigAsRotorFile"]

#: Exudyn differentiates the connector user functions numerically (measured 4e-7 relative)
EXUDYN_TOLERANCE = 1e-5
#: coarse Reynolds grid (nTheta, nZ) of the gas-bearing rows: both paths use it
RIG_GRID = (36, 12)


def HandWrittenTangents(model):
    """The rotor of ``models/example_rotor_laws.toml`` with its laws' tangents written by hand."""
    from ...model.components import LinearBearing
    from ...model.rotor import RotorModel
    cubic, mrf = model.laws
    p, x0 = cubic["parameters"], cubic["operatingPoint"]["x0"]
    k = LinearBearing(node=cubic["node"], kxx=p["stiffnessX"] + 3.0 * p["cubicStiffness"] * x0 ** 2,
                      kyy=p["stiffnessY"], cxx=p["damping"], cyy=p["damping"])
    q = mrf["parameters"]
    c = q["zeroCurrentCoefficient"] + q["coefficientSlope"] * mrf["operatingPoint"]["current"]
    return RotorModel(model.shaft, discs=model.discs, bearings=list(model.bearings) + [
        k, LinearBearing(node=mrf["node"], cxx=c, cyy=c)], unbalances=model.unbalances, materials=model.materials)


def _LawCases():
    from ...analysis.modalanalysis import ModalAnalysis
    from ...builders.eigen import ExudynEigenvalues
    from ...builders.fromfile import CreateRotorFromModel
    from ...builders.system import NewSystem
    from ...model.modelio import LoadRotorModel
    from ...modelfiles import ModelFile
    model = LoadRotorModel(ModelFile("example_rotor_laws.toml"))
    speed = 400.0  # rad/s, the initial spin speed of the motor-driven rotor
    SC, mbs = NewSystem()
    CreateRotorFromModel(mbs, model, speed=speed)  # drive: the file's DC motor
    mbs.Assemble()
    lam = ExudynEigenvalues(mbs)[:8]
    ref = ModalAnalysis(HandWrittenTangents(model), speed, method="dense")
    exact = ref.eigenvalues[:8]
    note = "Exudyn's numerical Jacobian of the law connectors (measured 4e-7)"
    return [
        ValidationCase("file laws in Exudyn: mode 1 damped frequency, 400 rad/s", float(lam[0].imag),
                       float(exact[0].imag), EXUDYN_TOLERANCE, "second method", "rad/s", note),
        ValidationCase("file laws in Exudyn: mode 1 damping ratio (cubic tangent, MRF current)",
                       float(-lam[0].real / abs(lam[0])), float(ref.dampingRatios[0]), EXUDYN_TOLERANCE,
                       "second method", "-", note),
        ValidationCase("file laws in Exudyn: largest eigenvalue error of the 8 lowest modes",
                       float(np.max(np.abs(lam - exact) / np.abs(exact))), 0.0, EXUDYN_TOLERANCE,
                       "second method", "-", note),
    ]


def _MotorCase():
    """The file's DC motor as the drive: spin-up from 50 rad/s against the closed form."""
    import math
    from ...builders.fromfile import CreateRotorFromModel
    from ...builders.simulate import SimulateTime
    from ...builders.system import NewSystem
    from ...model.modelio import LoadRotorModel
    from ...modelfiles import ModelFile
    model = LoadRotorModel(ModelFile("example_rotor_laws.toml"))
    p = model.motor["parameters"]
    w0, tEnd = 50.0, 1.0
    SC, mbs = NewSystem()
    items = CreateRotorFromModel(mbs, model, speed=w0)
    mbs.Assemble()
    SimulateTime(mbs, tEnd, stepSize=1e-3, solver="GeneralizedAlpha", progress=False)
    w = float(items.Spin()[2][-1])
    # J w' = (c_m / R)(U - c_e w): w(t) = w_nl - (w_nl - w0) exp(-t / tau), tau = J R / (c_m c_e)
    wNl = p["voltage"] / p["backEmfConstant"]
    tau = items.state["spinInertia"] * p["resistance"] / (p["torqueConstant"] * p["backEmfConstant"])
    ref = wNl - (wNl - w0) * math.exp(-tEnd / tau)
    return [ValidationCase("file motor as the drive: spin speed 1 s after 50 rad/s", w, ref, 1e-6, "closed form",
                           "rad/s", "implicit integration at 1 ms against tau = 1.35 s (measured 6e-8)")]


def WriteRigAsRotorFile(folder, staticLoad, grid=RIG_GRID):
    """The gas-bearing rig (``models/gas_bearing_rig.toml``) as a plain rotor file with a
    ``[[gasBearing]]`` entry (and its bearing file with the rig's overrides) in ``folder``; returns its path.

    Args:
        folder: where the two files go.
        staticLoad: the gas bearing's static load (N), the rig loader's ``staticLoad``.
        grid: Reynolds grid (nTheta, nZ).
    """
    import tomllib

    import tomli_w

    from ...modelfiles import ModelFile
    folder = Path(folder)
    raw = tomllib.loads(ModelFile("gas_bearing_rig.toml").read_text())
    rig = raw.pop("gasBearingRig")
    raw.pop("provenance", None)
    bearing = tomllib.loads(ModelFile(rig["gasBearingFile"]).read_text())
    bearing["bearing"]["clearance"] = rig["clearance"]
    bearing["injectorDefaults"]["feedLength"] = rig["feedLength"]
    (folder / "rig_bearing.toml").write_text(tomli_w.dumps(bearing))
    raw["gasBearing"] = [{"node": rig["gasBearingNode"], "file": "rig_bearing.toml",
                          "staticLoad": [float(v) for v in staticLoad], "grid": list(grid),
                          "frequenciesHz": list(rig["frequenciesHz"]), "nPoles": rig["nPoles"]}]
    path = folder / "rig_rotor.toml"
    path.write_text(tomli_w.dumps(raw))
    return path


def _GasBearingCases():
    from ...analysis.modalanalysis import ModalAnalysis
    from ...machines.gasbearingrig import LoadGasBearingRig
    from ...machines.modellaws import LinearisedRotor
    from ...model.modelio import LoadRotorModel
    from ...reynolds.grid import Grid
    from ...units import RPM
    rpm = [0.0, 2000.0]
    with tempfile.TemporaryDirectory() as tmp:
        rig = LoadGasBearingRig(speedsRpm=rpm, grid=Grid(*RIG_GRID, 0.0), cacheDir=tmp)
        path = WriteRigAsRotorFile(tmp, rig.staticLoad)
        rotor = LinearisedRotor(LoadRotorModel(path), speedsRpm=rpm, cacheDir=tmp)
    a = ModalAnalysis(rotor, rpm[1] * RPM, nModes=4, method="dense")
    b = ModalAnalysis(rig.rotor, rpm[1] * RPM, nModes=4, method="dense")
    note = "same Reynolds solutions per speed and the same rational fit: round-off only"
    return [
        ValidationCase("[[gasBearing]] rotor file vs the rig loader: mode 1 damped frequency, 2000 rpm",
                       float(a.dampedFrequenciesHz[0]), float(b.dampedFrequenciesHz[0]), 1e-8, "second method",
                       "Hz", note),
        ValidationCase("[[gasBearing]] rotor file vs the rig loader: mode 1 damping ratio, 2000 rpm",
                       float(a.dampingRatios[0]), float(b.dampingRatios[0]), 1e-8, "second method", "-", note),
    ]


def ValidationCases(quick=False):
    """The rows of this suite (the same in quick mode: they take about 2 s)."""
    return _LawCases() + _MotorCase() + _GasBearingCases()
