"""Sweep spec files (TOML): loading, errors naming file and key before anything runs (also through the
exurotor command), SweepMain end to end, and the own-task example of docs/sweeps.md."""

import csv
import math
import sys
from pathlib import Path

import pytest

from exurotor.errors import ModelFileError
from exurotor.sweeps.spec import LoadSweepSpec, SweepMain
from exurotor.sweeps.tasks import LogDecTask

ROOT = Path(__file__).resolve().parents[2]

SPEC = """
[sweep]
task = "campbell"
output = "out/sweep.csv"
cache = "cache"
progress = false

[executor]
kind = "serial"

[parameters]
speed = 0.0
nModes = 2

[parameters.rigid]
mass = 10.0
polarInertia = 0.0
diametralInertia = 0.04
bearings = [{ axialPosition = -0.2, kxx = 1e6, kyy = 1e6 }, { axialPosition = 0.2, kxx = 1e6, kyy = 1e6 }]

[grid]
"bearing.kxx" = [5e5, 2e6]
"bearing.kyy" = [5e5, 2e6]
"""


def _Write(tmp_path, text, name="spec.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_example_spec_loads():
    spec = LoadSweepSpec(ROOT / "examples" / "sweep_bearing_montecarlo.toml")
    assert spec.task is LogDecTask and spec.executorKind == "processes" and spec.workers == 2
    assert len(spec.cases) == 64  # n = 64 samples, no grid
    assert Path(spec.cases[0]["model"]) == (ROOT / "models" / "fe17_benchmark.toml").resolve()
    assert spec.output == (ROOT / "examples" / "../results/sweep_bearing_montecarlo.csv")
    again = LoadSweepSpec(ROOT / "examples" / "sweep_bearing_montecarlo.toml")
    assert again.cases == spec.cases  # seeded: the same samples every time


def test_sweep_main_runs_writes_csv_and_resumes(tmp_path):
    spec = _Write(tmp_path, SPEC)
    lines = []
    assert SweepMain(spec, log=lines.append) == 0
    with open(tmp_path / "out" / "sweep.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 4 and lines[-2] == "4 cases: 4 completed (0 from cache), 0 failed"
    # kxx = kyy = 2e6 per bearing (case 3): translation sqrt(2*2e6/10) rad/s, undamped -> f_n
    assert float(rows[3]["frequency_Hz[0]"]) == pytest.approx(math.sqrt(4e6 / 10.0) / (2 * math.pi), rel=1e-10)
    assert float(rows[0]["bearing.kxx"]) == 5e5 and float(rows[1]["bearing.kyy"]) == 2e6
    lines.clear()
    assert SweepMain(spec, outPath=tmp_path / "again.csv", log=lines.append) == 0
    assert lines[-2] == "4 cases: 4 completed (4 from cache), 0 failed"
    assert (tmp_path / "again.csv").read_text() == (tmp_path / "out" / "sweep.csv").read_text()


def test_sweep_main_returns_1_when_a_case_fails(tmp_path):
    text = SPEC.replace('"bearing.kyy" = [5e5, 2e6]', '"bearing.cxx" = [-1.0, 10.0]')
    lines = []
    assert SweepMain(_Write(tmp_path, text), noCache=True, log=lines.append) == 1
    assert any("direct damping must be >= 0" in ln for ln in lines)
    assert not (tmp_path / "cache").exists()


@pytest.mark.parametrize("change, key, message", [
    (('task = "campbell"', 'task = "campbel"'), "sweep.task", "unknown task"),
    (('task = "campbell"', 'task = "no_such_module:Task"'), "sweep.task", "cannot be loaded"),
    (("[executor]", "[executors]"), "executors", "unknown table"),
    (('progress = false', 'progres = false'), "sweep.progres", "unknown key"),
    (('kind = "serial"', 'kind = "threads"'), "executor.kind", "must be one of"),
    (('kind = "serial"', 'kind = "serial"\naddress = "local"'), "executor.address", "only used with kind = 'dask'"),
    (('kind = "serial"', 'kind = "processes"\nworkers = 0'), "executor.workers", "integer in [1, 4096]"),
    (("nModes = 2", "nModes = 2\nstifness = 1.0"), "parameters.stifness", "unknown parameter"),
    (("nModes = 2", "nModes = -1"), "parameters.nModes", "must be an integer in [1, 1000]"),
    (("nModes = 2", 'nModes = 2\nmodel = "m.toml"'), "parameters.model", "give the model file as sweep.model"),
    (("mass = 10.0", "mass = -10.0"), "parameters.rigid", "mass = -10.0: must be > 0"),
    (('"bearing.kyy" = [5e5, 2e6]', '"bearing[2].kyy" = [5e5]'), "grid.bearing[2].kyy", "allowed range [0, 1]"),
    (('"bearing.kyy" = [5e5, 2e6]', '"bearing.kyy" = []'), "grid.bearing.kyy", "non-empty list"),
    (("speed = 0.0", 'speed = 0.0\nrpm = [0.0, 1.0, 2]'), "parameters.speeds", "exactly one of"),
    (("[grid]", '[montecarlo]\nn = 3\nseed = 1\n[montecarlo.distributions]\n'
                '"bearing.cxx" = { kind = "normal", mean = 1.0 }\n[grid]'),
     "montecarlo.distributions.bearing.cxx", "missing 'std'"),
    (("[grid]", "[montecarlo]\nn = 0\nseed = 1\ndistributions = {}\n[grid]"), "montecarlo.distributions",
     "non-empty table"),

    (("progress = false", 'progress = false\nspeeds = "fast"'), "sweep.speeds", "non-empty list of speeds"),
    (("progress = false", "progress = false\nspeeds = [0.0, 1.0]"), "sweep.speeds", "which [parameters] gives too"),
    (("speed = 0.0", ""), "sweep.speeds", "speed = -1.0: must be a number in [0, 1.0472e+06] rad/s"),
    (("speed = 0.0", "speed = 0.0\nday = 1979-05-27"), "parameters.day", "must be plain data"),
    (('"bearing.kyy" = [5e5, 2e6]', '"bearing.kyy" = [5e5, nan]'), "grid.bearing.kyy", "kyy[1] = nan: must be finite"),
])
def test_bad_spec_names_file_and_key(tmp_path, change, key, message):
    text = SPEC.replace(*change)
    if "-1.0" in message:  # speeds from [sweep] with one negative value
        text = text.replace("progress = false", "progress = false\nspeeds = [0.0, -1.0]")
    assert text != SPEC
    p = _Write(tmp_path, text)
    with pytest.raises(ModelFileError) as e:
        LoadSweepSpec(p)
    assert e.value.path == str(p) and e.value.key == key, str(e.value)
    assert message in str(e.value)
    assert not (tmp_path / "cache").exists()  # nothing ran


def test_missing_and_broken_spec_files(tmp_path):
    with pytest.raises(ModelFileError, match="file not found"):
        LoadSweepSpec(tmp_path / "none.toml")
    with pytest.raises(ModelFileError, match="TOML syntax error"):
        LoadSweepSpec(_Write(tmp_path, "[sweep\ntask = 1"))
    with pytest.raises(ModelFileError, match=r"sweep: missing table \[sweep\]"):
        LoadSweepSpec(_Write(tmp_path, "[parameters]\nspeed = 1.0\n"))
    # a model file that is not there is reported at the spec's own key
    with pytest.raises(ModelFileError) as e:
        LoadSweepSpec(_Write(tmp_path, '[sweep]\ntask = "logdec"\nmodel = "nothere.toml"\n[parameters]\nspeed = 1.0\n'))
    assert e.value.key == "sweep.model" and "nothere.toml" in str(e.value) and "file not found" in str(e.value)


def test_cache_that_is_a_file_and_output_that_is_a_folder(tmp_path):
    (tmp_path / "cache").write_text("not a folder")
    with pytest.raises(ModelFileError) as e:
        LoadSweepSpec(_Write(tmp_path, SPEC))
    assert e.value.key == "sweep.cache" and "exists and is not a folder" in str(e.value)
    (tmp_path / "cache").unlink()
    (tmp_path / "out" / "sweep.csv").mkdir(parents=True)
    spec = LoadSweepSpec(_Write(tmp_path, SPEC))
    with pytest.raises(ModelFileError) as e:
        spec.Run()  # found before the cases run, not when the CSV is written at the end
    assert e.value.key == "sweep.output" and "is a folder" in str(e.value)
    assert not (tmp_path / "cache").exists()


def test_task_module_failing_on_import_names_the_task_key(tmp_path, monkeypatch):
    (tmp_path / "xr_broken_task.py").write_text('raise ValueError("broken at import")\n')
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.raises(ModelFileError) as e:
        LoadSweepSpec(_Write(tmp_path, SPEC.replace('task = "campbell"', 'task = "xr_broken_task:Task"')))
    assert e.value.key == "sweep.task" and "cannot be loaded (ValueError: broken at import)" in str(e.value)


@pytest.mark.parametrize("change, key", [
    (("[executor]", "[executors]"), "executors"),
    (("nModes = 2", "nModes = -1"), "parameters.nModes"),  # refused by the task's own Check
    (('output = "out/sweep.csv"', 'output = "out"'), "sweep.output"),  # a folder
])
def test_cli_bad_spec_is_one_line_with_status_2_and_nothing_runs(tmp_path, capsys, change, key):
    from exurotor.cli import main
    (tmp_path / "out").mkdir()
    p = _Write(tmp_path, SPEC.replace(*change))
    assert main(["sweep", str(p)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and (err[0].startswith(f"exurotor: error: {p}: {key}: ")
                              or err[0].startswith(f"exurotor: error: {p}: {key} = ")), err
    assert not (tmp_path / "cache").exists() and list((tmp_path / "out").iterdir()) == []


def test_unreachable_dask_scheduler_is_one_line_with_status_2(tmp_path, capsys):
    dask = pytest.importorskip("dask")
    pytest.importorskip("distributed")
    from exurotor.cli import main
    p = _Write(tmp_path, SPEC)
    with dask.config.set({"distributed.comm.timeouts.connect": "1s"}):  # port 1: nothing listens
        assert main(["sweep", str(p), "--executor", "dask", "--scheduler", "tcp://127.0.0.1:1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("exurotor: error: executor address = 'tcp://127.0.0.1:1': cannot connect"), err
    assert not (tmp_path / "out").exists()


def test_own_task_example_of_the_user_guide_runs(tmp_path, monkeypatch):
    import re
    text = (ROOT / "docs" / "sweeps.md").read_text()
    code = next(b for b in re.findall(r"```python\n(.*?)```", text, flags=re.S) if "def JeffcottTask" in b)
    spec = next(b for b in re.findall(r"```toml\n(.*?)```", text, flags=re.S) if "JeffcottTask" in b)
    (tmp_path / "mypackage").mkdir()
    (tmp_path / "mypackage" / "__init__.py").write_text("")
    (tmp_path / "mypackage" / "tasks.py").write_text(code)
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.delitem(sys.modules, "mypackage.tasks", raising=False)
    p = _Write(tmp_path, spec + "[executor]\nkind = \"serial\"\n", name="jeffcott.toml")
    assert SweepMain(p, log=lambda s: None) == 0
    with open(tmp_path / "jeffcott.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 6 and [float(r["speed"]) for r in rows[:3]] == [100.0, 200.0, 300.0]
    # k = 1e5 N/m, m = 10 kg: w_n = 100 rad/s; at W = w_n the amplitude is e / (2 zeta),
    # zeta = c / (2 sqrt(k m)) = 0.025 -> 2e-4 m (closed form, round-off only)
    assert float(rows[0]["criticalSpeed"]) == pytest.approx(100.0, rel=1e-14)
    assert float(rows[0]["amplitude_m"]) == pytest.approx(2e-4, rel=1e-12)
    # k = 4e5 N/m: w_n = 200 rad/s, zeta = 50 / (2 sqrt(4e6)) = 0.0125 -> 4e-4 m at W = 200 rad/s
    assert float(rows[4]["amplitude_m"]) == pytest.approx(4e-4, rel=1e-12)
    with pytest.raises(ModelFileError) as e:  # the example's Check, named at the key it was written
        LoadSweepSpec(_Write(tmp_path, spec.replace("stiffness = [1e5, 4e5]", "stiffness = [1e5, -4e5]"),
                             name="bad.toml"))
    assert e.value.key == "grid.stiffness" and "must be a number >= 0" in str(e.value)
