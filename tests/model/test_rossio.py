"""ROSS rotor files: the compressor-like rotor saved by ROSS 3.1.0 gives ROSS's lateral modes.

The reference numbers (tests/model/data/ross_compressor_modes.json) are ROSS's own
``run_modal`` on the same file (how: tests/model/data/make_ross_fixtures.py, docs/ross.md); ROSS
is not needed to run these tests.
"""

import json
import math
import warnings
from pathlib import Path

import numpy as np
import pytest

from exurotor import LoadRossRotor
from exurotor.analysis.modalanalysis import ModalAnalysis
from exurotor.errors import ModelFileError
from exurotor.model.modelio import LoadRotorModel, SaveRotorModel
from exurotor.model.rossio import (HutchinsonShearCoefficient, LoadRotorFile, RossImportWarning,
                                   RossPedestal)
from exurotor.model.shaft import LayeredShaftElement

DATA = Path(__file__).parent / "data"
COMPRESSOR = DATA / "ross_compressor.toml"
NO_PEDESTAL = DATA / "ross_rotor_no_pedestal.toml"


def _Load(path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RossImportWarning)
        return LoadRossRotor(path)


def _RossEigenvalues(entry):
    wn = np.array(entry["naturalFrequencies_rad_s"])
    wd = np.array(entry["dampedFrequencies_rad_s"])
    ld = np.array(entry["logDecrements"])
    zeta = ld / np.sqrt(4.0 * math.pi ** 2 + ld ** 2)
    return -zeta * wn + 1j * wd


def test_compressor_rotor_gives_ross_lateral_modes():
    # 20 spans (2 tapered, 4 layered: 3 mass-only hubs and a sleeve), 4 discs by m/Id/Ip, a journal
    # bearing and two seals with speed tables, one bearing on a pedestal (n_link): ROSS's damped
    # modes at 400 and 1000 rad/s (table points). Measured agreement ~2e-8 relative in the complex
    # eigenvalue (the same Timoshenko element physics; differences are eigen-solver rounding on
    # matrices spanning 1e-3..1e9); tolerance 1e-6. A flipped gyroscopic or cross-coupling sign moves
    # these eigenvalues by >1e-3 (the 1000 rad/s set includes a slightly unstable mode, log dec -0.028).
    rotor = _Load(COMPRESSOR)
    ref = json.loads((DATA / "ross_compressor_modes.json").read_text())
    for entry in ref["modes"]:
        res = ModalAnalysis(rotor, entry["speed_rad_s"])
        for lam in _RossEigenvalues(entry):
            err = np.min(np.abs(res.eigenvalues - lam)) / abs(lam)
            assert err < 1e-6, (entry["speed_rad_s"], lam, err)
        # and the log decrement of the lightly damped modes, the number a stability check uses
        for wd, ld in zip(entry["dampedFrequencies_rad_s"], entry["logDecrements"]):
            j = np.argmin(np.abs(res.dampedFrequencies - wd))
            if abs(ld) < 2.0:
                assert res.logDecrements[j] == pytest.approx(ld, abs=1e-6)


def test_compressor_structure_is_mapped():
    rotor = _Load(COMPRESSOR)
    layered = [i for i, e in enumerate(rotor.shaft) if isinstance(e, LayeredShaftElement)]
    assert layered == [4, 7, 9, 11]
    assert sum(e.isTapered for e in rotor.shaft) == 2
    names = [getattr(b, "name", None) for b in rotor.bearings]
    assert names == ["Journal bearing DE", "Balance piston seal", "Eye seal", "Pedestal mass"]
    ped = rotor.bearings[-1]
    assert isinstance(ped, RossPedestal) and ped.node == 17 and ped.massX == 35.0
    assert rotor.ndof == 4 * 21 + 2            # shaft nodes 0..20 and the pedestal's x, y
    # masses: shaft (with layers) + discs; ROSS's layer and disc values are in the file
    assert rotor.mass == pytest.approx(sum(e.mass for e in rotor.shaft) + 71.0, rel=1e-12)


def test_ignored_entries_reported_in_one_line():
    with pytest.warns(RossImportWarning) as rec:
        LoadRossRotor(COMPRESSOR)
    msgs = [str(w.message) for w in rec if issubclass(w.category, RossImportWarning)]
    assert len(msgs) == 1 and "\n" not in msgs[0]
    assert "kzz" in msgs[0] and "ignored" in msgs[0]


def test_speed_outside_a_table_names_element_and_range():
    rotor = _Load(COMPRESSOR)
    with pytest.warns(UserWarning, match=r"'Journal bearing DE'.*1300 rad/s is above its coefficient "
                                         r"table \[0, 1200\] rad/s"):
        rotor.Matrices(1300.0)


def test_convert_writes_an_equivalent_exurotor_file(tmp_path):
    rotor = _Load(NO_PEDESTAL)
    out = SaveRotorModel(rotor, tmp_path / "converted.toml")
    back = LoadRotorModel(out)
    for s in (0.0, 500.0, 1100.0):
        A, B = rotor.Matrices(s).Dense(), back.Matrices(s).Dense()
        for X, Y in ((A.M, B.M), (A.K, B.K), (A.C, B.C), (A.G, B.G)):
            assert np.array_equal(X, Y)
    assert [b.name for b in back.bearings] == [b.name for b in rotor.bearings]
    # the file of either format loads through the detecting reader
    assert LoadRotorFile(out).ndof == LoadRotorFile(NO_PEDESTAL).ndof == rotor.ndof


def test_pedestal_cannot_be_written_says_so(tmp_path):
    from exurotor.errors import InputError
    with pytest.raises(InputError, match="cannot be written"):
        SaveRotorModel(_Load(COMPRESSOR), tmp_path / "x.toml")


_ROSS2 = '''ross_version = "2.0.0"
[parameters]
["ShaftElement_0"]
L = 0.25
idl = 0.0
odl = 0.05
n = {n0}
shear_method_calc = "{method}"
["ShaftElement_0".material]
name = "steel"
rho = 7810.0
E = 211e9
G_s = 81.2e9
["ShaftElement_1"]
L = 0.25
idl = 0.0
odl = 0.05
n = 1
axial_force = 100.0
["ShaftElement_1".material]
name = "steel"
rho = 7810.0
E = 211e9
G_s = 81.2e9
["DiskElement_0"]
n = 1
m = 10.0
Id = 0.1
Ip = 0.2
["BearingElement_0"]
n = 0
kxx = [1e6, 2e6]
kyy = [1e6, 2e6]
cxx = [10.0, 20.0]
frequency = [0.0, 100.0]
tag = "left"
["BearingElement_1"]
n = 2
kxx = 1e6
cxx = 0.0
'''


def test_ross2_frequency_table_is_a_speed_table(tmp_path):
    p = tmp_path / "r2.toml"
    p.write_text(_ROSS2.format(n0=0, method="cowper"))
    with pytest.warns(RossImportWarning, match="axial force/torque of 1 shaft element"):
        rotor = LoadRossRotor(p)
    b = rotor.bearings[0]
    assert b.name == "left" and b.isSpeedDependent
    assert b.Coefficients(100.0)[0][0, 0] == 2e6 and b.Coefficients(0.0)[1][0, 0] == 10.0
    # as in ROSS, an omitted kyy (cyy) is kxx (cxx)
    K, C = rotor.bearings[1].Coefficients(0.0)
    assert K[1, 1] == 1e6 and C[1, 1] == 0.0 and K[0, 1] == 0.0


def test_hutchinson_shear_coefficient():
    # Hutchinson (2001): solid circle 6(1+nu)^2/(7+12nu+4nu^2); nu = 0.3: 6*1.69/10.96 = 0.925182
    assert HutchinsonShearCoefficient(0.3) == pytest.approx(6 * 1.69 / 10.96, rel=1e-14)
    # nu = 0: 6/7 for any bore (as Cowper's)
    assert HutchinsonShearCoefficient(0.0, 0.0) == pytest.approx(6.0 / 7.0, rel=1e-14)


def test_bad_ross_files_are_named(tmp_path):
    p = tmp_path / "gap.toml"
    p.write_text(_ROSS2.format(n0=3, method="cowper"))
    with pytest.raises(ModelFileError, match=r"spans \[0, 2\] have no shaft element"):
        _Load(p)
    p.write_text(_ROSS2.format(n0=0, method="timoshenko"))
    with pytest.raises(ModelFileError, match=r"ShaftElement_0.shear_method_calc.*'cowper' or 'hutchinson'"):
        _Load(p)
    p.write_text('name = "not ross"\n')
    with pytest.raises(ModelFileError, match="not a ROSS rotor file"):
        LoadRossRotor(p)
