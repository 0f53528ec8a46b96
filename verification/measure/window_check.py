"""The moving window of the depth studies (numerics/front_window.py) against the full chain:
the same scene run once with the window that follows the front and once with every grain
integrated from the start (no trailing cut, the exact-rest front: the plain kernel, bit for
bit, tests/numerics/test_front_window.py), and every leading-peak observable compared.

The full chain has its fixed bottom wall; both runs end when the last recorded grain's window
ends, before the front reaches the wall (the plan refuses a trailing cut past that), so the
wall's echo reaches no recorded grain in either and any difference is the window's.
"""

from __future__ import annotations

import dataclasses
import time
from fractions import Fraction

import numpy as np

from numerics.front_window import AHEAD_TOL
from numerics.planner import make_plan
from numerics.purpose import DEPTH_STUDY
from numerics.scene import Scene
from numerics.trajectory import NumericalFailure, simulate
from verification.measure.observables import READINGS, measure

EXP_DENOMINATOR = 12  # the trailing width's exponent as a fraction for the report (1/3)
CHECK_SCENE = Scene(p=1.5, v_i=1e-3, N=100_000, integrator="pefrl")  # the depth study's scene


def _run(plan) -> tuple[object, object, float]:
    t0 = time.perf_counter()
    traj = simulate(plan)
    wall = time.perf_counter() - t0
    return traj, measure(traj, np.full(len(traj.grains), np.inf)), wall  # no echo: see above


def _largest_difference(a, b) -> dict[str, float]:
    """Per observable and reading, the largest relative difference over the recorded grains."""
    out = {}
    for name, readings in READINGS.items():
        for reading in readings:
            (ha, ya), (hb, yb) = a.series(name, reading), b.series(name, reading)
            if not np.array_equal(ha, hb) or not len(yb):
                out[f"{name} {reading}"] = float("inf")  # a grain read in one run only
                continue
            out[f"{name} {reading}"] = float(np.max(np.abs(ya - yb) / np.abs(yb)))
    return out


def window_against_full(N: int, scene: Scene = CHECK_SCENE) -> dict:
    """{N, p, v_i, steps, window (W(h) = max(w_min, w0 h^w_exp), the ahead tolerance),
    width_at_N, grains, rel (per observable and reading), by_observable
    (the largest over its readings), worst, updates, wall_s} of the window and the full chain
    at chain length N (numerics/front_window.py); {N, p, v_i, failed, worst = inf} where the
    window loses a recorded grain."""
    plan = make_plan(dataclasses.replace(scene, N=N), DEPTH_STUDY)
    full = dataclasses.replace(plan, front=dataclasses.replace(plan.front, w0=0.0, tol_u=0.0,
                                                               tol_v=0.0))
    try:
        tw, ow, sw = _run(plan)
    except NumericalFailure as exc:  # a grain left the window before its recording ended
        return {"N": N, "p": scene.p, "v_i": scene.v_i, "failed": str(exc),
                "worst": float("inf")}
    tf, of, sf = _run(full)
    rel = _largest_difference(ow, of)
    by_observable = {name: max(rel[f"{name} {r}"] for r in readings)
                     for name, readings in READINGS.items()}
    f = plan.front
    return {"N": N, "p": scene.p, "v_i": scene.v_i, "steps": plan.steps,
            "window": {"w0": f.w0, "w_exp": f.w_exp, "w_min": f.w_min, "ahead": AHEAD_TOL,
                       "w_exp_text": str(Fraction(f.w_exp).limit_denominator(EXP_DENOMINATOR))},
            "width_at_N": f.width(N), "grains": len(plan.record), "rel": rel,
            "by_observable": by_observable, "worst": max(rel.values()),
            "updates": {"window": tw.grain_updates, "full": tf.grain_updates},
            "wall_s": {"window": sw, "full": sf}}
