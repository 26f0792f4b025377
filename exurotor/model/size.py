"""Size guard: an up-front memory estimate of an analysis, checked before anything is allocated.

A rotor model's sparse matrices, the sparse factorisations and the kept results grow linearly
with the number of coordinates n; the dense reference paths grow like n^2. :func:`EstimateMemory`
gives the peak working memory (bytes) of one analysis from n and the problem sizes, and
:func:`CheckModelSize` refuses with the figure and the limit where it cannot fit, instead of a
numpy ``ArrayMemoryError`` (or the machine swapping) minutes later.

The per-coordinate figures are measured peaks (``tracemalloc``) of the sparse paths on shafts of
1088-17 408 elements, rounded up (benchmarks/bench_scaling.py prints the measured peaks); the dense
ones count the arrays LAPACK works on. The limit is ``EXUROTOR_MEMORY_LIMIT_GB`` (GB = 1e9 bytes)
if set, else 80 % of the memory the operating system reports available.

Example:
    >>> EstimateMemory(8004, "campbell") < 1e9            # 2000 elements, sparse: well below 1 GB
    True
    >>> EstimateMemory(8004, "campbell", dense=True) > 5e9   # the dense state space: several GB
    True
"""

import os

from ..checks import CheckChoice, CheckInteger
from ..errors import InputError

__all__ = ["ANALYSES", "EstimateMemory", "MemoryLimit", "CheckModelSize", "ModelSizeError"]

#: analyses with an estimate
ANALYSES = ("assembly", "modal", "campbell", "unbalance", "harmonic", "static")

#: bytes per coordinate of the sparse assembly (COO triplets, CSR matrices, coordinate map)
_ASSEMBLY_PER_DOF = 3000.0
#: bytes per coordinate of a sparse LU of the banded (complex) dynamic stiffness, fill included
_FACTOR_PER_DOF = 2000.0
_DOUBLE, _COMPLEX = 8.0, 16.0


class ModelSizeError(InputError):
    """The analysis of a model this large would not fit in the memory limit.

    Attributes:
        estimate: estimated peak memory (bytes).
        limit: the limit (bytes).
    """

    def __init__(self, message, estimate, limit):
        self.estimate = float(estimate)
        self.limit = float(limit)
        super().__init__(message)


def EstimateMemory(ndof, analysis="assembly", nModes=12, nSpeeds=1, dense=False, keepShapes=True):
    """Estimated peak working memory (bytes) of one analysis of a model with ``ndof`` coordinates.

    Args:
        ndof: number of coordinates n (>= 1).
        analysis: one of :data:`ANALYSES`; every estimate includes the assembly.
        nModes: modes per speed (modal, campbell); None for all modes (dense only).
        nSpeeds: number of speeds (campbell, unbalance).
        dense: the dense reference path (state space of 2n states, n x n LU) instead of the sparse one.
        keepShapes: campbell keeps the mode shapes of every speed.

    Returns:
        bytes (float).
    """
    w = "EstimateMemory"
    n = float(CheckInteger("ndof", ndof, low=1, where=w))
    analysis = CheckChoice("analysis", analysis, ANALYSES, where=w)
    nSpeeds = CheckInteger("nSpeeds", nSpeeds, low=1, where=w)
    if nModes is None:
        dense = True
        nModes = int(n)
    nModes = CheckInteger("nModes", nModes, low=1, where=w)
    total = _ASSEMBLY_PER_DOF * n
    if analysis == "assembly":
        return total
    if analysis in ("modal", "campbell"):
        if dense:
            # real 2n x 2n state matrix, its complex eigenvectors and LAPACK's copies
            total += 3.0 * (2.0 * n) ** 2 * _COMPLEX
        else:
            # Arnoldi workspace (2n x (2k + 1)) and one sparse LU; the reduced basis (~4 nModes
            # vectors) with its projections (8 products of n x basis)
            k = 2 * nModes + 6
            total += _FACTOR_PER_DOF * n + 2.0 * n * (2 * k + 1) * _COMPLEX
            total += 10.0 * n * 4 * nModes * _COMPLEX
        if analysis == "campbell" and keepShapes:
            # shapes of every speed, twice (per-speed list and the tracked result array)
            total += 2.0 * nSpeeds * n * nModes * _COMPLEX
        return total
    if dense:                                          # unbalance, harmonic, static: n x n LU
        return total + 3.0 * n * n * _COMPLEX
    # one sparse LU at a time; the kept x and y amplitudes of every station (n / 4 stations)
    return total + _FACTOR_PER_DOF * n + nSpeeds * 2.0 * (n / 4.0) * _COMPLEX


def MemoryLimit():
    """The memory limit (bytes): ``EXUROTOR_MEMORY_LIMIT_GB`` or 80 % of the available memory."""
    text = os.environ.get("EXUROTOR_MEMORY_LIMIT_GB")
    if text:
        try:
            v = float(text)
        except ValueError:
            v = -1.0
        if not v > 0:
            raise InputError(f"EXUROTOR_MEMORY_LIMIT_GB = {text!r}: must be a number > 0 (GB)")
        return v * 1e9
    return 0.8 * _AvailableMemory()


def _AvailableMemory():
    """Bytes the operating system reports available (Linux MemAvailable; else physical memory)."""
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return float(line.split()[1]) * 1024.0
    except OSError:
        pass
    try:
        return float(os.sysconf("SC_PAGE_SIZE")) * float(os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return 8e9


def CheckModelSize(ndof, analysis="assembly", where="", limit=None, **sizes):
    """Refuse an analysis whose estimated memory exceeds the limit, before it allocates anything.

    Args:
        ndof: number of coordinates (for a model file: 4 x (elements + 1) plus extra coordinates).
        analysis: one of :data:`ANALYSES`.
        where: prefix of the message (the command or function).
        limit: bytes; default :func:`MemoryLimit`.
        **sizes: nModes, nSpeeds, dense, keepShapes as in :func:`EstimateMemory`.

    Returns:
        the estimate (bytes).

    Raises:
        ModelSizeError: (an InputError) naming the estimate, the limit and what to change.

    Example:
        >>> CheckModelSize(4 * (10_000_000 + 1), limit=8e9)
        Traceback (most recent call last):
        ...
        exurotor.model.size.ModelSizeError: the model has 40000004 coordinates: assembly needs about 120.0 GB (estimate), more than the memory limit of 8.0 GB (EXUROTOR_MEMORY_LIMIT_GB, default 80 % of the available memory)
    """
    estimate = EstimateMemory(ndof, analysis, **sizes)
    limit = MemoryLimit() if limit is None else float(limit)
    if estimate > limit:
        prefix = f"{where}: " if where else ""
        path = " on the dense path" if sizes.get("dense") or sizes.get("nModes", 0) is None else ""
        raise ModelSizeError(f"{prefix}the model has {int(ndof)} coordinates: {analysis}{path} needs "
                             f"about {estimate / 1e9:.1f} GB (estimate), more than the memory limit of "
                             f"{limit / 1e9:.1f} GB (EXUROTOR_MEMORY_LIMIT_GB, default 80 % of the "
                             f"available memory)", estimate, limit)
    return estimate
