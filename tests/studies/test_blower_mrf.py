"""Seed 000 study `blower_mrf`: the quick run, the two force conventions, validation rows, bad input."""

import json
import math

import numpy as np
import pytest

from exurotor.control.oct.dimensional import SdofOscillator
from exurotor.control.oct.model import PassiveEnergy
from exurotor.errors import InputError
from exurotor.io import ToJsonable
from exurotor.machines.blower import BlowerRotor, LoadBlowerModel
from exurotor.studies import blower_mrf
from exurotor.studies.blower_matrix import CompareControls, ModalCase


@pytest.fixture(scope="module")
def quickRun(tmp_path_factory):
    out = tmp_path_factory.mktemp("blower_mrf")
    return out, blower_mrf.Run(out, quick=True)


def test_quick_run_has_every_key_and_figure(quickRun):
    out, res = quickRun
    s = res.summary
    for key in ("f1B_3080rpm_Hz", "f1F_6600rpm_Hz", "caseA", "caseA_resonance", "caseB", "exudyn", "campbell",
                "conventions", "reductionMap", "authority"):
        assert key in s
    for case in ("caseA", "caseA_resonance", "caseB"):
        for key in ("passiveVsNone", "octVsPassive", "octVsNone"):
            assert math.isfinite(s[case][key])
        for conv in ("paper", "consistent"):
            assert math.isfinite(s["conventions"][conv][case]["octVsPassive"])
    for law in ("oneCurrent", "twoCurrents"):
        for key in ("rmsRatioOctVsPassive", "energyRatioOctVsPassive"):
            assert math.isfinite(s["exudyn"][law][key])
    for conv in ("paper", "consistent"):
        c8 = s["authority"][conv]["cMaxFor8pct_Ns_per_m"]
        assert c8 is None or c8 > 0
    json.dumps(ToJsonable(s))                                 # summary.json must be writable
    for name, caption in res.figures:
        assert (out / name).stat().st_size > 5000 and caption
    assert res.name == blower_mrf.NAME == "blower_mrf"
    # the printed frequencies: calibration of the undamped model (6.1 / 13.67 Hz); the damped values
    # differ by the rubber damping only (1.5e-3 / 1.4e-3 Hz, seed note item 7/8)
    assert s["f1B_3080rpm_Hz"] == pytest.approx(6.1, abs=3e-3)
    assert s["f1F_6600rpm_Hz"] == pytest.approx(13.67, abs=3e-3)


def test_quick_run_validation_rows_pass(quickRun):
    _, res = quickRun
    bad = [(c.name, c.computed, c.reference) for c in res.validation if not c.passed]
    assert not bad
    assert len(res.validation) >= 15


def test_summary_energies_against_closed_form(quickRun):
    # passive and none energies of the SDOF have a closed form; the summary's relative changes must match
    _, res = quickRun
    for case in ("caseA", "caseA_resonance", "caseB"):
        c = res.summary[case]
        ref = PassiveEnergy(c["zeta"], c["rho"], c["wMax"]) / PassiveEnergy(c["zeta"], c["rho"], 0.0) - 1.0
        assert c["passiveVsNone"] == pytest.approx(ref, rel=1e-12)
        # OCT never above passive, and at resonance equal to it (resonance theorem, 1e-6)
        assert c["octVsPassive"] <= 1e-9
    assert abs(res.summary["caseA_resonance"]["octVsPassive"]) < 1e-6
    # forced at the shaft speed, far above the 1B resonance, the passive damper hardly changes 1B
    # (the paper's Fig. 4 statement), unlike at resonance
    assert abs(res.summary["caseA"]["passiveVsNone"]) < 0.05 < abs(res.summary["caseA_resonance"]["passiveVsNone"])


def test_exudyn_ratios_agree_with_ltp(quickRun):
    # the Exudyn ordering is measured and must match the LTP second method (1e-5 on the ratios)
    _, res = quickRun
    e = res.summary["exudyn"]
    for law in ("oneCurrent", "twoCurrents"):
        assert e[law]["rmsRatioOctVsPassive"] == pytest.approx(e[law]["ltp"]["rmsRatioOctVsPassive"], rel=1e-5)
        assert e[law]["energyRatioOctVsPassive"] == pytest.approx(e[law]["ltp"]["energyRatioOctVsPassive"], rel=1e-5)
    assert e["campbellMaxRelError"] < 1e-10


def test_conventions():
    b = LoadBlowerModel("R2")
    p = blower_mrf.ConventionModel(b, "paper")
    c = blower_mrf.ConventionModel(b, "consistent")
    assert p.mrfPosition == 0.0 and p.rotor.unbalancePosition == 0.0
    assert c.mrfPosition == b.rotor.bearings[0].axialPosition
    assert c.rotor.unbalancePosition == blower_mrf.IMPELLER_POSITION
    # 'paper': the damper matrix acts only on the translational rows (c I on x, y)
    Cp = p.MrfDampingMatrix(1.0)
    assert np.allclose(Cp, np.diag([1.0, 1.0, 0.0, 0.0]), atol=1e-15)
    # the SDOF problem is homogeneous in the force: moving the unbalance changes F and phi, not the
    # ratios (consistent vs model file: same damper station, identical ratios to round-off)
    Bc = CompareControls(c, "B", nPieces=64, nPeriodsHistory=2)
    Bf = CompareControls(b, "B", nPieces=64, nPeriodsHistory=2)
    assert Bc["octVsPassive"] == pytest.approx(Bf["octVsPassive"], rel=1e-12)
    assert Bc["modal"]["forceAmplitude"] != pytest.approx(Bf["modal"]["forceAmplitude"], rel=1e-3)
    # moving the damper to the mass centre changes its modal authority: u/c_MR = 2 m (-Re dlambda/dc)
    mp, mc = ModalCase(p, "B"), ModalCase(c, "B")
    assert mp["wMax"] != pytest.approx(mc["wMax"], rel=1e-2)


def test_provenance_rows_from_model_file():
    rows = blower_mrf.Provenance("R2")
    b = LoadBlowerModel("R2")
    assert len(rows) == len(b.provenance) + 6
    names = [r["quantity"] for r in rows]
    assert "rotor.mass" in names and all(r["source"] in ("paper", "reconstructed", "calibrated") for r in rows)
    for r in rows[len(b.provenance):]:                        # the provenance schema
        assert set(r) == {"quantity", "value", "unit", "source", "reference", "note"}


def test_bad_input_errors():
    with pytest.raises(InputError, match="mrfMax"):
        ModalCase("R2", "B", mrfMax=-1.0)                       # u_max < 0
    with pytest.raises(InputError, match="mass"):
        BlowerRotor(0.0, 0.7, 1.2, 4e5, 0.08, 0.275)            # non-positive mass
    with pytest.raises(InputError, match="stiffness"):
        BlowerRotor(60.0, 0.7, 1.2, -4e5, 0.08, 0.275)          # non-positive stiffness
    o = SdofOscillator(mass=1.0, stiffness=100.0, damping=1.0, forceAmplitude=1.0, frequency=10.0, uMax=1.0)
    with pytest.raises(InputError, match="horizon"):
        o.FiniteHorizonOCT(0.5 * o.period)                      # horizon shorter than one period
    with pytest.raises(InputError, match="uMax"):
        SdofOscillator(mass=1.0, stiffness=100.0, damping=1.0, forceAmplitude=1.0, frequency=10.0, uMax=-1.0)
    with pytest.raises(InputError, match="stepsPerPeriod"):
        blower_mrf.OctSchedule(CompareControls("R2", "B", nPieces=32, nPeriodsHistory=1), stepsPerPeriod=2)
