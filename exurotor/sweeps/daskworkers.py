"""Local Dask workers set up for CPU-bound sweep cases (used by ``MakeExecutor('dask')``).

Two of Dask's worker defaults cost a numerical case time (measured on the 4352-element rotor's
``LogDecTask``, benchmarks/bench_scaling.py):

* ``MALLOC_TRIM_THRESHOLD_=65536`` in the workers' environment (``distributed.nanny.pre-spawn-environ``):
  setting it switches off glibc's dynamic mmap threshold, so every array above 128 kB (a vector of
  17 000 coordinates) is mapped and unmapped afresh: 10x the page faults and +20-25 % CPU per
  case. It is left out here; the one-thread BLAS/OpenMP settings of that table are kept.
* the statistical profiler of every worker (a stack sample every 10 ms): about 8 % CPU per case;
  switched off.

Nothing else differs from ``distributed.LocalCluster(n_workers, processes=True,
threads_per_worker=1)``.
"""

__all__ = ["WORKER_ENVIRONMENT", "LocalDaskCluster"]

#: environment of the local worker processes: one BLAS/OpenMP thread each (a case per core)
WORKER_ENVIRONMENT = {"OMP_NUM_THREADS": 1, "MKL_NUM_THREADS": 1, "OPENBLAS_NUM_THREADS": 1}


def LocalDaskCluster(workers):
    """A started ``distributed.LocalCluster`` of ``workers`` single-threaded processes.

    Args:
        workers: number of worker processes (int >= 1; checked by the caller).

    Returns:
        the cluster (connect a ``distributed.Client`` to it; ``close()`` it when done).
    """
    import dask
    import distributed
    settings = {"distributed.nanny.pre-spawn-environ": dict(WORKER_ENVIRONMENT),
                "distributed.worker.profile.enabled": False}
    # the workers are spawned (and read the settings) while the cluster starts
    with dask.config.set(settings):
        return distributed.LocalCluster(n_workers=workers, processes=True, threads_per_worker=1,
                                        dashboard_address=None)
