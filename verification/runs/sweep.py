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

from numerics.scene import Scene
from numerics.trajectory import NumericalFailure
from store.cache import Cache
from verification.measure.exponents import compare, depth_scene, measure_exponents, theory_exponents

DEFAULT_P = tuple(1.0 + 5.0 * k / 20 for k in range(21))  # 1 to 6, 21 values
DEFAULT_VI = (1e-3, 1e-2, 1e-1, 1.0)
JOB = "exponents"
POLL_S = 0.2  # the main thread wakes this often, so Ctrl-C and SIGTERM act at once


def exponents_job(scene: Scene) -> dict:
    """One grid point, measured only (a top-level function: any executor can pickle it)."""
    return measure_exponents(scene, theory=False)


def failed_point(exc: Exception, p: float, v_i: float, N: int) -> dict:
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
    """sweep_scenes over the depth-fit scenes of every (p, v_i), v_i outer."""
    scenes = [depth_scene(float(p), float(v), N) for v in vis for p in ps]
    return sweep_scenes(scenes, executor, cache, progress)


def sweep_scenes(scenes: Sequence[Scene], executor: Executor | None = None,
                 cache: Cache | None = None,
                 progress: Callable[[int, int], None] | None = None) -> list[dict]:
    """measure_exponents for every scene, in order; cached entries are reused.

    Workers measure; the comparison with theory is made here, so the cache holds only
    measurements and theory's derivation runs once, while the workers simulate.  The
    cache key is (p, v_i, N): scenes of a sweep differ in nothing else.
    """
    keys = [dict(p=float(s.p), v_i=float(s.v_i), N=s.N) for s in scenes]
    for s, k in zip(scenes, keys, strict=True):
        if s != depth_scene(**k):
            raise ValueError(f"a sweep runs the harness's depth-fit scenes only, got {s}")
    results: list[dict | None] = [None] * len(scenes)
    pending = []
    for i, key in enumerate(keys):
        hit = cache.get(JOB, **key) if cache else None
        if hit is None:
            pending.append(i)
        else:
            results[i] = hit
    done = len(scenes) - len(pending)
    if progress:
        progress(done, len(scenes))
    own = executor is None and pending
    if own:
        executor = ProcessPoolExecutor(max_workers=min(len(pending), os.cpu_count() or 1))
    side = ThreadPoolExecutor(1)  # theory's derivation, while the workers simulate
    theory_future = side.submit(lambda: {k["p"]: theory_exponents(k["p"]) for k in keys})
    try:
        futures = {executor.submit(exponents_job, scenes[i]): i for i in pending}
        waiting = set(futures)
        while waiting:
            finished, waiting = wait(waiting, timeout=POLL_S, return_when=FIRST_COMPLETED)
            for future in sorted(finished, key=futures.get):
                i = futures[future]
                try:
                    result = future.result()
                except NumericalFailure as exc:  # this point failed; the others still count
                    result = failed_point(exc, **keys[i])
                if cache and "failed" not in result:
                    cache.put(JOB, result, **keys[i])
                results[i] = result
                done += 1
                if progress:
                    progress(done, len(scenes))
        theory = theory_future.result()
    finally:
        side.shutdown(wait=False, cancel_futures=True)
        if own:
            executor.shutdown(wait=True, cancel_futures=True)
    return [with_theory(r, theory[k["p"]]) for r, k in zip(results, keys, strict=True)]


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
