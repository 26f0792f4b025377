"""Tables of gas-bearing coefficients vs excitation frequency (and spin speed), cached on disk.

The cache key is a SHA-256 hash of every input (bearing description, grid, scheme, frequencies,
speeds, operating point, inputs, solver version). Files are written atomically; a damaged cache
file is recomputed. Cache folder: argument ``cacheDir``, else ``$EXUROTOR_CACHE_DIR``, else
``~/.cache/exurotor``.
"""

import hashlib
import io
import json
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..checks import CheckChoice
from ..errors import InputError
from ..io import WriteBytesAtomic
from .grid import Grid
from .perturbation import DynamicCoefficients
from .static import SCHEMES, DefaultGrid, EquilibriumPosition, SolveStatic

__all__ = ["CoefficientTable", "CacheDirectory", "TABLE_VERSION", "RichardsonTable"]

#: bump when the discretisation changes, so that old cache files are not reused
TABLE_VERSION = "reynolds-2"   # 2: default scheme 'auto' is central (was hybrid)


def CacheDirectory(cacheDir=None):
    """The cache folder (not created): argument, else $EXUROTOR_CACHE_DIR, else ~/.cache/exurotor."""
    if cacheDir is not None:
        return Path(cacheDir)
    env = os.environ.get("EXUROTOR_CACHE_DIR")
    return Path(env) if env else Path.home() / ".cache" / "exurotor"


@dataclass
class CoefficientTable:
    """K(w), D(w), B(w) on a grid of excitation frequencies w and spin speeds Omega.

    Attributes:
        frequencies: w (rad/s), increasing, shape (nF,).
        speeds: Omega (rad/s), increasing, shape (nS,).
        stiffness: (nS, nF, 2, 2) N/m; damping: (nS, nF, 2, 2) N s/m (row = force).
        activeForce: (nS, nF, 2, nInputs) complex, N per unit input.
        positions: (nS, 2) journal positions (m) at which the coefficients hold.
        key: the cache hash; fromCache: True if read from disk.
    """
    frequencies: np.ndarray
    speeds: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    activeForce: np.ndarray
    positions: np.ndarray
    key: str = ""
    fromCache: bool = False
    meta: dict = field(default_factory=dict)

    @property
    def impedance(self):
        """Z = K + i w D, (nS, nF, 2, 2)."""
        return self.stiffness + 1j * self.frequencies[None, :, None, None] * self.damping

    # --- construction -------------------------------------------------------------------------------
    @classmethod
    def Compute(cls, bearing, frequencies, speeds=(0.0,), position=None, load=None, grid=None, inputs=None,
                scheme="auto", cacheDir=None, useCache=True, progress=False):
        """Compute (or read from the cache) the coefficient table.

        Args:
            bearing: :class:`GasBearing`.
            frequencies: excitation frequencies w (rad/s), >= 0, strictly increasing.
            speeds: spin speeds Omega (rad/s), strictly increasing.
            position: fixed journal position (m) for all speeds, or
            load: static load (W_x, W_y) (N): the equilibrium position is found at each speed.
            grid, inputs, scheme: as in :func:`SolveStatic`.
            cacheDir: cache folder (see :func:`CacheDirectory`); useCache=False always recomputes (and
                does not write).
            progress: show a progress bar over the speeds.

        Example:
            >>> from exurotor.reynolds.geometry import GasBearing
            >>> b = GasBearing(radius=0.02, length=0.04, clearance=25e-6)
            >>> t = CoefficientTable.Compute(b, [0.0, 500.0], speeds=[1000.0], position=(0, -5e-6),
            ...                              grid=Grid(24, 9), useCache=False)
            >>> t.stiffness.shape
            (1, 2, 2, 2)
        """
        w = np.asarray(frequencies, float).reshape(-1)
        om = np.asarray(speeds, float).reshape(-1)
        for name, v, low in (("frequencies", w, 0.0), ("speeds", om, -np.inf)):
            if v.size == 0 or not np.all(np.isfinite(v)) or np.any(np.diff(v) <= 0) or np.any(v < low):
                raise InputError(f"{name} = {v.tolist()!r}: must be finite and strictly increasing"
                                 + (" and >= 0 (rad/s)" if low == 0 else " (rad/s)"))
        if (position is None) == (load is None):
            raise InputError("CoefficientTable.Compute: give exactly one of position (m) or load (N)")
        grid = grid or DefaultGrid(bearing)
        CheckChoice("scheme", scheme, SCHEMES, "CoefficientTable.Compute")
        desc = {"version": TABLE_VERSION, "bearing": bearing.Describe(), "grid": grid.Describe(), "scheme": scheme,
                "frequencies": w.tolist(), "speeds": om.tolist(),
                "position": None if position is None else [float(v) for v in position],
                "load": None if load is None else [float(v) for v in load],
                "inputs": None if inputs is None else [float(v) for v in np.ravel(inputs)]}
        key = hashlib.sha256(json.dumps(desc, sort_keys=True).encode()).hexdigest()
        path = CacheDirectory(cacheDir) / f"gasbearing-{key[:24]}.npz"
        if useCache and path.exists():
            try:
                t = cls.Load(path)
                if t.key == key:
                    t.fromCache = True
                    return t
            except Exception:  # damaged or foreign file: recompute and overwrite
                pass
        nS, nF, nIn = om.size, w.size, bearing.nInputs
        K = np.zeros((nS, nF, 2, 2))
        D = np.zeros((nS, nF, 2, 2))
        B = np.zeros((nS, nF, 2, nIn), dtype=complex)
        pos = np.zeros((nS, 2))
        it = range(nS)
        if progress:
            from ..progress import Progress
            it = Progress(it, desc="gas bearing table", total=nS)
        prev = None
        for k in it:
            if load is not None:
                eq = EquilibriumPosition(bearing, load, om[k], grid, inputs, scheme,
                                         initialPosition=None if prev is None else prev)
                sol = eq.solution
                prev = eq.position
            else:
                sol = SolveStatic(bearing, position, om[k], grid, inputs, scheme)
            r = DynamicCoefficients(sol, w, includeInputs=nIn > 0)
            K[k], D[k], B[k], pos[k] = r.stiffness, r.damping, r.activeForce, sol.position
        t = cls(frequencies=w, speeds=om, stiffness=K, damping=D, activeForce=B, positions=pos, key=key, meta=desc)
        if useCache:
            t.Save(path)
        return t

    # --- interpolation ------------------------------------------------------------------------------
    def _Weights(self, grid, value, name):
        if grid.size == 1:
            if value is not None and not np.isclose(value, grid[0]):
                raise InputError(f"{name} = {value!r}: table holds only {grid[0]!r}")
            return 0, 0, 0.0
        v = grid[0] if value is None else float(value)
        if not grid[0] <= v <= grid[-1]:
            raise InputError(f"{name} = {value!r}: outside the table range [{grid[0]:g}, {grid[-1]:g}] (rad/s)")
        i = int(np.clip(np.searchsorted(grid, v) - 1, 0, grid.size - 2))
        return i, i + 1, (v - grid[i]) / (grid[i + 1] - grid[i])

    def _Interp(self, arr, frequency, speed):
        i0, i1, a = self._Weights(self.speeds, speed, "speed")
        j0, j1, b = self._Weights(self.frequencies, frequency, "frequency")
        row = lambda i: (1 - b) * arr[i, j0] + b * arr[i, j1]
        return (1 - a) * row(i0) + a * row(i1)

    def Interpolate(self, frequency, speed=None):
        """(K, D) (2x2 each) at w = frequency and Omega = speed, bilinear; no extrapolation."""
        return self._Interp(self.stiffness, frequency, speed), self._Interp(self.damping, frequency, speed)

    def ActiveForce(self, frequency, speed=None):
        """B (2 x nInputs, complex) at (frequency, speed), bilinear."""
        return self._Interp(self.activeForce, frequency, speed)

    # --- files --------------------------------------------------------------------------------------
    def Save(self, path):
        """Write the table as .npz atomically."""
        buf = io.BytesIO()
        np.savez(buf, frequencies=self.frequencies, speeds=self.speeds, stiffness=self.stiffness,
                 damping=self.damping, activeForce=self.activeForce, positions=self.positions,
                 key=np.array(self.key), meta=np.array(json.dumps(self.meta)))
        return WriteBytesAtomic(path, buf.getvalue())

    @classmethod
    def Load(cls, path):
        """Read a table written by :meth:`Save`."""
        with np.load(path, allow_pickle=False) as f:
            return cls(frequencies=f["frequencies"], speeds=f["speeds"], stiffness=f["stiffness"],
                       damping=f["damping"], activeForce=f["activeForce"], positions=f["positions"],
                       key=str(f["key"]), meta=json.loads(str(f["meta"])))


def RichardsonTable(fine, coarse, order=2.0):
    """Richardson extrapolation of two tables on grids h and 2h: Z = Z_h + (Z_h - Z_2h) / (2^p - 1).

    For coefficients that converge at order p with the grid (a family with the same mapping and half the
    node counts), this removes the leading error term: the rig's film (docs/gas_bearing_rig.md) is
    converged to < 1 % by two affordable grids where a single grid would need four times the nodes.

    Args:
        fine, coarse: :class:`CoefficientTable` of the same bearing, frequencies, speeds and load on grids
            h and 2h.
        order: p (2 for the central finite-volume scheme on a smooth grid family).

    Returns:
        :class:`CoefficientTable` (key = hash of both keys and p; meta holds both tables' descriptions).

    Example:
        >>> t = CoefficientTable(np.zeros(1), np.zeros(1), np.ones((1, 1, 2, 2)), np.ones((1, 1, 2, 2)),
        ...                      np.ones((1, 1, 2, 0)), np.zeros((1, 2)))
        >>> float(RichardsonTable(t, t).stiffness[0, 0, 0, 0])
        1.0
    """
    for name in ("frequencies", "speeds"):
        a, b = getattr(fine, name), getattr(coarse, name)
        if a.shape != b.shape or not np.allclose(a, b, rtol=1e-12, atol=0.0):
            raise InputError(f"RichardsonTable: the two tables have different {name}")
    if not (np.isfinite(order) and order > 0):
        raise InputError(f"RichardsonTable: order = {order!r}: must be > 0")
    f = 1.0 / (2.0 ** order - 1.0)
    ext = lambda a, b: a + (a - b) * f          # noqa: E731
    key = hashlib.sha256(f"{fine.key}|{coarse.key}|{order!r}".encode()).hexdigest()
    return CoefficientTable(frequencies=fine.frequencies, speeds=fine.speeds,
                            stiffness=ext(fine.stiffness, coarse.stiffness), damping=ext(fine.damping, coarse.damping),
                            activeForce=ext(fine.activeForce, coarse.activeForce),
                            positions=ext(fine.positions, coarse.positions), key=key,
                            fromCache=fine.fromCache and coarse.fromCache,
                            meta={"richardson": {"order": order, "fine": fine.meta, "coarse": coarse.meta}})
