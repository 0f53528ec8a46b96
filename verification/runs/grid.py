"""One runner for a grid of cached points: the sweeps' depth fits and the depth studies.

Each point has a cache key (its scene) and the arguments of the job.  Cached points are read
here; the missing ones run through any concurrent.futures.Executor (a process pool over the
local cores when none is given, shut down after), and the finished ones are cached here too,
so workers never touch the cache.  A run that fails numerically (NumericalFailure) becomes a
failure record ``{"scene": key, "failed": reason}`` that is never cached; the other points
still count.  The main thread waits in steps of POLL_S, so Ctrl-C and SIGTERM act at once.
Results come back in the grid's order whatever the order of completion: the output is
bit-identical for any worker count.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Executor, ProcessPoolExecutor, wait
from dataclasses import dataclass

from numerics.trajectory import NumericalFailure
from store.cache import Cache

POLL_S = 0.2  # the main thread wakes this often, so Ctrl-C and SIGTERM act at once


@dataclass(frozen=True)
class Point:
    """One grid point: its cache key (and failure record's scene) and the job's arguments."""

    key: dict
    args: tuple


@dataclass(frozen=True)
class Outcome:
    """A point's result (or failure record) and whether it was read from the cache."""

    result: dict
    cached: bool


def failure(key: dict, exc: Exception) -> dict:
    """The record of a point whose run failed: its scene and the reason, on one line."""
    return {"scene": dict(key), "failed": " ".join(str(exc).split())}


def run_grid(job: str, work: Callable[..., dict], points: Sequence[Point],
             executor: Executor | None = None, cache: Cache | None = None,
             progress: Callable[[int, int], None] | None = None) -> list[Outcome]:
    """``work(*point.args)`` for every point not in ``cache`` under ``job``; in grid order.

    ``work`` must be a top-level function (any executor can pickle it) returning a JSON-able
    document; ``progress(done, total)`` after the cache is read and after each point.
    """
    outcomes: list[Outcome | None] = [None] * len(points)
    for i, point in enumerate(points):
        hit = cache.get(job, **point.key) if cache is not None else None
        if hit is not None:
            outcomes[i] = Outcome(hit, True)
    pending = [i for i, o in enumerate(outcomes) if o is None]
    done = len(points) - len(pending)
    if progress:
        progress(done, len(points))
    pool = executor
    if pool is None and pending:
        pool = ProcessPoolExecutor(max_workers=min(len(pending), os.cpu_count() or 1))
    try:
        futures = {pool.submit(work, *points[i].args): i for i in pending}
        waiting = set(futures)
        while waiting:
            finished, waiting = wait(waiting, timeout=POLL_S, return_when=FIRST_COMPLETED)
            for future in sorted(finished, key=futures.get):
                i = futures[future]
                outcomes[i] = Outcome(_result(future, points[i], job, cache), False)
                done += 1
                if progress:
                    progress(done, len(points))
    finally:
        if pool is not None and pool is not executor:
            pool.shutdown(wait=True, cancel_futures=True)
    return outcomes


def _result(future, point: Point, job: str, cache: Cache | None) -> dict:
    """A finished point's document, cached; a numerical failure's record, not cached."""
    try:
        result = future.result()
    except NumericalFailure as exc:  # this point failed; the others still count
        return failure(point.key, exc)
    if cache is not None:
        cache.put(job, result, **point.key)
    return result
