"""The audit's ``needs-numerics`` claims, decided by the harness.

theory/ marks what only a simulation can decide and says what to simulate in each
claim's ``numeric_check``; here the scenes are run (through the cached sweep) and turned
into the results ``theory.audit.run_audit`` takes:

* a fitted exponent of the paper (text after [HJK eq. 19]) -> ``{"value", "err"}``,
  our exponent and its total error (statistical and systematic in quadrature);
* "a very nice fit to the theoretical curves up to p = 2" (Fig. 3) -> holds when every
  listed observable agrees with theory, |z| < Z_BUDGET, at every listed p;
* "for large values of p, the deviation from theory occurs especially in grain
  velocity" -> holds when at every listed p the grain velocity deviates more than the
  displacement, |z_v| > |z_A|, and deviates, |z_v| >= Z_BUDGET, at the largest;
* "this is understandable because nonlinearity becomes stronger as p increases" -> a
  deviation caused by nonlinearity vanishes as v_i -> 0: holds when at the weak impulse
  LINEAR_VI, where the chain is linear, the deviation at the largest p falls below Z_BUDGET
  (or to less than half of its size at the paper's impulse).
"""

from __future__ import annotations

import math

from theory.verdict import Z_BUDGET
from verification.sweep import sweep

LINEAR_VI = 1e-3  # response linear to ~1e-5 here (tests/test_trajectory.py)


def _requests(claims: list[dict]) -> dict[str, dict]:
    return {c["id"]: c["numeric_check"] for c in claims
            if c["verdict"] == "needs-numerics" and c.get("numeric_check")}


def _grid(requests: dict[str, dict]) -> set[tuple[float, float, int]]:
    grid = set()
    for req in requests.values():
        ps = req.get("p_values") or [req["p"]]
        for p in ps:
            grid.add((float(p), float(req["v_i"]), int(req["N"])))
            if "observables" in req:
                grid.add((float(p), LINEAR_VI, int(req["N"])))
    return grid


def _z(results, p, v_i, name) -> float:
    return results[(p, v_i)]["observables"][name]["z"]


def _fig3_fit(req, results) -> dict:
    rows = [(p, name, _z(results, p, req["v_i"], name))
            for p in req["p_values"] for name in req["observables"]]
    bad = [r for r in rows if not abs(r[2]) < Z_BUDGET]
    worst = max(rows, key=lambda r: abs(r[2]) if math.isfinite(r[2]) else math.inf)
    return {"holds": not bad, "evidence": (
        f"|z| < {Z_BUDGET:g} at {len(rows) - len(bad)}/{len(rows)} (p, observable) points; "
        f"worst {worst[1]} at p = {worst[0]:g}, z = {worst[2]:+.1f}")}


def _fig3_deviation(req, results) -> dict:
    v_i, ps = req["v_i"], sorted(req["p_values"])
    zv = {p: abs(_z(results, p, v_i, "v_max")) for p in ps}
    za = {p: abs(_z(results, p, v_i, "A_max")) for p in ps}
    holds = all(zv[p] > za[p] for p in ps) and zv[ps[-1]] >= Z_BUDGET
    return {"holds": holds, "evidence": (
        f"|z_v| vs |z_A| at p = {', '.join(f'{p:g}' for p in ps)}: "
        + ", ".join(f"{zv[p]:.1f}/{za[p]:.1f}" for p in ps))}


def _fig3_cause(req, results) -> dict:
    """Nonlinearity as the cause: the deviation must vanish at a linear impulse."""
    ps, name = sorted(req["p_values"]), req["observables"][0]
    strong = {p: _z(results, p, req["v_i"], name) for p in ps}
    weak = {p: _z(results, p, LINEAR_VI, name) for p in ps}
    top = ps[-1]
    holds = abs(weak[top]) < Z_BUDGET or abs(weak[top]) < 0.5 * abs(strong[top])
    return {"holds": holds, "evidence": (
        f"{name} z at v_i = {req['v_i']:g} / at v_i = {LINEAR_VI:g} (linear): "
        + ", ".join(f"p={p:g}: {strong[p]:+.1f}/{weak[p]:+.1f}" for p in ps)
        + f"; the deviation {'vanishes' if holds else 'persists'} without nonlinearity")}


def numeric_results(claims: list[dict], executor=None, cache=None, progress=None) -> dict:
    """{claim id: result} for every needs-numerics claim of an audit's JSON ``claims``."""
    requests = _requests(claims)
    grid = sorted(_grid(requests))
    results = {}
    for N in sorted({g[2] for g in grid}):
        for v_i in sorted({g[1] for g in grid if g[2] == N}):
            ps = sorted(g[0] for g in grid if g[1:] == (v_i, N))
            for r in sweep(ps, (v_i,), N, executor=executor, cache=cache, progress=progress):
                results[(r["scene"]["p"], v_i)] = r
    out = {}
    for cid, req in requests.items():
        if "cause" in req:
            out[cid] = _fig3_cause(req, results)
        elif "observables" in req:
            decide = _fig3_deviation if min(req["p_values"]) > 2 else _fig3_fit
            out[cid] = decide(req, results)
        else:
            o = results[(req["p"], req["v_i"])]["observables"][req["observable"]]
            out[cid] = {"value": o["exponent"], "err": math.hypot(o["stat_err"], o["sys_err"])}
    return out
