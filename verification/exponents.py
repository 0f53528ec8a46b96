"""Fitted depth exponents of one scene, with statistical and systematic errors, against
the theory's exponents [HJK eq. 10] [HJK eq. 15] [HJK eq. 17] [HJK eq. 18].

Per observable (verification/observables.py) the baseline is the first reading fitted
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

from numerics.plan import default_record, front_time, make_plan
from numerics.scene import Scene
from numerics.trajectory import Trajectory, simulate
from theory.verdict import fit_verdict
from verification.fits import FitError, fit_power_law
from verification.observables import READINGS, measure

FIT_RANGE = (1 / 100, 1 / 2)  # of N: past the top's transient, well before the wall
RANGE_VARIANTS = ((1 / 200, 1 / 2), (1 / 40, 3 / 4), (1 / 100, 1 / 4))
DT_FACTOR = 2.0
N_FACTOR = 2
SNAPSHOTS = 48  # velocity snapshots for N_lead, geometric in time
DEEPEST = 0.8  # record grains down to 0.8 N: past every fit range, short of the wall
INTEGRATOR = "pefrl"  # 4th order symplectic, the cheapest at this accuracy here
# dt omega_max = 0.6 for pefrl: trajectory error <= 2e-8 (p = 1.5, 6), <= 3e-4 where
# contacts open at p = 1 (against dt omega_max = 0.15, measured); dt is a sys variation
DT_OMEGA = {"pefrl": 0.6}


def harness_scene(p: float, v_i: float, N: int = 2000, integrator: str = INTEGRATOR,
                  dt: float | None = None, accuracy: float | None = None) -> Scene:
    """The baseline scene: grains recorded geometrically down to DEEPEST N, snapshots."""
    probe = Scene(p=p, v_i=v_i, N=N, integrator=integrator, dt=dt, accuracy=accuracy)
    if dt is None and accuracy is None and integrator in DT_OMEGA:
        dt = DT_OMEGA[integrator] / make_plan(probe).omega_max
    t0 = front_time(probe, max(2.0, N * RANGE_VARIANTS[0][0]))
    snaps = tuple(float(t) for t in np.geomspace(t0, front_time(probe, DEEPEST * N), SNAPSHOTS))
    record = tuple(n for n in default_record(N) if n <= DEEPEST * N)
    return dataclasses.replace(probe, record=record, snapshots=snaps, dt=dt)


def variant_scenes(base: Scene, dt: float, t_end: float) -> dict[str, Scene]:
    """The runs the systematic error needs, beyond the baseline."""
    return {
        "dt": dataclasses.replace(base, dt=DT_FACTOR * dt, t_end=t_end),
        "N": dataclasses.replace(base, N=N_FACTOR * base.N, dt=dt, t_end=t_end),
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


def verdict(z: float) -> str:
    return fit_verdict(z)


def theory_exponents(p: float) -> dict[str, dict[str, float]]:
    """Theory's exponents per observable, through theory's one bridge (lambdify)."""
    from theory.exponents import OBSERVABLE_EXPONENTS, SETS, numeric

    return {name: {which: float(numeric(name, which)(p)) for which in SETS}
            for name in OBSERVABLE_EXPONENTS}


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


def compare(observables: dict, theory: dict[str, dict[str, float]]) -> dict:
    """Add theory, z = (measured - theory)/total error and the verdict, per theory set."""
    out = {}
    for name, o in observables.items():
        total = math.hypot(o["stat_err"], o["sys_err"])
        row = dict(o)
        for which, value in theory[name].items():
            z = (o["exponent"] - value) / total if total > 0 else math.nan
            suffix = "" if which == "paper" else "_" + which.replace("-", "_")
            row |= {f"theory{suffix}": value, f"z{suffix}": z, f"verdict{suffix}": verdict(z)}
        out[name] = row
    return out


def measure_exponents(p: float, v_i: float, N: int = 2000, integrator: str = INTEGRATOR,
                      dt: float | None = None, theory: dict | None = None,
                      accuracy: float | None = None) -> dict:
    """Run the baseline and variant scenes and fit; the `granaudit exponents` document.

    ``theory=False`` leaves out the comparison (the sweep adds it in the parent).
    ``accuracy``: the plan picks the step (and with integrator "auto" the integrator) from
    the frontier (numerics/frontier.py); the variants keep that integrator.
    """
    start = time.perf_counter()
    base = harness_scene(p, v_i, N, integrator, dt, accuracy)
    runs = {"base": simulate(base)}
    plan = runs["base"].plan
    for key, scene in variant_scenes(base, plan.dt, plan.t_end).items():
        runs[key] = simulate(scene)
    result = fitted(runs, N)
    if theory is not False:
        result = compare(result, theory or theory_exponents(p))
    return {
        "scene": dict(p=p, v_i=v_i, N=N, integrator=plan.integrator, dt=plan.dt,
                      t_end=plan.t_end, eta=base.eta, accuracy=accuracy),
        "fit_range": [FIT_RANGE[0] * N, FIT_RANGE[1] * N],
        "observables": result,
        "energy_drift_rel": runs["base"].energy_drift_rel,
        "wall_s": time.perf_counter() - start,
    }


