"""Project-level promises: the README's commands, CI calling them, atomic writes, argument checks."""

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from exurotor.checks import CheckPositive, CheckRange, CheckInteger, CheckIncreasing
from exurotor.errors import InputError, ConvergenceError
from exurotor.io import WriteJsonAtomic

ROOT = Path(__file__).resolve().parents[1]


def _ReadmeCommands():
    text = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```\n(.*?)```", text, flags=re.S)
    return [b.strip() for b in blocks if b.strip().startswith("python3 -m venv")]


def test_readme_shows_exactly_two_setup_commands():
    cmds = _ReadmeCommands()
    assert len(cmds) == 2
    assert "exurotor reproduce" in cmds[0]
    assert "pytest" in cmds[1]


def test_ci_runs_the_readme_test_command():
    ci = (ROOT / ".ci" / "run").read_text()
    assert _ReadmeCommands()[1] in ci


def test_atomic_json_write_replaces_whole_file(tmp_path):
    p = tmp_path / "a" / "s.json"
    WriteJsonAtomic(p, {"x": 1.5})
    WriteJsonAtomic(p, {"x": 2.5, "y": [1, 2]})
    assert json.loads(p.read_text()) == {"x": 2.5, "y": [1, 2]}
    assert [f.name for f in p.parent.iterdir()] == ["s.json"]  # no temporary left behind


@pytest.mark.parametrize("call, text", [
    (lambda: CheckPositive("mass", -1.0, where="Disc"), "Disc: mass = -1.0: must be > 0"),
    (lambda: CheckRange("eccentricity", 1.0, 0.0, 1.0, highOpen=True), "eccentricity = 1.0: allowed range [0, 1)"),
    (lambda: CheckInteger("node", 7, low=0, high=5), "node = 7: allowed range [0, 5]"),
    (lambda: CheckIncreasing("speeds", [0.0, 2.0, 1.0]), "speeds: must be strictly increasing"),
    (lambda: CheckPositive("stiffness", float("nan")), "stiffness = nan: must be finite"),
])
def test_checks_name_argument_value_and_range(call, text):
    with pytest.raises(InputError) as e:
        call()
    assert text in str(e.value)


def test_convergence_error_carries_history():
    e = ConvergenceError("Newton did not converge", history=[1.0, 0.5, 0.4])
    assert e.history == [1.0, 0.5, 0.4] and "4.000e-01" in str(e)


def test_import_is_light():
    # importing the package must not pull in exudyn or matplotlib (import time target <= 1 s)
    code = ("import sys, exurotor; "
            "print(int('exudyn' in sys.modules), int('matplotlib' in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["0", "0"]


def test_readme_usage_example_runs(tmp_path):
    text = (ROOT / "README.md").read_text()
    code = re.findall(r"```python\n(.*?)```", text, flags=re.S)[0]
    script = tmp_path / "usage.py"
    script.write_text(code)
    env = dict(__import__("os").environ, EXUROTOR_NO_PROGRESS="1", EXUDYN_SUPPRESS_UI_WINDOW_OPEN="1")
    r = subprocess.run([sys.executable, str(script)], cwd=ROOT, capture_output=True, text=True, env=env,
                       timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    # the rotor starts at rest and is driven by unbalance: after 0.2 s the orbit is of the order of the
    # steady unbalance response at the disc (|X| = 1.19e-5 m, |Y| = 1.48e-5 m in the validation suite)
    radius = float(re.search(r"radius after 0.2 s: ([0-9.]+) um", r.stdout).group(1)) * 1e-6
    assert 0.3e-5 < radius < 5e-5


def test_atomic_write_gives_ordinary_file_mode(tmp_path):
    import os
    p = WriteJsonAtomic(tmp_path / "m.json", {"a": 1})
    umask = os.umask(0)
    os.umask(umask)
    assert (p.stat().st_mode & 0o777) == (0o666 & ~umask)


def test_model_file_error_reads_key_equals_value():
    from exurotor.errors import ModelFileError
    e = ModelFileError("rotor.toml", "shaft[2].length", "= -1.0: allowed range (0, inf) m")
    assert str(e) == "rotor.toml: shaft[2].length = -1.0: allowed range (0, inf) m"
    assert str(ModelFileError("rotor.toml", "", "file not found")) == "rotor.toml: file not found"


def test_shipped_model_files_are_found_through_the_package():
    from exurotor.modelfiles import ModelsFolder
    # in a checkout exurotor/_models links to models/; a wheel carries the files under that name
    assert ModelsFolder().resolve() == (ROOT / "models").resolve()
    shipped = sorted(p.name for p in ModelsFolder().glob("*.toml"))
    assert shipped == sorted(p.name for p in (ROOT / "models").glob("*.toml")) and len(shipped) >= 7
    assert '"_models/*.toml"' in (ROOT / "pyproject.toml").read_text()
