"""Undamped critical speed map: critical speeds of a FE rotor against the bearing stiffness.

Every bearing of the model (or the ones chosen) is replaced by an isotropic spring k to ground
with no damping and no cross-coupling; other bearings (e.g. seals) are left out, and so are
pedestals' own masses. Without damping and gyroscopic effect (speed 0) the x-z and y-z planes
decouple and are equal, so the natural frequencies are those of one plane,
``K_x phi = w^2 M_x phi`` on the [x, thetaY] coordinates (``scipy.linalg.eigh``, solved as
``M_x phi = w^-2 K_x phi`` for the largest w^-2, which keeps soft-bearing modes accurate), for each
stiffness of a grid. The bearings' actual direct stiffness against speed, kxx(speed) and
kyy(speed), drawn on the same axes (stiffness, speed), crosses the mode lines where a critical
speed of the real rotor is expected: those crossings are the ``intersections``.

Example:
    >>> from exurotor.model.material import STEEL
    >>> from exurotor.model.shaft import ShaftElement
    >>> from exurotor.model.components import LinearBearing
    >>> from exurotor.model.rotor import RotorModel
    >>> rotor = RotorModel([ShaftElement(0.25, 0.05, STEEL)] * 4,
    ...                    bearings=[LinearBearing(0, kxx=1e6, kyy=1e6), LinearBearing(4, kxx=1e6, kyy=1e6)])
    >>> ucs = UndampedCriticalSpeedMap(rotor, np.logspace(5, 9, 5), nModes=2)
    >>> ucs.frequencies.shape
    (5, 2)
"""

import math
from dataclasses import dataclass, field

import numpy as np

from ..checks import CheckInteger
from ..errors import InputError, NumericalError

__all__ = ["UcsResult", "UndampedCriticalSpeedMap"]


@dataclass
class UcsResult:
    """Undamped critical speed map.

    Attributes:
        stiffnesses: (nK,) bearing stiffness grid (N/m).
        frequencies: (nK, nModes) undamped natural frequencies (rad/s) = critical speeds.
        bearingCurves: one dict per (bearing, direction): ``name``, ``node``, ``coefficient``
            ("kxx" / "kyy"), ``speeds`` (rad/s) and ``stiffness`` (N/m) arrays.
        intersections: one dict per crossing: ``name``, ``coefficient``, ``mode`` (0-based),
            ``stiffness`` (N/m), ``speed`` (rad/s).
        bearingNodes: nodes of the springs that were varied.
    """
    stiffnesses: np.ndarray
    frequencies: np.ndarray
    bearingCurves: list = field(default_factory=list)
    intersections: list = field(default_factory=list)
    bearingNodes: list = field(default_factory=list)

    def ToDict(self):
        """Plain-data form for JSON (speeds in rpm)."""
        rpm = 30.0 / math.pi
        return {"stiffnesses_N_m": self.stiffnesses.tolist(),
                "criticalSpeeds_rpm": (self.frequencies * rpm).tolist(),
                "bearingNodes": list(self.bearingNodes),
                "bearingCurves": [{"name": c["name"], "node": c["node"], "coefficient": c["coefficient"],
                                   "speeds_rpm": (np.asarray(c["speeds"]) * rpm).tolist(),
                                   "stiffness_N_m": np.asarray(c["stiffness"]).tolist()}
                                  for c in self.bearingCurves],
                "intersections": [{"name": i["name"], "coefficient": i["coefficient"], "mode": i["mode"],
                                   "stiffness_N_m": i["stiffness"], "speed_rpm": i["speed"] * rpm}
                                  for i in self.intersections]}


def _PlaneMatrices(model):
    """Dense M, K of the x-z plane ([x, thetaY] of every shaft node) of shaft, discs, point masses."""
    c = model.ConstantMatrices()
    idx = np.sort(np.concatenate([4 * np.arange(model.nNodes), 4 * np.arange(model.nNodes) + 3]))
    M = c.M[idx][:, idx].toarray() if hasattr(c.M, "toarray") else np.asarray(c.M)[np.ix_(idx, idx)]
    K = c.K[idx][:, idx].toarray() if hasattr(c.K, "toarray") else np.asarray(c.K)[np.ix_(idx, idx)]
    return M, K


def _Crossings(stiff, freq, ks, speeds):
    """Points where speed = freq(k_b(speed)) along one bearing curve (log-log interpolation)."""
    out = []
    ks = np.asarray(ks, dtype=float)
    speeds = np.asarray(speeds, dtype=float)
    ok = ks > 0.0
    if ok.sum() < 2:
        return out
    ks, speeds = ks[ok], speeds[ok]
    # a fine walk along the curve
    t = np.linspace(0.0, len(ks) - 1.0, 20 * len(ks))
    kk = np.exp(np.interp(t, np.arange(len(ks)), np.log(ks)))
    ss = np.interp(t, np.arange(len(ks)), speeds)
    inside = (kk >= stiff[0]) & (kk <= stiff[-1])
    f = np.exp(np.interp(np.log(kk), np.log(stiff), np.log(freq)))
    g = np.where(inside, f - ss, np.nan)
    for j in range(len(g) - 1):
        if np.isfinite(g[j]) and np.isfinite(g[j + 1]) and g[j] * g[j + 1] <= 0.0 and g[j] != g[j + 1]:
            a = g[j] / (g[j] - g[j + 1])
            out.append((float(np.exp(np.log(kk[j]) + a * (np.log(kk[j + 1]) - np.log(kk[j])))),
                        float(ss[j] + a * (ss[j + 1] - ss[j]))))
    return out


def UndampedCriticalSpeedMap(model, stiffnesses, nModes=4, bearings=None, bearingSpeeds=None):
    """Undamped critical speeds against bearing stiffness, with the bearings' K(speed) crossings.

    Args:
        model: a :class:`~exurotor.model.rotor.RotorModel`.
        stiffnesses: bearing stiffness grid (N/m), > 0, increasing (e.g. ``np.logspace(6, 10, 50)``).
        nModes: number of lowest modes (int >= 1).
        bearings: indices into ``model.bearings`` of the bearings replaced by the spring (default all
            of them); the others are left out of the map.
        bearingSpeeds: speeds (rad/s) at which the bearing curves are drawn; default: each
            bearing's own table speeds, or for constant coefficients 0 to 1.2 x the highest
            critical speed of the map.

    Returns:
        :class:`UcsResult`.

    Raises:
        InputError: bad arguments (named, with the allowed range).
    """
    from ..model.components import LinearBearing
    from ..model.rotor import RotorModel
    from scipy.linalg import eigh
    w = "UndampedCriticalSpeedMap"
    if not isinstance(model, RotorModel):
        raise InputError(f"{w}: model = {type(model).__name__}: must be a RotorModel (FE rotor)")
    k = np.asarray(stiffnesses, dtype=float).ravel()
    if k.size < 2 or not np.all(np.isfinite(k)) or np.any(k <= 0.0) or np.any(np.diff(k) <= 0.0):
        raise InputError(f"{w}: stiffnesses: must be at least 2 increasing values in (0, inf) N/m")
    nModes = CheckInteger("nModes", nModes, low=1, high=2 * model.nNodes - 1, where=w)
    if bearings is None:
        bearings = list(range(len(model.bearings)))
    chosen = []
    for i in bearings:
        if isinstance(i, bool) or not isinstance(i, (int, np.integer)) or not 0 <= i < len(model.bearings):
            raise InputError(f"{w}: bearings: index {i!r}: allowed range [0, {len(model.bearings) - 1}]")
        chosen.append(model.bearings[i])
    if not chosen:
        raise InputError(f"{w}: no bearings to vary: the model has no bearings")
    nodes = [int(b.node) for b in chosen]
    M, K0 = _PlaneMatrices(model)
    rows = [2 * n for n in nodes]
    freq = np.empty((k.size, nModes))
    n = M.shape[0]
    for j, kj in enumerate(k):
        K = K0.copy()
        K[rows, rows] += kj
        # the lowest w^2 as the largest 1/w^2 of M phi = (1/w^2) K phi: accurate for soft bearings,
        # where the lowest w^2 of K phi = w^2 M phi is lost next to the stiff shaft modes
        try:
            mu = eigh(M, K, eigvals_only=True, subset_by_index=[n - nModes, n - 1])
        except np.linalg.LinAlgError:
            raise NumericalError(f"{w}: stiffness matrix not positive definite at k = {kj:g} N/m "
                                 f"(is the rotor held by the varied bearings?)") from None
        freq[j] = 1.0 / np.sqrt(mu[::-1])
    res = UcsResult(k, freq, bearingNodes=nodes)
    for b in chosen:
        base = b.bearing if (not isinstance(b, LinearBearing) and hasattr(b, "bearing")) else b
        if not isinstance(base, LinearBearing):
            continue
        if bearingSpeeds is not None:
            sp = np.asarray(bearingSpeeds, dtype=float)
        elif base.speeds is not None:
            sp = np.asarray(base.speeds, dtype=float)
        else:
            sp = np.linspace(0.0, 1.2 * float(freq.max()), 50)
        for coeff in ("kxx", "kyy"):
            ks = np.array([base.Value(coeff, s) for s in sp])
            name = getattr(base, "name", None) or f"bearing at node {int(b.node)}"
            res.bearingCurves.append({"name": name, "node": int(b.node), "coefficient": coeff,
                                      "speeds": sp, "stiffness": ks})
            for m in range(nModes):
                for kx, s in _Crossings(k, freq[:, m], ks, sp):
                    res.intersections.append({"name": name, "coefficient": coeff, "mode": m,
                                              "stiffness": kx, "speed": s})
    return res
