"""Where the laws hold, against both theories, and why the map and the claim verdicts differ.

The regime map colours each (p, v_i, observable) point by its own fit verdict (|z| < Z_AGREE:
agrees), against the paper's formula and against the lattice-dispersion exponents; a claim
verdict (verification/decide/verdicts.py) judges a family of points against one budget |z| <
Z_BUDGET.  ``regime_runs`` gives the agreeing runs of p per theory; ``map_against_claims``
counts, for each claim decided from the sweep at the paper's impulse, how the two judge the
same points, so the report can say where and why they differ.
"""

from __future__ import annotations

import math

from theory.exponents import SETS
from theory.verdict import Z_AGREE, Z_BUDGET

THEORIES = {k: SETS[k].suffix for k in ("paper", "lattice-dispersion")}  # z field suffix


def runs_of(rows: list[tuple[float, bool]]) -> list[list[float]]:
    """``[[p_lo, p_hi], ...]``: the runs of consecutive p (sorted) whose flag is true."""
    runs, start, last = [], None, None
    for p, ok in sorted(rows):
        if ok:
            start = p if start is None else start
            last = p
        elif start is not None:
            runs.append([start, last])
            start = None
    return runs + ([[start, last]] if start is not None else [])


def regime_runs(sweep: list[dict]) -> dict:
    """{theory: {observable: {v_i: [[p_lo, p_hi], ...]}}}: runs of p where |z| < Z_AGREE, at
    the impulses swept over more than one p."""
    out: dict = {}
    swept = [r for r in sweep
             if sum(1 for q in sweep if q["scene"]["v_i"] == r["scene"]["v_i"]) > 1]
    for theory, suffix in THEORIES.items():
        rows: dict = {}
        for r in swept:
            for name, o in r["observables"].items():
                z = o.get(f"z{suffix}")
                ok = z is not None and math.isfinite(z) and abs(z) < Z_AGREE
                rows.setdefault(name, {}).setdefault(f"{r['scene']['v_i']:g}", []).append(
                    (r["scene"]["p"], ok))
        out[theory] = {name: {v: runs_of(pts) for v, pts in by_v.items()}
                       for name, by_v in rows.items()}
    return out


def map_against_claims(sweep: list[dict], audit: dict) -> list[dict]:
    """For each sweep-decided claim over several p: its points' map verdicts against its own
    budget, so that a point in 'tension' on the map inside a holding claim is explained."""
    by = {(r["scene"]["p"], r["scene"]["v_i"]): r for r in sweep}
    out = []
    for c in audit["claims"]:
        req = c.get("request") or {}
        if req.get("kind") not in ("agreement-up-to", "deviation-at-large-p"):
            continue
        v_i = req["scenes"]["v_i"]
        zs = [by[(p, v_i)]["observables"][o]["z"] for p in req["scenes"]["p_values"]
              for o in req["observables"] if (p, v_i) in by]
        zs = [z for z in zs if z is not None]
        out.append({"claim": c["id"], "verdict": c["verdict"], "v_i": v_i, "points": len(zs),
                    "map_agrees": sum(abs(z) < Z_AGREE for z in zs),
                    "within_budget": sum(abs(z) < Z_BUDGET for z in zs),
                    "z_agree": Z_AGREE, "z_budget": Z_BUDGET})
    return out


def beyond(sweep: list[dict], audit: dict) -> dict:
    """Beyond the largest p of the paper's agreement claim (Fig. 3): how many (p, v_i,
    observable) points agree (|z| < Z_AGREE) with each theory."""
    claim = next((c for c in audit["claims"] if (c.get("request") or {}).get("kind")
                  == "agreement-up-to"), None)
    if claim is None:
        return {}
    p_max = max(claim["request"]["scenes"]["p_values"])
    pts = [o for r in sweep if r["scene"]["p"] > p_max for o in r["observables"].values()]
    count = {theory: sum(1 for o in pts if o.get(f"z{suffix}") is not None
                         and abs(o[f"z{suffix}"]) < Z_AGREE)
             for theory, suffix in THEORIES.items()}
    return {"p_max": p_max, "points": len(pts), "agree": count}


def regime_map(results: list[dict]) -> dict:
    """{observable: {v_i: [(p, verdict), ...]}}: where each of the paper's laws holds."""
    out: dict = {}
    for r in results:
        p, v = r["scene"]["p"], r["scene"]["v_i"]
        for name, obs in r["observables"].items():
            out.setdefault(name, {}).setdefault(str(v), []).append((p, obs["verdict"]))
    return out


def regime_summary(results: list[dict]) -> dict:
    """Per observable and v_i, the p ranges (runs of consecutive grid points) that agree."""
    return {name: {v: runs_of([(p, verdict == "agrees") for p, verdict in rows])
                   for v, rows in by_vi.items()}
            for name, by_vi in regime_map(results).items()}
