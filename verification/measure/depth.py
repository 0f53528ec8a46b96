"""The depth study of one scene: the runs (baseline and half step, in the window that follows
the front), the observables, and their running and asymptotic exponents (verification/measure/
scaling.py) against every theory set [HJK eq. 10] [HJK eq. 15] [HJK eq. 17] [HJK eq. 18].

The variants that make the errors: the other readings of the paper's definition
(DEPTH_READINGS), half the recording resolution, and DT_VARIANT x dt (the chain-length
variation is what the asymptotic fit is for).  The correction exponent of the asymptotic fit is
the leading-pulse set's (theory/exponents.py's registry); the freely fitted one is reported
beside it in the method.
"""

from __future__ import annotations

import dataclasses
import math
import time

from numerics.planner import make_plan
from numerics.purpose import DEPTH_STUDY
from numerics.scene import Scene
from numerics.trajectory import simulate
from store.cache import json_safe
from theory.verdict import fit_verdict
from verification.measure.exponents import reflection_times, subsampled
from verification.measure.fits import FitError
from verification.measure.observables import READINGS, measure
from verification.measure.scaling import (
    TOP,
    asymptotic,
    check_length,
    running_exponents,
    windows,
)

# half the step: the test of the step at depth; twice the depth-study step
# (dt omega_max = 2.4) is past pefrl's stable range on the harmonic chain (p = 1: energy
# drift 1e-2 at N = 1e6), so doubling would measure the instability, not the step's error
DT_VARIANT = 0.5
# the "largest" readings (the largest value before the wall's echo) are left out: a depth
# study integrates a window that follows the front, exact for the leading pulse only, and
# records each grain while that pulse passes, so what comes after it is neither modelled
# exactly nor recorded whole. Measured (N = 1e5, deepest decade): A_max "largest" at
# p = 1.25 has slope +0.26 against -0.062 for "first" (the displacement behind the pulse
# keeps rising towards the plateau the impulse's momentum leaves); v_max "largest" at p = 1
# has -0.119 against -0.333 (c(h) is constant there, so what trails the pulse keeps pace
# with it and stays inside its recording window; which part of that tail is physical and
# which comes from the trailing cut was not separated)
DEPTH_READINGS = {name: tuple(r for r in readings if r != "largest")
                  for name, readings in READINGS.items()}

JOB = "depth"


def series_sets(obs: dict) -> dict:
    """Per observable: (base (h, X), [variant (h, X), ...]) from measured Observables.

    ``obs``: {"base", "resolution", "dt"} -> Observables; the base is the first reading.
    """
    out = {}
    for name, readings in DEPTH_READINGS.items():
        base = obs["base"].series(name, readings[0])
        variants = [obs["base"].series(name, r) for r in readings[1:]]
        variants += [obs[k].series(name, readings[0]) for k in ("resolution", "dt")]
        out[name] = (base, variants)
    return out


def theory_table(p: float) -> dict:
    """{theory set's field: {observable: exponent}} at p, through theory's one door."""
    from theory.exponents import SETS, at

    return {SETS[key].field: values for key, values in at(p).items()}


def correction_exponent(p: float) -> float:
    """w of the asymptotic fit at p: the leading-pulse set's, from theory's registry."""
    from theory.exponents import correction_at

    return correction_at(p, "leading-pulse")


def verdicts(asym: dict, theory: dict) -> dict:
    """{observable: {theory set: {z, verdict}}}, z = (X_inf - theory) / err."""
    out: dict = {}
    for name, fit in asym.items():
        for which, values in theory.items():
            err = fit.get("err") or math.nan
            z = (fit["exponent"] - values[name]) / err if err and err > 0 else math.nan
            out.setdefault(name, {})[which] = {"z": z, "verdict": fit_verdict(z)}
    return out


def analyse(N: int, sets: dict, w_theory: float) -> tuple[dict, dict]:
    """(local, asymptotic) documents from ``series_sets``; a fit without signal gives its
    reason instead of a number."""
    local, asym = {}, {}
    spans = windows(N)
    for name, (base, variants) in sets.items():
        local[name] = [r.to_dict() for r in running_exponents(name, spans, base, variants)]
        try:
            asym[name] = asymptotic(base, variants, w_theory, TOP * N).to_dict()
        except FitError as exc:
            asym[name] = {"exponent": math.nan, "err": math.nan, "method": "none",
                          "reason": str(exc)}
    return local, asym


def observe(p: float, v_i: float, N: int, integrator: str | None = None,
            progress=None) -> dict:
    """Simulate the baseline and the dt variant and measure: {scene, plan, obs, drift}."""
    check_length(N)  # before any work
    base = Scene(p=p, v_i=v_i, N=N, integrator=integrator or DEPTH_STUDY.integrator)
    plan = make_plan(base, DEPTH_STUDY)  # the window that follows the front, and why
    runs = {"base": simulate(plan)}
    if progress:
        progress(1, 2)
    runs["dt"] = simulate(make_plan(dataclasses.replace(base, dt=DT_VARIANT * plan.dt),
                                    DEPTH_STUDY))
    if progress:
        progress(2, 2)
    obs = {k: measure(t, reflection_times(t)) for k, t in runs.items()}
    obs["resolution"] = measure(subsampled(runs["base"]), reflection_times(runs["base"]))
    return {"scene": base, "plan": plan, "obs": obs,
            "energy_drift_rel": runs["base"].energy_drift_rel}


def study(p: float, v_i: float, N: int, integrator: str | None = None,
          progress=None) -> dict:
    """The `granaudit depth` document (see module doc); ``progress(done, total)`` per run."""
    start = time.perf_counter()
    measured = observe(p, v_i, N, integrator, progress)
    base, plan = measured["scene"], measured["plan"]
    w = correction_exponent(p)
    local, asym = analyse(N, series_sets(measured["obs"]), w)
    theory = theory_table(p)
    return {
        "scene": dict(p=p, v_i=v_i, N=N, integrator=plan.integrator, dt=plan.dt,
                      t_end=plan.t_end, eta=base.eta),
        "plan": plan.to_dict(),
        "correction_exponent": {"w": w, "source": "theory/leading_pulse.py"},
        "local": local, "asymptotic": asym, "theory": theory,
        "verdicts": verdicts(asym, theory),
        "energy_drift_rel": measured["energy_drift_rel"],
        "wall_s": time.perf_counter() - start,
    }


def study_job(p: float, v_i: float, N: int) -> dict:
    """``study`` as a JSON-safe document (a top-level function: any executor can pickle it)."""
    return json_safe(study(p, v_i, N))
