"""Seed 001 centrifuge model: loader, critical speeds and dimensionless parameters against the
numbers printed in the paper."""

import math

import pytest

from exurotor.analysis.centrifuge import CentrifugeCriticalSpeeds, DimensionlessParameters
from exurotor.errors import ModelFileError
from exurotor.machines.centrifuge import LoadCentrifugeModel


@pytest.fixture(scope="module")
def model():
    return LoadCentrifugeModel("centrifuge")


def test_critical_speeds_paper(model):
    # paper: omega1 = 64.94, omega2 = 71.34 1/s (4 significant digits -> half a unit of the last digit)
    w1, w2 = CentrifugeCriticalSpeeds(model)
    assert abs(w1 - 64.94) <= 0.005
    assert abs(w2 - 71.34) <= 0.005


def test_critical_speeds_isotropic_closed_form(model):
    # c12 = c11: the quartic factorises into sqrt(k / (J0 -+ JP)) (independent closed form, rounding only)
    w1, w2 = CentrifugeCriticalSpeeds(model, isotropic=True)
    k = model.stiffnessX * model.supportHeight ** 2 - model.mass * model.gravity * model.diskHeight
    J0 = model.hingeInertia
    assert w1 == pytest.approx(math.sqrt(k / (J0 + model.polarInertia)), rel=1e-12)
    assert w2 == pytest.approx(math.sqrt(k / (J0 - model.polarInertia)), rel=1e-12)


def test_dimensionless_paper_values(model):
    d = DimensionlessParameters(model)
    # paper prints e/r = 0.0346 and JP1 = 0.021: agreement to the printed digits
    assert abs(d.q - 0.0346) <= 0.00005
    assert abs(d.j - 0.021) <= 0.0005
    assert d.omegaXSq == pytest.approx(1.0, rel=1e-14)
    # anisotropic frequencies with the paper's time scale 65 1/s: 64.94/65 and 71.34/65 are the paper's
    # critical speeds in dimensionless form (same 4-digit tolerance)
    w1, w2 = CentrifugeCriticalSpeeds(model)
    assert w1 / 65.0 == pytest.approx(64.94 / 65.0, abs=0.005 / 65)
    assert w2 / 65.0 == pytest.approx(71.34 / 65.0, abs=0.005 / 65)


def test_reconstructed_dimensional_values_give_study_targets(model):
    # the reconstructed b1, b3, c3, motor constants must give the study's mu1, mu3, C3, chi;
    # the file stores 7 significant digits -> 1e-6
    d = DimensionlessParameters(model)
    t = model.targets
    for name in ("mu1", "mu3", "C3", "chi"):
        assert getattr(d, name) == pytest.approx(t[name], rel=1e-6), name


def test_provenance_table_present(model):
    keys = " ".join(p["quantity"] for p in model.provenance)
    for k in ("support.damping", "support.cubicDamping", "support.cubicStiffness", "motor", "gravity"):
        assert k in keys
    src = {p["quantity"]: p["source"] for p in model.provenance}
    assert src["support.stiffnessX"] == "paper" and src["support.damping"] == "reconstructed"


def test_loader_errors_name_file_and_key(tmp_path, model):
    with pytest.raises(ModelFileError, match="file not found"):
        LoadCentrifugeModel(tmp_path / "none.toml")
    text = open(model.path).read()
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace("mass = 2.0", "mass = -2.0"))
    with pytest.raises(ModelFileError) as err:
        LoadCentrifugeModel(bad)
    assert err.value.key == "inertia.mass" and str(bad) in str(err.value)
    missing = tmp_path / "missing.toml"
    missing.write_text(text.replace("resistance = 0.02997295", ""))
    with pytest.raises(ModelFileError) as err:
        LoadCentrifugeModel(missing)
    assert err.value.key == "motor.resistance"
    form = tmp_path / "form.toml"
    form.write_text(text.replace('form = "perAxis"', 'form = "square"'))
    with pytest.raises(ModelFileError, match="support.form"):
        LoadCentrifugeModel(form)
    broken = tmp_path / "broken.toml"
    broken.write_text("[geometry\n")
    with pytest.raises(ModelFileError, match="TOML syntax error"):
        LoadCentrifugeModel(broken)
