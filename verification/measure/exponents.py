"""Fitted depth exponents of one scene, with statistical and systematic errors, against
the theory's exponents [HJK eq. 10] [HJK eq. 15] [HJK eq. 17] [HJK eq. 18].

Per observable (verification/measure/observables.py) the baseline is the first reading fitted
over FIT_RANGE on the baseline run.  Its statistical error is the regression's; the
systematic error adds in quadrature, per factor, the largest shift of the exponent when
that one factor changes: the fit range, the reading of the paper's definition, dt
(DT_FACTOR x), the chain length (N_FACTOR x, same grains recorded: the wall's effect),
and the recording resolution (every second sample or snapshot).  The paper's error bars
(+-0.0001 to +-0.004) are the size of a regression error alone; ``paper_style_err``
reports that number beside ours.
"""

from __future__ import annotations

import dataclasses
import math
import time

import numpy as np

from numerics.plan import Plan, front_time
from numerics.planner import make_plan
from numerics.purpose import DEPTH_FIT
from numerics.scene import Scene
from numerics.trajectory import Trajectory, simulate
from theory.verdict import fit_verdict
from verification.measure.fits import FitError, fit_power_law
from verification.measure.observables import READINGS, measure

FIT_RANGE = (1 / 100, 1 / 2)  # of N: past the top's transient, well before the wall
RANGE_VARIANTS = ((DEPTH_FIT.shallowest_fraction, 1 / 2), (1 / 40, 3 / 4), (1 / 100, 1 / 4))
DT_FACTOR = 2.0
N_FACTOR = 2
INTEGRATOR = DEPTH_FIT.integrator


def depth_scene(p: float, v_i: float, N: int = 2000, integrator: str = INTEGRATOR,
                accuracy: float | None = None) -> Scene:
    """The scene of a depth fit at (p, v_i, N); recording and step are the plan's."""
    return Scene(p=p, v_i=v_i, N=N, integrator=integrator, accuracy=accuracy)


def variant_scenes(plan: Plan) -> dict[str, Scene]:
    """The runs the systematic error needs beyond the baseline ``plan``: dt x DT_FACTOR,
    and N x N_FACTOR with the same grains, snapshots, dt and end time (the wall's effect)."""
    same = dict(record=plan.record, snapshots=plan.snapshots, t_end=plan.t_end)
    base = plan.scene
    return {
        "dt": dataclasses.replace(base, dt=DT_FACTOR * plan.dt, **same),
        "N": dataclasses.replace(base, N=N_FACTOR * base.N, dt=plan.dt, **same),
    }


def reflection_times(traj: Trajectory) -> np.ndarray:
    """Earliest arrival of the wall's echo at each recorded grain (linear front speed)."""
    s = traj.scene
    return np.array([2 * front_time(s, s.N) - front_time(s, n) for n in traj.grains])


def subsampled(traj: Trajectory) -> Trajectory:
    """Every second sample and snapshot: the recording-resolution variation."""
    return dataclasses.replace(traj, t=traj.t[::2], u=traj.u[::2], v=traj.v[::2],
                               a=traj.a[::2], snapshot_t=traj.snapshot_t[::2],
                               snapshot_v=traj.snapshot_v[::2], snapshot_u=traj.snapshot_u[::2])


def _slope(obs, name, reading, N, frac) -> float:
    try:
        h, y = obs.series(name, reading)
        return fit_power_law(h, y, frac[0] * N, frac[1] * N).exponent
    except FitError:
        return math.nan


def theory_exponents(p: float) -> dict[str, dict[str, float]]:
    """{observable: {theory set: exponent}} at p, through theory's one door (exponents.at)."""
    from theory.exponents import OBSERVABLE_EXPONENTS, at

    table = at(p)
    return {name: {which: t[name] for which, t in table.items()} for name in OBSERVABLE_EXPONENTS}


def fitted(runs: dict[str, Trajectory], N: int) -> dict:
    """Exponents with statistical and systematic errors for the four observables."""
    obs = {key: measure(traj, reflection_times(traj)) for key, traj in runs.items()}
    obs["resolution"] = measure(subsampled(runs["base"]), reflection_times(runs["base"]))
    out = {}
    for name, readings in READINGS.items():
        try:
            h, y = obs["base"].series(name, readings[0])
            fit = fit_power_law(h, y, FIT_RANGE[0] * N, FIT_RANGE[1] * N)
        except FitError as exc:
            out[name] = dict(exponent=math.nan, stat_err=math.nan, sys_err=math.nan,
                             paper_style_err=math.nan, reason=str(exc))
            continue
        k = fit.exponent
        shifts = {
            "fit_range": [_slope(obs["base"], name, readings[0], N, r) for r in RANGE_VARIANTS],
            "reading": [_slope(obs["base"], name, r, N, FIT_RANGE) for r in readings[1:]],
            "dt": [_slope(obs["dt"], name, readings[0], N, FIT_RANGE)],
            "N": [_slope(obs["N"], name, readings[0], N, FIT_RANGE)],
            "resolution": [_slope(obs["resolution"], name, readings[0], N, FIT_RANGE)],
        }
        parts = {f: max((abs(s - k) for s in v if math.isfinite(s)), default=0.0)
                 for f, v in shifts.items()}
        sys_err = math.sqrt(sum(x * x for x in parts.values()))
        out[name] = dict(
            exponent=k, stat_err=fit.stat_err, sys_err=sys_err,
            paper_style_err=fit.stat_err, sys_breakdown=parts, variants=shifts,
            fit=fit.to_dict(),
        )
    return out


def suffix_of(which: str) -> str:
    """The z/verdict field suffix of a theory set (theory/exponents.py's registry)."""
    from theory.exponents import SETS

    return SETS[which].suffix


def compare(observables: dict, theory: dict[str, dict[str, float]]) -> dict:
    """Add theory, z = (measured - theory)/total error and the verdict, per theory set."""
    out = {}
    for name, o in observables.items():
        total = math.hypot(o["stat_err"], o["sys_err"])
        row = dict(o)
        for which, value in theory[name].items():
            z = (o["exponent"] - value) / total if total > 0 else math.nan
            suffix = suffix_of(which)
            row |= {f"theory{suffix}": value, f"z{suffix}": z, f"verdict{suffix}": fit_verdict(z)}
        out[name] = row
    return out


def measure_exponents(scene: Scene, compare_with_theory: bool = True) -> dict:
    """Plan ``scene`` as a depth fit, run it and its variants, and fit; the
    `granaudit exponents` document.

    ``compare_with_theory=False`` leaves out the comparison (the sweep adds it in the parent).  With
    ``scene.accuracy`` the plan picks the step (and with integrator "auto" the integrator)
    from the frontier (numerics/frontier.py); the variants keep that integrator.
    """
    start = time.perf_counter()
    plan = make_plan(scene, DEPTH_FIT)
    runs = {"base": simulate(plan)}
    for key, variant in variant_scenes(plan).items():
        runs[key] = simulate(make_plan(variant, DEPTH_FIT))
    N = scene.N
    result = fitted(runs, N)
    if compare_with_theory:
        result = compare(result, theory_exponents(scene.p))
    return {
        "scene": dict(p=scene.p, v_i=scene.v_i, N=N, integrator=plan.integrator, dt=plan.dt,
                      t_end=plan.t_end, eta=scene.eta, accuracy=scene.accuracy),
        "fit_range": [FIT_RANGE[0] * N, FIT_RANGE[1] * N],
        "observables": result,
        "energy_drift_rel": runs["base"].energy_drift_rel,
        "wall_s": time.perf_counter() - start,
    }


