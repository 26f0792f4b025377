"""Atomic result files: write to a temporary file in the same folder, then rename."""

import json
import os
import tempfile
from pathlib import Path

import numpy as np

__all__ = ["WriteTextAtomic", "WriteBytesAtomic", "WriteJsonAtomic", "ToJsonable"]


def WriteBytesAtomic(path, data: bytes):
    """Write ``data`` to ``path`` so that readers see either the old or the complete new file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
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
