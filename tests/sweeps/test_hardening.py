"""Sweep results survive: boolean flags stay boolean (failed cases included), and an output path
that becomes unwritable during a run does not lose the computed cases."""

import csv
import sys
from pathlib import Path

import numpy as np
import pytest

from exurotor.errors import ExurotorError, InputError
from exurotor.sweeps import GridCases, RunSweep
from exurotor.sweeps.spec import LoadSweepSpec, SweepMain
from exurotor.sweeps.tasks import LogDecTask

FE17 = str(Path(__file__).resolve().parents[2] / "models" / "fe17_benchmark.toml")


def test_stable_column_is_boolean_with_failed_cases(tmp_path):
    # case 1 fails (negative direct damping); the cross-coupling of case 2 destabilises the rotor
    cases = GridCases({"bearing[1].kxyFactor": [0.0, 0.0, 40.0]}, base={"model": FE17, "rpm": [0.0, 20000.0, 3],
                                                                        "nModes": 4})
    cases[1]["bearing.cxxFactor"] = -1.0
    res = RunSweep(LogDecTask, cases, progress=False)
    assert res.failed == [1]
    stable = res.outputs["stable"]
    assert stable.dtype == bool
    # a stable case has minLogDec > 0 (its own output); a failed one is not claimed stable
    assert stable.tolist() == [bool(res.outputs["minLogDec"][0] > 0), False, bool(res.outputs["minLogDec"][2] > 0)]
    assert stable[0] and not stable[2]
    res.ToCsv(tmp_path / "s.csv")
    with open(tmp_path / "s.csv", newline="") as f:
        assert [r["stable"] for r in csv.DictReader(f)] == ["True", "False", "False"]


SPEC = """
[sweep]
task = "breakout:Task"
output = "out/sweep.csv"
progress = false
[grid]
x = [1.0, 2.0, 3.0]
"""

BREAKOUT = '''
import shutil
from pathlib import Path
def Task(params):
    out = Path(params["folder"]) / "out"
    if out.is_dir():  # the output folder is replaced by a file while the sweep runs
        shutil.rmtree(out)
        out.write_text("in the way")
    return {"y": params["x"] ** 2}
'''


def test_output_that_breaks_during_the_run_keeps_the_results(tmp_path, monkeypatch):
    (tmp_path / "breakout.py").write_text(BREAKOUT)
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.chdir(tmp_path)
    (tmp_path / "out").mkdir()
    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC + f'[parameters]\nfolder = "{tmp_path}"\n')
    with pytest.raises(ExurotorError, match="cannot be written") as e:
        SweepMain(spec, noCache=True, log=lambda s: None)
    rescue = Path(str(e.value).rsplit(" are in ", 1)[1])
    with open(rescue, newline="") as f:
        assert [float(r["y"]) for r in csv.DictReader(f)] == [1.0, 4.0, 9.0]


@pytest.mark.parametrize("out, text", [
    ("{tmp}", "is a folder"),
    ("{tmp}/spec.toml/x.csv", "which is a file"),
    ("/proc/x.csv", "is not writable"),
])
def test_bad_out_is_refused_before_any_case(tmp_path, out, text, monkeypatch):
    (tmp_path / "breakout.py").write_text("def Task(params):\n    raise SystemExit('ran')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC + f'[parameters]\nfolder = "{tmp_path}"\n')
    with pytest.raises(InputError, match=text):
        SweepMain(spec, outPath=out.format(tmp=tmp_path), noCache=True, log=lambda s: None)
