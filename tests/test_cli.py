"""The exurotor command: JSON layouts, numbers against a second method, and one-line errors."""

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg as sl

from exurotor.cli import main
from exurotor.model.modelio import LoadRotorModel

MODELS = Path(__file__).resolve().parents[1] / "models"
EXAMPLE = MODELS / "example_rotor.toml"


def _DenseEig(model, W):
    S = model.Matrices(W).Dense()
    n = S.M.shape[0]
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(S.M, S.K), -np.linalg.solve(S.M, S.C + W * S.G)]])
    lam = sl.eigvals(A)
    lam = lam[lam.imag > 0]
    return lam[np.argsort(lam.imag)]


def test_campbell_json_matches_dense_eigenvalues(tmp_path):
    out = tmp_path / "c.json"
    assert main(["campbell", str(EXAMPLE), "--rpm", "0", "6000", "4", "--modes", "6", "--json", str(out),
                 "--plot", str(tmp_path / "c.png")]) == 0
    d = json.loads(out.read_text())
    assert {"speeds_rpm", "naturalFrequencies_Hz", "dampedFrequencies_Hz", "dampingRatios", "logDecrements",
            "whirl", "criticalSpeeds", "trackingMac"} <= set(d) and d["units"] == "rpm"
    model = LoadRotorModel(EXAMPLE)
    for k, rpm in enumerate(d["speeds_rpm"]):
        lam = _DenseEig(model, rpm * math.pi / 30)[:6]
        # columns follow tracked modes; at each speed the filled ones are the 6 lowest modes
        f = np.array([v for v in d["dampedFrequencies_Hz"][k] if v is not None])
        z = np.array([v for v in d["dampingRatios"][k] if v is not None])
        o = np.argsort(f)
        # reduced-basis Campbell with its own error control (1e-5) vs the full dense eigen-solution
        np.testing.assert_allclose(f[o], lam.imag / (2 * math.pi), rtol=1e-5)
        np.testing.assert_allclose(z[o], -lam.real / np.abs(lam), atol=1e-6)
        assert set(d["whirl"][k]) <= {"forward", "backward", "mixed", ""}
    assert (tmp_path / "c.png").stat().st_size > 1000


def test_unbalance_json_matches_direct_solve(tmp_path):
    out = tmp_path / "u.json"
    assert main(["unbalance", str(EXAMPLE), "--rpm", "500", "5000", "10", "--nodes", "2", "6",
                 "--json", str(out)]) == 0
    d = json.loads(out.read_text())
    assert d["nodes"] == [2, 6]
    model = LoadRotorModel(EXAMPLE)
    for k, rpm in enumerate(d["speeds_rpm"]):
        W = rpm * math.pi / 30
        S = model.Matrices(W).Dense()
        q = np.linalg.solve(S.K - W ** 2 * S.M + 1j * W * (S.C + W * S.G), model.UnbalanceForce(W))
        for c, node in enumerate((2, 6)):
            X, Y = q[4 * node], q[4 * node + 1]
            # banded LU vs dense LU of the same complex system: round-off
            assert d["amplitudeX_m"][k][c] == pytest.approx(abs(X), rel=1e-9)
            assert d["amplitudeY_m"][k][c] == pytest.approx(abs(Y), rel=1e-9)
            assert d["phaseX_deg"][k][c] == pytest.approx(math.degrees(np.angle(X)), abs=1e-7)
            assert d["phaseY_deg"][k][c] == pytest.approx(math.degrees(np.angle(Y)), abs=1e-7)
            assert d["X_m"]["real"][k][c] == pytest.approx(X.real, rel=1e-9, abs=1e-20)


@pytest.mark.parametrize("args, text", [
    (["campbell", "missing.toml", "--rpm", "0", "1", "2"], "missing.toml: file not found"),
    (["campbell", str(EXAMPLE), "--rpm", "10", "0", "2"], "--rpm STOP = 0.0: must be >= START = 10.0"),
    (["campbell", str(EXAMPLE), "--rpm", "0", "1e309", "10"], "--rpm STOP = '1e309': allowed range [0, 1e+07] rpm"),
    (["campbell", str(EXAMPLE), "--rpm", "0", "1e12", "10"], "--rpm STOP = '1e12': allowed range [0, 1e+07] rpm"),
    (["campbell", str(EXAMPLE), "--rpm", "nan", "10", "2"], "--rpm START = 'nan': allowed range"),
    (["campbell", str(EXAMPLE), "--rpm", "-5", "10", "2"], "--rpm START = '-5': allowed range"),
    (["campbell", str(EXAMPLE), "--rpm", "0", "10", "x"], "N = 'x': must be an integer"),
    (["campbell", str(EXAMPLE), "--rpm", "0", "10", "3", "--modes", "0"], "--modes = 0: allowed range"),
    (["unbalance", str(EXAMPLE), "--rpm", "0", "10", "3", "--nodes", "99"], "node 99: allowed range [0, 6]"),
])
def test_bad_input_is_one_line_with_status_2(args, text, capsys):
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert text in err and len(err.splitlines()) == 1 and "Traceback" not in err


def test_bad_model_key_names_file_and_key(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text('[materials.steel]\ndensity = 7810.0\nyoungsModulus = 211e9\nshearModulus = 81.2e9\n'
                   '[[shaft]]\nlength = -0.2\nouterDiameter = 0.05\nmaterial = "steel"\n')
    assert main(["campbell", str(bad), "--rpm", "0", "100", "2"]) == 2
    err = capsys.readouterr().err
    assert "bad.toml: shaft[0].length" in err and "allowed range [1e-06, 1000] m" in err


def test_console_script_runs_headless(tmp_path):
    # the installed entry point, as a user calls it
    exe = Path(sys.executable).with_name("exurotor")
    r = subprocess.run([str(exe), "campbell", str(EXAMPLE), "--rpm", "0", "3000", "2", "--modes", "2"],
                       capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines()[0].startswith("speed_rpm")
    assert list(tmp_path.iterdir()) == []  # no stray files
