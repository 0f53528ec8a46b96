"""Depth studies through the cache: one scene in the time domain (``cached_study``), one p
from the deep propagator (``cached_deep``), and a grid over p of either (``studies`` and
``deep_studies``) through the one grid runner (verification/runs/grid.py)."""

from __future__ import annotations

import numpy as np

from numerics import budget
from numerics.planner import make_plan
from numerics.purpose import DEPTH_STUDY
from numerics.scene import Scene
from store.cache import json_safe
from verification.measure import deep
from verification.measure.depth import JOB, study, study_job
from verification.measure.scaling import check_length
from verification.runs.grid import Point, run_grid


def _cached(cache, job: str, compute, **key) -> dict:
    """``compute()`` through ``cache`` under (job, key), marked ``cached``; no cache: computed."""
    if cache is None:
        return compute() | {"cached": False}
    doc, cached = cache.get_or_compute(job, compute, **key)
    return doc | {"cached": cached}


def cached_study(p: float, v_i: float, N: int, cache=None, progress=None) -> dict:
    """``study`` through the cache (store/cache.py), keyed by scene and code."""
    def compute() -> dict:
        return json_safe(study(p, v_i, N, progress=progress))

    return _cached(cache, JOB, compute, p=float(p), v_i=float(v_i), N=int(N))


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


DEEP_JOB = "depth-deep"


def cached_deep(p: float, h_max: float = deep.H_MAX, cache=None, progress=None) -> dict:
    """``deep.deep_study`` through the cache, keyed by p, h_max and the code."""
    def compute() -> dict:
        return deep.deep_study(p, h_max, progress=progress)

    return _cached(cache, DEEP_JOB, compute, p=float(p), h_max=float(h_max))


VALIDATION_JOB = "depth-validation"


def validation_job(p: float, v_i: float, N: int, progress=None) -> dict:
    """The deep study's check against the time-domain chain of N grains at v_i (the time
    domain's runs and the propagator at its grains: verification/measure/deep.validation)."""
    return validations_job(p, (v_i,), N, progress)["checks"][0]


def cached_validation(p: float, v_i: float, N: int, cache=None, progress=None) -> dict:
    """``validation_job`` through the cache."""
    return _cached(cache, VALIDATION_JOB, lambda: validation_job(p, v_i, N, progress),
                   p=float(p), v_i=float(v_i), N=int(N))


LADDER_JOB = "finite-impulse-ladder"


def ladder_job(p: float, v_i: float, depths: tuple, h0s: tuple) -> dict:
    """numerics/finite_impulse.ladder as a document: the finite impulse carried below h0 by
    the linear transfer, for each h0, and what the ladder says of its error."""
    from numerics.finite_impulse import ladder

    return json_safe(ladder(p, v_i, depths, h0s).to_dict())


def cached_ladder(p: float, v_i: float, depths: tuple, h0s: tuple, cache=None) -> dict:
    """``ladder_job`` through the cache."""
    return _cached(cache, LADDER_JOB, lambda: ladder_job(p, v_i, depths, h0s), p=float(p),
                   v_i=float(v_i), depths=[int(h) for h in depths], h0s=[int(h) for h in h0s])


def validations_job(p: float, v_is: tuple, N: int, progress=None) -> dict:
    """``validation`` at every v_i of ``v_is`` on chains of N grains, the deep propagator run
    once for the grains they share: {"checks": [document per v_i]}."""
    from verification.measure.depth import observe

    measured = [observe(p, v, N, progress=progress) for v in v_is]
    grains = np.unique(np.concatenate([deep.validation_grains(m) for m in measured]))
    linear = grains, deep.linear_peaks(p, grains)
    return {"checks": [json_safe(deep.validation(p, v, m, linear))
                       for v, m in zip(v_is, measured, strict=True)]}


def validations(ps, v_is, N: int, executor=None, cache=None, progress=None) -> list[dict]:
    """``validations_job`` for every p, in parallel and cached, in grid order; each document
    carries its p and v_i (a failed p: a record per v_i with its scene and reason)."""
    check_length(N)
    v_is = tuple(sorted({float(v) for v in v_is}))
    points = [Point(dict(p=float(p), v_i=list(v_is), N=int(N)), (float(p), v_is, int(N)))
              for p in sorted({float(x) for x in ps})]
    outcomes = run_grid(VALIDATION_JOB + "-pair", validations_job, points, executor, cache,
                        progress)
    out = []
    for pt, o in zip(points, outcomes, strict=True):
        docs = o.result.get("checks") or [o.result | {"v_i": v} for v in v_is]
        out += [{"p": pt.key["p"], "N": pt.key["N"]} | d | {"cached": o.cached} for d in docs]
    return out


def deep_studies(ps, h_max: float = deep.H_MAX, executor=None, cache=None,
                 progress=None) -> dict:
    """{p: deep study document} for every p, in parallel and cached as ``studies``."""
    from numerics.deep_study import check_h_max
    from numerics.propagator import check_input

    check_h_max(h_max)
    ps = sorted({float(p) for p in ps})
    for p in ps:  # bad input refused before any work
        check_input(p, 1.0)
    points = [Point(dict(p=p, h_max=float(h_max)), (p, float(h_max))) for p in ps]
    outcomes = run_grid(DEEP_JOB, deep.deep_job, points, executor, cache, progress)
    return {p: o.result | {"cached": o.cached} for p, o in zip(ps, outcomes, strict=True)}

