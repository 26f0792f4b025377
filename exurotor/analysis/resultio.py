"""Lossless result files: modal, Campbell and unbalance results as JSON, and back.

One writer serves :meth:`ModalResult.Save`, :meth:`CampbellResult.Save`,
:meth:`UnbalanceResult.Save` and the command line's ``--json``, so a file written by either holds
the same content and reads back with :func:`LoadResult`.

* **Exact.** Floats are written by ``repr`` (JSON numbers round-trip bit for bit), complex arrays
  as ``{"real": [...], "imag": [...]}``, NaN as ``null`` and +-inf as the strings ``"inf"`` /
  ``"-inf"`` (never a large finite number). In SI units (``units="rad/s"``, the default of
  ``Save``) load -> save -> load is the identity; in ``units="rpm"`` (speeds in rpm, frequencies in
  Hz) the conversion back to rad/s costs at most an ulp or two.
* **Complete.** Campbell files keep the tracked columns as computed (each column one mode branch,
  ``null`` where the branch is absent), the whirl labels, damping ratios and log decrements, the
  tracking MAC, the mode shapes (if kept), the solver info and the critical speeds (1X).
* **Named units.** Every field with a unit carries it in its name (``speeds_rpm``,
  ``dampedFrequencies_Hz``, ``speeds_rad_s``); ``"units"`` says which convention the file uses.

Layout (``kind`` = "modal" | "campbell" | "unbalance", ``format`` = :data:`FORMAT_VERSION`)::

    {"kind": "campbell", "format": 1, "units": "rpm",
     "speeds_rpm": [...], "eigenvalues_1_s": {"real": [[...]], "imag": [[...]]},
     "naturalFrequencies_Hz": [[...]], "dampedFrequencies_Hz": [[...]],
     "dampingRatios": [[...]], "logDecrements": [[...]], "whirl": [["forward", ...]],
     "trackingMac": [[...]], "modeShapes": null | {"real": ..., "imag": ...},
     "method": "reduced", "info": {...}, "criticalSpeeds": [{"speed_rpm": ..., ...}]}
"""

import json
import math
from pathlib import Path

import numpy as np

from ..errors import InputError, ModelFileError
from ..io import WriteTextAtomic
from ..units import TWO_PI

__all__ = ["LosslessResult", "ResultToDict", "ResultFromDict", "SaveResult", "LoadResult", "FORMAT_VERSION",
           "RESULT_UNITS", "UnitNames"]

#: version of the file layout
FORMAT_VERSION = 1
#: unit conventions: "rad/s" (speeds and frequencies in rad/s, SI) or "rpm" (rpm and Hz)
RESULT_UNITS = ("rad/s", "rpm")


def UnitNames(units):
    """(speed factor from rad/s, speed suffix, frequency factor from rad/s, frequency suffix).

    Example:
        >>> UnitNames("rpm")[1], UnitNames("rad/s")[3]
        ('rpm', 'rad_s')
    """
    if units == "rpm":
        return 60.0 / TWO_PI, "rpm", 1.0 / TWO_PI, "Hz"
    if units == "rad/s":
        return 1.0, "rad_s", 1.0, "rad_s"
    raise InputError(f"units = {units!r}: must be one of {list(RESULT_UNITS)}")


# --------------------------------------------------------------------------- plain values
def _Float(v):
    v = float(v)
    if math.isnan(v):
        return None
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return v


def _Real(a):
    """float array (any shape) -> nested lists with null / "inf" for non-finite entries."""
    a = np.asarray(a, dtype=float)
    if a.ndim == 0:
        return _Float(a)
    return [_Real(x) for x in a]


def _Complex(a):
    if a is None:
        return None
    a = np.asarray(a, dtype=complex)
    return {"real": _Real(a.real), "imag": _Real(a.imag)}


def _Info(v):
    """Solver info (dict of numbers, strings, lists, arrays) as plain JSON data."""
    if isinstance(v, dict):
        return {str(k): _Info(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_Info(x) for x in v]
    if isinstance(v, np.ndarray):
        return _Info(v.tolist())
    if isinstance(v, np.generic):
        v = v.item()
    if isinstance(v, float):
        return _Float(v)
    if isinstance(v, complex):
        return {"real": _Float(v.real), "imag": _Float(v.imag)}
    if v is None or isinstance(v, (bool, int, str)):
        return v
    return str(v)


def _ToFloat(x):
    if x is None:
        return math.nan
    if isinstance(x, str):
        if x in ("inf", "-inf"):
            return float(x)
        raise ValueError(f"{x!r} is not a number")
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise ValueError(f"{x!r} is not a number")
    return float(x)


def _FromReal(v):
    if isinstance(v, list):
        return np.array([_FromReal(x) for x in v], dtype=float) if v else np.zeros(0)
    return _ToFloat(v)


def _FromComplex(v):
    if v is None:
        return None
    re = np.asarray(_FromReal(v["real"]), dtype=float)
    out = np.empty(re.shape, dtype=complex)
    out.real = re  # assigned, not added: re + 1j*im would turn -0.0 into 0.0
    out.imag = np.asarray(_FromReal(v["imag"]), dtype=float)
    return out


# --------------------------------------------------------------------------- results -> dict
def _Kind(result):
    from .campbell import CampbellResult
    from .modalanalysis import ModalResult
    from .response import UnbalanceResult
    for kind, cls in (("campbell", CampbellResult), ("modal", ModalResult), ("unbalance", UnbalanceResult)):
        if isinstance(result, cls):
            return kind
    raise InputError(f"result = {type(result).__name__}: must be a ModalResult, CampbellResult or "
                     f"UnbalanceResult")


def ResultToDict(result, units="rad/s"):
    """Plain-data form (for JSON) of a modal, Campbell or unbalance result.

    Args:
        result: ModalResult, CampbellResult or UnbalanceResult.
        units: "rad/s" (SI, exact round trip) or "rpm" (speeds in rpm, frequencies in Hz).

    Example:
        >>> from exurotor.analysis.campbell import CampbellResult
        >>> s = np.array([0.0, 100.0]); e = np.array([[-1 + 10j], [-1 + 10j]])
        >>> cr = CampbellResult(s, e, abs(e), e.imag, -e.real / abs(e), 0 * s[:, None], [["forward"]] * 2)
        >>> sorted(ResultToDict(cr, "rpm"))[:3]
        ['criticalSpeeds', 'dampedFrequencies_Hz', 'dampingRatios']
    """
    kind = _Kind(result)
    sF, sN, fF, fN = UnitNames(units)
    d = {"kind": kind, "format": FORMAT_VERSION, "units": units}
    if kind == "unbalance":
        d[f"speeds_{sN}"] = _Real(result.speeds * sF)
        d["nodes"] = [int(n) for n in result.nodes]
        d["X_m"] = _Complex(result.X)
        d["Y_m"] = _Complex(result.Y)
        d["amplitudeX_m"] = _Real(np.abs(result.X))
        d["amplitudeY_m"] = _Real(np.abs(result.Y))
        d["phaseX_deg"] = _Real(np.degrees(np.angle(result.X)))
        d["phaseY_deg"] = _Real(np.degrees(np.angle(result.Y)))
        d["info"] = _Info(result.info)
        return d
    if kind == "modal":
        d[f"speed_{sN}"] = _Float(result.speed * sF)
        d["nReal"] = int(result.nReal)
    else:
        d[f"speeds_{sN}"] = _Real(result.speeds * sF)
    d["eigenvalues_1_s"] = _Complex(result.eigenvalues)
    d[f"naturalFrequencies_{fN}"] = _Real(result.naturalFrequencies * fF)
    d[f"dampedFrequencies_{fN}"] = _Real(result.dampedFrequencies * fF)
    d["dampingRatios"] = _Real(result.dampingRatios)
    d["logDecrements"] = _Real(result.logDecrements)
    d["whirl"] = [[str(w) for w in row] for row in result.whirl] if kind == "campbell" else \
        [str(w) for w in result.whirl]
    d["modeShapes"] = _Complex(result.modeShapes)
    if kind == "campbell":
        from .criticalspeeds import CriticalSpeeds
        d["trackingMac"] = None if result.trackingMac is None else _Real(result.trackingMac)
        d["method"] = str(result.method)
        d["info"] = _Info(result.info)
        d["criticalSpeeds"] = [{f"speed_{sN}": _Float(c.speed * sF),
                                f"frequency_{fN}": _Float(c.frequencyHz * TWO_PI * fF),
                                "mode": int(c.mode), "whirl": str(c.whirl), "harmonic": 1.0}
                               for c in CriticalSpeeds(result)]
    return d


# --------------------------------------------------------------------------- dict -> results
def ResultFromDict(d, where="<dict>"):
    """Inverse of :func:`ResultToDict`: the result object (SI units inside).

    Raises:
        ModelFileError: not a result layout (missing field, unknown kind or format), naming
            ``where`` and the field.
    """
    if not isinstance(d, dict):
        raise ModelFileError(where, "", f"must be a JSON object, got {type(d).__name__}")
    kind = d.get("kind")
    if kind not in ("modal", "campbell", "unbalance"):
        raise ModelFileError(where, "kind", f"= {kind!r}: must be one of ['campbell', 'modal', 'unbalance']")
    if d.get("format") != FORMAT_VERSION:
        raise ModelFileError(where, "format", f"= {d.get('format')!r}: this version reads format {FORMAT_VERSION}")
    units = d.get("units")
    if units not in RESULT_UNITS:
        raise ModelFileError(where, "units", f"= {units!r}: must be one of {list(RESULT_UNITS)}")
    sF, sN, fF, fN = UnitNames(units)
    try:
        return _Build(kind, d, sF, sN, fF, fN)
    except KeyError as e:
        raise ModelFileError(where, str(e.args[0]), "missing") from None
    except (TypeError, ValueError) as e:
        raise ModelFileError(where, "", f"not a {kind} result: {e}") from None


def _Build(kind, d, sF, sN, fF, fN):
    if kind == "unbalance":
        from .response import UnbalanceResult
        return UnbalanceResult(_FromReal(d[f"speeds_{sN}"]) / sF, [int(n) for n in d["nodes"]],
                               _FromComplex(d["X_m"]), _FromComplex(d["Y_m"]), dict(d.get("info") or {}))
    lam = _FromComplex(d["eigenvalues_1_s"])
    wn = _FromReal(d[f"naturalFrequencies_{fN}"]) / fF
    wd = _FromReal(d[f"dampedFrequencies_{fN}"]) / fF
    zeta = _FromReal(d["dampingRatios"])
    logdec = _FromReal(d["logDecrements"])
    shapes = _FromComplex(d.get("modeShapes"))
    if kind == "modal":
        from .modalanalysis import ModalResult
        if shapes is None:
            shapes = np.zeros((0, len(lam)), dtype=complex)
        return ModalResult(_ToFloat(d[f"speed_{sN}"]) / sF, lam, wn, wd, zeta, logdec,
                           [str(w) for w in d["whirl"]], shapes, int(d.get("nReal", 0)))
    from .campbell import CampbellResult
    mac = d.get("trackingMac")
    return CampbellResult(_FromReal(d[f"speeds_{sN}"]) / sF, lam, wn, wd, zeta, logdec,
                          [[str(w) for w in row] for row in d["whirl"]], shapes,
                          None if mac is None else _FromReal(mac), str(d.get("method", "dense")),
                          dict(d.get("info") or {}))


# --------------------------------------------------------------------------- files
def SaveResult(result, path, units="rad/s"):
    """Write a result as JSON (atomically); the same content as the command line's ``--json``.

    Args:
        result: ModalResult, CampbellResult or UnbalanceResult.
        path: the file (folders are created).
        units: "rad/s" (SI, exact round trip; default) or "rpm" (rpm and Hz).

    Returns:
        the Path written.
    """
    text = json.dumps(ResultToDict(result, units), indent=1, allow_nan=False)
    return WriteTextAtomic(path, text + "\n")


def LoadResult(path):
    """Read a result file written by :func:`SaveResult` (or ``exurotor ... --json``).

    Raises:
        ModelFileError: missing or unreadable file, not JSON, or not a result layout.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ModelFileError(p, "", "file not found") from None
    except (OSError, UnicodeDecodeError) as e:
        raise ModelFileError(p, "", f"cannot be read: {e}") from None
    try:
        d = json.loads(text)
    except ValueError as e:
        raise ModelFileError(p, "", f"not JSON: {e}") from None
    return ResultFromDict(d, where=str(p))


class LosslessResult:
    """``Save(path)`` / ``Load(path)`` of a result object as a lossless JSON file (the modal, Campbell
    and unbalance results inherit them)."""

    def Save(self, path, units="rad/s"):
        """Write this result as JSON, losslessly (see :mod:`exurotor.analysis.resultio`)."""
        return SaveResult(self, path, units)

    @classmethod
    def Load(cls, path):
        """Read a result written by :meth:`Save` (or the command line's ``--json``)."""
        res = LoadResult(path)
        if not isinstance(res, cls):
            raise ModelFileError(path, "kind", f"holds a {type(res).__name__}, not a {cls.__name__}")
        return res
