"""Field sensitivities of the transient film step, kept between refinements and extrapolated in time.

The field sensitivities S = dP/d(X, Y, V_X, V_Y) of a film step (4 fields, one per row) change
smoothly along a journal orbit. :class:`KeptSensitivities` stores the last refined S, the slope
between the last two refinements and an error model measured by the refinements themselves, so
that :class:`~exurotor.reynolds.transient.TransientFilm` refines (a 4-column back-substitution
with the step Jacobian, the costly part) only when the estimated error of the extrapolated S
exceeds what its user asked for (docs/transient_film.md, "Sensitivities and the linear commit").

Error model (per row, relative to the row's largest entry, max over rows): with one refinement
kept, S is held constant and its error grows as r a (a = steps since the refinement, r measured
as the change per step between two refinements); once a slope is known, S is extrapolated
linearly, S(k + a) = S_k + a (S_k - S_{k-m}) / m, whose error grows as K a (a + m) / 2 with K the
second derivative per step^2 measured from the last extrapolation's error (smooth changes of the
spin and of the injector gaps are part of that history). A change of the time step, or a change of
the bearing number or the injector gaps by more than 0.1 % per step (a jump), starts the history
again.
"""

import math

import numpy as np

__all__ = ["KeptSensitivities", "RelativeRowError"]


def RelativeRowError(error, reference):
    """max over rows of max|error_row| / max|reference_row| (rows: the four fields)."""
    return float(np.max(np.max(np.abs(error), axis=1) / np.max(np.abs(reference), axis=1)))


class KeptSensitivities:
    """The last refined field sensitivities with their linear extrapolation and its estimated error.

    Args:
        maxAge: steps after a refinement beyond which the extrapolation is not trusted.

    Attributes:
        rows: S of the last refinement, shape (4, n) (rows: d/dX, d/dY (1/m), d/dV_X, d/dV_Y (s/m)).
        step: the film step (TransientFilm.stats["steps"] at its evaluation) of that refinement.
        evaluation: the Advance call it was refined at.
    """

    #: relative change per step of the bearing number or of the injector gaps that starts the history
    #: again (a jump; a run-up or a controller's gap signal changes far less per step)
    OPERATING_POINT_CHANGE = 1e-3

    def __init__(self, maxAge=16):
        self.maxAge = int(maxAge)
        self.rows = None
        self.step, self.evaluation, self.key = None, None, None
        self.accuracy = math.inf
        self._slope, self._spacing = None, None
        self._rate, self._curvature = None, None

    def _SameFamily(self, key, steps):
        """Same time step, and bearing number and gaps within OPERATING_POINT_CHANGE per step of ``steps``."""
        alpha, lam, gaps = key
        a0, l0, g0 = self.key
        change = self.OPERATING_POINT_CHANGE * max(1, steps)
        return (alpha == a0 and abs(lam - l0) <= change * abs(l0)
                and (len(g0) == 0 or float(np.max(np.abs(gaps - g0))) <= change * float(np.max(np.abs(g0)))))

    def Error(self, step, evaluation, key):
        """Estimated relative error of :meth:`At` for the step evaluated at (step, evaluation, key);
        inf when there is nothing to extrapolate from.

        Args:
            step: film step of the evaluation (steps committed before it).
            evaluation: the Advance call (the same call: the refined S itself).
            key: (alpha (1/s), bearing number, injector gaps (m)) of the evaluation.
        """
        if self.rows is None:
            return math.inf
        if evaluation == self.evaluation:
            return self.accuracy
        a = max(1, step - self.step)
        if not self._SameFamily(key, a):
            return math.inf
        if a > self.maxAge:
            return math.inf
        if self._curvature is not None:
            return self.accuracy + self._curvature * a * (a + self._spacing) / 2.0
        if self._rate is not None:                               # no curvature yet: the constant S's bound
            return self.accuracy + self._rate * a
        return math.inf

    def At(self, step):
        """S extrapolated to a film step, shape (4, n)."""
        if self._slope is None:
            return self.rows
        return self.rows + (step - self.step) * self._slope

    def Refined(self, rows, step, evaluation, key, accuracy):
        """Store a refined S and measure the error the extrapolation to it had (the error model).

        Args:
            rows: refined S, shape (4, n).
            step, evaluation, key: as in :meth:`Error`.
            accuracy: relative accuracy of the refinement.
        """
        m = step - self.step if self.rows is not None else 0
        same = self.rows is not None and self._SameFamily(key, m)
        if same and m > 0:
            error = RelativeRowError(rows - self.At(step), rows)
            if self._slope is None:
                self._rate = error / m                           # constant S: error grows linearly
            else:                                                # linear extrapolation: error K a (a + m_old) / 2
                self._curvature = 2.0 * error / (m * (m + self._spacing))
            self._slope, self._spacing = (rows - self.rows) / m, m
        elif not same:
            self._slope, self._spacing, self._rate, self._curvature = None, None, None, None
        self.rows, self.step, self.evaluation, self.key = rows, step, evaluation, key
        self.accuracy = accuracy
