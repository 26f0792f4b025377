"""Case generators of a parameter study: plain-data parameter dicts, one per case.

:func:`GridCases` gives a full factorial grid, :func:`MonteCarloCases` reproducible random samples;
both return lists of dicts of plain data (numbers, strings, bools, lists, dicts) that
:func:`exurotor.sweeps.RunSweep` hands to a task. :func:`PlainData` is the check that every
parameter value is such plain data (a model object cannot cross a process boundary).
"""

import itertools
import math
import zlib

import numpy as np

from ..checks import CheckChoice, CheckFinite, CheckInteger, CheckNonNegative, CheckPositive
from ..errors import InputError

__all__ = ["GridCases", "MonteCarloCases", "PlainData", "CheckDistribution", "DISTRIBUTIONS"]

#: distribution kinds of :func:`MonteCarloCases` and their required keys
DISTRIBUTIONS = {"normal": ("mean", "std"), "uniform": ("low", "high"), "lognormal": ("median", "sigma")}


def PlainData(value, where):
    """Canonical plain-data copy of a parameter value (numpy scalars and arrays -> Python).

    Args:
        value: number, string, bool, None, or a list/tuple/array/dict (string keys) of them.
        where: name of the value for the error message, e.g. ``"cases[3]"``.

    Raises:
        InputError: a non-finite float or anything that is not plain data (naming ``where``).

    Example:
        >>> PlainData({"k": np.float64(2.0), "v": np.arange(2)}, "params")
        {'k': 2.0, 'v': [0, 1]}
    """
    if isinstance(value, (bool, str)) or value is None:
        return value
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        v = float(value)
        if not math.isfinite(v):
            raise InputError(f"{where} = {value!r}: must be finite")
        return v
    if isinstance(value, np.ndarray):
        return [PlainData(v, f"{where}[{i}]") for i, v in enumerate(value.tolist())]
    if isinstance(value, (list, tuple)):
        return [PlainData(v, f"{where}[{i}]") for i, v in enumerate(value)]
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            if not isinstance(k, str):
                raise InputError(f"{where}: key {k!r}: parameter names must be strings")
            out[k] = PlainData(v, f"{where}[{k!r}]")
        return out
    raise InputError(f"{where} = {value!r}: must be plain data (number, string, bool, list, dict); "
                     "build models inside the task from plain parameters")


def GridCases(grid, base=None, speeds=None, speedKey="speed"):
    """Full-factorial cases: every combination of the ``grid`` values, merged into ``base``.

    Args:
        grid: dict name -> list of values (first key varies slowest); may be empty ({}).
        base: dict of fixed parameters of every case (not repeated in ``grid``).
        speeds: optional list of speeds (rad/s), the innermost (fastest) axis, stored as ``speedKey``.
        speedKey: parameter name of the speed axis.

    Returns:
        list of dicts, len = product of the list lengths.

    Example:
        >>> [c["b"] for c in GridCases({"a": [1, 2], "b": [10, 20]})]
        [10, 20, 10, 20]
    """
    base = {} if base is None else base
    if not isinstance(grid, dict):
        raise InputError(f"grid = {grid!r}: must be a dict name -> list of values")
    if not isinstance(base, dict):
        raise InputError(f"base = {base!r}: must be a dict of fixed parameters")
    axes = dict(grid)
    if speeds is not None:
        if speedKey in axes:
            raise InputError(f"speeds: the grid already has {speedKey!r}; give the speeds once")
        axes[speedKey] = [CheckFinite(f"speeds[{i}]", s) for i, s in enumerate(np.atleast_1d(speeds))]
    for k, vals in axes.items():
        if not isinstance(k, str):
            raise InputError(f"grid: key {k!r}: parameter names must be strings")
        if k in base:
            raise InputError(f"grid[{k!r}]: also given as a fixed parameter; give it in one place only")
        if isinstance(vals, (str, bytes, dict)) or not hasattr(vals, "__len__"):
            raise InputError(f"grid[{k!r}] = {vals!r}: must be a list of values")
        if len(vals) == 0:
            raise InputError(f"grid[{k!r}]: is empty: give at least one value")
    base = PlainData(base, "base")
    keys = list(axes)
    lists = [[PlainData(v, f"grid[{k!r}][{j}]") for j, v in enumerate(axes[k])] for k in keys]
    out = []
    for combo in itertools.product(*lists):
        c = dict(base)
        c.update(zip(keys, combo))
        out.append(c)
    return out


def CheckDistribution(name, d):
    """Check one distribution table of :func:`MonteCarloCases` (see there for the kinds).

    Returns:
        (kind, dict of its checked float parameters).

    Raises:
        InputError: unknown kind, missing or unknown key, or a value out of range.

    Example:
        >>> CheckDistribution("k", {"kind": "uniform", "low": 1, "high": 2})
        ('uniform', {'low': 1.0, 'high': 2.0})
    """
    w = f"distributions[{name!r}]"
    if not isinstance(d, dict):
        raise InputError(f"{w} = {d!r}: must be a dict like {{'kind': 'normal', 'mean': 1.0, 'std': 0.1}}")
    kind = CheckChoice(f"{w}.kind", d.get("kind"), tuple(DISTRIBUTIONS))
    need = DISTRIBUTIONS[kind]
    extra = set(d) - {"kind", *need}
    if extra:
        raise InputError(f"{w}: unknown key(s) {sorted(extra)} for kind {kind!r}; allowed {list(need)}")
    for k in need:
        if k not in d:
            raise InputError(f"{w}: missing {k!r} (a {kind} distribution needs {list(need)})")
    p = {}
    if kind == "normal":
        p["mean"] = CheckFinite(f"{w}.mean", d["mean"])
        p["std"] = CheckNonNegative(f"{w}.std", d["std"])
    elif kind == "uniform":
        p["low"] = CheckFinite(f"{w}.low", d["low"])
        p["high"] = CheckFinite(f"{w}.high", d["high"])
        if p["high"] < p["low"]:
            raise InputError(f"{w}.high = {p['high']!r}: must be >= low = {p['low']!r}")
    else:
        p["median"] = CheckPositive(f"{w}.median", d["median"])
        p["sigma"] = CheckNonNegative(f"{w}.sigma", d["sigma"])
    return kind, p


def MonteCarloCases(base, distributions, n, seed, sampleKey="sample"):
    """``n`` random cases: ``base`` plus one draw of every distributed parameter.

    Each parameter has its own random stream seeded by ``(seed, crc32(name))``, so the samples are
    reproducible, do not depend on the dict order, and adding a parameter leaves the others' samples
    unchanged.

    Args:
        base: dict of fixed parameters (may be {}).
        distributions: dict name -> ``{'kind': 'normal', 'mean': m, 'std': s}``,
            ``{'kind': 'uniform', 'low': a, 'high': b}`` or
            ``{'kind': 'lognormal', 'median': m, 'sigma': s}`` (ln x ~ N(ln m, s^2); e.g. a
            coefficient factor with median 1).
        n: number of samples, >= 1.
        seed: integer >= 0.
        sampleKey: name of the sample-index parameter added to each case (None: not added).

    Example:
        >>> cs = MonteCarloCases({}, {"k": {"kind": "uniform", "low": 1.0, "high": 2.0}}, 3, seed=7)
        >>> len(cs), all(1.0 <= c["k"] <= 2.0 for c in cs)
        (3, True)
    """
    base = {} if base is None else base
    if not isinstance(base, dict):
        raise InputError(f"base = {base!r}: must be a dict of fixed parameters")
    if not isinstance(distributions, dict) or not distributions:
        raise InputError(f"distributions = {distributions!r}: must be a non-empty dict name -> distribution")
    n = CheckInteger("n", n, low=1, high=10 ** 7)
    seed = CheckInteger("seed", seed, low=0)
    draws = {}
    for name, d in distributions.items():
        if not isinstance(name, str):
            raise InputError(f"distributions: key {name!r}: parameter names must be strings")
        if name in base:
            raise InputError(f"distributions[{name!r}]: also given as a fixed parameter; give it in one place only")
        kind, p = CheckDistribution(name, d)
        rng = np.random.default_rng([seed, zlib.crc32(name.encode("utf-8"))])
        if kind == "normal":
            x = rng.normal(p["mean"], p["std"], n)
        elif kind == "uniform":
            x = rng.uniform(p["low"], p["high"], n)
        else:
            x = p["median"] * np.exp(rng.normal(0.0, p["sigma"], n))
        draws[name] = x
    if sampleKey is not None and (sampleKey in base or sampleKey in distributions):
        raise InputError(f"sampleKey = {sampleKey!r}: clashes with a parameter name")
    base = PlainData(base, "base")
    out = []
    for i in range(n):
        c = dict(base)
        if sampleKey is not None:
            c[sampleKey] = i
        for name, x in draws.items():
            c[name] = float(x[i])
        out.append(c)
    return out

