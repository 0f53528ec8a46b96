"""Fitted depth exponents of one scene, with statistical and systematic errors, against
the theory's exponents [HJK eqs. 10, 15, 17, 18].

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
from verification.fits import FitError, fit_power_law
from verification.observables import READINGS, measure

FIT_RANGE = (1 / 100, 1 / 2)  # of N: past the top's transient, well before the wall
RANGE_VARIANTS = ((1 / 200, 1 / 2), (1 / 40, 3 / 4), (1 / 100, 1 / 4))
DT_FACTOR = 1.5
N_FACTOR = 2
SNAPSHOTS = 48  # velocity snapshots for N_lead, geometric in time
INTEGRATOR = "pefrl"  # 4th order, conserves energy to ~1e-8 at its default dt here
Z_AGREE, Z_TENSION = 2.0, 4.0  # |z| below: agrees; below Z_TENSION: tension; else disagrees


def harness_scene(p: float, v_i: float, N: int = 2000, integrator: str = INTEGRATOR,
                  dt: float | None = None) -> Scene:
    """The baseline scene: every grain depth recorded geometrically, snapshots in time."""
    probe = Scene(p=p, v_i=v_i, N=N, integrator=integrator, dt=dt)
    t0, t1 = front_time(probe, max(2.0, N * RANGE_VARIANTS[0][0])), front_time(probe, 0.8 * N)
    snaps = tuple(float(t) for t in np.geomspace(t0, t1, SNAPSHOTS))
    return dataclasses.replace(probe, record=default_record(N), snapshots=snaps)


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
    if not math.isfinite(z):
        return "no-signal"
    return "agrees" if abs(z) < Z_AGREE else "tension" if abs(z) < Z_TENSION else "disagrees"


def theory_exponents(p: float) -> dict[str, dict[str, float]]:
    """Theory's exponents per observable, through theory's one bridge (lambdify)."""
    from theory.exponents import OBSERVABLE_EXPONENTS, SETS, numeric

    return {name: {which: float(numeric(name, which)(p)) for which in SETS}
            for name in OBSERVABLE_EXPONENTS}


def analyse(runs: dict[str, Trajectory], N: int, p: float) -> dict:
    """Exponents with both errors for the four observables from the runs."""
    obs = {key: measure(traj, reflection_times(traj)) for key, traj in runs.items()}
    obs["resolution"] = measure(subsampled(runs["base"]), reflection_times(runs["base"]))
    theory = theory_exponents(p)
    out = {}
    for name, readings in READINGS.items():
        try:
            h, y = obs["base"].series(name, readings[0])
            fit = fit_power_law(h, y, FIT_RANGE[0] * N, FIT_RANGE[1] * N)
        except FitError as exc:
            out[name] = dict(exponent=math.nan, stat_err=math.nan, sys_err=math.nan,
                             theory=theory[name]["paper"], z=math.nan, verdict="no-signal",
                             reason=str(exc))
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
        total = math.hypot(fit.stat_err, sys_err)
        z = (k - theory[name]["paper"]) / total if total > 0 else math.nan
        z_alt = (k - theory[name]["lattice-dispersion"]) / total if total > 0 else math.nan
        out[name] = dict(
            exponent=k, stat_err=fit.stat_err, sys_err=sys_err, paper_style_err=fit.stat_err,
            theory=theory[name]["paper"], z=z, verdict=verdict(z),
            theory_lattice=theory[name]["lattice-dispersion"], z_lattice=z_alt,
            verdict_lattice=verdict(z_alt), sys_breakdown=parts,
            variants={f: v for f, v in shifts.items()}, fit=fit.to_dict(),
        )
    return out


def measure_exponents(p: float, v_i: float, N: int = 2000, integrator: str = INTEGRATOR,
                      dt: float | None = None) -> dict:
    """Run the baseline and variant scenes and fit; the `granaudit exponents` document."""
    start = time.perf_counter()
    base = harness_scene(p, v_i, N, integrator, dt)
    runs = {"base": simulate(base)}
    plan = runs["base"].plan
    for key, scene in variant_scenes(base, plan.dt, plan.t_end).items():
        runs[key] = simulate(scene)
    result = analyse(runs, N, p)
    return {
        "scene": dict(p=p, v_i=v_i, N=N, integrator=integrator, dt=plan.dt,
                      t_end=plan.t_end, eta=base.eta),
        "fit_range": [FIT_RANGE[0] * N, FIT_RANGE[1] * N],
        "observables": result,
        "energy_drift_rel": runs["base"].energy_drift_rel,
        "wall_s": time.perf_counter() - start,
    }


__all__ = ["measure_exponents", "harness_scene", "analyse", "verdict", "make_plan"]
