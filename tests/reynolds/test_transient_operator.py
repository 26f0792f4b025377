"""FastFilmOperator evaluates exactly the static solver's FilmOperator (same physics, other data layout)."""

from pathlib import Path

import numpy as np
import pytest

from exurotor.reynolds.grid import Grid
from exurotor.reynolds.modelfile import LoadGasBearing
from exurotor.reynolds.static import FilmGridFor, FilmOperator
from exurotor.reynolds.transientoperator import FastFilmOperator

MODELS = Path(__file__).resolve().parents[2] / "models"


@pytest.mark.parametrize("scheme", ["auto", "upwind", "hybrid"])
def test_fast_operator_equals_film_operator(scheme):
    b = LoadGasBearing(MODELS / "gas_bearing.toml")              # injection-fed: the source terms count too
    fg = FilmGridFor(b, Grid(20, 9, 0.3))
    gaps = b.InjectorGaps((4.0, -3.0))
    x, y, lam = 0.3, -0.4, 12.0
    ref = FilmOperator(b, fg, lam, x, y, gaps, scheme)
    fast = FastFilmOperator(b, fg, scheme)
    fast.Update(lam, x, y, gaps)
    assert fast._structured                                     # the view-based central residual is the one checked
    rng = np.random.default_rng(1)
    p = 1.0 + rng.random(fg.grid.nUnknowns)
    scale = np.max(np.abs(ref.Residual(p)))
    assert np.allclose(fast.Residual(p), ref.Residual(p), rtol=0, atol=1e-13 * scale)
    J = ref.Jacobian(p).toarray()
    Jf = fast.Matrix(fast.JacobianData(p)).toarray()
    assert np.allclose(Jf, J, rtol=0, atol=1e-13 * np.abs(J).max())
    v = rng.standard_normal((p.size, 2))
    assert np.allclose(fast.JacobianProduct(p, v), J @ v, rtol=0, atol=1e-12 * np.abs(J @ v).max())
    assert np.allclose(fast.PositionDerivatives(p), ref.PositionDerivatives(p), rtol=0,
                       atol=1e-13 * np.abs(ref.PositionDerivatives(p)).max())
    assert np.allclose(fast.hNode, ref.hNode[fg.interior])


def test_matrix_product():
    b = LoadGasBearing(MODELS / "gas_bearing.toml")
    fg = FilmGridFor(b, Grid(16, 7))
    fast = FastFilmOperator(b, fg)
    fast.Update(3.0, 0.2, 0.1, b.InjectorGaps())
    p = 1.0 + np.random.default_rng(2).random(fg.grid.nUnknowns)
    data = fast.JacobianData(p, 0.3)
    M = fast.Matrix(data).toarray()
    v = np.random.default_rng(3).standard_normal((p.size, 2))
    for _ in range(2):                                          # the kept matrix object takes new values
        assert np.allclose(fast.MatrixProduct(data, v), M @ v, rtol=0, atol=1e-12 * np.abs(M @ v).max())
        data, M = 2.0 * data, 2.0 * M
