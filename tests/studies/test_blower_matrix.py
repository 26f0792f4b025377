"""Seed 000: the matrix-path study functions (cases A and B, authority sweep)."""

import numpy as np
import pytest

from exurotor.control.oct.model import CostateGains, PassiveEnergy
from exurotor.machines.blower import LoadBlowerModel
from exurotor.studies.blower_matrix import (AuthorityForReduction, CompareControls, ModalCase, ReductionMap,
                                           ReductionVsAuthority)
from exurotor.units import RpmToRadPerS


@pytest.fixture(scope="module")
def r2():
    return LoadBlowerModel("R2")


def test_case_a_oct_equals_passive_near_resonance(r2):
    # case A at resonance sits at rho = omega_d / omega_n ~ 0.9998: the costate gain a ~ 2e-3 b, so the
    # PMP law is u = u_max almost everywhere and E_OCT = E_passive (resonance theorem; 1e-6 rel)
    A = CompareControls(r2, "A_resonance", nPieces=128, nPeriodsHistory=10)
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


def test_case_a_is_forced_at_the_shaft_speed(r2):
    # the paper's eq. (3): modal force f cos(Omega t - phi) at the shaft speed; 1B at 3080 rpm is 6.1 Hz,
    # so rho = Omega / omega_n = (3080 / 60) / 6.1 within the damping shift (1e-3)
    A = ModalCase(r2, "A")
    assert A["frequency"] == pytest.approx(RpmToRadPerS(3080.0), rel=1e-15)
    assert A["rho"] == pytest.approx((3080.0 / 60.0) / 6.1, rel=1e-3)
    Ar = ModalCase(r2, "A_resonance")
    assert Ar["rho"] == pytest.approx(1.0, abs=1e-3)
    # same mode, same station, same force: the two readings differ only in the forcing frequency
    assert A["mass"] == pytest.approx(Ar["mass"], rel=1e-12) and A["wMax"] == pytest.approx(Ar["wMax"], rel=1e-12)


def test_authority_for_reduction_inverts_the_curve(r2):
    # the returned authority, fed back as c_MR,max, gives the target reduction (Brent xtol 1e-5 in
    # log c: ~1e-4 of the target); a target above the curve's maximum is reported as not reached
    a = AuthorityForReduction(r2, "B", targets=(5.0, 99.0), bounds=(500.0, 5e4), nGrid=5, nPieces=32)
    c5 = a["cMax_Ns_per_m"]["energy"]["5"]
    assert 500.0 < c5 < 5e4
    from exurotor.control.oct.periodic import PeriodicOCT
    m = ModalCase(r2, "B", mrfMax=c5)                    # the same direct method, 32 pieces, no polish
    e = PeriodicOCT(m["zeta"], m["rho"], m["wMax"], nPieces=32, polish=False).energy
    assert 100 * (1 - e / PassiveEnergy(m["zeta"], m["rho"], m["wMax"])) == pytest.approx(5.0, rel=1e-3)
    assert a["cMax_Ns_per_m"]["energy"]["99"] is None
    # amplitude reduction = 1 - sqrt(energy ratio): always smaller, so a larger authority is needed
    assert a["maxReductionPercent"]["amplitude"] < a["maxReductionPercent"]["energy"]
