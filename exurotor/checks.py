"""Argument checks shared by all layers.

Each check raises :class:`exurotor.errors.InputError` with a message that names the argument,
the value and the allowed range, before any work starts. Use them at the top of every public
function and constructor.
"""

import math

from .errors import InputError

__all__ = ["CheckFinite", "CheckPositive", "CheckNonNegative", "CheckRange", "CheckInteger",
           "CheckChoice", "CheckIncreasing", "CheckOutputFile", "CheckOutputFolder", "MAX_SPEED_RPM",
           "MAX_SPEED", "OutputProblem"]

#: highest spin speed accepted from a user (rpm): above any machine, far below float trouble
MAX_SPEED_RPM = 1e7
#: the same in rad/s
MAX_SPEED = MAX_SPEED_RPM * math.pi / 30.0


def _Where(where):
    return f"{where}: " if where else ""


def CheckFinite(name, value, where=""):
    """Return float(value); raise if it is not a finite real number."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{_Where(where)}{name} = {value!r}: must be a real number") from None
    if not math.isfinite(v):
        raise InputError(f"{_Where(where)}{name} = {value!r}: must be finite")
    return v


def CheckPositive(name, value, where=""):
    """Return float(value); raise unless 0 < value < inf."""
    v = CheckFinite(name, value, where)
    if v <= 0.0:
        raise InputError(f"{_Where(where)}{name} = {value!r}: must be > 0 (allowed range (0, inf))")
    return v


def CheckNonNegative(name, value, where=""):
    """Return float(value); raise unless 0 <= value < inf."""
    v = CheckFinite(name, value, where)
    if v < 0.0:
        raise InputError(f"{_Where(where)}{name} = {value!r}: must be >= 0 (allowed range [0, inf))")
    return v


def CheckRange(name, value, low=-math.inf, high=math.inf, lowOpen=False, highOpen=False, where=""):
    """Return float(value); raise unless it lies in the interval [low, high] (or open ends)."""
    v = CheckFinite(name, value, where)
    bad = (v < low or v > high or (lowOpen and v == low) or (highOpen and v == high))
    if bad:
        lb = "(" if lowOpen else "["
        hb = ")" if highOpen else "]"
        raise InputError(f"{_Where(where)}{name} = {value!r}: allowed range {lb}{low:g}, {high:g}{hb}")
    return v


def CheckInteger(name, value, low=None, high=None, where=""):
    """Return int(value); raise unless value is an integer in [low, high]."""
    if isinstance(value, bool) or not hasattr(value, "__index__"):  # int and numpy integers
        raise InputError(f"{_Where(where)}{name} = {value!r}: must be an integer")
    v = int(value)
    if (low is not None and v < low) or (high is not None and v > high):
        lo = "-inf" if low is None else str(low)
        hi = "inf" if high is None else str(high)
        raise InputError(f"{_Where(where)}{name} = {value!r}: allowed range [{lo}, {hi}]")
    return v


def CheckChoice(name, value, choices, where=""):
    """Return value; raise unless it is one of ``choices``."""
    if value not in choices:
        raise InputError(f"{_Where(where)}{name} = {value!r}: must be one of {sorted(map(str, choices))}")
    return value


def CheckIncreasing(name, values, where=""):
    """Return the values as a list of floats; raise unless finite and strictly increasing."""
    out = [CheckFinite(f"{name}[{i}]", v, where) for i, v in enumerate(values)]
    for i in range(1, len(out)):
        if out[i] <= out[i - 1]:
            raise InputError(f"{_Where(where)}{name}: must be strictly increasing "
                             f"({name}[{i-1}] = {out[i-1]!r}, {name}[{i}] = {out[i]!r})")
    return out


def OutputProblem(path):
    """Why a file cannot be written at ``path`` ('' if it looks writable)."""
    from pathlib import Path
    path = Path(path)
    if path.is_dir():
        return "is a folder; give a file path"
    folder = path.parent
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent  # the first existing ancestor: the rest is created
    if not folder.is_dir():
        return f"lies under {str(folder)!r}, which is a file, not a folder"
    if not _CanWriteIn(folder):
        return f"folder {str(folder)!r} is not writable"
    return ""


def _CanWriteIn(folder):
    """True if a file can be created in ``folder`` (tried, not guessed: os.access lies for root)."""
    import tempfile
    try:
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError:
        return False
    return True


def CheckOutputFile(name, path, suffixes=None, where=""):
    """Return ``Path(path)``; raise unless a file can be written there (checked before any work).

    Args:
        name: argument name for the message (e.g. ``"--json"``).
        path: the file to be written; missing parent folders are allowed (they are created).
        suffixes: allowed file name endings (e.g. ``(".png", ".pdf", ".svg")``), or None.
        where: context for the message.

    Raises:
        InputError: the path is a folder, lies under a file, its folder is not writable, or its
            ending is not one of ``suffixes``.

    Example:
        >>> CheckOutputFile("--plot", "/tmp/x.png", (".png",)).name
        'x.png'
    """
    from pathlib import Path
    if not isinstance(path, (str, Path)) or not str(path):
        raise InputError(f"{_Where(where)}{name} = {path!r}: must be a file path")
    p = Path(path)
    problem = OutputProblem(p)
    if problem:
        raise InputError(f"{_Where(where)}{name} = {str(path)!r}: {problem}")
    if suffixes is not None and p.suffix.lower() not in suffixes:
        raise InputError(f"{_Where(where)}{name} = {str(path)!r}: file type {p.suffix or '(none)'!r} "
                         f"is not supported; use one of {', '.join(suffixes)}")
    return p


def CheckOutputFolder(name, path, where=""):
    """Return ``Path(path)``; raise unless it is (or can be created as) a writable folder.

    Example:
        >>> CheckOutputFolder("--out", "/tmp").name
        'tmp'
    """
    from pathlib import Path
    if not isinstance(path, (str, Path)) or not str(path):
        raise InputError(f"{_Where(where)}{name} = {path!r}: must be a folder path")
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise InputError(f"{_Where(where)}{name} = {str(path)!r}: is a file, not a folder")
    folder = p
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    if not folder.is_dir():
        raise InputError(f"{_Where(where)}{name} = {str(path)!r}: lies under {str(folder)!r}, which "
                         f"is a file, not a folder")
    if not _CanWriteIn(folder):
        raise InputError(f"{_Where(where)}{name} = {str(path)!r}: folder {str(folder)!r} is not writable")
    return p
