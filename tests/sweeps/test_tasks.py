"""Built-in sweep tasks against closed forms of a rigid rotor, and bearing overrides on an FE model."""

import math
from pathlib import Path

import numpy as np
import pytest

from exurotor.errors import InputError
from exurotor.sweeps.tasks import BuildSystem, CampbellTask, LogDecTask, UnbalanceTask

FE17 = str(Path(__file__).resolve().parents[2] / "models" / "fe17_benchmark.toml")

M, JD, A, K, C = 10.0, 0.04, 0.2, 1e6, 50.0


def _Rigid(polarInertia=0.0, c=C, unbalance=0.0):
    b = [{"axialPosition": z, "kxx": K, "kyy": K, "cxx": c, "cyy": c} for z in (-A, A)]
    return {"mass": M, "polarInertia": polarInertia, "diametralInertia": JD, "bearings": b,
            "unbalanceMagnitude": unbalance}


def test_campbell_task_rigid_rotor_closed_form():
    # symmetric bearings at +-a about the centre of mass: translation and tilt uncouple, and C is
    # proportional to K, so each mode is an exact SDOF oscillator
    out = CampbellTask({"rigid": _Rigid(), "speed": 0.0, "nModes": 4})
    wT, wR = math.sqrt(2 * K / M), math.sqrt(2 * K * A * A / JD)
    zT, zR = 2 * C / (2 * math.sqrt(2 * K * M)), 2 * C * A * A / (2 * math.sqrt(2 * K * A * A * JD))
    fd = [w * math.sqrt(1 - z * z) / (2 * math.pi) for w, z in ((wT, zT), (wT, zT), (wR, zR), (wR, zR))]
    # dense eigenvalues of a 8x8 state matrix: round-off ~1e-12 relative
    assert np.allclose(out["frequency_Hz"], fd, rtol=1e-10)
    assert np.allclose(out["dampingRatio"], [zT, zT, zR, zR], rtol=1e-8)
    assert np.allclose(out["logDec"], [2 * math.pi * z / math.sqrt(1 - z * z) for z in (zT, zT, zR, zR)], rtol=1e-8)


def test_campbell_task_gyroscopic_split_closed_form():
    # undamped tilt modes: Jd w^2 -+ Jp W w - kR = 0  ->  w = (+-Jp W + sqrt(Jp^2 W^2 + 4 Jd kR)) / (2 Jd)
    Jp, W, kR = 0.08, 500.0, 2 * K * A * A
    out = CampbellTask({"rigid": _Rigid(polarInertia=Jp, c=0.0), "speeds": [W], "nModes": 4})
    r = math.sqrt(Jp * Jp * W * W + 4 * JD * kR)
    wB, wF = (-Jp * W + r) / (2 * JD), (Jp * W + r) / (2 * JD)
    wT = math.sqrt(2 * K / M)
    ref = np.sort([wT, wT, wB, wF]) / (2 * math.pi)
    assert out["frequency_Hz"].shape == (1, 4)
    assert np.allclose(out["frequency_Hz"][0], ref, rtol=1e-10)  # eigen round-off only
    assert np.allclose(out["logDec"], 0.0, atol=1e-9)  # no damping


def test_logdec_task_picks_the_least_damped_mode():
    out = LogDecTask({"rigid": _Rigid(), "rpm": [0.0, 3000.0, 4], "nModes": 4})
    zT = 2 * C / (2 * math.sqrt(2 * K * M))
    zR = 2 * C * A * A / (2 * math.sqrt(2 * K * A * A * JD))
    z = min(zT, zR)  # Jp = 0: damping does not change with speed
    assert out["minLogDec"] == pytest.approx(2 * math.pi * z / math.sqrt(1 - z * z), rel=1e-8)
    assert out["stable"] is True
    wd = math.sqrt(2 * K / M) * math.sqrt(1 - zT * zT) if zT < zR else None
    assert out["minLogDecFrequency_Hz"] == pytest.approx(wd / (2 * math.pi), rel=1e-10)


def test_unbalance_task_rigid_rotor_closed_form():
    U = 1e-4
    p = {"rigid": _Rigid(unbalance=U), "rpm": [1000.0, 8000.0, 141], "node": 0}
    out = UnbalanceTask(p)
    W = np.linspace(1000.0, 8000.0, 141) * math.pi / 30.0
    X = U * W ** 2 / (2 * K - M * W ** 2 + 2j * C * W)  # translational SDOF at the centre of mass
    j = int(np.argmax(np.abs(X)))
    # linear solve of a 4x4 complex system: round-off only
    assert np.allclose(out["amplitude_m"], np.abs(X), rtol=1e-10)
    assert out["peakAmplitude_m"] == pytest.approx(abs(X[j]), rel=1e-10)
    assert out["peakSpeed"] == W[j]


def test_bearing_overrides_on_the_fe_model():
    base = BuildSystem({"model": FE17}).Matrices(0.0)
    mod = BuildSystem({"model": FE17, "bearing[1].kxxFactor": 3.0, "bearing.cyy": 500.0,
                       "bearing[0].kxy": 1e5}).Matrices(0.0)
    i1, i0 = 4 * 17, 0  # x of node 17 (bearing 1) and of node 0 (bearing 0)
    # file: bearing 1 kxx = 1e6, both cyy = 200 / 600, bearing 0 kxy = 0
    assert mod.K[i1, i1] - base.K[i1, i1] == pytest.approx(2e6, rel=1e-12)
    assert mod.K[0, 0] == base.K[0, 0]
    assert mod.C[1, 1] == 500.0 and mod.C[i1 + 1, i1 + 1] == 500.0 and base.C[i1 + 1, i1 + 1] == 600.0
    assert mod.K[i0, i0 + 1] - base.K[i0, i0 + 1] == pytest.approx(1e5, rel=1e-12)
    # the loaded model itself stays untouched for the next case in this process
    again = BuildSystem({"model": FE17}).Matrices(0.0)
    assert again.K[i1, i1] == base.K[i1, i1]


def test_case_copies_equal_a_freshly_loaded_model():
    # the cases' copies share the shaft and its assembled constant matrices; a case's overrides
    # must not reach the next case, and every matrix must equal that of a model loaded afresh
    from exurotor.model.modelio import LoadRotorModel
    first = BuildSystem({"model": FE17, "bearing[1].kxxFactor": 3.0, "bearing.cyy": 500.0})
    plain = BuildSystem({"model": FE17})
    assert first.shaft is plain.shaft and first.bearings is not plain.bearings
    for system, fresh in ((plain, LoadRotorModel(FE17)), (first, LoadRotorModel(FE17))):
        if system is first:
            fresh.bearings[1] = type(fresh.bearings[1])(**{**fresh.bearings[1].AsDict(), "kxx": 3e6})
            for i, b in enumerate(fresh.bearings):
                fresh.bearings[i] = type(b)(**{**b.AsDict(), "cyy": 500.0})
        a, b = system.Matrices(1000.0), fresh.Matrices(1000.0)
        for name in "MKCG":
            assert abs(getattr(a, name) - getattr(b, name)).max() == 0.0, name


def test_task_checks_name_the_parameter():
    good = {"rigid": _Rigid(), "speed": 0.0}
    with pytest.raises(InputError, match="speeds: give exactly one of"):
        CampbellTask.Check(dict(good, rpm=[0.0, 1.0, 2]))
    with pytest.raises(InputError, match="model: give exactly one of"):
        CampbellTask.Check({"speed": 0.0})
    with pytest.raises(InputError, match="model = '/nonexistent.toml': file not found"):
        LogDecTask.Check({"model": "/nonexistent.toml", "speed": 0.0})
    with pytest.raises(InputError, match=r"rpm: N = 0: must be an integer in \[1, 100000\]"):
        LogDecTask.Check({"model": FE17, "rpm": [0.0, 100.0, 0]})
    with pytest.raises(InputError, match=r"node = 18: allowed range \[0, 17\]"):
        UnbalanceTask.Check({"model": FE17, "speed": 100.0, "node": 18})
    with pytest.raises(InputError, match=r"rigid.mas: unknown key"):
        CampbellTask.Check({"rigid": dict(_Rigid(), mas=1.0), "speed": 0.0})
