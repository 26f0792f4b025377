"""A model file's [[law]] entries, [motor] and [[gasBearing]] built in Exudyn by CreateRotorFromModel:
Exudyn's eigenvalues (its own linearisation of the law connectors at the initial state) against the
matrix path of the same rotor with the tangent coefficients written by hand."""

import numpy as np
import pytest

import exudyn as exu
import exurotor.builders  # noqa: F401 - binds mbs.CreateRotorFromModel
from exurotor.analysis.modalanalysis import ModalAnalysis
from exurotor.builders.eigen import ExudynEigenvalues, SetRotorSpeed
from exurotor.errors import InputError
from exurotor.machines.modellaws import LinearisedRotor
from exurotor.model.components import LinearBearing
from exurotor.model.modelio import LoadRotorModel
from exurotor.model.rotor import RotorModel
from exurotor.modelfiles import ModelFile

# Exudyn differentiates the connector user functions numerically (measured 4e-7 relative)
TOL = 1e-5


def _Write(tmp_path, text, name="m.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def _FileAndTangents():
    """models/example_rotor_laws.toml and the same rotor with the laws' tangents by hand: cubic
    support k = kx + 3 k3 x0^2 = 1e6 + 3e13 * 1e-8 = 1.3e6 N/m along x at x0 = 0.1 mm, ky = 1.2e6
    N/m, c = 100 N s/m; MRF c = c0 + s I = 50 + 200 * 0.5 = 150 N s/m."""
    model = LoadRotorModel(ModelFile("example_rotor_laws.toml"))
    ref = RotorModel(model.shaft, discs=model.discs, bearings=list(model.bearings) + [
        LinearBearing(node=0, kxx=1.3e6, kyy=1.2e6, cxx=100.0, cyy=100.0), LinearBearing(node=6, cxx=150.0, cyy=150.0)])
    return model, ref


def _ExudynModes(model, speeds, **kw):
    mbs = exu.SystemContainer().AddSystem()
    items = mbs.CreateRotorFromModel(model, speed=float(speeds[0]), **kw)
    mbs.Assemble()
    out = []
    for s in speeds:
        SetRotorSpeed(mbs, items, s)
        out.append(ExudynEigenvalues(mbs)[:8])
    return mbs, items, out


@pytest.mark.parametrize("drive", [None, "prescribed"])  # None: the file's DC motor drives a free spin
def test_file_laws_in_exudyn_equal_the_hand_written_tangents(drive):
    model, ref = _FileAndTangents()
    speeds = [0.0, 400.0]
    mbs, items, lams = _ExudynModes(model, speeds, drive=drive)
    kinds = [mbs.GetObject(obj)["objectType"] for _, obj in items.connectors]
    assert kinds == ["ConnectorCartesianSpringDamper"] * 2
    assert items.state["controls"] == ["rotor:law[1].current"] and mbs.variables["rotor:law[1].current"] == 0.5
    for s, lam in zip(speeds, lams):
        exact = ModalAnalysis(ref, s, method="dense").eigenvalues[:8]
        np.testing.assert_allclose(lam, exact, rtol=TOL)
        # and the matrix path of the file itself (machines.modellaws)
        np.testing.assert_allclose(lam, ModalAnalysis(LinearisedRotor(model), s, method="dense").eigenvalues[:8],
                                   rtol=TOL)


def test_without_the_operating_point_the_cubic_tangent_is_the_linear_one():
    # starting at the centre, the cubic support's tangent is k = stiffnessX (1e6, not 1.3e6 N/m):
    # the first mode moves far beyond the tolerance, so the test above sees the operating point
    model, ref = _FileAndTangents()
    _, _, (lam,) = _ExudynModes(model, [0.0], atOperatingPoint=False)
    exact = ModalAnalysis(ref, 0.0, method="dense").eigenvalues[:8]
    assert np.max(np.abs(lam - exact) / np.abs(exact)) > 100 * TOL


def test_gas_bearing_entry_in_exudyn_equals_the_matrix_path(tmp_path, monkeypatch):
    monkeypatch.setenv("EXUROTOR_CACHE_DIR", str(tmp_path / "cache"))
    (tmp_path / "gb.toml").write_text(GAS_BEARING_FILE)
    base = ModelFile("example_rotor.toml").read_text()
    model = LoadRotorModel(_Write(tmp_path, base + '\n[[gasBearing]]\nnode = 0\nfile = "gb.toml"\nstaticLoad = [0.0, -20.0]\n'
                                  'grid = [24, 8]\nfrequenciesHz = [0.0, 1000.0, 11]\n'))
    speed = 300.0
    mbs = exu.SystemContainer().AddSystem()
    mbs.CreateRotorFromModel(model, speed=speed)
    mbs.Assemble()
    lam = ExudynEigenvalues(mbs)
    exact = ModalAnalysis(LinearisedRotor(model, speedsRpm=[speed * 60 / (2 * np.pi)]), speed,
                          method="dense").eigenvalues
    assert lam.size == exact.size
    # the film's matrices are constant C++ matrices: only the eigen-solution's round-off differs
    # (the nearly real film states are the most sensitive)
    np.testing.assert_allclose(lam, exact, rtol=1e-3)
    modes = np.abs(exact.real) < 0.5 * np.abs(exact)
    np.testing.assert_allclose(lam[modes], exact[modes], rtol=TOL)


def test_bad_arguments_are_named():
    mbs = exu.SystemContainer().AddSystem()
    with pytest.raises(InputError, match="rotorModel = dict: must be a RotorModel"):
        mbs.CreateRotorFromModel({})


GAS_BEARING_FILE = """
[bearing]
radius = 0.025
length = 0.05
clearance = 25e-6
[gas]
viscosity = 1.8e-5
ambientPressure = 1.01325e5
supplyPressure = 5e5
[injectorDefaults]
axialPosition = 0.025
orificeDiameter = 2e-3
gap = 45e-6
feedLength = 5e-3
dischargeCoefficient = 0.8
[[injectors]]
angleDeg = 0.0
[[injectors]]
angleDeg = 90.0
[[injectors]]
angleDeg = 180.0
[[injectors]]
angleDeg = 270.0
"""


def test_create_flexible_rotor_warns_that_it_leaves_the_file_laws_out():
    model, _ = _FileAndTangents()
    mbs = exu.SystemContainer().AddSystem()
    with pytest.warns(UserWarning, match=r"\[\[law\]\] entries are not built .* mbs.CreateRotorFromModel"):
        mbs.CreateFlexibleRotor(model, speed=100.0)


def test_the_file_motor_spins_the_rotor_up_as_the_closed_form():
    # DC motor as the drive of a free spin: J w' = (c_m / R)(U - c_e w), so w(t) = w_nl - (w_nl - w0) e^(-t/tau),
    # w_nl = U / c_e = 100 rad/s, tau = J R / (c_m c_e); the laws act laterally and do not load the spin
    from exurotor.builders.simulate import SimulateTime
    model, _ = _FileAndTangents()
    mbs = exu.SystemContainer().AddSystem()
    items = mbs.CreateRotorFromModel(model, speed=50.0)
    mbs.Assemble()
    SimulateTime(mbs, 0.5, stepSize=1e-3, solver="GeneralizedAlpha", progress=False)
    t, _, w = items.Spin()
    tau = items.state["spinInertia"] * 1.0 / (0.5 * 0.5)
    ref = 100.0 - 50.0 * np.exp(-t / tau)
    # implicit integration error at 1 ms against tau = 1.35 s (measured 6e-8)
    np.testing.assert_allclose(w, ref, rtol=1e-6)
