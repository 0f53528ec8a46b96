"""A dask.distributed cluster as a concurrent.futures Executor, for sweeps beyond one machine.

``cluster_executor(address)`` connects to a running scheduler (``dask scheduler``, with
``dask worker ADDRESS`` on each machine), refuses a cluster that cannot give the same numbers
(no workers, workers that cannot import granaudit, or workers on other code: their results
would be cached under this code's hash), and yields ``Client.get_executor()``, which
verification/runs/sweep.py takes unchanged.  A worker lost for good mid-run (dask's KilledWorker)
ends the run as a BrokenExecutor, as a process pool's lost worker does.  dask is an optional
extra: without it the refusal says how to install it.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from concurrent.futures import BrokenExecutor, Executor

from store.cache import code_version

INSTALL = "pip install -e '.[cluster]' (or: pip install 'dask[distributed]')"
CONNECT_TIMEOUT_S = 10  # a scheduler that does not answer in 10 s is not there
WORKERS_TIMEOUT_S = 30  # time for the first worker to join a freshly started scheduler


def distributed_module():
    """dask.distributed, or ValueError (the CLI's exit 2) saying how to install it."""
    try:
        import distributed
    except ImportError:
        raise ValueError(f"--scheduler needs dask.distributed, which is not installed: "
                         f"{INSTALL}") from None
    return distributed


def worker_code_version() -> str:
    """The code hash a worker would cache results under (run on each worker)."""
    from store import cache

    return cache.code_version()


def check_workers(versions: dict[str, str | Exception], address: str) -> None:
    """Refuse a cluster with no workers, workers that cannot import granaudit, or workers
    whose code differs from ours (``versions``: worker -> code version or its error)."""
    if not versions:
        raise ValueError(f"the dask scheduler at {address} has no workers: start one with "
                         f"`dask worker {address}`")
    broken = sorted(w for w, v in versions.items() if isinstance(v, Exception))
    if broken:
        raise ValueError(f"dask workers {', '.join(broken)} cannot run granaudit "
                         f"({versions[broken[0]]}): install this checkout on every worker")
    ours = code_version()
    other = sorted(w for w, v in versions.items() if v != ours)
    if other:
        raise ValueError(f"dask workers {', '.join(other)} run other granaudit code than this "
                         f"one (code version {ours}): install the same checkout on every worker")


@contextlib.contextmanager
def cluster_executor(address: str) -> Iterator[Executor]:
    """An Executor on the dask scheduler at ``address``; on exit (or Ctrl-C) whatever is
    still queued is cancelled and the connection closed."""
    distributed = distributed_module()
    try:
        client = distributed.Client(address, timeout=CONNECT_TIMEOUT_S)
    except (OSError, TimeoutError) as exc:
        raise ValueError(f"no dask scheduler answers at {address}: {exc}") from None
    except ValueError as exc:  # dask's word on a malformed address
        raise ValueError(f"--scheduler {address!r}: {exc}") from None
    try:
        try:
            client.wait_for_workers(1, timeout=WORKERS_TIMEOUT_S)
        except TimeoutError:
            check_workers({}, address)
        check_workers(client.run(worker_code_version, on_error="return"), address)
        executor = client.get_executor()
        try:
            yield executor
        except (distributed.KilledWorker, distributed.comm.CommClosedError) as exc:
            raise BrokenExecutor(f"the dask cluster at {address} lost the run: "
                                 f"{type(exc).__name__}: {exc}") from None
        finally:
            executor.shutdown(wait=False)  # dask's: cancels the futures not yet done
    finally:
        client.close()
