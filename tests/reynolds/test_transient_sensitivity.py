"""KeptSensitivities: the extrapolation of the field sensitivities and its error model, on histories with a
known answer."""

import math

import numpy as np
import pytest

from exurotor.reynolds.transientsensitivity import KeptSensitivities, RelativeRowError

KEY = (4.0e4, 12.0, np.array([1e-5, 1e-5]))


def QuadraticHistory(k):
    """S(k) = A (1 + 0.01 k + 0.002 k^2): every row changes by the same factor, so the error of the linear
    extrapolation a steps beyond a refinement at k with slope spacing m is exactly 0.002 a (a + m) A."""
    A = np.array([[1.0, -2.0, 0.5], [3.0, 1.0, -1.0], [0.2, 0.1, 0.4], [-1.0, 2.0, 2.0]])
    return A * (1.0 + 0.01 * k + 0.002 * k * k)


def test_error_model_is_exact_on_a_quadratic_history():
    kept = KeptSensitivities()
    assert kept.Error(0, 0, KEY) == math.inf                      # nothing kept yet
    for evaluation, k in enumerate((0, 3, 6)):                     # refinements every 3 steps
        kept.Refined(QuadraticHistory(k), k, evaluation, KEY, accuracy=0.0)
    for a in (1, 2, 3, 5):
        # the error of the extrapolation relative to S of the last refinement (the model's measure)
        actual = RelativeRowError(kept.At(6 + a) - QuadraticHistory(6 + a), QuadraticHistory(6))
        assert kept.Error(6 + a, 99, KEY) == pytest.approx(actual, rel=1e-9)
    assert kept.Error(6, 2, KEY) == 0.0                           # the refined evaluation itself: its accuracy


def test_constant_extrapolation_before_a_slope_is_known():
    kept = KeptSensitivities()
    kept.Refined(QuadraticHistory(0), 0, 0, KEY, accuracy=1e-4)
    assert np.array_equal(kept.At(5), QuadraticHistory(0))
    assert kept.Error(1, 1, KEY) == math.inf                      # no rate measured yet: refine
    kept.Refined(QuadraticHistory(2), 2, 1, KEY, accuracy=1e-4)
    rate = RelativeRowError(QuadraticHistory(2) - QuadraticHistory(0), QuadraticHistory(2)) / 2
    assert kept.Error(4, 2, KEY) == pytest.approx(1e-4 + 2 * rate)


def test_a_new_time_step_or_a_jump_of_gaps_or_speed_starts_the_history_again():
    kept = KeptSensitivities()
    for evaluation, k in enumerate((0, 1, 2)):
        kept.Refined(QuadraticHistory(k), k, evaluation, KEY, accuracy=0.0)
    alpha, lam, gaps = KEY
    assert math.isfinite(kept.Error(3, 9, KEY))
    assert math.isfinite(kept.Error(3, 9, (alpha, lam * (1 + 5e-4), gaps)))   # within 0.1 % per step: history
    assert math.isfinite(kept.Error(3, 9, (alpha, lam, gaps * (1 + 5e-4))))
    for other in ((2 * alpha, lam, gaps), (alpha, lam * 1.01, gaps), (alpha, lam, gaps * 1.01)):
        assert kept.Error(3, 9, other) == math.inf
    assert math.isfinite(kept.Error(12, 9, (alpha, lam * (1 + 5e-3), gaps)))  # 0.05 % per step: a run-up
    assert kept.Error(2 + kept.maxAge + 1, 9, KEY) == math.inf    # too far from the last refinement
    kept.Refined(QuadraticHistory(3), 3, 3, (2 * alpha, lam, gaps), accuracy=0.0)
    assert np.array_equal(kept.At(7), QuadraticHistory(3))        # no slope across the change
