"""Figures: PNG files are written, figures closed, and the plotted data are the analysed numbers."""

import math

import matplotlib.pyplot as plt
import numpy as np
import pytest

from exurotor.analysis.campbell import Campbell
from exurotor.analysis.criticalspeeds import CriticalSpeeds
from exurotor.analysis.modalanalysis import ModalAnalysis
from exurotor.analysis.response import UnbalanceResponse
from exurotor.errors import InputError
from exurotor.model.components import LinearBearing
from exurotor.model.rigidrotor import RigidRotorModel
from exurotor.plots import (PlotBode, PlotCampbell, PlotModeShape, PlotOrbit, PlotPolar,
                            PlotTimeHistory)

PNG = b"\x89PNG\r\n\x1a\n"


def _Rotor():
    b = [LinearBearing(axialPosition=-0.15, kxx=1e6, kyy=1.4e6, cxx=80.0, cyy=80.0),
         LinearBearing(axialPosition=0.25, kxx=1e6, kyy=1.4e6, cxx=80.0, cyy=80.0)]
    return RigidRotorModel(mass=10.0, polarInertia=0.1, diametralInertia=0.06, bearings=b,
                           unbalanceMagnitude=1e-4)


def _CheckPng(path):
    data = path.read_bytes()
    assert data[:8] == PNG
    # width and height from the IHDR chunk: a real picture, not an empty canvas
    w, h = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert w > 200 and h > 200
    assert len(data) > 5000


def test_campbell_plot(tmp_path):
    r = _Rotor()
    cr = Campbell(r, np.linspace(0, 1500, 16), nModes=4)
    before = len(plt.get_fignums())
    fig = PlotCampbell(cr, tmp_path / "campbell.png")
    _CheckPng(tmp_path / "campbell.png")
    assert len(plt.get_fignums()) == before                 # closed after saving
    ax = fig.axes[0]
    oneX = [l for l in ax.get_lines() if l.get_label() == "1X"][0]
    # the 1X line: f = speed/(2 pi) Hz against rpm = speed*60/(2 pi): slope 1/60
    np.testing.assert_allclose(oneX.get_ydata(), np.asarray(oneX.get_xdata()) / 60.0, rtol=1e-12)
    crit = [l for l in ax.get_lines() if l.get_label() == "critical speeds"][0]
    ref = CriticalSpeeds(cr)
    np.testing.assert_allclose(crit.get_xdata(), [c.rpm for c in ref], rtol=1e-12)
    assert len(fig.axes) == 2                                # the damping colour bar
    with pytest.raises(InputError, match="units"):
        PlotCampbell(cr, units="Hz")
    with pytest.raises(InputError, match="harmonics"):
        PlotCampbell(cr, harmonics=(1, -2))
    with pytest.raises(InputError, match="campbellResult"):
        PlotCampbell(ref)


def test_mode_shape_plot(tmp_path):
    r = _Rotor()
    res = ModalAnalysis(r, 500.0)
    fig = PlotModeShape(r, res, 1, tmp_path / "mode.png")
    _CheckPng(tmp_path / "mode.png")
    reX = [l for l in fig.axes[0].get_lines() if l.get_label() == "Re x"][0]
    np.testing.assert_allclose(reX.get_ydata(), res.modeShapes[[0], 1].real, rtol=1e-15)
    with pytest.raises(InputError, match="modeIndex"):
        PlotModeShape(r, res, 7)


def test_bode_and_polar_plots(tmp_path):
    r = _Rotor()
    ur = UnbalanceResponse(r, np.linspace(50, 1500, 60))
    fig = PlotBode(ur, 0, tmp_path / "bode.png")
    _CheckPng(tmp_path / "bode.png")
    ampX = fig.axes[0].get_lines()[0]
    # micrometres, 0-peak
    np.testing.assert_allclose(ampX.get_ydata(), ur.AmplitudeX(0) * 1e6, rtol=1e-15)
    np.testing.assert_allclose(ampX.get_xdata(), ur.speeds * 30 / math.pi, rtol=1e-15)
    PlotPolar(ur, 0, tmp_path / "polar.png")
    _CheckPng(tmp_path / "polar.png")


def test_orbit_and_time_history_plots(tmp_path):
    r = _Rotor()
    ur = UnbalanceResponse(r, [300.0])
    x, y = ur.Orbit(0, 0, 200)
    fig = PlotOrbit(x, y, tmp_path / "orbit.png")
    _CheckPng(tmp_path / "orbit.png")
    np.testing.assert_allclose(fig.axes[0].get_lines()[0].get_xdata(), x * 1e6, rtol=1e-15)
    t = np.linspace(0, 0.05, 300)
    fig = PlotTimeHistory(t, {"x": np.sin(300 * t), "y": np.cos(300 * t)}, tmp_path / "th.png")
    _CheckPng(tmp_path / "th.png")
    assert [l.get_label() for l in fig.axes[0].get_lines()] == ["x", "y"]
    with pytest.raises(InputError, match="signals"):
        PlotTimeHistory(t, {"x": t[:-1]})


def test_no_figures_accumulate(tmp_path):
    r = _Rotor()
    ur = UnbalanceResponse(r, np.linspace(50, 1500, 20))
    before = len(plt.get_fignums())
    for i in range(5):
        PlotBode(ur, 0, tmp_path / f"b{i}.png")
    assert len(plt.get_fignums()) == before


def test_figure_format_from_the_ending(tmp_path):
    cr = Campbell(_Rotor(), np.linspace(0, 1500, 6), nModes=2)
    PlotCampbell(cr, tmp_path / "c.pdf")
    PlotCampbell(cr, tmp_path / "c.svg")
    assert (tmp_path / "c.pdf").read_bytes()[:4] == b"%PDF"
    assert b"<svg" in (tmp_path / "c.svg").read_bytes()[:500]
    before = len(plt.get_fignums())
    with pytest.raises(InputError, match="file type '.gif' is not supported"):
        PlotCampbell(cr, tmp_path / "c.gif")
    assert len(plt.get_fignums()) == before and not (tmp_path / "c.gif").exists()


def test_campbell_focuses_on_the_1x_region_and_shows_log_decrement():
    r = _Rotor()
    cr = Campbell(r, np.linspace(0, 300, 16), nModes=4)  # 1X reaches 300/(2 pi) = 47.7 Hz; modes up to ~200 Hz
    fig = PlotCampbell(cr, damping="logdec")
    top = fig.axes[0].get_ylim()[1]
    lowest = np.nanmin(cr.dampedFrequenciesHz)
    assert top == pytest.approx(max(1.2 * 300 / (2 * math.pi), 1.1 * lowest))
    assert top < np.nanmax(cr.dampedFrequenciesHz)
    assert fig.axes[1].get_ylabel() == "log decrement (-)"
    full = PlotCampbell(cr, focus=False).axes[0].get_ylim()[1]
    assert full == pytest.approx(1.05 * np.nanmax(cr.dampedFrequenciesHz))


def test_bode_phase_is_unwrapped_through_the_resonance():
    r = _Rotor()
    ur = UnbalanceResponse(r, np.linspace(50, 3000, 300))
    fig = PlotBode(ur, [0], units="rad/s")
    phase = fig.axes[1].get_lines()[0].get_ydata()
    assert np.max(np.abs(np.diff(phase))) < 90.0  # no jumps of 360 deg
    np.testing.assert_allclose(np.mod(phase + 180, 360) - 180, np.mod(ur.PhaseX(0) + 180, 360) - 180, atol=1e-9)
    assert fig.axes[1].get_xlabel() == "speed (rad/s)"


def test_orbit_labels_its_start_time():
    fig = PlotOrbit([0.0, 1e-6, 0.0], [1e-6, 0.0, -1e-6], startTime=0.8)
    assert [l.get_label() for l in fig.axes[0].get_lines()][1] == "t = 0.8 s"


def test_rotor_study_figures(tmp_path):
    from exurotor.plots import RotorStudyFigures
    figs = RotorStudyFigures(tmp_path, _Rotor(), np.linspace(0, 1500, 16), probes=[0], nModes=4, prefix="r")
    names = [f for f, _ in figs]
    assert names == ["r_campbell.png", "r_bode.png", "r_polar.png", "r_orbit_0.png", "r_mode_1.png", "r_mode_2.png"]
    for f in names:
        _CheckPng(tmp_path / f)
    crit = CriticalSpeeds(Campbell(_Rotor(), np.linspace(0, 1500, 16), nModes=4, method="dense"))
    assert f"{crit[0].rpm:.0f} rpm" in figs[0][1]  # the caption gives the 1X critical speeds
