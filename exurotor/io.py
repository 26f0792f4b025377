"""File helpers: atomic result files (write to a temporary file in the same folder, then rename)
and reading TOML input files with errors that name the file."""

import json
import os
import tempfile
import tomllib
from pathlib import Path

import numpy as np

from .errors import ModelFileError

__all__ = ["WriteTextAtomic", "WriteBytesAtomic", "WriteJsonAtomic", "ToJsonable", "ReadTomlFile"]


def WriteBytesAtomic(path, data: bytes):
    """Write ``data`` to ``path`` so that readers see either the old or the complete new file.

    The folder is created if missing; an interrupted write leaves no temporary file behind.

    Returns:
        the Path written.

    Example:
        >>> import tempfile, pathlib
        >>> p = WriteBytesAtomic(pathlib.Path(tempfile.mkdtemp()) / "a" / "b.bin", b"xy")
        >>> p.read_bytes()
        b'xy'
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        # mkstemp creates the file private (0600); give it the mode a plain open() would
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def WriteTextAtomic(path, text: str):
    """Write a text file atomically (UTF-8)."""
    return WriteBytesAtomic(path, text.encode("utf-8"))


def ToJsonable(obj):
    """Convert numpy scalars/arrays (recursively, in dicts/lists/tuples) to plain Python."""
    if isinstance(obj, dict):
        return {str(k): ToJsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [ToJsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return ToJsonable(obj.tolist())
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, float) and not np.isfinite(obj):
        return None if np.isnan(obj) else (1e308 if obj > 0 else -1e308)
    return obj


def WriteJsonAtomic(path, obj, indent=2):
    """Write ``obj`` as JSON atomically; numpy types are converted."""
    return WriteTextAtomic(path, json.dumps(ToJsonable(obj), indent=indent) + "\n")


def ReadTomlFile(path):
    """Read a TOML file (UTF-8) into a dict.

    Args:
        path: file path (str or Path).

    Raises:
        ModelFileError: the file is missing, unreadable, not UTF-8 text or not valid TOML (the
            message names the file; key '').

    Example:
        >>> ReadTomlFile("no/such/file.toml")  # doctest: +ELLIPSIS
        Traceback (most recent call last):
        ...
        exurotor.errors.ModelFileError: no/such/file.toml: file not found
    """
    p = Path(path)
    try:
        raw = p.read_bytes()
    except FileNotFoundError:
        raise ModelFileError(p, "", "file not found") from None
    except OSError as e:
        raise ModelFileError(p, "", f"cannot be read: {e.strerror or e}") from None
    try:
        return tomllib.loads(raw.decode("utf-8"))
    except UnicodeDecodeError as e:
        raise ModelFileError(p, "", f"not UTF-8 text: {e}") from None
    except tomllib.TOMLDecodeError as e:
        raise ModelFileError(p, "", f"TOML syntax error: {e}") from None
