"""Rotor model files: loading against models built in Python, round trip, and every kind of error."""

import math
from pathlib import Path

import numpy as np
import pytest

from exurotor.errors import ModelFileError
from exurotor.model.components import Disc, LinearBearing, Unbalance
from exurotor.model.material import STEEL
from exurotor.model.modelio import LoadRotorModel, RotorModelFromDict, RotorModelToDict, SaveRotorModel
from exurotor.model.rotor import RotorModel
from exurotor.model.shaft import ShaftElement

MODELS = Path(__file__).resolve().parents[2] / "models"

BASE = """
[materials.steel]
density = 7810.0
youngsModulus = 211e9
shearModulus = 81.2e9
[[shaft]]
length = 0.25
outerDiameter = 0.05
innerDiameter = 0.0
material = "steel"
count = 2
[[shaft]]
length = 0.25
outerDiameter = 0.06
material = "steel"
[[shaft]]
length = 0.25
outerDiameter = 0.05
material = "steel"
count = 3
[[disc]]
node = 2
mass = 32.59
polarInertia = 0.3296
diametralInertia = 0.1781
[[bearing]]
node = 0
kxx = 1e6
kyy = 1e6
[[bearing]]
node = 6
kxx = 1e6
kyy = 1e6
[[unbalance]]
node = 2
magnitude = 1e-4
phase = 0.0
"""


def _Dense(model, speed=0.0):
    return model.Matrices(speed).Dense()


def _Same(a, b, speed=0.0):
    A, B = _Dense(a, speed), _Dense(b, speed)
    return all(np.array_equal(getattr(A, k), getattr(B, k)) for k in "MKCG")


def _Write(tmp_path, text, name="m.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def _Error(tmp_path, text):
    p = _Write(tmp_path, text)
    with pytest.raises(ModelFileError) as info:
        LoadRotorModel(p)
    assert str(p) in str(info.value)                    # every message names the file
    return info.value


# ---------------------------------------------------------------------------- loading
def test_example_rotor_equals_model_built_in_python():
    m = LoadRotorModel(MODELS / "example_rotor.toml")
    ref = RotorModel([ShaftElement(0.25, 0.05, STEEL) for _ in range(6)],
                     discs=[Disc(2, 32.59, 0.3296, 0.1781)],
                     bearings=[LinearBearing(n, kxx=1e6, kyy=1.2e6, cxx=100.0, cyy=100.0) for n in (0, 6)],
                     unbalances=[Unbalance(2, 1e-4, 0.0)])
    assert _Same(m, ref)                               # identical numbers: exact equality
    np.testing.assert_array_equal(m.UnbalanceForce(100.0), ref.UnbalanceForce(100.0))


def test_fe17_benchmark_model():
    m = LoadRotorModel(MODELS / "fe17_benchmark.toml")
    assert (m.ndof, m.nElements) == (72, 17)
    assert m.nodePositions[-1] == pytest.approx(1.0, abs=1e-15)   # 17 * (1/17) to rounding
    K = _Dense(m).K
    Kshaft = m.ConstantMatrices().Dense().K
    b = (K - Kshaft)[68:70, 68:70]                      # bearing at node 17 (x, y of node 17)
    np.testing.assert_array_equal(b, [[1e6, 1e5], [-1e5, 1.5e6]])
    assert m.discs[0].node == 6 and m.unbalances[0].magnitude == 2e-4


def test_disc_from_geometry_hand_formulas(tmp_path):
    text = BASE.replace("mass = 32.59\npolarInertia = 0.3296\ndiametralInertia = 0.1781",
                        'outerDiameter = 0.3\ninnerDiameter = 0.05\nwidth = 0.04\nmaterial = "steel"')
    d = LoadRotorModel(_Write(tmp_path, text)).discs[0]
    # m = rho pi w (Do^2 - Di^2)/4 = 7810 pi 0.04 0.0875 / 4 = 21.468859...; Jp = m (Do^2+Di^2)/8; Jd = Jp/2 + m w^2/12
    m = 7810.0 * math.pi * 0.04 * 0.0875 / 4
    assert m == pytest.approx(21.468859, rel=1e-7)     # digits computed by hand
    assert d.mass == pytest.approx(m, rel=1e-14)
    assert d.polarInertia == pytest.approx(m * 0.0925 / 8, rel=1e-14)
    assert d.diametralInertia == pytest.approx(m * 0.0925 / 16 + m * 0.0016 / 12, rel=1e-14)


def test_flags_and_tabulated_bearing(tmp_path):
    text = ("shearDeformation = false\n" + BASE.replace("kxx = 1e6\nkyy = 1e6\n[[unbalance]]",
            "speeds = [0.0, 500.0, 1000.0]\nkxx = [1e6, 2e6, 3e6]\nkyy = 1e6\ncxx = [10.0, 20.0, 30.0]\n[[unbalance]]")
            .replace("count = 3", "count = 3\nshearDeformation = true"))
    m = LoadRotorModel(_Write(tmp_path, text))
    assert [e.shearDeformation for e in m.shaft] == [False, False, False, True, True, True]
    assert m.isSpeedDependent
    Kb, Cb = m.BearingMatrices(500.0)
    assert Kb[24, 24] == 2e6 and Cb[24, 24] == 20.0     # table points are reproduced exactly


# ---------------------------------------------------------------------------- round trip
def test_round_trip_reproduces_identical_matrices(tmp_path):
    text = ('name = "rt"\naxialOffset = 0.1\n[[provenance]]\nquantity = "k"\nvalue = 1.0\nunit = "N/m"\nsource = "defined"\n' + BASE
            .replace("count = 2", "count = 2\nshearCoefficient = 0.9\nrotaryInertia = false")
            .replace("outerDiameter = 0.06", "outerDiameter = 0.06\ninnerDiameter = 0.02")
            .replace("kxx = 1e6\nkyy = 1e6\n[[unbalance]]",
                     "speeds = [0.0, 500.0, 1000.0]\nkxx = [1e6, 2e6, 3e6]\nkyx = -1e5\ncyy = 40.0\n[[unbalance]]")
            + '[[pointMass]]\nnode = 4\nmass = 2.5\n'
            + '[[disc]]\nnode = 5\nouterDiameter = 0.2\nwidth = 0.03\nmaterial = "steel"\n'
            + '[materials.alu]\ndensity = 2700.0\nyoungsModulus = 70e9\npoissonRatio = 0.33\n')
    custom = _Write(tmp_path, text)
    # repeated elements are written back as count: 2 x (kappa 0.9, no rotary inertia), 1 hollow, 3 plain
    assert [t.get("count", 1) for t in RotorModelToDict(LoadRotorModel(custom))["shaft"]] == [2, 1, 3]
    for src in (custom, MODELS / "example_rotor.toml", MODELS / "fe17_benchmark.toml"):
        a = LoadRotorModel(src)
        out = SaveRotorModel(a, tmp_path / "out" / "saved.toml")
        b = LoadRotorModel(out)
        for speed in (0.0, 321.0, 1000.0):
            assert _Same(a, b, speed)
        np.testing.assert_array_equal(a.UnbalanceForce(300.0), b.UnbalanceForce(300.0))
        assert RotorModelToDict(b) == RotorModelToDict(a)
        assert (a.name, a.axialOffset, a.provenance, sorted(a.materials)) == \
               (b.name, b.axialOffset, b.provenance, sorted(b.materials))


def test_from_dict_uses_source_in_messages():
    with pytest.raises(ModelFileError, match=r"^<my data>: shaft: missing"):
        RotorModelFromDict({"materials": {}}, source="<my data>")


# ---------------------------------------------------------------------------- errors, one kind each
def test_error_missing_file(tmp_path):
    with pytest.raises(ModelFileError, match="file not found") as info:
        LoadRotorModel(tmp_path / "nope.toml")
    assert info.value.key == "" and "nope.toml" in str(info.value)


def test_error_toml_syntax(tmp_path):
    e = _Error(tmp_path, BASE.replace("count = 2", "count = = 2"))
    assert e.key == "" and "TOML syntax error" in str(e) and "line 11" in str(e)


def test_error_missing_key(tmp_path):
    e = _Error(tmp_path, BASE.replace("length = 0.25\nouterDiameter = 0.06", "outerDiameter = 0.06"))
    assert e.key == "shaft[1].length"
    assert "missing" in str(e) and "[1e-06, 1000] m" in str(e)


def test_error_unknown_key(tmp_path):
    e = _Error(tmp_path, BASE.replace("kxx = 1e6\nkyy = 1e6\n[[unbalance]]", "kxx = 1e6\nkzz = 1e6\n[[unbalance]]"))
    assert e.key == "bearing[1].kzz" and "unknown key" in str(e) and "kyy" in str(e)


def test_error_unknown_top_level_key(tmp_path):
    e = _Error(tmp_path, "[[shafts]]\nlength = 1.0\n" + BASE)
    assert e.key == "shafts" and "allowed keys" in str(e)


def test_error_wrong_type(tmp_path):
    e = _Error(tmp_path, BASE.replace("mass = 32.59", 'mass = "heavy"'))
    assert e.key == "disc[0].mass" and "must be a number" in str(e) and "(0, 1e+09] kg" in str(e)


def test_error_wrong_type_integer(tmp_path):
    e = _Error(tmp_path, BASE.replace("count = 3", "count = 3.0"))
    assert e.key == "shaft[2].count" and "must be an integer" in str(e)


def test_error_out_of_range(tmp_path):
    e = _Error(tmp_path, BASE.replace("outerDiameter = 0.05\nmaterial", "outerDiameter = -0.05\nmaterial"))
    assert e.key == "shaft[2].outerDiameter"
    assert "-0.05" in str(e) and "allowed range [1e-06, 100] m" in str(e)


def test_error_inner_diameter_not_below_outer(tmp_path):
    e = _Error(tmp_path, BASE.replace("innerDiameter = 0.0", "innerDiameter = 0.05"))
    assert e.key == "shaft[0].innerDiameter" and "allowed range [0, 0.05) m" in str(e)


def test_error_material_moduli_inconsistent(tmp_path):
    e = _Error(tmp_path, BASE.replace("shearModulus = 81.2e9", "shearModulus = 81.2e9\npoissonRatio = 0.2"))
    assert e.key == "materials.steel" and "disagree" in str(e)


def test_error_unknown_material(tmp_path):
    e = _Error(tmp_path, BASE.replace('outerDiameter = 0.06\nmaterial = "steel"', 'outerDiameter = 0.06\nmaterial = "brass"'))
    assert e.key == "shaft[1].material" and "'brass'" in str(e) and "steel" in str(e)


def test_error_node_out_of_range(tmp_path):
    e = _Error(tmp_path, BASE.replace("node = 6", "node = 7"))
    assert e.key == "bearing[1].node" and "allowed range [0, 6]" in str(e)


def test_error_mixed_disc_forms(tmp_path):
    e = _Error(tmp_path, BASE.replace("mass = 32.59", "mass = 32.59\nwidth = 0.05"))
    assert e.key == "disc[0].width" and "either" in str(e)


def test_error_table_length_mismatch(tmp_path):
    e = _Error(tmp_path, BASE.replace("node = 6\nkxx = 1e6", "node = 6\nspeeds = [0.0, 100.0]\nkxx = [1e6, 2e6, 3e6]"))
    assert e.key == "bearing[1].kxx" and "one per speed (2)" in str(e)


def test_error_speeds_not_increasing(tmp_path):
    e = _Error(tmp_path, BASE.replace("node = 6\nkxx = 1e6", "node = 6\nspeeds = [0.0, 100.0, 50.0]\nkxx = 1e6"))
    assert e.key == "bearing[1].speeds[2]" and "strictly increasing" in str(e)


def test_error_negative_direct_damping(tmp_path):
    e = _Error(tmp_path, BASE.replace("node = 6\nkxx = 1e6", "node = 6\ncyy = -5.0\nkxx = 1e6"))
    assert e.key == "bearing[1].cyy" and "allowed range [0, 1e+10] N s/m" in str(e)
