"""Exponents over ranges of p and v_i, through any concurrent.futures.Executor, cached.

The default executor is a process pool over the local cores; dask.distributed's
``Client.get_executor()`` works unchanged.  The grid runs through verification/runs/grid.py:
results in the order of the grid, so the output is bit-identical for any worker count.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from concurrent.futures import Executor, ThreadPoolExecutor

from numerics import budget
from numerics.planner import make_plan
from numerics.purpose import DEPTH_FIT
from numerics.scene import Scene
from store.cache import Cache
from verification.measure.exponents import (
    compare,
    depth_scene,
    measure_exponents,
    theory_exponents,
)
from verification.runs.grid import Point, run_grid

DEFAULT_P = tuple(1.0 + 5.0 * k / 20 for k in range(21))  # 1 to 6, 21 values
DEFAULT_VI = (1e-3, 1e-2, 1e-1, 1.0)
JOB = "exponents"


def exponents_job(scene: Scene) -> dict:
    """One grid point, measured only (a top-level function: any executor can pickle it)."""
    return measure_exponents(scene, compare_with_theory=False)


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
    return result | {"observables": compare(result.get("observables", {}), theory)}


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
    measurements and theory's derivation runs once, in a thread, while the workers simulate.
    The cache key is (p, v_i, N): scenes of a sweep differ in nothing else.
    """
    keys = [dict(p=float(s.p), v_i=float(s.v_i), N=s.N) for s in scenes]
    for s, k in zip(scenes, keys, strict=True):
        if s != depth_scene(**k):
            raise ValueError(f"a sweep runs the harness's depth-fit scenes only, got {s}")
        budget.check(s, make_plan(s, DEPTH_FIT))  # refused here, before any worker starts
    derivation = ThreadPoolExecutor(1)
    theory_future = derivation.submit(lambda: {k["p"]: theory_exponents(k["p"]) for k in keys})
    try:
        points = [Point(k, (s,)) for s, k in zip(scenes, keys, strict=True)]
        outcomes = run_grid(JOB, exponents_job, points, executor, cache, progress)
        theory = theory_future.result()
    finally:
        derivation.shutdown(wait=False, cancel_futures=True)
    return [with_theory(o.result, theory[k["p"]]) for o, k in zip(outcomes, keys, strict=True)]
