"""The case cache of a parameter study: one small JSON file per completed case.

A case's file is named by :func:`CaseKey`, a stable hash of the task name, the case parameters and
an optional token (e.g. a hash of the model file), so an interrupted study resumes where it stopped
and a changed case or model never reuses an old result. Results round-trip exactly (floats by
repr, arrays with their dtype); files are written atomically, and a damaged file reads as missing.
"""

import hashlib
import json

import numpy as np

from ..io import WriteTextAtomic
from .cases import PlainData

__all__ = ["TaskName", "CaseKey", "ReadCachedCase", "WriteCachedCase", "CACHE_VERSION"]

#: format version of the cache files; a file of another version is recomputed
CACHE_VERSION = 1


def TaskName(task):
    """Stable name ``module.qualname`` of a task function (used in cache keys and results)."""
    mod = getattr(task, "__module__", None) or "?"
    qual = getattr(task, "__qualname__", None) or getattr(task, "__name__", None) or repr(task)
    return f"{mod}.{qual}"


def CaseKey(task, params, token=""):
    """Stable hex hash (sha256, 24 digits) of task name, plain parameters and an optional token.

    Args:
        task: the task function (its ``module.qualname`` enters the key).
        params: the case's parameter dict (plain data; key order does not matter).
        token: extra text, e.g. a hash of the model file the case reads.

    Example:
        >>> CaseKey(len, {"a": 1.0}) == CaseKey(len, {"a": 1.0})
        True
    """
    blob = json.dumps({"task": TaskName(task), "params": PlainData(params, "params"), "token": str(token),
                       "version": CACHE_VERSION}, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(blob.encode("utf-8")).hexdigest()[:24]


def _Encode(v):
    """Result value -> JSON with exact round trip (floats by repr; arrays tagged with dtype)."""
    if isinstance(v, np.ndarray):
        if v.dtype.kind == "c":
            return {"__ndarray__": v.real.tolist(), "imag": v.imag.tolist(), "dtype": str(v.dtype)}
        if v.dtype.kind in "biufU":
            return {"__ndarray__": v.tolist(), "dtype": str(v.dtype)}
        return {"__ndarray__": [_Encode(x) for x in v.tolist()], "dtype": "object"}
    if isinstance(v, np.generic):
        return _Encode(v.item())
    if isinstance(v, complex):
        return {"__complex__": [v.real, v.imag]}
    if isinstance(v, dict):
        return {"__dict__": {str(k): _Encode(x) for k, x in v.items()}}
    if isinstance(v, (list, tuple)):
        return [_Encode(x) for x in v]
    if v is None or isinstance(v, (bool, int, float, str)):
        return v
    raise TypeError(f"result value {v!r} of type {type(v).__name__} cannot be stored "
                    "(use numbers, strings, bools, lists or numpy arrays)")


def _Decode(v):
    """Inverse of :func:`_Encode`."""
    if isinstance(v, dict):
        if "__ndarray__" in v:
            if v["dtype"] == "object":
                return np.array([_Decode(x) for x in v["__ndarray__"]], dtype=object)
            a = np.array(v["__ndarray__"], dtype=np.dtype(v["dtype"]).type(0).real.dtype
                         if "imag" in v else v["dtype"])
            if "imag" in v:
                a = a + 1j * np.array(v["imag"], dtype=a.dtype)
                a = a.astype(v["dtype"])
            return a
        if "__complex__" in v:
            return complex(*v["__complex__"])
        if "__dict__" in v:
            return {k: _Decode(x) for k, x in v["__dict__"].items()}
    if isinstance(v, list):
        return [_Decode(x) for x in v]
    return v


def ReadCachedCase(path, key):
    """The result dict stored in cache file ``path`` for case ``key``, or None (missing, damaged,
    another key or version: the case is then computed again)."""
    try:
        with open(path, "r", encoding="utf-8") as f:
            d = json.load(f)
        if d.get("key") != key or d.get("version") != CACHE_VERSION:
            return None
        return {k: _Decode(v) for k, v in d["result"].items()}
    except (OSError, ValueError, KeyError, TypeError):
        return None  # missing or damaged file: recompute that case


def WriteCachedCase(path, key, taskName, params, result):
    """Store the result dict of one case atomically in ``path``.

    Raises:
        TypeError: a result value that JSON cannot hold (not a number, string, bool, list,
            dict or numpy array).
    """
    d = {"version": CACHE_VERSION, "key": key, "task": taskName, "params": params,
         "result": {k: _Encode(v) for k, v in result.items()}}
    WriteTextAtomic(path, json.dumps(d, allow_nan=True) + "\n")
