"""Second methods and reference set-ups used to validate the Reynolds solver.

Finite differences of the nonlinear solver (stiffness, active force), the plain test bearing and
a three-grid convergence study. The validation rows themselves (ValidationCase lists for
``exurotor validate``) are built in :mod:`exurotor.studies.gas_bearing` (``ValidationCases``), so
that this layer does not import the study layer.
"""

import math

import numpy as np

from .geometry import Gas, GasBearing
from .grid import Grid
from .static import SolveStatic

__all__ = ["PlainBearing", "GridConvergence", "FiniteDifferenceStiffness", "FiniteDifferenceActiveForce"]


def PlainBearing(lengthToDiameter=1.0):
    """Plain self-acting test bearing: R = 20 mm, C = 25 um, air; only Lambda and L/D matter."""
    return GasBearing(radius=0.02, length=0.04 * lengthToDiameter, clearance=25e-6, gas=Gas(), name="plain")


def FiniteDifferenceStiffness(bearing, position, grid, relStep=1e-6, **kw):
    """-dF/dX by central differences of the nonlinear solver (N/m), Newton tolerance 1e-13."""
    c = bearing.clearance
    h = relStep * c
    base = SolveStatic(bearing, position, grid=grid, tolerance=1e-13, **kw)
    K = np.zeros((2, 2))
    for j in range(2):
        d = np.zeros(2)
        d[j] = h
        fp = SolveStatic(bearing, np.add(position, d), grid=grid, tolerance=1e-13, initial=base.pressure, **kw).force
        fm = SolveStatic(bearing, np.subtract(position, d), grid=grid, tolerance=1e-13, initial=base.pressure,
                         **kw).force
        K[:, j] = -(fp - fm) / (2 * h)
    return K, base


def FiniteDifferenceActiveForce(bearing, position, grid, step=1e-2, **kw):
    """dF/du by central differences of the nonlinear solver (N per unit input).

    The default step (0.01 V = 1.5 nm of gap for the studied bearing) balances truncation and the
    1e-13 Newton round-off (measured optimum)."""
    base = SolveStatic(bearing, position, grid=grid, tolerance=1e-13, **kw)
    B = np.zeros((2, bearing.nInputs))
    for m in range(bearing.nInputs):
        u = np.zeros(bearing.nInputs)
        u[m] = step
        fp = SolveStatic(bearing, position, grid=grid, inputs=u, tolerance=1e-13, initial=base.pressure, **kw).force
        fm = SolveStatic(bearing, position, grid=grid, inputs=-u, tolerance=1e-13, initial=base.pressure, **kw).force
        B[:, m] = (fp - fm) / (2 * step)
    return B, base


def GridConvergence(bearingNumber=1.0, eccentricity=0.5, grids=((36, 13), (72, 25), (144, 49))):
    """W_bar on three nested grids (refinement 2): (values, observed order, Richardson value)."""
    b = PlainBearing(1.0)
    w = []
    for nT, nZ in grids:
        s = SolveStatic(b, (0.0, -eccentricity * b.clearance), bearingNumber=bearingNumber, grid=Grid(nT, nZ),
                        scheme="central")
        w.append(s.loadCapacityBar)
    p = math.log2((w[0] - w[1]) / (w[1] - w[2]))
    rich = w[2] + (w[2] - w[1]) / (2 ** p - 1)
    return w, p, rich
