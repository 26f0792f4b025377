"""Static analysis, undamped critical speed map, API 684 evaluation and API 617 level I against
closed forms (tolerances and their reasons at each assert)."""

import math
import warnings

import numpy as np
import pytest

from exurotor.analysis.api684 import Api684Evaluation, CriticalSpeedPeaks, RequiredSeparationMargin
from exurotor.analysis.response import UnbalanceResponse
from exurotor.analysis.stability import (AnticipatedCrossCoupling, LevelOneStability, UnstableWarning,
                                         WarnIfUnstable)
from exurotor.analysis.static import StaticAnalysis
from exurotor.analysis.ucs import UndampedCriticalSpeedMap
from exurotor.errors import InputError, NumericalError
from exurotor.model.components import Disc, LinearBearing
from exurotor.model.material import STEEL
from exurotor.model.modelio import LoadRotorModel
from exurotor.model.rotor import RotorModel
from exurotor.model.shaft import ShaftElement
from exurotor.studies.suites.ross import (BeamOnSpringsSag, JeffcottRotor, LevelOneJeffcott,
                                          SingleDofAmplificationFactor)

G = 9.80665


# ---------------------------------------------------------------- static
def test_static_sag_reactions_moment_closed_form():
    # nodal sag of the Nelson element under its consistent load is exact: rounding-level agreement
    res, sag, moment, half = BeamOnSpringsSag()
    assert -res.nodeDisplacements[5, 1] == pytest.approx(sag, rel=1e-10)
    assert res.maxMoment[0] == pytest.approx(moment, rel=1e-10) and res.maxMoment[1] == pytest.approx(0.5)
    for r in res.reactions:
        assert r["force_N"][1] == pytest.approx(half, rel=1e-12) and r["force_N"][0] == 0.0
    # equilibrium: shear and moment vanish past the right end, shear is +W/2 just right of node 0
    assert abs(res.shear[-1, 1]) < 1e-9 * half and abs(res.moment[-1, 1]) < 1e-9 * moment
    assert res.shear[0, 1] == pytest.approx(half, rel=1e-12)


def test_static_gravity_in_any_direction_and_disc_weight():
    # overhung disc: reactions by statics (lever rule), independent of the FE solution
    shaft = [ShaftElement(0.2, 0.05, STEEL)] * 5          # z = 0 .. 1 m, bearings at 0 and 0.8 m
    disc = Disc(5, 20.0, 0.1, 0.05)
    rotor = RotorModel(shaft, discs=[disc], bearings=[LinearBearing(0, kxx=1e8, kyy=1e8),
                                                      LinearBearing(4, kxx=1e8, kyy=1e8)])
    g = np.array([G / math.sqrt(2), -G / math.sqrt(2), 1.0])      # tilted, with an axial part
    res = StaticAnalysis(rotor, gravity=g)
    W = (sum(e.mass for e in shaft) * 1.0, disc.mass)              # shaft weight at 0.5 m, disc at 1 m
    # moments about node 0: R1 * 0.8 = -(Ws * 0.5 + Wd * 1.0) g_dir
    for d in (0, 1):
        R1 = -(W[0] * 0.5 + W[1] * 1.0) * g[d] / 0.8
        R0 = -(W[0] + W[1]) * g[d] - R1
        assert res.reactions[1]["force_N"][d] == pytest.approx(R1, rel=1e-10)
        assert res.reactions[0]["force_N"][d] == pytest.approx(R0, rel=1e-10)
    assert res.notes and "gz" in res.notes[0]
    # hogging over the right bearing: moment there is -(Wd * 0.2 + shaft weight beyond it * 0.1) g
    k = int(np.argmin(np.abs(res.stations - 0.8)))
    Mref = (W[1] * 0.2 + W[0] * 0.2 * 0.1) * g[1]
    assert res.moment[k, 1] == pytest.approx(Mref, rel=1e-9)


def test_static_unsupported_rotor_raises():
    with pytest.raises(NumericalError, match="singular"):
        StaticAnalysis(RotorModel([ShaftElement(0.2, 0.05, STEEL)] * 3))
    with pytest.raises(InputError, match="gravity"):
        StaticAnalysis(RotorModel([ShaftElement(0.2, 0.05, STEEL)]), gravity=(0.0, 1.0))


# ---------------------------------------------------------------- UCS
def test_ucs_jeffcott_closed_form_and_asymptotes():
    # closed form 1/sqrt(m/2k + m/ks) of a massless shaft; the FE shaft weighs 7e-4 kg against the
    # 10 kg disc, which lowers w by <= 3.5e-5: tolerance 5e-5 over 10..1e11 N/m
    rotor, curve, ks = JeffcottRotor()
    k = np.logspace(1, 11, 41)
    ucs = UndampedCriticalSpeedMap(rotor, k, nModes=2)
    assert np.abs(ucs.frequencies[:, 0] / curve(k) - 1).max() < 5e-5
    assert ucs.frequencies[0, 0] == pytest.approx(math.sqrt(2 * k[0] / 10.0), rel=1e-4)
    assert ucs.frequencies[-1, 0] == pytest.approx(math.sqrt(ks / 10.0), rel=1e-4)


def test_ucs_intersections_with_speed_dependent_bearings():
    # bearings k(speed) = 1e4 speed^2 (N/m): the map's mode-1 crossing must satisfy
    # w_ucs(k*) = speed* with k* = 1e4 speed*^2, i.e. the closed form w(1e4 w^2) = w
    rotor, curve, ks = JeffcottRotor()
    sp = np.linspace(1.0, 400.0, 60)
    brg = [LinearBearing(n, speeds=sp, kxx=1e4 * sp ** 2, kyy=1e4 * sp ** 2) for n in (0, 8)]
    rotor = RotorModel(rotor.shaft, discs=rotor.discs, bearings=brg)
    ucs = UndampedCriticalSpeedMap(rotor, np.logspace(3, 10, 200), nModes=1)
    from scipy.optimize import brentq
    wStar = brentq(lambda w: curve(1e4 * w * w) - w, 1.0, 300.0)
    pts = [i for i in ucs.intersections if i["coefficient"] == "kxx" and i["name"] == "bearing at node 0"]
    assert len(pts) == 1 and pts[0]["speed"] == pytest.approx(wStar, rel=1e-3)   # interpolation on the grid


# ---------------------------------------------------------------- API 684
def test_half_power_af_of_single_dof_unbalance_response():
    api, af, nc, zeta = SingleDofAmplificationFactor()
    p = api.peaks[0]
    # grid 3001 speeds over 0.5..1.5 wn; half-power points interpolated linearly: ~3e-6 measured
    assert p["amplificationFactor"] == pytest.approx(af, rel=2e-5)
    assert p["criticalSpeed"] == pytest.approx(nc, rel=1e-6)
    # the common approximation 1/(2 zeta) differs by ~1 % at zeta = 0.045: the exact form is used
    assert abs(af - 1 / (2 * zeta)) / af > 5e-3
    assert p["position"] == "above" and p["verdict"] == "pass"


def test_required_margin_and_verdicts():
    # API 617: SM below = min(16, 17(1 - 1/(AF - 1.5))), above = min(26, 10 + 17(1 - 1/(AF - 1.5)))
    assert RequiredSeparationMargin(2.4, True) == 0.0
    assert RequiredSeparationMargin(3.5, True) == pytest.approx(8.5)
    assert RequiredSeparationMargin(3.5, False) == pytest.approx(18.5)
    assert RequiredSeparationMargin(1e9, True) == 16.0
    r = np.linspace(0.5, 1.5, 2001) * 100.0
    zeta = 0.02
    amp = (r / 100) ** 2 / np.sqrt((1 - (r / 100) ** 2) ** 2 + (2 * zeta * r / 100) ** 2)
    peaks = CriticalSpeedPeaks(r, amp)
    assert len(peaks) == 1 and peaks[0]["amplificationFactor"] > 20


def test_api684_on_fe_rotor_inside_range_fails():
    rotor = LoadRotorModel_fe17()
    speeds = np.linspace(10.0, 2000.0, 800)
    res = UnbalanceResponse(rotor, speeds, nodes=[6])
    first = CriticalSpeedPeaks(speeds, res.SemiAxes(6)[0])[0]["criticalSpeed"]
    inside = Api684Evaluation(res, 6, 0.9 * first, 1.1 * first)
    assert inside.peaks[0]["position"] == "inside" and inside.peaks[0]["verdict"] == "fail"
    assert not inside.passed
    d = inside.ToDict()
    assert d["peaks"][0]["criticalSpeed_rpm"] == pytest.approx(first * 30 / math.pi)


def LoadRotorModel_fe17():
    from pathlib import Path
    return LoadRotorModel(Path(__file__).resolve().parents[2] / "models" / "fe17_benchmark.toml")


# ---------------------------------------------------------------- API 617 level I
def test_level_one_q0_closed_form_and_sign():
    # rigid rotor bounce mode: Q0 = c sqrt(k/m) exactly (secant to 1e-9 in log dec)
    res, q0 = LevelOneJeffcott()
    assert res.q0 == pytest.approx(q0, rel=1e-7)
    assert res.logDecrements[0] > 0 and np.all(np.diff(res.logDecrements) < 0)   # Q destabilises
    assert res.ratio == pytest.approx(5.0, rel=1e-7) and res.levelTwoRequired is False


def test_level_one_q0_checked_by_independent_modal_analysis():
    from exurotor.analysis.modalanalysis import ModalAnalysis
    rotor = LoadRotorModel_fe17()
    speed = 3000 * math.pi / 30
    res = LevelOneStability(rotor, speed, [6], qA=2e5)
    # the rotor with kxy = Q0, kyx = -Q0 at the disc: a forward mode with log dec 0 (1e-7)
    r2 = RotorModel(rotor.shaft, rotor.discs, list(rotor.bearings) + [LinearBearing(6, kxy=res.q0, kyx=-res.q0)])
    m = ModalAnalysis(r2, speed, nModes=8)
    j = int(np.argmin(np.abs(m.logDecrements)))
    assert abs(m.logDecrements[j]) < 1e-7 and m.whirl[j] == "forward"
    assert res.levelTwoRequired is True and res.ratio < 2.0


def test_anticipated_cross_coupling():
    # Bc T / (Dc Hc): 3 * (1e6 W / 1000 rad/s) / (0.5 m * 0.02 m) = 3e5 N/m; density ratio scales it
    assert AnticipatedCrossCoupling([1e6], 1000.0, [0.5], [0.02]) == pytest.approx(3e5, rel=1e-14)
    assert AnticipatedCrossCoupling([1e6], 1000.0, [0.5], [0.02], [1.5]) == pytest.approx(4.5e5, rel=1e-14)
    with pytest.raises(InputError, match="heights"):
        AnticipatedCrossCoupling([1e6], 1000.0, [0.5], [0.0])


def test_unstable_rotor_is_flagged():
    rotor = LoadRotorModel_fe17()
    b = list(rotor.bearings) + [LinearBearing(6, kxy=2e6, kyx=-2e6)]
    r2 = RotorModel(rotor.shaft, rotor.discs, b)
    with pytest.warns(UnstableWarning, match="UNSTABLE"):
        bad = WarnIfUnstable(r2, [100.0, 300.0])
    assert bad and all(ld < 0 for _, _, ld in bad)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert WarnIfUnstable(rotor, [100.0]) == []
