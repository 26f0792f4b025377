"""Nonlinear laws, motor and gas-bearing references in a model file: read, written back, and the
linearised rotor equal to the same rotor with the tangent coefficients written by hand."""

from pathlib import Path

import numpy as np
import pytest

from exurotor.analysis.campbell import Campbell
from exurotor.cli import main
from exurotor.errors import InputError, ModelFileError
from exurotor.machines.modellaws import BuildMotor, LinearisedRotor
from exurotor.model.modelio import LoadRotorModel, RotorModelFromDict, SaveRotorModel

BASE = """
name = "rotor with laws"
[materials.steel]
density = 7810.0
youngsModulus = 211e9
shearModulus = 81.2e9
[[shaft]]
length = 0.25
outerDiameter = 0.05
material = "steel"
count = 6
[[disc]]
node = 2
mass = 32.59
polarInertia = 0.3296
diametralInertia = 0.1781
"""

LAWS = """
[[law]]
node = 0
kind = "cubicSupport"
stiffnessX = 1e6
stiffnessY = 1.2e6
cubicStiffness = 1e13
damping = 100.0
x0 = 1e-4
[[law]]
node = 6
kind = "mrf"
maxCurrent = 2.0
coefficientSlope = 200.0
zeroCurrentCoefficient = 50.0
current = 0.5
[[bearing]]
node = 6
kxx = 1e6
kyy = 1.2e6
[motor]
kind = "dc"
torqueConstant = 0.5
backEmfConstant = 0.5
resistance = 1.0
voltage = 50.0
"""

# the same tangents by hand: cubic (per axis) k = kx + 3 k3 x0^2 along x at x0 = 0.1 mm, ky along y;
# MRF c = c0 + s I = 50 + 200 * 0.5 N s/m in both directions
BY_HAND = """
[[bearing]]
node = 0
kxx = 1.3e6
kyy = 1.2e6
cxx = 100.0
cyy = 100.0
[[bearing]]
node = 6
kxx = 1e6
kyy = 1.2e6
[[bearing]]
node = 6
cxx = 150.0
cyy = 150.0
"""


def _Write(tmp_path, text, name="m.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_linearised_laws_equal_the_hand_written_tangents(tmp_path):
    model = LoadRotorModel(_Write(tmp_path, BASE + LAWS))
    assert [e["kind"] for e in model.laws] == ["cubicSupport", "mrf"] and model.motor["kind"] == "dc"
    ref = LoadRotorModel(_Write(tmp_path, BASE + BY_HAND, "ref.toml"))
    speeds = np.linspace(0.0, 400.0, 5)
    a = Campbell(LinearisedRotor(model), speeds, nModes=6, method="dense")
    b = Campbell(ref, speeds, nModes=6, method="dense")
    # same matrices summed in another order: round-off only
    np.testing.assert_allclose(a.eigenvalues, b.eigenvalues, rtol=1e-10)
    assert BuildMotor(model.motor).NoLoadSpeed() == pytest.approx(100.0)  # U / c_e


def test_laws_motor_and_gas_bearing_reference_are_written_back(tmp_path):
    (tmp_path / "gb.toml").write_text("# a bearing file\n")
    text = BASE + LAWS + '[[gasBearing]]\nnode = 3\nfile = "gb.toml"\n'
    model = LoadRotorModel(_Write(tmp_path, text))
    again = LoadRotorModel(SaveRotorModel(model, tmp_path / "saved.toml"))
    assert [(e["kind"], e["parameters"], e["operatingPoint"]) for e in again.laws] == \
        [(e["kind"], e["parameters"], e["operatingPoint"]) for e in model.laws]
    assert again.motor == model.motor and again.gasBearings == model.gasBearings
    with pytest.raises(InputError, match="need the speeds of the analysis for their Reynolds coefficients"):
        LinearisedRotor(model)


@pytest.mark.parametrize("change, key, text", [
    (('kind = "mrf"', 'kind = "magnetic"'), "law[1].kind", "must be one of ['cubicSupport', 'mrf', 'sfd']"),
    (("maxCurrent = 2.0", "maxCurrent = -2.0"), "law[1]", "maxCurrent = -2.0: must be > 0"),
    (("stiffnessX = 1e6", "stiffnes = 1e6"), "law[0].stiffnes", "unknown key"),
    (("x0 = 1e-4", "current = 1.0"), "law[0].current", "unknown key"),
    (("resistance = 1.0", "resistance = 0.0"), "motor", "resistance = 0.0: must be > 0"),
    (("node = 6\nkind", "node = 60\nkind"), "law[1].node", "allowed range [0, 6]"),
])
def test_bad_law_entries_name_the_key(tmp_path, change, key, text):
    p = _Write(tmp_path, BASE + LAWS.replace(*change))
    with pytest.raises(ModelFileError) as e:
        m = LoadRotorModel(p)
        LinearisedRotor(m, source=str(p))
        BuildMotor(m.motor, source=str(p))
    assert e.value.key == key and text in str(e.value)


def test_missing_gas_bearing_file_is_named(tmp_path):
    with pytest.raises(ModelFileError, match="gasBearing\\[0\\].file = 'nope.toml': no such bearing file"):
        LoadRotorModel(_Write(tmp_path, BASE + '[[gasBearing]]\nnode = 3\nfile = "nope.toml"\n'))


def test_cli_runs_a_file_with_laws(tmp_path, capsys):
    assert main(["campbell", str(_Write(tmp_path, BASE + LAWS)), "--rpm", "0", "3000", "2", "--modes", "2"]) == 0
    err = capsys.readouterr().err
    assert "law[0] (cubicSupport, node 0) linearised at its operating point (x0 = 0.0001)" in err


hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings, strategies as st  # noqa: E402


def _LawData():
    import tomllib
    return tomllib.loads(BASE + LAWS)


_SCALARS = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10 ** 6, 10 ** 6),
                     st.booleans(), st.text(max_size=6), st.sampled_from(["perAxis", "radial", "pi", "2pi"]))
_FIELDS = [("law", 0, k) for k in ("stiffnessX", "stiffnessY", "cubicStiffness", "damping", "form", "x0", "kind",
                                   "node", "current")] + \
          [("law", 1, k) for k in ("maxCurrent", "coefficientSlope", "saturationCurrent", "current", "kind")] + \
          [("motor", k) for k in ("torqueConstant", "voltage", "kind", "lossTorque")]


@settings(max_examples=60, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(st.sampled_from(_FIELDS), _SCALARS), min_size=1, max_size=3))
def test_any_law_value_gives_a_rotor_or_a_model_file_error(changes):
    import warnings
    data = _LawData()
    for path, value in changes:
        d = data
        for k in path[:-1]:
            d = d[k]
        d[path[-1]] = value
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            model = RotorModelFromDict(data, source="m.toml")
            rotor = LinearisedRotor(model, source="m.toml")
            BuildMotor(model.motor, source="m.toml")
    except ModelFileError as e:
        assert str(e).startswith("m.toml") and "\n" not in str(e)
        return
    S = rotor.Matrices(0.0).Dense()
    assert np.all(np.isfinite(S.K)) and np.all(np.isfinite(S.C))


_GAS_VALUES = st.one_of(_SCALARS, st.lists(_SCALARS, max_size=4))
_GAS_KEYS = st.sampled_from(["staticLoad", "grid", "frequenciesHz", "nPoles", "model", "node"])


@settings(max_examples=60, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(_GAS_KEYS, _GAS_VALUES), min_size=1, max_size=3))
def test_any_gas_bearing_option_gives_a_record_or_a_model_file_error(changes):
    import tempfile
    import tomllib
    import warnings
    with tempfile.TemporaryDirectory() as tmp:
        (Path(tmp) / "gb.toml").write_text("# a bearing file\n")
        data = tomllib.loads(BASE)
        entry = {"node": 3, "file": str(Path(tmp) / "gb.toml")}
        entry.update(dict(changes))
        data["gasBearing"] = [entry]
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                model = RotorModelFromDict(data, source="m.toml")
        except ModelFileError as e:
            assert str(e).startswith("m.toml") and "\n" not in str(e)
            return
    rec = model.gasBearings[0]
    if "grid" in rec:
        assert all(8 <= v <= 2000 for v in rec["grid"])
    if "frequenciesHz" in rec:
        f0, f1, n = rec["frequenciesHz"]
        assert 0 <= f0 < f1 and 2 <= n <= 1000
    if "staticLoad" in rec:
        assert all(np.isfinite(rec["staticLoad"]))
