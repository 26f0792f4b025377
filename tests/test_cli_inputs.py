"""Bad input to the exurotor command: one line, exit 2, before any computation (output paths
included); figure formats from the file ending; every shipped model file runs or says which
loader it needs; warnings and numerical trouble in one line."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from exurotor.cli import main

ROOT = Path(__file__).resolve().parents[1]
MODELS = ROOT / "models"
EXAMPLE = MODELS / "example_rotor.toml"


def _OneLine(capsys):
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    return err


@pytest.fixture
def slowModel(tmp_path, monkeypatch):
    """Any computation would fail the test: the checks must come first."""
    import exurotor.cli as cli

    def Refuse(*a, **k):
        raise AssertionError("a model was loaded before the arguments were checked")
    monkeypatch.setattr(cli, "_LoadModel", Refuse)
    return EXAMPLE


@pytest.mark.parametrize("cmd", ["campbell", "unbalance"])
@pytest.mark.parametrize("option, value, text", [
    ("--json", "{tmp}", "--json = '{tmp}': is a folder"),
    ("--json", "{tmp}/file.txt/x.json", "lies under '{tmp}/file.txt', which is a file"),
    ("--json", "/proc/x.json", "folder '/proc' is not writable"),
    ("--plot", "{tmp}/c.gif", "file type '.gif' is not supported; use one of .png, .pdf, .svg"),
    ("--plot", "{tmp}/noext", "file type '(none)' is not supported"),
    ("--plot", "{tmp}", "is a folder"),
    ("--plot", "{tmp}/file.txt/c.png", "which is a file"),
])
def test_output_paths_checked_before_work(tmp_path, capsys, slowModel, cmd, option, value, text):
    (tmp_path / "file.txt").write_text("x")
    args = [cmd, str(slowModel), "--rpm", "0", "100", "3", option, value.format(tmp=tmp_path)]
    if cmd == "unbalance":
        args += ["--nodes", "2"]
    assert main(args) == 2
    assert text.format(tmp=tmp_path) in _OneLine(capsys)


@pytest.mark.parametrize("args, text", [
    (["reproduce", "--out", "{tmp}/file.txt"], "--out = '{tmp}/file.txt': is a file, not a folder"),
    (["reproduce", "--out", "{tmp}/file.txt/sub"], "which is a file"),
    (["reproduce", "--out", "/proc/results"], "is not writable"),
    (["validate", "--markdown", "{tmp}"], "--markdown = '{tmp}': is a folder"),
    (["validate", "--json", "{tmp}/file.txt/v.json"], "which is a file"),
    (["sweep", str(ROOT / "examples" / "sweep_bearing_montecarlo.toml"), "--out", "{tmp}"], "is a folder"),
    (["sweep", str(ROOT / "examples" / "sweep_bearing_montecarlo.toml"), "--no-cache", "--out",
      "{tmp}/file.txt/s.csv"], "which is a file"),
])
def test_other_commands_check_output_paths_first(tmp_path, capsys, args, text, monkeypatch):
    (tmp_path / "file.txt").write_text("x")
    import exurotor.reproduce as rep
    import exurotor.studies.validation as val
    monkeypatch.setattr(rep, "RunStudies", lambda *a, **k: pytest.fail("studies ran"))
    monkeypatch.setattr(val, "AllValidationCases", lambda *a, **k: pytest.fail("validation ran"))
    assert main([a.format(tmp=tmp_path) for a in args]) == 2
    assert text.format(tmp=tmp_path) in _OneLine(capsys)


def test_argparse_errors_are_one_line(capsys):
    assert _Exit(["campbell", str(EXAMPLE), "--rpm", "0", "1"]) == 2
    assert "expected 3 arguments" in _OneLine(capsys)
    assert _Exit(["campbell", str(EXAMPLE), "--rpm", "0", "1", "2", "--units", "Hz"]) == 2
    assert "invalid choice: 'Hz'" in _OneLine(capsys)


def _Exit(args):
    with pytest.raises(SystemExit) as e:
        main(args)
    return e.value.code


@pytest.mark.parametrize("suffix, magic", [(".png", b"\x89PNG"), (".pdf", b"%PDF"), (".svg", b"<?xml")])
def test_plot_format_follows_the_file_ending(tmp_path, suffix, magic):
    p = tmp_path / f"c{suffix}"
    assert main(["campbell", str(EXAMPLE), "--rpm", "0", "3000", "3", "--modes", "2", "--plot", str(p),
                 "--json", str(tmp_path / "c.json")]) == 0
    assert p.read_bytes()[:len(magic)] == magic


def test_unbalance_plot_shows_every_node_asked_for(tmp_path, monkeypatch):
    import exurotor.plots as plots
    drawn = {}
    real = plots.PlotBode

    def Spy(res, nodes, path=None, units="rpm"):
        fig = real(res, nodes, path=None, units=units)
        drawn["labels"] = [l.get_label() for l in fig.axes[0].get_lines()]
        drawn["x"] = fig.axes[0].get_lines()[0].get_xdata()
        return real(res, nodes, path=path, units=units)
    monkeypatch.setattr(plots, "PlotBode", Spy)
    assert main(["unbalance", str(EXAMPLE), "--rpm", "100", "3000", "5", "--nodes", "3", "6", "--units", "rad/s",
                 "--plot", str(tmp_path / "b.png"), "--json", str(tmp_path / "u.json")]) == 0
    assert drawn["labels"] == ["node 3 x", "node 3 y", "node 6 x", "node 6 y"]
    # the speed axis in the units asked for: rad/s
    np.testing.assert_allclose(drawn["x"], np.linspace(100, 3000, 5) * math.pi / 30, rtol=1e-14)


def test_units_rad_s_names_json_fields_and_converts(tmp_path):
    a, b = tmp_path / "rpm.json", tmp_path / "rad.json"
    base = ["campbell", str(EXAMPLE), "--rpm", "0", "6000", "4", "--modes", "4"]
    assert main(base + ["--json", str(a)]) == 0 and main(base + ["--json", str(b), "--units", "rad/s"]) == 0
    da, db = json.loads(a.read_text()), json.loads(b.read_text())
    assert "speeds_rad_s" in db and "dampedFrequencies_rad_s" in db and "speeds_rpm" not in db
    np.testing.assert_allclose(db["speeds_rad_s"], np.array(da["speeds_rpm"]) * math.pi / 30, rtol=1e-14)
    np.testing.assert_allclose(np.array(db["dampedFrequencies_rad_s"], float),
                               np.array(da["dampedFrequencies_Hz"], float) * 2 * math.pi, rtol=1e-14)
    assert db["criticalSpeeds"][0]["speed_rad_s"] == pytest.approx(
        da["criticalSpeeds"][0]["speed_rpm"] * math.pi / 30, rel=1e-14)


def _Model(tmp_path, old, new):
    text = EXAMPLE.read_text()
    assert old in text
    p = tmp_path / "m.toml"
    p.write_text(text.replace(old, new, 1))
    return p


@pytest.mark.parametrize("old, new, text", [
    ("outerDiameter = 0.05", "outerDiameter = 1e200", "shaft[0].outerDiameter = 1e+200: allowed range [1e-06, 100] m"),
    ("length = 0.25", "length = 1e-300", "shaft[0].length = 1e-300: allowed range [1e-06, 1000] m"),
    ("kxx = 1e6", "kxx = 1e300", "bearing[0].kxx = 1e+300: allowed range [-1e+13, 1e+13] N/m"),
    ("density = 7810.0", "density = 7.81e30", "materials.steel.density = 7.81e+30: allowed range"),
    ("magnitude = 1e-4", "magnitude = 1e30", "unbalance[0].magnitude = 1e+30: allowed range [0, 10000] kg m"),
])
def test_absurd_model_values_are_range_errors(tmp_path, capsys, old, new, text):
    assert main(["campbell", str(_Model(tmp_path, old, new)), "--rpm", "0", "1000", "2"]) == 2
    assert text in _OneLine(capsys)


def test_rotor_without_bearings_is_a_one_line_warning(tmp_path, capsys):
    text = EXAMPLE.read_text()
    free = tmp_path / "free.toml"
    free.write_text(text[:text.index("[[bearing]]")])
    assert main(["campbell", str(free), "--rpm", "0", "1000", "2", "--modes", "2"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("exurotor: warning:") and "free-free" in err[0]


def test_only_cross_coupled_stiffness_is_a_warning(tmp_path, capsys):
    p = _Model(tmp_path, "kxx = 1e6", "kxx = 0.0")
    text = p.read_text().replace("kyy = 1.2e6", "kyy = 0.0").replace("kxx = 1e6", "kxx = 0.0")
    p.write_text(text.replace("[[bearing]]\nnode = 0", "[[bearing]]\nnode = 0\nkxy = 1e6", 1))
    main(["campbell", str(p), "--rpm", "0", "1000", "2", "--modes", "2"])
    assert "no bearing has direct stiffness" in capsys.readouterr().err


@pytest.mark.parametrize("name", sorted(p.name for p in MODELS.glob("*.toml")))
def test_every_shipped_model_runs_campbell_or_names_its_loader(name, tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("EXUROTOR_CACHE_DIR", str(tmp_path / "cache"))  # gas-bearing tables
    out = tmp_path / "c.json"
    status = main(["campbell", str(MODELS / name), "--rpm", "0", "3000", "3", "--modes", "2", "--json", str(out)])
    err = capsys.readouterr().err.strip()
    if status == 0:
        d = json.loads(out.read_text())
        assert np.isfinite(np.array(d["dampedFrequencies_Hz"], float)).any()
    else:
        assert status == 2 and len(err.splitlines()) == 1 and "load it with exurotor." in err, err
