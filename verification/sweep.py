"""Exponents over ranges of p and v_i, through any concurrent.futures.Executor, cached.

The default executor is a process pool over the local cores; dask.distributed's
``Client.get_executor()`` works unchanged.  Results come back in the order of the grid
whatever the order of completion, so the output is bit-identical for any worker count.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from concurrent.futures import (
    FIRST_COMPLETED,
    Executor,
    ProcessPoolExecutor,
    ThreadPoolExecutor,
    wait,
)

from numerics.trajectory import NumericalFailure
from verification.cache import Cache
from verification.exponents import compare, measure_exponents, theory_exponents

DEFAULT_P = tuple(1.0 + 5.0 * k / 20 for k in range(21))  # 1 to 6, 21 values
DEFAULT_VI = (1e-3, 1e-2, 1e-1, 1.0)
JOB = "exponents"
POLL_S = 0.2  # the main thread wakes this often, so Ctrl-C and SIGTERM act at once


def exponents_job(p: float, v_i: float, N: int) -> dict:
    """One grid point, measured only (a top-level function: any executor can pickle it)."""
    return measure_exponents(p, v_i, N, theory=False)


def failed_point(p: float, v_i: float, N: int, exc: Exception) -> dict:
    """A grid point whose run failed: its scene and the reason, no observables (no cache)."""
    return {"scene": {"p": p, "v_i": v_i, "N": N}, "observables": {},
            "failed": " ".join(str(exc).split())}


def failed_points(results: list[dict]) -> list[dict]:
    """{p, v_i, reason} of every point that failed or whose fits found no signal."""
    out = []
    for r in results:
        s = r["scene"]
        reasons = ([r["failed"]] if "failed" in r else
                   [f"{name}: {o.get('reason', 'no signal')}" for name, o in
                    r["observables"].items() if o.get("verdict") == "no-signal"])
        if reasons:
            out.append({"p": s["p"], "v_i": s["v_i"], "reason": "; ".join(reasons)})
    return out


def with_theory(result: dict, theory: dict) -> dict:
    """The measurement compared with theory's exponents at its p (computed fresh)."""
    return result | {"observables": compare(result["observables"], theory)}


def sweep(ps: Sequence[float], vis: Sequence[float], N: int = 2000,
          executor: Executor | None = None, cache: Cache | None = None,
          progress: Callable[[int, int], None] | None = None) -> list[dict]:
    """measure_exponents for every (p, v_i), v_i outer; cached entries are reused.

    Workers measure; the comparison with theory is made here, so the cache holds only
    measurements and theory's derivation runs once, while the workers simulate.
    """
    grid = [(float(p), float(v)) for v in vis for p in ps]
    results: list[dict | None] = [None] * len(grid)
    pending = []
    for i, (p, v) in enumerate(grid):
        hit = cache.get(JOB, p=p, v_i=v, N=N) if cache else None
        if hit is None:
            pending.append(i)
        else:
            results[i] = hit
    done = len(grid) - len(pending)
    if progress:
        progress(done, len(grid))
    own = executor is None and pending
    if own:
        executor = ProcessPoolExecutor(max_workers=min(len(pending), os.cpu_count() or 1))
    side = ThreadPoolExecutor(1)  # theory's derivation, while the workers simulate
    theory_future = side.submit(lambda: {p: theory_exponents(p) for p, _ in grid})
    try:
        futures = {executor.submit(exponents_job, grid[i][0], grid[i][1], N): i
                   for i in pending}
        waiting = set(futures)
        while waiting:
            finished, waiting = wait(waiting, timeout=POLL_S, return_when=FIRST_COMPLETED)
            for future in sorted(finished, key=futures.get):
                i = futures[future]
                try:
                    result = future.result()
                except NumericalFailure as exc:  # this point failed; the others still count
                    result = failed_point(grid[i][0], grid[i][1], N, exc)
                if cache and "failed" not in result:
                    cache.put(JOB, result, p=grid[i][0], v_i=grid[i][1], N=N)
                results[i] = result
                done += 1
                if progress:
                    progress(done, len(grid))
        theory = theory_future.result()
    finally:
        side.shutdown(wait=False, cancel_futures=True)
        if own:
            executor.shutdown(wait=True, cancel_futures=True)
    return [with_theory(r, theory[p]) for r, (p, _) in zip(results, grid, strict=True)]


def regime_map(results: list[dict]) -> dict:
    """{observable: {v_i: [(p, verdict), ...]}}: where each of the paper's laws holds."""
    out: dict = {}
    for r in results:
        p, v = r["scene"]["p"], r["scene"]["v_i"]
        for name, obs in r["observables"].items():
            out.setdefault(name, {}).setdefault(str(v), []).append((p, obs["verdict"]))
    return out


def regime_summary(results: list[dict]) -> dict:
    """Per observable and v_i, the p ranges (runs of consecutive grid points) that agree."""
    summary: dict = {}
    for name, by_vi in regime_map(results).items():
        for v, rows in by_vi.items():
            runs, start, last = [], None, None
            for p, verdict in sorted(rows):
                if verdict == "agrees":
                    start = p if start is None else start
                    last = p
                elif start is not None:
                    runs.append([start, last])
                    start = None
            if start is not None:
                runs.append([start, last])
            summary.setdefault(name, {})[v] = runs
    return summary
