"""Grid convergence of the gas-bearing rig's film: K, D and B at the study's operating points.

The rig's film (18 um clearance, short feed) is fed by four 2 mm orifices; its coefficients converge only
when the grid resolves the orifices, so the rig uses a grid refined around them
(:class:`~exurotor.reynolds.grid.Grid` ``orificeRefinement``). A family of grids with the same mapping
and node counts n, 2n, 4n gives the observed order p = log2(d1/d2) of each coefficient matrix (d1, d2
the largest entry change from n to 2n and from 2n to 4n) and the Richardson estimate of the converged
matrix, Z_inf = Z_4n + (Z_4n - Z_2n)/(2^p - 1); the error of a grid is max|Z - Z_inf| / max|Z_inf|.
"""

import math
from dataclasses import dataclass, replace

import numpy as np

from ..errors import InputError
from ..reynolds.grid import Grid
from ..reynolds.perturbation import DynamicCoefficients
from ..reynolds.static import EquilibriumPosition
from ..units import HzToRadPerS, RpmToRadPerS

__all__ = ["FilmCoefficients", "GridConvergence", "GridConvergenceResult", "GridFamily", "RichardsonPairError"]


def GridFamily(base, levels=3):
    """Grids base x 1, 2, 4, ... (node counts doubled in both directions, same refinement mapping)."""
    if not isinstance(base, Grid):
        raise InputError(f"GridFamily: base = {base!r}: must be a reynolds.grid.Grid")
    return [replace(base, nTheta=base.nTheta * 2 ** k, nZ=base.nZ * 2 ** k) for k in range(levels)]


def FilmCoefficients(bearing, load, speedRpm, grid, frequenciesHz):
    """K, D (N/m, N s/m; shape (nf, 2, 2)) and B (N per unit input, (2, nInputs)) at the static equilibrium.

    Args:
        bearing: GasBearing. load: static load on the journal (N). speedRpm: spin (rpm).
        grid: Reynolds Grid. frequenciesHz: excitation frequencies (Hz).
    """
    eq = EquilibriumPosition(bearing, load, RpmToRadPerS(speedRpm), grid)
    r = DynamicCoefficients(eq.solution, HzToRadPerS(np.asarray(frequenciesHz, float)))
    return {"K": r.stiffness, "D": r.damping, "B": r.activeForce[0].real, "position_m": np.asarray(eq.position)}


@dataclass
class GridConvergenceResult:
    """Coefficients on each grid and their Richardson estimate, per speed.

    Attributes:
        grids: the family (coarse to fine). speedsRpm, frequenciesHz: operating points.
        values: {rpm: [FilmCoefficients dict per grid]}.
        order: {rpm: {'K', 'D', 'B': observed order p (per frequency for K, D)}}.
        extrapolated: {rpm: {'K', 'D', 'B': Richardson estimate}}.
    """
    grids: list
    speedsRpm: tuple
    frequenciesHz: tuple
    values: dict
    order: dict
    extrapolated: dict

    def Error(self, rpm, grid, name):
        """max|Z - Z_inf| / max|Z_inf| of coefficient ``name`` ('K', 'D', 'B') on ``grid`` (per frequency for K, D)."""
        k = self.grids.index(grid)
        return _RelativeError(self.values[rpm][k][name], self.extrapolated[rpm][name])

    def Rows(self):
        """Plain rows (JSON-able): per speed and grid, K, D at each frequency and B, and their errors."""
        rows = []
        for rpm in self.speedsRpm:
            for g, v in zip(self.grids, self.values[rpm]):
                rows.append({"rpm": rpm, "grid": [g.nTheta, g.nZ], "orificeRefinement": g.orificeRefinement,
                             "orificeSource": g.orificeSource, "frequencies_Hz": list(self.frequenciesHz),
                             "K_N_m": v["K"].tolist(), "D_Ns_m": v["D"].tolist(), "B": v["B"].tolist(),
                             "errorK": np.atleast_1d(self.Error(rpm, g, "K")).tolist(),
                             "errorD": np.atleast_1d(self.Error(rpm, g, "D")).tolist(),
                             "errorB": float(self.Error(rpm, g, "B"))})
        return rows


def _Largest(a):
    """max |entry| over the last two axes."""
    return np.max(np.abs(a), axis=(-2, -1))


def _RelativeError(z, ref):
    return _Largest(np.asarray(z) - ref) / _Largest(ref)


def GridConvergence(bearing, load, grids, speedsRpm=(0.0,), frequenciesHz=(0.0, 500.0), progress=None):
    """Film coefficients on a grid family (:func:`GridFamily`, at least three grids) and their Richardson estimate.

    The observed order is clipped to [0.5, 4] (a smaller one means the family is not in its asymptotic range:
    the estimate is then conservative, a larger one a lucky cancellation).

    Returns:
        :class:`GridConvergenceResult`.
    """
    if len(grids) < 3:
        raise InputError(f"GridConvergence: {len(grids)} grids given: need at least three (n, 2n, 4n)")
    for a, b in zip(grids[:-1], grids[1:]):
        if (b.nTheta, b.nZ) != (2 * a.nTheta, 2 * a.nZ):
            raise InputError(f"GridConvergence: grids {a.nTheta} x {a.nZ} and {b.nTheta} x {b.nZ}: each grid must "
                             "double the node counts of the previous one (GridFamily)")
    values, order, extrap = {}, {}, {}
    for rpm in speedsRpm:
        vs = []
        for g in grids:
            vs.append(FilmCoefficients(bearing, load, rpm, g, frequenciesHz))
            if progress:
                progress(rpm, g)
        values[rpm], order[rpm], extrap[rpm] = vs, {}, {}
        for name in ("K", "D", "B"):
            z1, z2, z3 = (v[name] for v in vs[-3:])
            d1, d2 = _Largest(z2 - z1), _Largest(z3 - z2)
            p = np.clip(np.log2(np.maximum(d1, 1e-300) / np.maximum(d2, 1e-300)), 0.5, 4.0)
            f = (2.0 ** p - 1.0)
            extrap[rpm][name] = z3 + (z3 - z2) / (f[..., None, None] if np.ndim(f) else f)
            order[rpm][name] = p
    return GridConvergenceResult(grids=list(grids), speedsRpm=tuple(speedsRpm), frequenciesHz=tuple(frequenciesHz),
                                 values=values, order=order, extrapolated=extrap)


def RichardsonPairError(result, order=2.0):
    """Error of the Richardson pair of the two coarsest grids (the rig's table) per speed and coefficient.

    The pair (n, 2n) extrapolated at ``order`` is compared with the three-grid estimate (observed order)
    and with the finest grid (4n) itself: max|Z_pair - Z_ref| / max|Z_ref| over frequencies.

    Returns:
        {rpm: {'K', 'D', 'B': {'vsEstimate': e, 'vsFinest': e}}}.
    """
    out = {}
    f = 1.0 / (2.0 ** order - 1.0)
    for rpm in result.speedsRpm:
        v = result.values[rpm]
        out[rpm] = {}
        for name in ("K", "D", "B"):
            pair = v[1][name] + (v[1][name] - v[0][name]) * f
            out[rpm][name] = {"vsEstimate": float(np.max(_RelativeError(pair, result.extrapolated[rpm][name]))),
                              "vsFinest": float(np.max(_RelativeError(pair, v[2][name])))}
    return out
