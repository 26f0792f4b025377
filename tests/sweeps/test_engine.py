"""RunSweep: equality with a direct loop, resume from the cache, failures, CSV, input checks,
case generators."""

import csv
import json
import math

import numpy as np
import pytest

from exurotor.errors import InputError
from exurotor.sweeps import CaseKey, GridCases, MonteCarloCases, RunSweep
from exurotor.sweeps.tasks import CampbellTask, LogDecTask, ModelToken

RIGID = {"mass": 10.0, "polarInertia": 0.08, "diametralInertia": 0.04,
         "bearings": [{"axialPosition": -0.2, "kxx": 1e6, "kyy": 1.2e6, "cxx": 80.0, "cyy": 80.0},
                      {"axialPosition": 0.25, "kxx": 1.5e6, "kyy": 1e6, "kxy": 1e5, "kyx": -1e5,
                       "cxx": 60.0, "cyy": 60.0}]}

# call log of the counting task (serial runs only: same process)
CALLS = []
STOP = {"at": None, "fail": None}


def CountingTask(params):
    x = params["x"]
    if STOP["at"] is not None and x == STOP["at"]:
        raise KeyboardInterrupt  # stands for Ctrl-C / a killed run in the middle of the study
    CALLS.append(x)
    if STOP["fail"] is not None and x == STOP["fail"]:
        raise ValueError(f"no solution for x = {x}")
    return {"y": math.sqrt(x) / 3.0, "v": np.array([x, x / 7.0]), "n": int(x) * 2}


def _Direct(task, cases):
    return [task(dict(c)) for c in cases]


def _Equal(result, direct):
    for i, d in enumerate(direct):
        for k, v in d.items():
            assert np.array_equal(result.outputs[k][i], np.asarray(v)), (i, k)


@pytest.fixture(autouse=True)
def _Reset():
    CALLS.clear()
    STOP.update(at=None, fail=None)


def test_serial_sweep_equals_direct_loop_exactly():
    cases = GridCases({"bearing.kxx": [8e5, 1.6e6]}, base={"rigid": RIGID, "nModes": 4},
                      speeds=[0.0, 500.0, 1500.0])
    res = RunSweep(CampbellTask, cases, progress=False)
    # the same function on the same plain data: bit-identical, so exact comparison
    _Equal(res, _Direct(CampbellTask, cases))
    assert res.outputs["frequency_Hz"].shape == (6, 4)
    assert res.parameters["speed"].tolist() == [0.0, 500.0, 1500.0] * 2
    assert res.parameters["bearing.kxx"].tolist() == [8e5] * 3 + [1.6e6] * 3
    assert not res.failed and res.nComputed == 6


def test_resume_after_interruption_recomputes_nothing(tmp_path):
    cases = GridCases({"x": [float(i) for i in range(10)]})
    STOP["at"] = 6.0
    with pytest.raises(KeyboardInterrupt):
        RunSweep(CountingTask, cases, cacheDir=tmp_path, progress=False)
    assert CALLS == [0.0, 1.0, 2.0, 3.0, 4.0, 5.0]
    assert len(list(tmp_path.glob("*.json"))) == 6  # one file per completed case
    STOP["at"] = None
    CALLS.clear()
    res = RunSweep(CountingTask, cases, cacheDir=tmp_path, progress=False)
    assert CALLS == [6.0, 7.0, 8.0, 9.0]  # only the cases the interruption left
    assert res.cached.tolist() == [True] * 6 + [False] * 4
    CALLS.clear()
    again = RunSweep(CountingTask, cases, cacheDir=tmp_path, progress=False)
    assert CALLS == [] and again.nComputed == 0
    # cached values come back exactly (JSON floats by repr round-trip; dtype kept)
    _Equal(again, _Direct(CountingTask, cases))
    assert again.outputs["n"].dtype.kind == "i"


def test_failing_case_is_recorded_and_others_finish(tmp_path):
    STOP["fail"] = 3.0
    cases = GridCases({"x": [1.0, 2.0, 3.0, 4.0]})
    res = RunSweep(CountingTask, cases, cacheDir=tmp_path, progress=False)
    assert res.failed == [2]
    assert res.status.tolist() == ["ok", "ok", "failed", "ok"]
    assert res.errors[2].startswith("ValueError: no solution for x = 3.0")
    assert np.isnan(res.outputs["y"][2]) and np.all(np.isnan(res.outputs["v"][2]))
    ok = [0, 1, 3]
    assert res.outputs["y"][ok].tolist() == [math.sqrt(x) / 3.0 for x in (1.0, 2.0, 4.0)]
    # a failed case is not cached: the next run retries it alone
    CALLS.clear()
    STOP["fail"] = None
    res2 = RunSweep(CountingTask, cases, cacheDir=tmp_path, progress=False)
    assert CALLS == [3.0] and not res2.failed


def test_csv_content(tmp_path):
    STOP["fail"] = 2.0
    cases = GridCases({"x": [1.0, 2.0, 5.0]}, base={"label": "a"})
    res = RunSweep(CountingTask, cases, progress=False)
    path = res.ToCsv(tmp_path / "out" / "sweep.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == ["case", "label", "x", "y", "v[0]", "v[1]", "n", "status", "error"]
    assert len(rows) == 3
    # floats are written with repr: reading them back gives the very same numbers
    assert float(rows[2]["y"]) == math.sqrt(5.0) / 3.0
    assert float(rows[2]["v[1]"]) == 5.0 / 7.0
    assert rows[1]["y"] == "" and rows[1]["status"] == "failed"
    assert rows[1]["error"].startswith("ValueError: no solution for x = 2.0")
    assert rows[0]["label"] == "a" and rows[0]["error"] == ""
    assert not list((tmp_path / "out").glob(".*.tmp"))  # atomic write left no temporary


def test_bad_input_raises_before_any_task_runs():
    with pytest.raises(InputError, match="cases: is empty"):
        RunSweep(CountingTask, [], progress=False)
    with pytest.raises(InputError, match=r"cases\[1\]\['x'\] = <object"):
        RunSweep(CountingTask, [{"x": 1.0}, {"x": object()}], progress=False)
    with pytest.raises(InputError, match=r"cases\[0\] = 3"):
        RunSweep(CountingTask, [3], progress=False)
    with pytest.raises(InputError, match="must be finite"):
        RunSweep(CountingTask, [{"x": math.nan}], progress=False)
    with pytest.raises(InputError, match="task = 5"):
        RunSweep(5, [{"x": 1.0}], progress=False)
    assert CALLS == []
    # the task's own check runs for all cases first: the bad one is the last, nothing runs
    good = {"rigid": RIGID, "speed": 0.0}
    with pytest.raises(InputError, match=r"bearing\[2\]\.kxx: bearing index 2: allowed range \[0, 1\]"):
        RunSweep(CampbellTask, [good, dict(good, **{"bearing[2].kxx": 1e6})], progress=False)
    with pytest.raises(InputError, match="nModes = 0"):
        RunSweep(LogDecTask, [dict(good, nModes=0)], progress=False)
    with pytest.raises(InputError, match="unknown parameter"):
        RunSweep(LogDecTask, [dict(good, stifness=1.0)], progress=False)


def test_unpicklable_task_is_refused_for_an_executor():
    from concurrent.futures import ThreadPoolExecutor
    with ThreadPoolExecutor(1) as ex:
        with pytest.raises(InputError, match="cannot be pickled"):
            RunSweep(lambda p: {"y": 1.0}, [{"x": 1.0}], executor=ex, progress=False)


def test_damaged_cache_file_is_recomputed(tmp_path):
    cases = [{"x": 4.0}]
    RunSweep(CountingTask, cases, cacheDir=tmp_path, progress=False)
    f = next(tmp_path.glob("*.json"))
    f.write_text('{"version": 1, "key": "tr')  # half-written by a killed process
    CALLS.clear()
    res = RunSweep(CountingTask, cases, cacheDir=tmp_path, progress=False)
    assert CALLS == [4.0] and res.outputs["y"][0] == 2.0 / 3.0
    assert json.loads(f.read_text())["result"]["y"] == 2.0 / 3.0


def test_case_key_is_stable_and_specific(tmp_path):
    a = CaseKey(CountingTask, {"x": 1.0, "b": [1, 2]})
    assert a == CaseKey(CountingTask, {"b": [1, 2], "x": 1.0})  # dict order does not matter
    assert a == CaseKey(CountingTask, {"x": np.float64(1.0), "b": np.array([1, 2])})
    assert a != CaseKey(CountingTask, {"x": 1.0000000000000002, "b": [1, 2]})
    assert a != CaseKey(CampbellTask, {"x": 1.0, "b": [1, 2]})
    model = tmp_path / "m.toml"
    model.write_text("a = 1\n")
    t1 = ModelToken({"model": str(model)})
    model.write_text("a = 2\n")
    assert ModelToken({"model": str(model)}) != t1  # an edited model file invalidates the cache


def test_grid_cases_order_and_checks():
    cs = GridCases({"a": [1, 2], "b": [10, 20, 30]}, base={"c": "k"}, speeds=[0.0, 5.0])
    assert len(cs) == 12
    assert [(c["a"], c["b"], c["speed"]) for c in cs[:3]] == [(1, 10, 0.0), (1, 10, 5.0), (1, 20, 0.0)]
    assert all(c["c"] == "k" for c in cs)
    with pytest.raises(InputError, match=r"grid\['a'\]: is empty"):
        GridCases({"a": []})
    with pytest.raises(InputError, match="give it in one place only"):
        GridCases({"a": [1]}, base={"a": 2})
    with pytest.raises(InputError, match="must be a list"):
        GridCases({"a": 3.0})


def test_monte_carlo_reproducible_and_distributed_as_asked():
    d = {"k": {"kind": "normal", "mean": 2.0, "std": 0.5},
         "c": {"kind": "lognormal", "median": 1.0, "sigma": 0.3},
         "u": {"kind": "uniform", "low": -1.0, "high": 3.0}}
    n = 4000
    a = MonteCarloCases({"fixed": 1}, d, n, seed=11)
    b = MonteCarloCases({"fixed": 1}, dict(reversed(list(d.items()))), n, seed=11)
    assert a == b  # same seed: same samples, whatever the dict order
    c = MonteCarloCases({"fixed": 1}, d, n, seed=12)
    assert a[0]["k"] != c[0]["k"]
    only = MonteCarloCases({}, {"k": d["k"]}, n, seed=11)
    assert [x["k"] for x in only] == [x["k"] for x in a]  # other parameters do not shift the stream
    k = np.array([x["k"] for x in a])
    ln = np.log([x["c"] for x in a])
    u = np.array([x["u"] for x in a])
    # sample means within 4 standard errors of the requested values (false alarm ~ 6e-5)
    assert abs(k.mean() - 2.0) < 4 * 0.5 / math.sqrt(n)
    assert abs(ln.mean() - 0.0) < 4 * 0.3 / math.sqrt(n)
    assert abs(u.mean() - 1.0) < 4 * (4.0 / math.sqrt(12)) / math.sqrt(n)
    # sample standard deviation within 5 % (its standard error is ~1.1 % at n = 4000)
    assert abs(k.std() / 0.5 - 1.0) < 0.05 and abs(ln.std() / 0.3 - 1.0) < 0.05
    assert u.min() >= -1.0 and u.max() < 3.0
    assert [x["sample"] for x in a[:3]] == [0, 1, 2]
    with pytest.raises(InputError, match="kind = 'gamma'"):
        MonteCarloCases({}, {"k": {"kind": "gamma"}}, 3, 1)
    with pytest.raises(InputError, match="missing 'std'"):
        MonteCarloCases({}, {"k": {"kind": "normal", "mean": 1.0}}, 3, 1)
    with pytest.raises(InputError, match="n = 0"):
        MonteCarloCases({}, {"k": d["k"]}, 0, 1)
