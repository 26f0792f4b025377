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
