"""Speedup against the paper's Gear scheme at equal error, from the integrator studies."""

from __future__ import annotations

import math

import numpy as np

from numerics.integrators import INTEGRATORS


def _curve(row: dict, key: str, cost: str) -> tuple[np.ndarray, np.ndarray]:
    """(log err, log cost) of a method's points, sorted by error, errors > 0 only."""
    pts = sorted((pt[key], pt[cost]) for pt in row["points"]
                 if "failed" not in pt and 0 < pt[key] < math.inf)
    return np.log([p[0] for p in pts]), np.log([p[1] for p in pts])


def wall_at(row: dict, err: float, key: str = "err_exp", cost: str = "wall_s") -> float:
    """Cost at ``err`` by log-log interpolation inside the measured range, else NaN.

    Past the coarsest point the cheapest measured point still reaching ``err`` is used.
    """
    le, lw = _curve(row, key, cost)
    if len(le) == 0 or math.log(err) < le[0]:
        return math.nan
    if math.log(err) >= le[-1]:
        return float(np.exp(lw.min()))
    walls = [w for e, w in zip(le, lw, strict=True) if e <= math.log(err)]
    interp = float(np.exp(np.interp(math.log(err), le, lw)))
    return min(interp, float(np.exp(min(walls))))


def speedup_vs_gear(rows: list[dict], scene: str = "paper", key: str = "err_exp",
                    cost: str = "wall_s") -> dict:
    """cost(gear)/cost(best other method) at equal error, at the error of each gear point;
    the headline ``ratio`` is at gear's registered step (how the paper's scheme runs here).
    ``cost``: wall_s, or force_evals (machine-independent, DiffEqDevTools' second cost)."""
    mine = {r["method"]: r for r in rows if r["scene"] == scene}
    levels = []
    for pt in mine["gear"]["points"]:
        if "failed" in pt or not 0 < pt[key] < math.inf:
            continue
        others = {m: wall_at(r, pt[key], key, cost) for m, r in mine.items() if m != "gear"}
        others = {m: w for m, w in others.items() if math.isfinite(w)}
        if not others:
            continue
        best = min(others, key=others.get)
        levels.append(dict(err=pt[key], gear_dt_omega=pt["dt_omega"], gear_wall_s=pt[cost],
                           best=best, best_wall_s=others[best],
                           ratio=pt[cost] / others[best]))
    if not levels:
        return dict(ratio=math.nan, levels=[], measure=key, scene=scene, cost=cost)
    default = INTEGRATORS["gear"].dt_factor
    head = min(levels, key=lambda lv: abs(math.log(lv["gear_dt_omega"] / default)))
    return dict(ratio=head["ratio"], at=head, levels=levels, measure=key, scene=scene,
                cost=cost, max_ratio=max(lv["ratio"] for lv in levels))
