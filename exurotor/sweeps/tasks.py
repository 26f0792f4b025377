"""Built-in sweep tasks: plain parameters in, a dict of numbers out (:mod:`exurotor.sweeps`, docs/sweeps.md).

Every task builds its own rotor from plain parameters, so it can run in any worker process:

* ``model``: path of a rotor model file (TOML, :func:`exurotor.model.modelio.LoadRotorModel`), or
* ``rigid``: a table for :class:`~exurotor.model.rigidrotor.RigidRotorModel` — ``mass``,
  ``polarInertia``, ``diametralInertia``, optional ``centerOfMass``, ``unbalanceMagnitude``,
  ``unbalancePhase``, ``unbalancePosition``, and ``bearings`` = list of tables with
  ``axialPosition`` and any of ``kxx ... cyy``.

Bearing coefficient overrides (the usual Monte Carlo or grid variables), applied to the model's
:class:`~exurotor.model.components.LinearBearing` objects:

* ``"bearing.kxx" = v``: set kxx of every bearing to v (N/m; ``c..`` in N s/m);
* ``"bearing[1].cyy" = v``: set cyy of bearing 1 only (bearings counted from 0 in file order);
* ``"bearing.kxxFactor" = f`` or ``"bearing[1].kxxFactor" = f``: multiply the model's value (or
  its speed table) by f.

Speeds (exactly one of): ``speed`` (rad/s), ``speeds`` (list, rad/s), ``rpm = [START, STOP, N]``
(like the command line's ``--rpm``).

Tasks: :func:`CampbellTask`, :func:`UnbalanceTask`, :func:`LogDecTask` (and :func:`SquareTask`, a
trivial task for trying out executors). ``TASKS`` maps the spec-file names to them.
"""

import hashlib
import math
import os
import re

import numpy as np

from ..checks import MAX_SPEED, MAX_SPEED_RPM
from ..errors import InputError, NumericalError
from ..model.components import BEARING_COEFFICIENTS

__all__ = ["CampbellTask", "UnbalanceTask", "LogDecTask", "SquareTask", "TASKS", "BuildSystem",
           "ParameterError", "LowestModes", "ModelToken"]

RPM = math.pi / 30.0  # rad/s per rpm

_OVERRIDE = re.compile(r"^bearing(?:\[(\d+)\])?\.(" + "|".join(BEARING_COEFFICIENTS) + r")(Factor)?$")
_MODEL_KEYS = ("model", "rigid")
_SPEED_KEYS = ("speed", "speeds", "rpm")
_RIGID_KEYS = ("mass", "polarInertia", "diametralInertia", "centerOfMass", "unbalanceMagnitude",
               "unbalancePhase", "unbalancePosition", "bearings", "name")


class ParameterError(InputError):
    """Bad task parameter; ``key`` is the parameter name (used to point into a spec file)."""

    def __init__(self, key, message):
        self.key = key
        sep = " " if message.startswith("= ") else ": "
        super().__init__(f"{key}{sep}{message}")


# --------------------------------------------------------------------------- models
_MODEL_CACHE = {}


def _LoadModelFile(path):
    """Load a rotor model file; the parsed model is kept per (path, mtime, size) in this process.

    Its constant (shaft, disc) matrices are assembled here once, so that every case's copy
    (:func:`_CaseCopy`) shares them.
    """
    from ..model.modelio import LoadRotorModel
    st = os.stat(path)
    key = (os.path.abspath(path), st.st_mtime_ns, st.st_size)
    if key not in _MODEL_CACHE:
        _MODEL_CACHE.clear()  # keep one model: sweeps use one file
        model = LoadRotorModel(path)
        if _PlainParts(model):
            model.ConstantMatrices()
        _MODEL_CACHE[key] = model
    return _MODEL_CACHE[key]


def _PlainParts(model):
    """True for a RotorModel of plain components only (no hook objects with their own state)."""
    from ..model.components import Disc, LinearBearing, PointMass
    from ..model.rotor import RotorModel
    return (isinstance(model, RotorModel) and all(isinstance(b, LinearBearing) for b in model.bearings)
            and all(isinstance(d, Disc) for d in model.discs)
            and all(isinstance(p, PointMass) for p in model.pointMasses))


def _CaseCopy(model):
    """A copy of the loaded model that a case may change the bearings of.

    The overrides replace bearing objects (never change one in place) and the constant matrices
    hold no bearing coefficients, so a model of plain components is copied shallowly with its
    own bearing list: shaft, discs and the assembled constant matrices are shared (a deep copy
    of a 4352-element shaft and its re-assembly cost a quarter of a LogDecTask case). Anything
    else is copied deeply.
    """
    import copy
    if not _PlainParts(model):
        return copy.deepcopy(model)
    out = copy.copy(model)
    out.bearings = list(model.bearings)
    return out


def ModelToken(params):
    """Cache token of a case: sha256 of the model file's bytes ('' for a rigid model).

    A changed model file thus never reuses cached results of the old one.
    """
    path = params.get("model")
    if not isinstance(path, str):
        return ""
    try:
        with open(path, "rb") as f:
            return hashlib.sha256(f.read()).hexdigest()
    except OSError:
        return ""


def _Rigid(d):
    from ..model.components import LinearBearing
    from ..model.rigidrotor import RigidRotorModel
    if not isinstance(d, dict):
        raise ParameterError("rigid", f"= {d!r}: must be a table of RigidRotorModel arguments")
    bad = sorted(set(d) - set(_RIGID_KEYS))
    if bad:
        raise ParameterError(f"rigid.{bad[0]}", f"unknown key; allowed {list(_RIGID_KEYS)}")
    for k in ("mass", "polarInertia", "diametralInertia", "bearings"):
        if k not in d:
            raise ParameterError(f"rigid.{k}", "missing")
    bs = d["bearings"]
    if not isinstance(bs, list) or not bs:
        raise ParameterError("rigid.bearings", f"= {bs!r}: must be a non-empty list of bearing tables")
    bearings = []
    for i, b in enumerate(bs):
        if not isinstance(b, dict):
            raise ParameterError(f"rigid.bearings[{i}]", f"= {b!r}: must be a table")
        try:
            bearings.append(LinearBearing(**b))
        except (TypeError, InputError) as e:
            raise ParameterError(f"rigid.bearings[{i}]", str(e)) from None
    kw = {k: v for k, v in d.items() if k != "bearings"}
    try:
        return RigidRotorModel(bearings=bearings, **kw)
    except InputError as e:
        raise ParameterError("rigid", str(e)) from None


def _Overrides(params):
    """List of (bearing index or None, coefficient, isFactor, value) from the parameters."""
    out = []
    for k, v in params.items():
        m = _OVERRIDE.match(k)
        if m is None:
            continue
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ParameterError(k, f"= {v!r}: must be a finite number")
        out.append((None if m.group(1) is None else int(m.group(1)), m.group(2), m.group(3) is not None, float(v)))
    return out


def _ApplyOverrides(model, overrides):
    from ..model.components import LinearBearing
    for idx, name, isFactor, value in overrides:
        targets = range(len(model.bearings)) if idx is None else [idx]
        for i in targets:
            b = model.bearings[i]
            if not isinstance(b, LinearBearing):
                raise ParameterError(f"bearing[{i}].{name}", f"bearing {i} is a {type(b).__name__}, "
                                     "not a LinearBearing: its coefficients cannot be overridden")
            d = b.AsDict()
            old = d.get(name, 0.0)
            d[name] = (np.asarray(old) * value).tolist() if isFactor and np.ndim(old) else (
                old * value if isFactor else value)
            model.bearings[i] = LinearBearing(**d)
    return model


def BuildSystem(params):
    """The rotor of a case: the model (file or rigid table) with the bearing overrides applied.

    Example:
        >>> p = {"rigid": {"mass": 10.0, "polarInertia": 0.05, "diametralInertia": 0.025,
        ...      "bearings": [{"axialPosition": -0.2, "kxx": 1e6, "kyy": 1e6},
        ...                   {"axialPosition": 0.2, "kxx": 1e6, "kyy": 1e6}]}, "bearing[1].kxx": 3e6}
        >>> float(BuildSystem(p).Matrices(0.0).K[0, 0])
        4000000.0
    """
    if "model" in params:
        model = _CaseCopy(_LoadModelFile(params["model"]))
    elif "rigid" in params:
        model = _Rigid(params["rigid"])
    else:
        raise ParameterError("model", "missing: give model = 'file.toml' or a rigid = {...} table")
    return _ApplyOverrides(model, _Overrides(params))


def _Speeds(params):
    given = [k for k in _SPEED_KEYS if k in params]
    if len(given) != 1:
        raise ParameterError("speeds", f"give exactly one of {list(_SPEED_KEYS)} (got {given or 'none'})")
    k = given[0]
    v = params[k]
    if k == "speed":
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 <= v <= MAX_SPEED:
            raise ParameterError("speed", f"= {v!r}: must be a number in [0, {MAX_SPEED:.6g}] rad/s")
        return np.array([float(v)]), True
    if k == "speeds":
        if not isinstance(v, list) or not v or not all(
                isinstance(s, (int, float)) and not isinstance(s, bool) and 0 <= s <= MAX_SPEED for s in v):
            raise ParameterError("speeds", f"= {v!r}: must be a non-empty list of speeds in "
                                 f"[0, {MAX_SPEED:.6g}] rad/s")
        return np.array(v, dtype=float), False
    if not (isinstance(v, list) and len(v) == 3):
        raise ParameterError("rpm", f"= {v!r}: must be [START, STOP, N]")
    start, stop, n = v
    if not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v) or not (
            0 <= start <= stop <= MAX_SPEED_RPM):
        raise ParameterError("rpm", f"= {v!r}: need 0 <= START <= STOP <= {MAX_SPEED_RPM:g} (rpm)")
    if not isinstance(n, int) or not 1 <= n <= 100000:
        raise ParameterError("rpm", f"N = {n!r}: must be an integer in [1, 100000]")
    return np.linspace(start, stop, n) * RPM, False


def _CheckCommon(params, extra):
    known = set(_MODEL_KEYS) | set(_SPEED_KEYS) | set(extra) | {"sample"}
    for k in params:
        if k not in known and _OVERRIDE.match(k) is None:
            raise ParameterError(k, f"unknown parameter; allowed {sorted(known)} and bearing overrides "
                                 "like 'bearing.kxx', 'bearing[0].cyy', 'bearing.kxxFactor'")
    models = [k for k in _MODEL_KEYS if k in params]
    if len(models) != 1:
        raise ParameterError("model", f"give exactly one of 'model' (file) or 'rigid' (table), got {models or 'none'}")
    if "model" in params:
        p = params["model"]
        if not isinstance(p, str) or not os.path.isfile(p):
            raise ParameterError("model", f"= {p!r}: file not found")
        model = _LoadModelFile(p)
    else:
        model = _Rigid(params["rigid"])
    for idx, name, _f, _v in _Overrides(params):
        if idx is not None and idx >= len(model.bearings):
            raise ParameterError(f"bearing[{idx}].{name}", f"bearing index {idx}: allowed range "
                                 f"[0, {len(model.bearings) - 1}] ({len(model.bearings)} bearings)")
    _Speeds(params)
    return model


def _CheckModes(params):
    n = params.get("nModes", 4)
    if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= 1000:
        raise ParameterError("nModes", f"= {n!r}: must be an integer in [1, 1000]")
    return n


# --------------------------------------------------------------------------- analyses
def LowestModes(system, speed, nModes):
    """Lowest ``nModes`` oscillatory modes (Im > 0, by damped frequency) at ``speed`` (rad/s),
    from :func:`exurotor.analysis.modalanalysis.ModalAnalysis` (dense state space).

    Returns:
        (frequency_Hz, dampingRatio, logDec), each (nModes,), NaN-padded if the system has fewer.
    """
    from ..analysis.modalanalysis import ModalAnalysis
    res = ModalAnalysis(system, speed, nModes=nModes)
    f = np.full(nModes, np.nan)
    z = np.full(nModes, np.nan)
    d = np.full(nModes, np.nan)
    k = res.nModes
    f[:k] = res.dampedFrequenciesHz
    z[:k] = res.dampingRatios
    d[:k] = res.logDecrements
    return f, z, d


def CampbellTask(params):
    """Lowest natural frequencies, damping ratios and log decrements over speed.

    Parameters: model or rigid, bearing overrides, one of speed/speeds/rpm, ``nModes`` (default 4).

    Returns:
        dict with ``frequency_Hz``, ``dampingRatio``, ``logDec``: (nSpeeds, nModes) arrays, or
        (nModes,) for a single ``speed``; ``speeds`` (rad/s) for lists.

    Example:
        >>> p = {"rigid": {"mass": 10.0, "polarInertia": 0.0, "diametralInertia": 0.025,
        ...      "bearings": [{"axialPosition": -0.2, "kxx": 1e6, "kyy": 1e6},
        ...                   {"axialPosition": 0.2, "kxx": 1e6, "kyy": 1e6}]}, "speed": 0.0, "nModes": 1}
        >>> round(float(CampbellTask(p)["frequency_Hz"][0]), 4)  # sqrt(2e6/10)/2pi
        71.1763
    """
    nModes = _CheckModes(params)
    system = BuildSystem(params)
    speeds, single = _Speeds(params)
    rows = [LowestModes(system, s, nModes) for s in speeds]
    out = {name: np.array([r[j] for r in rows]) for j, name in enumerate(("frequency_Hz", "dampingRatio", "logDec"))}
    if single:
        return {k: v[0] for k, v in out.items()}
    out["speeds"] = speeds
    return out


def _CheckCampbell(params):
    _CheckCommon(params, ("nModes",))
    _CheckModes(params)


CampbellTask.Check = _CheckCampbell
CampbellTask.CacheToken = ModelToken


def LogDecTask(params):
    """Minimum log decrement of the lowest ``nModes`` modes over the speeds (a stability margin).

    Parameters: as :func:`CampbellTask`.

    Returns:
        dict with ``minLogDec``, ``minLogDecSpeed`` (rad/s), ``minLogDecSpeed_rpm``,
        ``minLogDecFrequency_Hz`` (damped frequency of that mode) and ``stable`` (minLogDec > 0).
    """
    nModes = _CheckModes(params)
    system = BuildSystem(params)
    speeds, _ = _Speeds(params)
    best = (math.inf, math.nan, math.nan)
    for s in speeds:
        f, _z, d = LowestModes(system, s, nModes)
        if np.all(np.isnan(d)):
            continue
        j = int(np.nanargmin(d))
        if d[j] < best[0]:
            best = (float(d[j]), float(s), float(f[j]))
    if not math.isfinite(best[0]):
        raise NumericalError("no oscillatory mode found at any speed (all eigenvalues real)")
    return {"minLogDec": best[0], "minLogDecSpeed": best[1], "minLogDecSpeed_rpm": best[1] / RPM,
            "minLogDecFrequency_Hz": best[2], "stable": bool(best[0] > 0.0)}


LogDecTask.Check = _CheckCampbell
LogDecTask.CacheToken = ModelToken


def UnbalanceTask(params):
    """Peak unbalance response at one station over the speeds (0-peak amplitude).

    Solves ``(K - W^2 M + i W (C + W G)) Q = F(W)`` at each speed W with
    :func:`exurotor.analysis.response.UnbalanceResponse`; the amplitude at the station is
    ``max(|X|, |Y|)`` of its lateral coordinates (``system.lateralDofs[node]``; node index of an
    FE model, 0 = centre of mass of a rigid one).

    Parameters: model or rigid, bearing overrides, one of speed/speeds/rpm, ``node`` (default 0).

    Returns:
        dict with ``peakAmplitude_m``, ``peakSpeed`` (rad/s), ``peakSpeed_rpm`` and
        ``amplitude_m`` ((nSpeeds,) for a speed list).
    """
    system = BuildSystem(params)
    speeds, single = _Speeds(params)
    node = _CheckNode(params, system)
    from ..analysis.response import UnbalanceResponse
    res = UnbalanceResponse(system, speeds, nodes=[node])
    amp = np.maximum(np.abs(res.X[:, 0]), np.abs(res.Y[:, 0]))
    if not np.all(np.isfinite(amp)):
        raise NumericalError("unbalance response is not finite (undamped resonance on the speed grid?)")
    j = int(np.argmax(amp))
    out = {"peakAmplitude_m": float(amp[j]), "peakSpeed": float(speeds[j]), "peakSpeed_rpm": float(speeds[j] / RPM)}
    if not single:
        out["amplitude_m"] = amp
    return out


def _CheckNode(params, system):
    """The ``node`` parameter (default 0), a station index of ``system.lateralDofs``."""
    node = params.get("node", 0)
    n = len(np.asarray(system.lateralDofs).reshape(-1, 2))
    if isinstance(node, bool) or not isinstance(node, int) or not 0 <= node < n:
        raise ParameterError("node", f"= {node!r}: allowed range [0, {n - 1}]")
    return node


def _CheckUnbalance(params):
    _CheckNode(params, _CheckCommon(params, ("node",)))


UnbalanceTask.Check = _CheckUnbalance
UnbalanceTask.CacheToken = ModelToken


def SquareTask(params):
    """Trivial task ``{'y': x**2}`` for trying out executors and caches (x: a number).

    Example:
        >>> SquareTask({"x": 3.0})
        {'y': 9.0}
    """
    x = params["x"]
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise TypeError(f"x = {x!r}: must be a number")
    return {"y": float(x) ** 2}


#: spec-file task names
TASKS = {"campbell": CampbellTask, "unbalance": UnbalanceTask, "logdec": LogDecTask, "square": SquareTask}
