"""Reynolds grids: the default grids unchanged, refinement around the orifices, orifice feed regions."""

import math
from dataclasses import replace

import numpy as np
import pytest

from exurotor.errors import InputError
from exurotor.reynolds.grid import FilmGrid, Grid, RefinedCoordinates
from exurotor.reynolds.modelfile import LoadGasBearing
from exurotor.reynolds.perturbation import DynamicCoefficients
from exurotor.reynolds.static import SolveStatic
from exurotor.reynolds.tables import CoefficientTable, RichardsonTable
from exurotor.reynolds.validation import FiniteDifferenceStiffness


@pytest.fixture(scope="module")
def rigFilm():
    """The rig's film: 18 um clearance and a short feed (2 mm), the case that needs refinement."""
    b = LoadGasBearing("models/gas_bearing.toml")
    return replace(b, clearance=18e-6, injectors=[replace(i, feedLength=2e-3) for i in b.injectors])


def test_default_grids_are_the_uniform_and_clustered_ones(rigFilm):
    # without the new options the grid is the former one exactly (cache keys and results unchanged)
    g = Grid(72, 24)
    assert g.Describe() == {"nTheta": 72, "nZ": 24, "clustering": 0.0}
    fg = FilmGrid(rigFilm, g)
    dt = 2 * math.pi / 72
    assert np.array_equal(fg.theta, np.arange(72) * dt) and np.array_equal(fg.cvTheta, np.full(72, dt))
    assert np.array_equal(fg.area, np.outer(fg.cvZeta, np.full(72, dt)))
    assert np.array_equal(fg.zeta, np.linspace(0.0, 2.0, 24) * (rigFilm.length / rigFilm.radius) / 2.0)


def test_refined_grid_geometry(rigFilm):
    g = Grid(96, 32, orificeRefinement=8.0)
    fg = FilmGrid(rigFilm, g)
    lr = rigFilm.length / rigFilm.radius
    # control volumes tile the film exactly; faces half-way between nodes
    assert fg.area.sum() == pytest.approx(2 * math.pi * lr, rel=1e-13)
    assert np.allclose(fg.thetaFace, fg.theta + 0.5 * fg.thetaSpacing, rtol=0, atol=1e-15)
    assert fg.theta[0] == 0.0 and fg.zeta[0] == 0.0 and fg.zeta[-1] == lr
    # about 1 + r times denser over an orifice (at 0 deg and mid-length) than half-way between two (45 deg)
    i45 = np.argmin(np.abs(fg.theta - math.pi / 4))
    assert 7.0 < fg.thetaSpacing[i45] / fg.thetaSpacing[0] < 9.5
    dz = np.diff(fg.zeta)
    assert 7.0 < dz[0] / dz[len(dz) // 2] < 9.5
    # the four injectors' footprints are mirror images: 0 rpm, vertical load has no cross-coupling
    w = fg.gammaWeights.sum(axis=0)
    mirror = (48 - np.arange(96)) % 96          # theta -> pi - theta
    assert np.allclose(w, w[:, mirror], rtol=0, atol=1e-15) and np.allclose(w, w[::-1], rtol=0, atol=1e-15)
    assert np.allclose(fg.gammaWeights.sum(axis=(1, 2)), 1.0, rtol=1e-14)


def test_refined_grid_keeps_mass_balance_and_exact_stiffness(rigFilm):
    # a conservative scheme on any spacing: injected = leaked; K(0) of the perturbation = -dF/dX (FD)
    g = Grid(48, 16, orificeRefinement=8.0, orificeSource="disc")
    pos = (0.05 * 18e-6, -0.3 * 18e-6)
    s = SolveStatic(rigFilm, pos, grid=g)
    assert s.massBalanceError < 1e-10
    Kfd, base = FiniteDifferenceStiffness(rigFilm, pos, g, speed=0.0)
    K = DynamicCoefficients(base, [0.0]).stiffness[0]
    assert np.max(np.abs(K - Kfd)) / np.max(np.abs(Kfd)) < 1e-5


def test_disc_feed_region_converges_at_second_order(rigFilm):
    # grid family n, 2n, 4n with the same mapping: observed order log2(d1/d2) of the film force and of
    # the damping at 0 Hz; the disc feed region is smooth enough for the second order of the scheme
    # (measured 1.9-2.2); the annulus (a ring source 45 um wide) converges at 0.65-0.85 only
    pos = (0.0, -0.45 * 18e-6)
    f, d = [], []
    for n in (1, 2, 4):
        s = SolveStatic(rigFilm, pos, grid=Grid(36 * n, 12 * n, orificeRefinement=8.0, orificeSource="disc"))
        f.append(s.force[1])
        d.append(DynamicCoefficients(s, [0.0], includeInputs=False).damping[0, 1, 1])
    for v in (f, d):
        p = math.log2(abs(v[1] - v[0]) / abs(v[2] - v[1]))
        assert 1.5 < p < 2.8


def test_refined_coordinates_and_bad_input(rigFilm):
    x = RefinedCoordinates(64, 2 * math.pi, [0.0, math.pi], 0.1, 5.0, periodic=True)
    assert x[0] == 0.0 and np.all(np.diff(x) > 0) and x[-1] < 2 * math.pi
    assert np.allclose(x[32], math.pi, atol=1e-12)
    with pytest.raises(InputError, match="orificeRefinement"):
        Grid(72, 24, orificeRefinement=-1.0)
    with pytest.raises(InputError, match="clustering"):
        Grid(72, 24, 0.7, orificeRefinement=4.0)
    with pytest.raises(InputError, match="orificeSource"):
        Grid(72, 24, orificeSource="point")
    with pytest.raises(InputError, match="refinementWidth"):
        Grid(72, 24, refinementWidth=0.0)
    assert Grid(72, 24, orificeRefinement=8.0).Describe()["orificeRefinement"] == 8.0


def test_richardson_table_removes_the_second_order_error(rigFilm):
    # the extrapolation of (2n, n) must be closer to the 4n solution than the 2n table itself
    w = [0.0, 2 * math.pi * 500.0]
    kw = dict(speeds=[0.0], load=(0.0, -38.9), useCache=False)
    t = [CoefficientTable.Compute(rigFilm, w, grid=Grid(36 * n, 12 * n, orificeRefinement=8.0, orificeSource="disc"),
                                  **kw) for n in (1, 2, 4)]
    r = RichardsonTable(t[1], t[0])
    for name in ("stiffness", "damping"):
        ref = getattr(t[2], name)
        assert np.max(np.abs(getattr(r, name) - ref)) < 0.5 * np.max(np.abs(getattr(t[1], name) - ref))
    with pytest.raises(InputError, match="frequencies"):
        RichardsonTable(t[1], CoefficientTable.Compute(rigFilm, [0.0], grid=Grid(36, 12), **kw))
