"""Lossless result files: Save/Load round trips are exact (tracking, whirl, log decrement, critical
speeds, mode shapes), non-finite values stay non-finite, and the command line's --json is the
same content."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from exurotor.analysis.campbell import CampbellResult
from exurotor.analysis.campbell import Campbell
from exurotor.analysis.criticalspeeds import CriticalSpeeds
from exurotor.analysis.modalanalysis import ModalAnalysis
from exurotor.analysis.modalanalysis import ModalResult
from exurotor.analysis.response import UnbalanceResponse, UnbalanceResult
from exurotor.analysis.resultio import LoadResult, ResultToDict
from exurotor.errors import ModelFileError
from exurotor.model.components import LinearBearing
from exurotor.model.modelio import LoadRotorModel
from exurotor.model.rigidrotor import RigidRotorModel

FE17 = Path(__file__).resolve().parents[2] / "models" / "fe17_benchmark.toml"


def _Rigid():
    # short rigid rotor: the forward cylindrical and backward conical branches cross over speed
    b = [LinearBearing(axialPosition=z, kxx=1e6, kyy=1e6, cxx=60.0, cyy=60.0) for z in (-0.2, 0.2)]
    return RigidRotorModel(mass=10.0, polarInertia=0.09, diametralInertia=0.06, bearings=b, unbalanceMagnitude=1e-4)


def _SameArrays(a, b, names):
    for n in names:
        x, y = getattr(a, n), getattr(b, n)
        assert (x is None) == (y is None), n
        if x is not None:
            assert x.dtype == y.dtype and x.shape == y.shape, n
            assert np.array_equal(x, y, equal_nan=True), n


def test_campbell_round_trip_is_exact(tmp_path):
    cr = Campbell(LoadRotorModel(FE17), np.linspace(0.0, 3000.0, 16), nModes=6)
    p = cr.Save(tmp_path / "c.json")
    back = CampbellResult.Load(p)
    _SameArrays(cr, back, ["speeds", "eigenvalues", "naturalFrequencies", "dampedFrequencies", "dampingRatios",
                           "logDecrements", "modeShapes", "trackingMac"])
    assert back.whirl == cr.whirl and back.method == cr.method and back.info == cr.info
    assert CriticalSpeeds(back) == CriticalSpeeds(cr)
    # saving the loaded result gives the same file, byte for byte
    assert back.Save(tmp_path / "again.json").read_text() == p.read_text()


def test_modal_and_unbalance_round_trips_are_exact(tmp_path):
    r = _Rigid()
    m = ModalAnalysis(r, 700.0)
    back = ModalResult.Load(m.Save(tmp_path / "m.json"))
    _SameArrays(m, back, ["eigenvalues", "naturalFrequencies", "dampedFrequencies", "dampingRatios",
                          "logDecrements", "modeShapes"])
    assert back.speed == m.speed and back.whirl == m.whirl and back.nReal == m.nReal
    u = UnbalanceResponse(r, np.linspace(10.0, 1500.0, 30))
    ub = UnbalanceResult.Load(u.Save(tmp_path / "u.json"))
    _SameArrays(u, ub, ["speeds", "X", "Y"])
    assert ub.nodes == u.nodes
    with pytest.raises(ModelFileError, match="holds a UnbalanceResult, not a ModalResult"):
        ModalResult.Load(tmp_path / "u.json")


def test_non_finite_values_are_not_large_numbers(tmp_path):
    s = np.array([0.0, 10.0])
    lam = np.array([[-1.0 + 10j, np.nan + 1j * np.nan], [-2.0 + 11j, -3.0 + 20j]])
    logdec = np.array([[np.inf, np.nan], [0.5, -np.inf]])
    cr = CampbellResult(s, lam, np.abs(lam), lam.imag, -lam.real / np.abs(lam), logdec,
                        [["forward", ""], ["forward", "backward"]])
    p = cr.Save(tmp_path / "c.json")
    text = p.read_text()
    assert "1e+308" not in text and "Infinity" not in text and "NaN" not in text  # strict JSON
    d = json.loads(text)
    assert d["logDecrements"] == [["inf", None], [0.5, "-inf"]]
    back = LoadResult(p)
    assert np.array_equal(back.logDecrements, logdec, equal_nan=True)


def test_rpm_units_convert_back_to_a_few_ulp(tmp_path):
    cr = Campbell(_Rigid(), np.linspace(0.0, 1200.0, 25), nModes=4, method="dense")
    d = ResultToDict(cr, units="rpm")
    assert "speeds_rpm" in d and "dampedFrequencies_Hz" in d and d["units"] == "rpm"
    (tmp_path / "c.json").write_text(json.dumps(d))
    back = LoadResult(tmp_path / "c.json")
    np.testing.assert_allclose(back.speeds, cr.speeds, rtol=1e-15, atol=0)
    np.testing.assert_allclose(back.dampedFrequencies, cr.dampedFrequencies, rtol=1e-15)
    assert np.array_equal(back.eigenvalues, cr.eigenvalues, equal_nan=True)  # not converted


def test_campbell_columns_follow_tracked_modes_in_the_json(tmp_path):
    cr = Campbell(_Rigid(), np.linspace(0.0, 3000.0, 31), nModes=4, method="dense")
    # branches cross: a per-speed re-sort would swap columns and whirl labels at the crossing
    f = cr.dampedFrequencies
    assert any(np.any(np.diff(np.sign(f[:, i] - f[:, j])) != 0) for i in range(4) for j in range(i))
    for j in range(cr.nModes):
        labels = {cr.whirl[i][j] for i in range(1, cr.nSpeeds)}  # at rest, whirl is not defined
        assert len(labels) == 1, labels
    d = ResultToDict(cr, units="rad/s")
    np.testing.assert_array_equal(np.array(d["dampedFrequencies_rad_s"], float), f)


def test_cli_json_is_the_save_content(tmp_path):
    from exurotor.cli import main
    out = tmp_path / "cli.json"
    assert main(["campbell", str(FE17), "--rpm", "0", "3000", "6", "--modes", "4", "--json", str(out)]) == 0
    d = json.loads(out.read_text())
    cr = Campbell(LoadRotorModel(FE17), np.linspace(0.0, 3000.0, 6) * math.pi / 30, nModes=4, keepShapes=False)
    ref = json.loads(json.dumps(ResultToDict(cr, units="rpm")))
    d["info"].pop("time_s"), ref["info"].pop("time_s")
    assert d == ref
    back = LoadResult(out)
    assert back.whirl == cr.whirl
    np.testing.assert_allclose(back.dampedFrequencies, cr.dampedFrequencies, rtol=1e-15)
