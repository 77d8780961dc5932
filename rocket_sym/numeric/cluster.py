"""Monte Carlo chunks on a ``dask.distributed`` cluster: a local one of processes, or an existing scheduler.

:func:`local_client` starts ``n_workers`` worker processes of one thread each (the integrator's own
threads are set to one per worker through ``ROCKET_SYM_THREADS``, so N workers use N cores);
:func:`connect` joins a scheduler already running (``tcp://host:8786``).  :func:`map_chunks` submits the
chunks a few at a time (at most ``2 × workers + 2`` in flight, so neither the scheduler nor this process
holds more than that many results) and yields each result as it completes, releasing it at once.  A
worker lost mid-run (killed, out of memory) has its chunks recomputed elsewhere by the scheduler; a
chunk's result depends only on the plan and its index, so the run's result is unchanged.

Examples
--------
>>> callable(map_chunks)
True
"""

from __future__ import annotations

__all__ = ["local_client", "connect", "map_chunks", "WORKER_ENV"]

WORKER_ENV = {"ROCKET_SYM_THREADS": "1", "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1"}
"""Environment of local worker processes: one thread each."""


def local_client(n_workers: int):
    """A client of a new local cluster of ``n_workers`` processes, one thread each.

    Parameters
    ----------
    n_workers : int
        >= 1.

    Returns
    -------
    distributed.Client
        Close it (``client.close(); client.cluster.close()``) or use it as a context manager.
    """
    import logging
    import os

    from distributed import Client, LocalCluster

    env = {**WORKER_ENV}
    if os.environ.get("ROCKET_SYM_CACHE_DIR"):
        env["ROCKET_SYM_CACHE_DIR"] = os.environ["ROCKET_SYM_CACHE_DIR"]
    # silence_logs: the workers' heartbeat complaints while the cluster shuts down are not the user's concern;
    # a failing chunk still raises in this process.
    cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True, dashboard_address=None,
                           env=env, silence_logs=logging.CRITICAL)
    return Client(cluster)


def connect(address: str):
    """A client of an existing scheduler.

    Parameters
    ----------
    address : str
        ``tcp://host:port`` (or anything ``distributed.Client`` accepts).

    Returns
    -------
    distributed.Client

    Raises
    ------
    rocket_sym.errors.InputError
        When no scheduler answers at ``address`` within 10 s.
    """
    from distributed import Client

    from rocket_sym.errors import InputError

    try:
        return Client(address, timeout=10)
    except (OSError, TimeoutError, ValueError) as err:
        raise InputError(f"--scheduler {address!r}: no Dask scheduler answered ({err})") from None


def map_chunks(client, plan, total: int):
    """Run chunks ``0 .. total-1`` of ``plan`` on ``client``; yield each result as it completes.

    Parameters
    ----------
    client : distributed.Client
    plan : Plan
    total : int

    Yields
    ------
    ChunkResult
    """
    from distributed import as_completed

    from rocket_sym.numeric.montecarlo import run_chunk

    workers = max(1, len(client.scheduler_info(n_workers=-1).get("workers", {})))
    window = 2 * workers + 2
    token = f"{plan.seed}-{plan.samples}-{id(plan)}"
    submitted = 0

    def submit(i):
        return client.submit(run_chunk, plan, i, key=f"rocket-sym-chunk-{token}-{i}", pure=False)

    futures = as_completed()
    while submitted < min(window, total):
        futures.add(submit(submitted))
        submitted += 1
    for future in futures:
        result = future.result()
        future.release()
        if submitted < total:
            futures.add(submit(submitted))
            submitted += 1
        yield result
