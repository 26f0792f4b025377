"""Static, UCS and level I of a ROSS-saved rotor against ROSS 3.1.0's own results on the same file
(stored from a ROSS run: tests/model/data/make_ross_fixtures.py; ROSS is not needed here)."""

import json
import warnings
from pathlib import Path

import numpy as np
import pytest

from exurotor.analysis.stability import LevelOneStability
from exurotor.analysis.static import StaticAnalysis
from exurotor.analysis.ucs import UndampedCriticalSpeedMap
from exurotor.model.rossio import LoadRossRotor, RossImportWarning

DATA = Path(__file__).resolve().parents[1] / "model" / "data"
REF = json.loads((DATA / "ross_rotor_no_pedestal_analyses.json").read_text())


def _Rotor():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RossImportWarning)
        return LoadRossRotor(DATA / REF["file"])


def test_static_bearing_forces_as_ross():
    # ROSS's run_static carries the weight on the two bearings (seals left out): statically
    # determinate, so the reactions test the weights and positions of all 24 elements and 4 discs;
    # measured 2e-14
    rotor = _Rotor()
    names = [b.name for b in rotor.bearings]
    res = StaticAnalysis(rotor, gravity=(0.0, REF["static"]["gravity_m_s2"], 0.0),
                         supports=[names.index("Journal bearing DE"), names.index("Journal bearing NDE")])
    ref = list(REF["static"]["bearingForces_N"].values())           # ROSS orders by node
    assert [r["force_N"][1] for r in res.reactions] == pytest.approx(ref, rel=1e-10)
    assert "Balance piston seal" in res.notes[0]


def test_ucs_as_ross():
    # ROSS run_ucs: isotropic springs at the bearings (seals left out), speed 0; measured 1.6e-10
    rotor = _Rotor()
    ucs = UndampedCriticalSpeedMap(rotor, REF["ucs"]["stiffnesses_N_m"], nModes=4, bearings=[0, 1])
    np.testing.assert_allclose(ucs.frequencies, REF["ucs"]["naturalFrequencies_rad_s"], rtol=1e-8)


def test_level_one_log_decrements_as_ross():
    # ROSS run_level1 at 1000 rad/s, Q at node 10; this rotor is already unstable there (the
    # seals' cross-coupling), which both codes show; measured 1e-10 in log dec
    rotor = _Rotor()
    l1 = REF["level1"]
    res = LevelOneStability(rotor, l1["speed_rad_s"], [l1["node"]], crossCouplings=l1["crossCouplings_N_m"])
    np.testing.assert_allclose(res.logDecrements, l1["logDecrements"], rtol=0, atol=1e-8)
    assert res.q0 == 0.0 and "unstable without cross-coupling" in " ".join(res.notes)
