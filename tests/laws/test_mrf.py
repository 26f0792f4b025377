"""Seed 000: MRF damper law and the blower model loader."""

import numpy as np
import pytest

from exurotor.errors import InputError
from exurotor.laws.base import LateralLaw
from exurotor.laws.mrf import MRFDamper
from exurotor.machines.blower import LoadBlowerModel


def test_force_and_saturation():
    # F = -c_MR(u) v in both directions, u clipped to [0, uMax] (closed form of the linear map)
    d = MRFDamper(maxCurrent=2.0, coefficientSlope=1000.0, zeroCurrentCoefficient=50.0)
    assert d.usesControl is True
    assert d.Force(1e-3, 2e-3, 0.01, -0.03, u=1.2) == pytest.approx((-0.01 * 1250.0, 0.03 * 1250.0), rel=1e-15)
    assert d.Force(0, 0, 0.01, 0.0, u=7.0)[0] == pytest.approx(-0.01 * 2050.0, rel=1e-15)
    assert d.Force(0, 0, 0.01, 0.0, u=-3.0)[0] == pytest.approx(-0.01 * 50.0, rel=1e-15)
    assert d.maxCoefficient == 2050.0
    assert d.CurrentForCoefficient(1050.0) == pytest.approx(1.0, rel=1e-15)


def test_saturating_map():
    # c = c0 + s Is tanh(I / Is): slope s at I = 0, inverse map round trip
    d = MRFDamper(maxCurrent=2.0, coefficientSlope=1000.0, saturationCurrent=1.0)
    h = 1e-7
    assert (d.Coefficient(h) - d.Coefficient(0.0)) / h == pytest.approx(1000.0, rel=1e-6)
    assert d.maxCoefficient == pytest.approx(1000.0 * np.tanh(2.0), rel=1e-15)
    assert d.CurrentForCoefficient(d.Coefficient(0.7)) == pytest.approx(0.7, rel=1e-12)


@pytest.mark.parametrize("u", [0.0, 0.8, 2.0, 3.5])
def test_linearization_vs_finite_differences(u):
    # closed-form Linearization against the base class's central differences of Force (1e-6 rel)
    for d in (MRFDamper(2.0, 1000.0), MRFDamper(2.0, 1000.0, 20.0, saturationCurrent=0.5)):
        K, C = d.Linearization(speed=300.0, u=u)
        Kf, Cf = LateralLaw.Linearization(d, speed=300.0, u=u)
        assert np.max(np.abs(K - Kf)) < 1e-6 * max(1.0, np.max(np.abs(C)))
        assert np.max(np.abs(C - Cf)) <= 1e-6 * max(1.0, np.max(np.abs(C)))


def test_symbolic_recording_matches_float():
    # the same Force code records with exudyn.symbolic (ops.min/max/tanh) and gives the float value
    exu = pytest.importorskip("exudyn")
    es = exu.symbolic
    for d in (MRFDamper(2.0, 1000.0, 10.0), MRFDamper(2.0, 1000.0, saturationCurrent=1.5)):
        for u in (-1.0, 0.6, 2.7):
            fx, fy = d.Force(es.Real(0.0), es.Real(0.0), es.Real(0.02), es.Real(-0.05), u=es.Real(u), ops=es)
            gx, gy = d.Force(0.0, 0.0, 0.02, -0.05, u=u)
            assert float(fx.Evaluate()) == pytest.approx(gx, rel=1e-14)
            assert float(fy.Evaluate()) == pytest.approx(gy, rel=1e-14)


def test_mrf_bad_inputs():
    with pytest.raises(InputError, match="maxCurrent"):
        MRFDamper(maxCurrent=0.0, coefficientSlope=1.0)
    with pytest.raises(InputError, match="coefficientSlope"):
        MRFDamper(maxCurrent=1.0, coefficientSlope=-1.0)
    with pytest.raises(InputError, match="coefficient"):
        MRFDamper(1.0, 100.0).CurrentForCoefficient(500.0)


def test_loader_mrf_and_passive_rotor():
    # the model file's damper: c_MR in [0, 2000] N s/m at bearing 1; Rotor(c) adds c T^T T to C
    b = LoadBlowerModel("R2")
    assert b.mrf.maxCoefficient == 2000.0 and b.mrf.minCoefficient == 0.0
    assert b.mrfPosition == b.rotor.bearings[0].axialPosition
    C0 = b.rotor.Matrices(0.0).C
    C1 = b.Rotor(mrfCoefficient=750.0).Matrices(0.0).C
    assert np.max(np.abs(C1 - C0 - b.MrfDampingMatrix(750.0))) < 1e-12 * np.max(np.abs(C1))
    # the MRF law's linearisation is the same isotropic damping block
    _, Cl = b.mrf.Linearization(u=0.75)
    T = b.mrfStation
    assert np.max(np.abs(T.T @ Cl @ T - b.MrfDampingMatrix(750.0))) < 1e-12


def test_directional_damper_one_current_per_direction():
    # each direction on its own current, both on the same current-to-coefficient map; one current
    # (a scalar) is the isotropic damper; the linearisation is the exact diagonal
    from exurotor.laws.mrf import DirectionalMRFDamper, MRFDamper
    base = MRFDamper(maxCurrent=2.0, coefficientSlope=1000.0, zeroCurrentCoefficient=50.0, saturationCurrent=1.5)
    d = DirectionalMRFDamper.FromDamper(base)
    fx, fy = d.Force(0.0, 0.0, 0.01, -0.02, u=(1.5, 0.3))
    assert fx == -base.Coefficient(1.5) * 0.01 and fy == base.Coefficient(0.3) * 0.02
    assert d.Force(0.0, 0.0, 0.01, -0.02, u=0.7) == base.Force(0.0, 0.0, 0.01, -0.02, u=0.7)
    K, C = d.Linearization(u=(2.5, 0.0))                # 2.5 A saturates at I_max
    assert not K.any() and C[0, 0] == base.maxCoefficient and C[1, 1] == 50.0 and C[0, 1] == C[1, 0] == 0.0
