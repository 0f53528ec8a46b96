"""Where a subcommand's grid runs: ``--workers K`` local processes, or ``--scheduler ADDRESS``
a dask.distributed cluster (verification/runs/cluster.py); shared by sweep, report and
audit --numerics."""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from concurrent.futures import Executor

OVERSUBSCRIBE = 8


def add_arguments(parser) -> None:
    parser.add_argument("--workers", type=int, default=None, help="processes (default: cores)")
    parser.add_argument("--scheduler", default=None, metavar="ADDRESS",
                        help="run the grid on the dask scheduler at ADDRESS (tcp://host:8786); "
                             "needs the cluster extra: pip install -e '.[cluster]'")


def max_workers() -> int:
    """The most local processes a grid may ask for: OVERSUBSCRIBE per core; beyond that the
    workers only compete for the cores (and each holds an interpreter and a chain)."""
    return OVERSUBSCRIBE * (os.cpu_count() or 1)


def validate(args) -> None:
    """Bad ``--workers``/``--scheduler`` (or dask missing) is refused before any work."""
    if args.workers is not None and not 1 <= args.workers <= max_workers():
        raise ValueError(f"--workers must be between 1 and {max_workers()} "
                         f"({OVERSUBSCRIBE} per core), got {args.workers}")
    if args.scheduler is not None:
        if args.workers is not None:
            raise ValueError("--workers and --scheduler exclude each other: a cluster's "
                             "workers are its own")
        if not args.scheduler.strip():
            raise ValueError("--scheduler must name an address, e.g. tcp://host:8786")
        from verification.runs.cluster import distributed_module

        distributed_module()


@contextlib.contextmanager
def cluster(args) -> Iterator[Executor | None]:
    """The cluster's Executor with ``--scheduler``, else None (the caller's own pool)."""
    if args.scheduler is None:
        yield None
        return
    from verification.runs.cluster import cluster_executor

    with cluster_executor(args.scheduler) as executor:
        yield executor


@contextlib.contextmanager
def grid_executor(args) -> Iterator[Executor | None]:
    """The cluster, or ``--workers`` processes, or None (verification/runs/sweep.py's own pool)."""
    if args.workers is None:
        with cluster(args) as executor:
            yield executor
        return
    from concurrent.futures import ProcessPoolExecutor

    pool = ProcessPoolExecutor(args.workers)
    try:
        yield pool
    finally:
        pool.shutdown(cancel_futures=True)
