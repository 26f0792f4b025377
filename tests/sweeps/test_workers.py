"""A sweep's workers end with it: SIGKILL of the sweep, Ctrl-C and SIGTERM leave no process and no
KeyboardInterrupt traceback behind."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from exurotor.sweeps.workers import WATCH_INTERVAL_S

SLOW_TASK = '''
import os, time
def SlowTask(params):
    with open(params["pidFolder"] + f"/{os.getpid()}", "w"):
        pass
    time.sleep(60.0)
    return {"y": 1.0}
'''

SPEC = """
[sweep]
task = "slowtask:SlowTask"
output = "out.csv"
progress = false
[executor]
kind = "{kind}"
workers = 2
[parameters]
pidFolder = "{pids}"
[grid]
x = [1.0, 2.0, 3.0, 4.0]
"""


def _Alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # a zombie has exited; only its parent's wait is missing
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except OSError:
        return False


def _StartSweep(tmp_path, kind="processes"):
    """``exurotor sweep`` of four 60 s cases on two workers, started as a user would."""
    pids = tmp_path / "pids"
    pids.mkdir()
    (tmp_path / "slowtask.py").write_text(SLOW_TASK)
    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC.format(kind=kind, pids=str(pids)))
    env = dict(os.environ, PYTHONPATH=str(tmp_path))
    # Ctrl-C as in a terminal: a test run in the background may have SIGINT ignored, which a child inherits
    proc = subprocess.Popen([sys.executable, "-m", "exurotor.cli", "sweep", str(spec), "--no-cache"],
                            stderr=subprocess.PIPE, text=True, start_new_session=True, env=env, cwd=tmp_path,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 120.0
    while len(list(pids.iterdir())) < 2:  # both workers run a case
        if proc.poll() is not None or time.monotonic() > deadline:
            proc.kill()
            pytest.fail(f"the sweep did not start its workers: {proc.communicate()[1]}")
        time.sleep(0.1)
    return proc, [int(p.name) for p in pids.iterdir()]


def _WaitGone(pids, seconds):
    deadline = time.monotonic() + seconds
    while any(_Alive(p) for p in pids) and time.monotonic() < deadline:
        time.sleep(0.1)
    return [p for p in pids if _Alive(p)]


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="/proc and PR_SET_PDEATHSIG")
def test_workers_die_with_a_killed_sweep(tmp_path):
    proc, workers = _StartSweep(tmp_path)
    os.kill(proc.pid, signal.SIGKILL)  # no cleanup code of the sweep runs
    proc.wait(timeout=30)
    left = _WaitGone(workers, 3 * WATCH_INTERVAL_S + 5.0)
    for p in left:  # do not leave them running if the check fails
        os.kill(p, signal.SIGKILL)
    assert not left, f"workers {left} outlived the killed sweep"


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="/proc")
@pytest.mark.parametrize("kind, sig, group, status", [("processes", signal.SIGINT, True, 130),
                                                      ("processes", signal.SIGTERM, False, 143),
                                                      ("dask", signal.SIGINT, True, 130)])
def test_interrupted_sweep_stops_its_workers_in_one_line(tmp_path, kind, sig, group, status):
    if kind == "dask":
        pytest.importorskip("distributed")
    proc, workers = _StartSweep(tmp_path, kind)
    # Ctrl-C goes to the terminal's whole process group; `kill PID` to the sweep only
    (os.killpg if group else os.kill)(proc.pid, sig)
    try:
        proc.wait(timeout=30)  # not the 60 s the running cases would take
    finally:
        left = _WaitGone(workers, 10.0)
        for p in left:
            os.kill(p, signal.SIGKILL)
    err = proc.stderr.read()
    assert not left, f"workers {left} still running"
    assert proc.returncode == status, err
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err
    assert err.strip().splitlines()[-1].startswith("exurotor: interrupted"), err
