"""Speed against error of every numerical method: the `granaudit precision` document.

Its studies, one module each: the integrators on a common grid (verification/
integrator_study.py, errors in verification/precision/trajectory_error.py), the speedup against
Gear (verification/precision/speedup.py), the exact-solution evaluators (verification/
evaluator_study.py), the linear modal solution against stepping (verification/
linear_study.py), and the frontier's defaults checked on a fresh run (verification/
accuracy_check.py).
"""

from __future__ import annotations

import time
from collections.abc import Callable

from verification.precision.accuracy_check import check_defaults
from verification.precision.evaluator_study import EVALUATOR_X, evaluator_study
from verification.precision.integrator_study import QUICK_N, integrator_studies
from verification.precision.linear_study import linear_study
from verification.precision.speedup import speedup_vs_gear

JOB = "precision"  # its cache entries, keyed by (quick, repeat)
REPEAT = 2  # granaudit precision's default number of timing repeats


def cached_document(cache, quick_only: bool = False, repeat: int = REPEAT) -> dict | None:
    """The document ``granaudit precision`` (or a report) cached for this code: the full
    study first, then the quick one; None when neither is cached."""
    for quick in (True,) if quick_only else (False, True):
        hit = cache.get(JOB, quick=quick, repeat=repeat)
        if hit is not None:
            return hit
    return None


def precision_document(quick: bool = False, repeat: int = 2,
                       progress: Callable[[str], None] | None = None) -> dict:
    """Studies, speedup against Gear, evaluator and linear studies (issue 6's JSON)."""
    from verification.precision import frontier

    start = time.perf_counter()
    studies = integrator_studies(quick, repeat, progress)
    if progress:
        progress("exact-solution evaluators")
    evals = evaluator_study(EVALUATOR_X[1:2] if quick else EVALUATOR_X, 1 if quick else 3)
    if progress:
        progress("linear modal solution against stepping")
    linear = linear_study(quick)
    tab = frontier.table(studies, "granaudit precision" + (" --quick" if quick else ""))
    if progress:
        progress("defaults checked on a fresh run")
    checked = check_defaults(tab, frontier.ACCURACIES, N=QUICK_N if quick else None)
    detail = speedup_vs_gear(studies)
    return dict(
        studies=studies,
        speedup_vs_gear=detail["ratio"],
        speedup_detail=detail,
        speedup_traj=speedup_vs_gear(studies, key="err_traj"),
        speedup_force_evals=speedup_vs_gear(studies, cost="force_evals"),
        orders={f"{r['scene']}/{r['method']}": r["observed_order"] for r in studies},
        defaults=frontier.defaults(tab) | dict(checked=checked),
        frontier=tab,
        evaluators=evals,
        linear_vs_nonlinear=linear,
        quick=quick,
        wall_s=time.perf_counter() - start,
    )
