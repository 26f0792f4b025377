"""Coefficient tables (cache, interpolation) and the rational state-space fit."""

import numpy as np
import pytest

from exurotor.errors import InputError
from exurotor.reynolds.grid import Grid
from exurotor.reynolds.modelfile import LoadGasBearing
from exurotor.reynolds.perturbation import DynamicCoefficients
from exurotor.reynolds.rationalfit import RationalFit
from exurotor.reynolds.static import SolveStatic
from exurotor.reynolds.tables import CoefficientTable


@pytest.fixture(scope="module")
def seed():
    return LoadGasBearing("models/gas_bearing.toml")


def test_table_cache_and_interpolation(seed, tmp_path):
    w = np.linspace(0.0, 2 * np.pi * 1000, 11)
    kw = dict(position=(0.0, -0.2 * seed.clearance), grid=Grid(36, 12), cacheDir=tmp_path)
    t1 = CoefficientTable.Compute(seed, w, **kw)
    assert not t1.fromCache and len(list(tmp_path.glob("gasbearing-*.npz"))) == 1
    t2 = CoefficientTable.Compute(seed, w, **kw)
    assert t2.fromCache and t2.key == t1.key and np.array_equal(t2.stiffness, t1.stiffness)
    # any changed input -> another key
    t3 = CoefficientTable.Compute(seed, w, **{**kw, "position": (0.0, -0.21 * seed.clearance)})
    assert t3.key != t1.key
    # at a node the interpolation is the direct value; half-way it is within the linear-interpolation
    # error |f''| h^2/8 (checked against a direct solve: < 0.5 % for this smooth K(w))
    s = SolveStatic(seed, kw["position"], grid=kw["grid"])
    wm = 0.5 * (w[3] + w[4])
    r = DynamicCoefficients(s, [w[3], wm])
    K, D = t1.Interpolate(w[3])
    assert np.allclose(K, r.stiffness[0], rtol=1e-12) and np.allclose(D, r.damping[0], rtol=1e-12)
    K, D = t1.Interpolate(wm)
    assert np.max(np.abs(K - r.stiffness[1])) / np.max(np.abs(r.stiffness[1])) < 5e-3
    assert np.max(np.abs(D - r.damping[1])) / np.max(np.abs(r.damping[1])) < 5e-3
    with pytest.raises(InputError, match="outside the table"):
        t1.Interpolate(1e9)


def test_damaged_cache_file_is_recomputed(seed, tmp_path):
    w = [0.0, 100.0]
    kw = dict(position=(0.0, 0.0), grid=Grid(24, 8), cacheDir=tmp_path)
    t1 = CoefficientTable.Compute(seed, w, **kw)
    f = next(tmp_path.glob("gasbearing-*.npz"))
    f.write_bytes(b"garbage")
    t2 = CoefficientTable.Compute(seed, w, **kw)
    assert not t2.fromCache and np.allclose(t2.stiffness, t1.stiffness)


def test_rational_fit_recovers_known_model():
    # a 2-pole Maxwell model must be recovered (poles to 1e-6) from its own samples
    w = np.linspace(0, 2e4, 40)
    a = np.array([800.0, 6000.0])
    k0 = np.array([[2e6, 3e5], [-3e5, 2.5e6]])
    km = np.array([[[4e5, 1e5], [0.0, 5e5]], [[8e5, -2e5], [1e5, 6e5]]])
    s = 1j * w[:, None, None]
    Z = k0 + s / (s + a[0]) * km[0] + s / (s + a[1]) * km[1]
    f = RationalFit.Fit(w, Z, nPoles=2)
    assert np.allclose(f.poles, a, rtol=1e-6)
    assert f.fitError < 1e-8


def test_rational_fit_of_gas_bearing_and_realisations(seed):
    s = SolveStatic(seed, (0.0, -0.2 * seed.clearance), grid=Grid(36, 12))
    w = np.linspace(0.0, 2 * np.pi * 2000, 30)
    r = DynamicCoefficients(s, w)
    f = RationalFit.Fit(w, r.impedance, nPoles=3)
    assert f.fitError < 1e-2                    # 3 poles fit the 0-2 kHz curves to < 1 %
    assert np.all(f.poles > 0)                  # stable
    # the state-space realisation reproduces the fit: F/x = D + C (sI - A)^-1 B = -Z(s)
    ss = f.StateSpace()
    for om in (0.0, 700.0, 9000.0):
        G = ss["D"] + ss["C"] @ np.linalg.solve(1j * om * np.eye(f.nStates) - ss["A"], ss["B"])
        assert np.allclose(-G, f.Evaluate(om)[0], rtol=1e-10, atol=1e-6)
    # second-order blocks: eliminate w from  Mww w'' + Dww w' + Dwx x' = 0  and recover Z(s)
    blk = f.SecondOrderBlocks()
    for om in (350.0, 5000.0):
        sI = 1j * om
        wx = -np.linalg.solve(sI ** 2 * blk["Mww"] + sI * blk["Dww"], sI * blk["Dwx"])
        Zs = blk["Kxx"] + blk["Kxw"] @ wx
        assert np.allclose(Zs, f.Evaluate(om)[0], rtol=1e-10, atol=1e-6)
    # zero-frequency limit of D of the fit equals the exact D(0) within the fit error
    K0, D0 = f.StiffnessDamping([0.0])
    assert np.max(np.abs(D0[0] - r.damping[0])) / np.max(np.abs(r.damping[0])) < 5e-2


def test_table_at_load_equilibrium_per_speed(seed):
    # each speed row is computed at the equilibrium under the load: a fresh solve there balances it
    load = (0.0, -20.0)
    t = CoefficientTable.Compute(seed, [0.0, 300.0], speeds=[0.0, 400.0], load=load, grid=Grid(24, 8),
                                 useCache=False)
    for k, om in enumerate(t.speeds):
        s = SolveStatic(seed, t.positions[k], speed=om, grid=Grid(24, 8))
        assert np.linalg.norm(s.force + np.array(load)) < 1e-6
    K, D = t.Interpolate(150.0, speed=200.0)          # bilinear: mean of the four corners here
    assert np.allclose(K, t.stiffness.mean(axis=(0, 1)), rtol=1e-12)
