"""Error estimate of the reduced-basis Campbell against the dense state space (second method).

The estimate of every reduced mode, ``|rL^H F rR| / |psi^H Q'(lambda) phi| / |lambda|`` scaled by
the left-out-mode bound, is evaluated from small residual Gram matrices when the matrices do not
change with speed, and from explicitly formed residuals otherwise. Both are checked here with a
deliberately small basis and no enrichment (errors 1e-9 ... 1e-4) against the true relative error
of each eigenvalue from the dense state space.

Tolerances: the estimate is second order (the next term is neglected), so it is not a strict
bound; measured err/est is 0.95-1.05 on these models (err/est <= 1.2 asserted, where est <=
1e-4 so that the neglected term is small). The two evaluations of the same quantity agree to the
round-off of the residuals, ~1e-5 relative at est ~ 1e-9 (1e-3 asserted).
"""

import numpy as np
import pytest

from exurotor.analysis.campbell import Campbell
from exurotor.analysis.reducedbasis import ReducedSolver
from exurotor.analysis.statespace import DampedEigenvalues, SelectOscillatory, ZeroLevel
from exurotor.model.components import Disc, LinearBearing
from exurotor.model.material import STEEL
from exurotor.model.rotor import RotorModel
from exurotor.model.shaft import ShaftElement

SPEEDS = (0.0, 1000.0, 3000.0)   # rad/s


def _Rotor(nElements, kxy=1e5):
    """1 m, 40 mm steel shaft, 8 kg disc at 35 %, anisotropic bearings, the second cross-coupled."""
    shaft = [ShaftElement(1.0 / nElements, 0.04, STEEL) for _ in range(nElements)]
    b = [LinearBearing(0, kxx=2e7, kyy=3e7, cxx=200.0, cyy=200.0),
         LinearBearing(nElements, kxx=1e6, kyy=1.5e6, kxy=kxy, kyx=-kxy, cxx=600.0, cyy=600.0)]
    return RotorModel(shaft, discs=[Disc(nElements * 6 // 17, 8.0, 0.08, 0.045)], bearings=b)


def _TrueErrors(rotor, speed, lam):
    """Relative distance of each reduced eigenvalue to the nearest dense one."""
    m = rotor.Matrices(speed)
    d = m.Dense()
    L, _ = DampedEigenvalues(d.M, d.K, d.C + speed * d.G)
    L = L[SelectOscillatory(L, ZeroLevel(m))]
    return np.array([np.min(np.abs(L - x)) / abs(x) for x in lam])


def _Estimates(rotor, nModes, basisSize, explicit):
    solver = ReducedSolver(rotor, SPEEDS, nModes, 1e-5, basisSize, 0, rotor.Matrices(0.0))
    if explicit:
        solver._varying = True       # as for matrices that change with speed
    return [solver.Estimates(s, rotor.Matrices(s)) for s in SPEEDS], solver


@pytest.mark.parametrize("nElements, nModes, basisSize", [(17, 4, 6), (34, 8, 12), (68, 12, 16)])
def test_error_estimate_bounds_the_true_error(nElements, nModes, basisSize):
    rotor = _Rotor(nElements)
    gram, solver = _Estimates(rotor, nModes, basisSize, explicit=False)
    explicit, _ = _Estimates(rotor, nModes, basisSize, explicit=True)
    assert solver._gram is not None and solver.stats["explicitResiduals"] == 0
    for s, (lam, est), (lamX, estX) in zip(SPEEDS, gram, explicit):
        err = _TrueErrors(rotor, s, lam)
        assert np.max(est) <= 1e-4 and np.max(err) > 1e-7          # a test of a real error
        assert np.all(err <= 1.2 * est), (s, err / est)
        # the Gram evaluation is the explicit one (same reduced modes, same quantity)
        np.testing.assert_allclose(lam, lamX, rtol=1e-10)
        np.testing.assert_allclose(est, estX, rtol=1e-3)


def test_error_estimate_follows_a_flipped_cross_coupling():
    # the estimate is of the model it is given: with the cross-coupling reversed the reduced
    # eigenvalues move, and the estimate still bounds the error against that model's dense solution
    rotor = _Rotor(34, kxy=-1e5)
    gram, _ = _Estimates(rotor, 8, 12, explicit=False)
    moved = _TrueErrors(_Rotor(34), SPEEDS[-1], gram[-1][0])
    for s, (lam, est) in zip(SPEEDS, gram):
        assert np.all(_TrueErrors(rotor, s, lam) <= 1.2 * est)
    assert np.max(moved) > 1e3 * np.max(gram[-1][1])


def test_campbell_on_the_gram_path_meets_its_tolerance():
    # constant matrices: the residual Gram matrices are used over all speeds and after enrichment
    rotor = _Rotor(34)
    speeds = np.linspace(0.0, 3000.0, 5)
    red = Campbell(rotor, speeds, nModes=10, basisSize=6, tolerance=1e-8, track=False)
    ref = Campbell(rotor, speeds, nModes=10, method="dense", track=False)
    assert red.info["enrichments"] + red.info["basisRebuilds"] > 0 and red.info["fullFallbacks"] == 0
    err = np.max(np.abs(np.sort_complex(red.eigenvalues) - np.sort_complex(ref.eigenvalues))
                 / np.abs(np.sort_complex(ref.eigenvalues)))
    assert err <= 1.2e-8
