"""The static, ucs, level1 and convert commands, ROSS files on the command line, log decrement and
UNSTABLE in the tables, and the API 684 table of the unbalance command."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from exurotor.cli import main
from exurotor.model.modelio import LoadRotorModel

ROOT = Path(__file__).resolve().parents[1]
FE17 = ROOT / "models" / "fe17_benchmark.toml"
ROSS = ROOT / "tests" / "model" / "data" / "ross_compressor.toml"
ROSS_PLAIN = ROOT / "tests" / "model" / "data" / "ross_rotor_no_pedestal.toml"


def test_static_command_json_and_plot(tmp_path, capsys):
    out = tmp_path / "s.json"
    assert main(["static", str(FE17), "--json", str(out), "--plot", str(tmp_path / "s.png")]) == 0
    d = json.loads(out.read_text())
    rotor = LoadRotorModel(FE17)
    # the reactions carry the whole weight (equilibrium, independent of the solution)
    assert sum(r["force_N"][1] for r in d["reactions"]) == pytest.approx(rotor.mass * 9.80665, rel=1e-10)
    assert (tmp_path / "s.png").stat().st_size > 0
    from exurotor.model.rossio import RossImportWarning
    with pytest.warns(RossImportWarning, match="ignored"):
        assert main(["static", str(ROSS)]) == 0
    text = capsys.readouterr()
    assert "Journal bearing DE" in text.out and "to ground" in text.out


def test_ucs_command(tmp_path):
    out = tmp_path / "u.json"
    assert main(["ucs", str(FE17), "--stiffness", "1e5", "1e10", "50", "--json", str(out),
                 "--plot", str(tmp_path / "u.png")]) == 0
    d = json.loads(out.read_text())
    assert len(d["stiffnesses_N_m"]) == 50 and len(d["criticalSpeeds_rpm"][0]) == 4
    assert np.all(np.diff(np.array(d["criticalSpeeds_rpm"]), axis=0) >= -1e-9)  # stiffer -> higher
    assert d["intersections"]


def test_level1_command_with_stages(tmp_path, capsys):
    out = tmp_path / "l.json"
    assert main(["level1", str(FE17), "--rpm", "3000", "--stations", "6", "--stage", "3e4", "0.3", "0.02",
                 "--json", str(out), "--plot", str(tmp_path / "l.png")]) == 0
    d = json.loads(out.read_text())
    # QA = 3 (P / Omega) / (Dc Hc)
    assert d["QA_N_m"] == pytest.approx(3 * 3e4 / (3000 * math.pi / 30) / (0.3 * 0.02), rel=1e-12)
    assert d["Q0_N_m"] > 0 and len(d["crossCouplings_N_m"]) >= 30
    assert main(["level1", str(FE17), "--rpm", "3000", "--stations", "99"]) == 2
    assert "--stations: node 99" in capsys.readouterr().err


def test_convert_command(tmp_path, capsys):
    out = tmp_path / "conv.toml"
    assert main(["convert", str(ROSS_PLAIN), str(out)]) == 0
    assert LoadRotorModel(out).nElements == 20
    assert main(["convert", str(ROSS), str(tmp_path / "p.toml")]) == 2
    assert "cannot be written" in capsys.readouterr().err


def test_campbell_of_a_ross_file_reports_log_dec_and_unstable(tmp_path, capsys):
    out = tmp_path / "c.json"
    assert main(["campbell", str(ROSS), "--rpm", "9000", "10000", "3", "--modes", "6", "--json", str(out),
                 "--color", "logdec", "--plot", str(tmp_path / "c.png")]) == 0
    d = json.loads(out.read_text())
    ld = np.array(d["logDecrements"])
    z = np.array(d["dampingRatios"])
    np.testing.assert_allclose(ld, 2 * np.pi * z / np.sqrt(1 - z ** 2), rtol=1e-12)
    assert (ld < 0).any()          # the ROSS rotor has a slightly unstable forward mode near 9500 rpm
    assert "UNSTABLE" in capsys.readouterr().err
    assert main(["campbell", str(ROSS), "--rpm", "9000", "10000", "3", "--modes", "6"]) == 0
    assert "UNSTABLE" in capsys.readouterr().out


def test_unbalance_api684_table_and_unstable_warning(tmp_path, capsys):
    out = tmp_path / "u.json"
    assert main(["unbalance", str(FE17), "--rpm", "100", "6000", "300", "--nodes", "6",
                 "--operating-range", "4000", "5000", "--json", str(out), "--plot", str(tmp_path / "b.png")]) == 0
    d = json.loads(out.read_text())
    p = d["api684"][0]["peaks"][0]
    assert p["position"] == "below" and p["amplificationFactor"] > 2.5
    assert p["separationMargin_percent"] == pytest.approx(100 * (4000 - p["criticalSpeed_rpm"]) / 4000)
    assert main(["unbalance", str(FE17), "--rpm", "100", "6000", "30", "--nodes", "6",
                 "--operating-range", "5000", "4000"]) == 2
    assert "--operating-range" in capsys.readouterr().err
