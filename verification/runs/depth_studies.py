"""Depth studies through the cache: one scene (``cached_study``) and a grid over p
(``studies``) through the one grid runner (verification/runs/grid.py)."""

from __future__ import annotations

from numerics import budget
from numerics.planner import make_plan
from numerics.purpose import DEPTH_STUDY
from numerics.scene import Scene
from store.cache import json_safe
from verification.measure.depth import JOB, study, study_job
from verification.measure.scaling import check_length
from verification.runs.grid import Point, run_grid


def cached_study(p: float, v_i: float, N: int, cache=None, progress=None) -> dict:
    """``study`` through the cache (store/cache.py), keyed by scene and code."""
    def compute() -> dict:
        return json_safe(study(p, v_i, N, progress=progress))

    if cache is None:
        return compute() | {"cached": False}
    doc, cached = cache.get_or_compute(JOB, compute, p=float(p), v_i=float(v_i), N=int(N))
    return doc | {"cached": cached}


def studies(ps, v_i: float, N: int, executor=None, cache=None, progress=None) -> dict:
    """{p: cached_study document} for every p, the missing ones run through ``executor`` in
    parallel; a p whose run fails gives {"scene", "failed": reason}; ``progress(done, total)``
    per finished p."""
    check_length(N)
    ps = sorted({float(p) for p in ps})
    for p in ps:  # bad input and runs beyond this machine are refused before any work
        scene = Scene(p=p, v_i=float(v_i), N=int(N), integrator=DEPTH_STUDY.integrator)
        budget.check(scene, make_plan(scene, DEPTH_STUDY))
    points = [Point(dict(p=p, v_i=float(v_i), N=int(N)), (p, float(v_i), int(N))) for p in ps]
    outcomes = run_grid(JOB, study_job, points, executor, cache, progress)
    return {p: o.result | {"cached": o.cached} for p, o in zip(ps, outcomes, strict=True)}
