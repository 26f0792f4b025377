"""Seed 000: the matrix-path study functions (cases A and B, authority sweep)."""

import numpy as np
import pytest

from exurotor.control.oct.model import CostateGains, PassiveEnergy
from exurotor.machines.blower import LoadBlowerModel
from exurotor.studies.blower_matrix import CompareControls, ReductionMap, ReductionVsAuthority


@pytest.fixture(scope="module")
def r2():
    return LoadBlowerModel("R2")


def test_case_a_oct_equals_passive_near_resonance(r2):
    # case A sits at rho = omega_d / omega_n ~ 0.9998: the costate gain a ~ 2e-3 b, so the PMP law is
    # u = u_max almost everywhere and E_OCT = E_passive (resonance theorem; 1e-6 rel)
    A = CompareControls(r2, "A", nPieces=128, nPeriodsHistory=10)
    a, b = CostateGains(A["zeta"], A["rho"], A["wMax"])
    assert abs(a) < 1e-2 * b                          # a / b = (1 - rho^2) / (2 (zeta + w)) ~ 2e-3
    assert A["octVsPassive"] == pytest.approx(1.0, abs=1e-6)
    assert A["octDuty"] == pytest.approx(1.0, abs=1e-6)
    # passive vs none: closed form of the SDOF energies
    assert A["passiveVsNone"] == pytest.approx(PassiveEnergy(A["zeta"], A["rho"], A["wMax"]) /
                                               PassiveEnergy(A["zeta"], A["rho"], 0.0), rel=1e-12)


def test_case_b_comparison(r2):
    # case B: item 23 (0.9777 +- 0.002); numerical optimisation (32 pieces) between OCT and passive;
    # the open-loop histories from rest end at the steady-state energies (1e-3: 40 periods of decay)
    B = CompareControls(r2, "B", nPieces=256, nPeriodsHistory=400)
    assert B["octVsPassive"] == pytest.approx(0.9777, abs=0.002)
    assert B["energyOCT"] <= B["energyNumOpt"] * (1 + 1e-9) <= B["energyPassive"] * (1 + 1e-9)
    assert B["energyPassive"] <= B["energyNone"]
    h = B["history"]["energyJ"]
    assert h["passive"][-1] == pytest.approx(B["energyPassiveJ"], rel=1e-3)
    assert h["none"][-1] == pytest.approx(B["energyNoneJ"], rel=1e-3)
    assert h["oct"][-1] == pytest.approx(B["energyOCTJ"], rel=1e-3)


def test_reduction_grows_with_authority(r2):
    # case B: the OCT gain over passive grows monotonically with the damper authority
    r = ReductionVsAuthority(r2, "B", factors=(0.5, 1.0, 4.0), nPieces=64)
    assert np.all(np.diff(r["octVsPassive"]) < 0)
    assert r["wMax"][1] == pytest.approx(0.14896, rel=1e-3)       # item 23's authority


def test_reduction_map_resonance_column():
    # at rho = 1 the ratio is exactly 1 for every authority (resonance theorem, 1e-9)
    m = ReductionMap(0.02, rhos=(1.0, 2.0), wMaxs=(0.05, 0.5), nPieces=64)
    assert np.allclose(np.array(m["ratio"])[:, 0], 1.0, atol=1e-9)
    assert np.all(np.array(m["ratio"])[:, 1] < 1.0)
