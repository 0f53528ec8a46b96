"""The depth study: running exponents d ln X / d ln h in one-decade windows, and the exponent
as h -> infinity from a correction-to-scaling fit (design.md: the paper's laws are statements
as h -> infinity) [HJK eq. 10] [HJK eq. 15] [HJK eq. 17] [HJK eq. 18].

Local exponent: the power-law slope (verification/measure/fits.py) over ``[h0, 10 h0]``, windows
geometric from h = H_MIN up to ``TOP N``, at least MIN_WINDOWS of them.  Its error is the
regression error with, in quadrature, the largest shift of that slope under each of: the
other readings of the paper's definition (DEPTH_READINGS), half the recording resolution, and
DT_VARIANT x dt (the chain-length variation is what the asymptotic fit is for).

Asymptotic exponent: ``X_eff(h) = X_inf + C h^-w``, integrated, is
``ln X = a + X_inf ln h - (C/w) h^-w``, fitted linearly by least squares on all points in
``[H_MIN, TOP N]`` (no overlapping windows: independent residuals).  w is taken from theory
(theory/leading_pulse.py ``correction_exponent``) where it gives a positive one; where it gives
0 (p = 3) the correction is logarithmic, ``X_eff = X_inf + C/ln h``, i.e. ``ln X = a +
X_inf ln h + C ln ln h``, and the method says so.  The error is the regression's with, in
quadrature, the largest shift under each of: w fitted freely (profile over W_GRID; at p = 3
a free power in place of the logarithm), the lower end of the fit raised (H_MIN_VARIANTS),
the readings, the resolution and dt.
"""

from __future__ import annotations

import dataclasses
import math
import os
import time
from dataclasses import dataclass

import numpy as np

from numerics.plan import make_plan
from numerics.purpose import DEPTH_STUDY
from numerics.scene import Scene
from numerics.trajectory import NumericalFailure, simulate
from store.cache import json_safe
from theory.leading_pulse import correction_exponent
from theory.verdict import fit_verdict
from verification.measure.exponents import (
    reflection_times,
    subsampled,
    theory_exponents,
)
from verification.measure.fits import FitError, fit_power_law
from verification.measure.observables import READINGS, measure

H_MIN = 10.0  # past the top's transient (the first grains are not yet a pulse)
TOP = 1 / 2  # of N: well before the wall's echo can reach the recorded grains
WINDOW = 10.0  # a window spans one decade in h
MIN_WINDOWS = 8
WINDOWS_PER_DECADE = 4  # window starts per decade beyond the minimum
H_MIN_VARIANTS = (3.0, 10.0)  # x H_MIN: the lower end of the asymptotic fit raised
W_GRID = tuple(np.round(np.geomspace(0.05, 2.0, 60), 6))  # free-w profile
MIN_N = int(2 * WINDOW * H_MIN)  # one decade above H_MIN must fit below TOP N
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


@dataclass(frozen=True)
class RunningExponent:
    """The local exponent of one observable over ``[h_lo, h_hi]``, at geometric centre h."""

    observable: str
    h: float
    h_lo: float
    h_hi: float
    exponent: float
    stat_err: float
    sys_err: float

    @property
    def err(self) -> float:
        return math.hypot(self.stat_err, self.sys_err)

    def to_dict(self) -> dict:
        return dataclasses.asdict(self) | {"err": self.err}


@dataclass(frozen=True)
class AsymptoticFit:
    """X_inf with its error, the correction model used and the shifts that make the error."""

    exponent: float
    stat_err: float
    sys_err: float
    method: str
    w: float | None
    points: int
    shifts: dict

    @property
    def err(self) -> float:
        return math.hypot(self.stat_err, self.sys_err)

    def to_dict(self) -> dict:
        return dataclasses.asdict(self) | {"err": self.err}


def windows(N: int) -> list[tuple[float, float]]:
    """One-decade windows ``(h0, 10 h0)`` from H_MIN to TOP N, at least MIN_WINDOWS."""
    if not isinstance(N, int) or N < MIN_N:
        raise ValueError(f"N must be an integer >= {MIN_N} for one-decade windows in "
                         f"[{H_MIN:g}, N/2], got {N!r}")
    last = TOP * N / WINDOW
    count = max(MIN_WINDOWS, int(math.ceil(WINDOWS_PER_DECADE * math.log10(last / H_MIN))) + 1)
    return [(float(h0), float(h0 * WINDOW)) for h0 in np.geomspace(H_MIN, last, count)]


def _slope(h, y, lo, hi) -> tuple[float, float]:
    try:
        fit = fit_power_law(h, y, lo, hi)
        return fit.exponent, fit.stat_err
    except FitError:
        return math.nan, math.nan


def running_exponents(name: str, N: int, base, variants=()) -> list[RunningExponent]:
    """Local exponents of ``base = (h, X)`` per window of a chain of N grains; ``variants``:
    other (h, X) series of the same observable (readings, resolution, dt) whose slope shifts
    make the sys error."""
    h, y = base
    out = []
    for lo, hi in windows(N):
        k, stat = _slope(h, y, lo, hi)
        shifts = [abs(_slope(vh, vy, lo, hi)[0] - k) for vh, vy in variants]
        sys = math.sqrt(sum(s * s for s in shifts if math.isfinite(s)))
        out.append(RunningExponent(name, math.sqrt(lo * hi), lo, hi, k, stat, sys))
    return out


def _design(h: np.ndarray, w: float | None) -> np.ndarray:
    x = np.log(h)
    corr = np.log(x) if w is None else h ** (-w)
    return np.column_stack([np.ones_like(x), x, corr])


def correction_fit(h, y, w: float | None, h_min: float = H_MIN, h_max: float = math.inf):
    """(X_inf, its regression error, SSR, points) of ln X = a + X_inf ln h + b f(h).

    ``f = h^-w``; ``w = None``: ``f = ln ln h`` (the logarithmic correction C/ln h).
    """
    h, y = np.asarray(h, dtype=float), np.asarray(y, dtype=float)
    keep = (h >= h_min) & (h <= h_max) & np.isfinite(y) & (y > 0)
    n = int(np.count_nonzero(keep))
    if n < 6:  # three parameters and an error need a few more points
        raise FitError(f"{n} usable points in h = [{h_min:g}, {h_max:g}]; need 6")
    A, z = _design(h[keep], w), np.log(y[keep])
    coef, *_ = np.linalg.lstsq(A, z, rcond=None)
    resid = z - A @ coef
    ssr = float(resid @ resid)
    cov = ssr / (n - 3) * np.linalg.pinv(A.T @ A)
    return float(coef[1]), math.sqrt(max(cov[1, 1], 0.0)), ssr, n


def free_w(h, y, h_min: float = H_MIN, h_max: float = math.inf) -> float:
    """The w of W_GRID with the smallest residual (profile likelihood)."""
    best = min(W_GRID, key=lambda w: correction_fit(h, y, float(w), h_min, h_max)[2])
    return float(best)


def asymptotic(base, variants=(), w_theory: float = 0.0, h_max: float = math.inf,
               ) -> AsymptoticFit:
    """X_inf of ``base = (h, X)``; ``w_theory`` > 0: h^-w correction, 0: logarithmic."""
    h, y = base
    w0 = w_theory if w_theory > 0 else None
    k, stat, _, n = correction_fit(h, y, w0, H_MIN, h_max)

    def shift(fn) -> float:
        try:
            return abs(fn() - k)
        except FitError:
            return math.nan

    shifts = {
        "h_min": [shift(lambda f=f: correction_fit(h, y, w0, f * H_MIN, h_max)[0])
                  for f in H_MIN_VARIANTS],
        "series": [shift(lambda vh=vh, vy=vy: correction_fit(vh, vy, w0, H_MIN, h_max)[0])
                   for vh, vy in variants],
    }
    wf = free_w(h, y, H_MIN, h_max)
    shifts["w"] = [shift(lambda: correction_fit(h, y, wf, H_MIN, h_max)[0])]
    if w0 is not None:
        method = f"X_inf + C h^-w, w = {w0:.4g} from theory (leading_pulse); w fitted: {wf:.3g}"
    else:
        method = (f"logarithmic: X_inf + C/ln h (theory: J(h) ~ ln h at p = 3, no power); "
                  f"a power h^-w fitted instead: w = {wf:.3g}")
    parts = {f: max((s for s in v if math.isfinite(s)), default=0.0) for f, v in shifts.items()}
    sys = math.sqrt(sum(x * x for x in parts.values()))
    return AsymptoticFit(k, stat, sys, method, w0, n, parts)


# ---------------------------------------------------------------------------------------
# The study of one scene: runs, observables, running and asymptotic exponents, theory.
# ---------------------------------------------------------------------------------------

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
    """{theory set: {observable: exponent}} at p, through theory's bridge (lambdify)."""
    table: dict = {}
    for name, by_set in theory_exponents(p).items():
        for which, value in by_set.items():
            table.setdefault(which.replace("-", "_"), {})[name] = value
    return table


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
    for name, (base, variants) in sets.items():
        local[name] = [r.to_dict() for r in running_exponents(name, N, base, variants)]
        try:
            asym[name] = asymptotic(base, variants, w_theory, TOP * N).to_dict()
        except FitError as exc:
            asym[name] = {"exponent": math.nan, "err": math.nan, "method": "none",
                          "reason": str(exc)}
    return local, asym


def observe(p: float, v_i: float, N: int, integrator: str | None = None,
            progress=None) -> dict:
    """Simulate the baseline and the dt variant and measure: {scene, plan, obs, drift}."""
    windows(N)  # validates N before any work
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
    w = float(correction_exponent(p))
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


def cached_study(p: float, v_i: float, N: int, cache=None, progress=None) -> dict:
    """``study`` through the cache (store/cache.py), keyed by scene and code."""
    if cache is not None:
        hit = cache.get(JOB, p=float(p), v_i=float(v_i), N=int(N))
        if hit is not None:
            return hit | {"cached": True}
    doc = json_safe(study(p, v_i, N, progress=progress))
    if cache is not None:
        cache.put(JOB, doc, p=float(p), v_i=float(v_i), N=int(N))
    return doc | {"cached": False}


def studies(ps, v_i: float, N: int, executor=None, cache=None, progress=None) -> dict:
    """{p: cached_study document} for every p, the missing ones run through ``executor`` in
    parallel (as verification/runs/sweep.py: the cache is read and written here, the workers
    study); a p whose run fails gives {"failed": reason, "scene"}; ``progress(done, total)``
    per finished p."""
    from concurrent.futures import ProcessPoolExecutor

    from numerics import budget

    windows(N)
    ps = sorted({float(p) for p in ps})
    for p in ps:  # bad input and runs beyond this machine are refused before any work
        scene = Scene(p=p, v_i=float(v_i), N=int(N), integrator=DEPTH_STUDY.integrator)
        budget.check(scene, make_plan(scene, DEPTH_STUDY))
    out: dict = {}
    for p in ps:
        hit = cache.get(JOB, p=p, v_i=float(v_i), N=int(N)) if cache is not None else None
        if hit is not None:
            out[p] = hit | {"cached": True}
    pending = [p for p in ps if p not in out]
    own = executor is None and pending
    pool = (ProcessPoolExecutor(max_workers=min(len(pending), os.cpu_count() or 1)) if own
            else executor)
    try:
        futures = {p: pool.submit(study, p, float(v_i), int(N)) for p in pending}
        if progress:
            progress(len(out), len(ps))
        for p, future in futures.items():
            try:
                doc = json_safe(future.result())
            except NumericalFailure as exc:  # this p failed (not cached); the others count
                out[p] = {"failed": str(exc), "scene": dict(p=p, v_i=float(v_i), N=int(N)),
                          "cached": False}
            else:
                if cache is not None:
                    cache.put(JOB, doc, p=p, v_i=float(v_i), N=int(N))
                out[p] = doc | {"cached": False}
            if progress:
                progress(len(out), len(ps))
    finally:
        if own:
            pool.shutdown(wait=True, cancel_futures=True)
    return {p: out[p] for p in ps}
