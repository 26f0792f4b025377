"""Parameter studies on any ``concurrent.futures`` executor (a Dask client's too).

One engine (:func:`RunSweep`, module :mod:`.engine`) runs a task over cases from :mod:`.cases`
(grids, Monte Carlo), caches each case (:mod:`.cache`) and returns a :class:`SweepResult`
(:mod:`.result`). Built-in tasks are in :mod:`.tasks`, TOML spec files and the ``exurotor sweep``
command in :mod:`.spec`, the workers' BLAS thread limit in :mod:`.blasthreads`. User guide:
docs/sweeps.md.
"""

from .blasthreads import BlasThreadLimit, LimitBlasThreads
from .cache import CaseKey
from .cases import GridCases, MonteCarloCases
from .engine import RunSweep
from .result import SweepResult

__all__ = ["RunSweep", "GridCases", "MonteCarloCases", "SweepResult", "CaseKey",
           "LimitBlasThreads", "BlasThreadLimit"]
