"""The audit's ``needs-numerics`` claims, decided by the harness.

theory/ marks what only a simulation can decide and says what to simulate in each claim's
typed request (theory/request.py); here the scenes are run (through the cached sweep) and each
request is answered by its kind, in the form ``theory.audit.Audit.with_numerics`` takes:

* ``fit``: a fitted exponent of the paper (text after [HJK eq. 19]) -> ``{"value", "err"}``,
  our exponent and its total error (statistical and systematic in quadrature);
* ``agreement-up-to``: "a very nice fit to the theoretical curves up to p = 2" (Fig. 3) ->
  holds when every listed observable agrees with theory, |z| < Z_BUDGET, at every listed p;
* ``deviation-at-large-p``: "for large values of p, the deviation from theory occurs
  especially in grain velocity" -> holds when at every listed p the grain velocity deviates
  more than the displacement, |z_v| > |z_A|, and deviates, |z_v| >= Z_BUDGET, at the largest;
* ``cause-is-nonlinearity``: "this is understandable because nonlinearity becomes stronger as
  p increases" -> a deviation caused by nonlinearity vanishes as v_i -> 0: holds when at the
  weak impulse LINEAR_VI, where the chain is linear, the deviation at the largest p falls
  below Z_BUDGET (or to less than half of its size at the paper's impulse).
"""

from __future__ import annotations

import math

from theory.request import NumericRequest
from theory.verdict import Z_BUDGET
from verification.sweep import sweep

LINEAR_VI = 1e-3  # response linear to ~1e-5 here (tests/test_trajectory.py)


def _grid(requests: dict[str, NumericRequest]) -> set[tuple[float, float, int]]:
    """The scenes (p, v_i, N) the requests need; a cause request adds its linear twins."""
    grid = set()
    for req in requests.values():
        s = req.scenes
        for p in s.p_values:
            grid.add((float(p), float(s.v_i), int(s.N)))
            if req.kind == "cause-is-nonlinearity":
                grid.add((float(p), LINEAR_VI, int(s.N)))
    return grid


def _z(results, p, v_i, name) -> float:
    return results[(p, v_i)]["observables"][name]["z"]


def _fit(req: NumericRequest, results) -> dict:
    p, v_i = req.scenes.p_values[0], req.scenes.v_i
    o = results[(p, v_i)]["observables"][req.observables[0]]
    return {"value": o["exponent"], "err": math.hypot(o["stat_err"], o["sys_err"])}


def _fig3_fit(req: NumericRequest, results) -> dict:
    rows = [(p, name, _z(results, p, req.scenes.v_i, name))
            for p in req.scenes.p_values for name in req.observables]
    bad = [r for r in rows if not abs(r[2]) < Z_BUDGET]
    worst = max(rows, key=lambda r: abs(r[2]) if math.isfinite(r[2]) else math.inf)
    return {"holds": not bad, "evidence": (
        f"|z| < {Z_BUDGET:g} at {len(rows) - len(bad)}/{len(rows)} (p, observable) points; "
        f"worst {worst[1]} at p = {worst[0]:g}, z = {worst[2]:+.1f}")}


def _fig3_deviation(req: NumericRequest, results) -> dict:
    v_i, ps = req.scenes.v_i, sorted(req.scenes.p_values)
    zv = {p: abs(_z(results, p, v_i, "v_max")) for p in ps}
    za = {p: abs(_z(results, p, v_i, "A_max")) for p in ps}
    holds = all(zv[p] > za[p] for p in ps) and zv[ps[-1]] >= Z_BUDGET
    return {"holds": holds, "evidence": (
        f"|z_v| vs |z_A| at p = {', '.join(f'{p:g}' for p in ps)}: "
        + ", ".join(f"{zv[p]:.1f}/{za[p]:.1f}" for p in ps))}


def _fig3_cause(req: NumericRequest, results) -> dict:
    """Nonlinearity as the cause: the deviation must vanish at a linear impulse."""
    ps, name = sorted(req.scenes.p_values), req.observables[0]
    strong = {p: _z(results, p, req.scenes.v_i, name) for p in ps}
    weak = {p: _z(results, p, LINEAR_VI, name) for p in ps}
    top = ps[-1]
    holds = abs(weak[top]) < Z_BUDGET or abs(weak[top]) < 0.5 * abs(strong[top])
    return {"holds": holds, "evidence": (
        f"{name} z at v_i = {req.scenes.v_i:g} / at v_i = {LINEAR_VI:g} (linear): "
        + ", ".join(f"p={p:g}: {strong[p]:+.1f}/{weak[p]:+.1f}" for p in ps)
        + f"; the deviation {'vanishes' if holds else 'persists'} without nonlinearity")}


ANSWERS = {"fit": _fit, "agreement-up-to": _fig3_fit, "deviation-at-large-p": _fig3_deviation,
           "cause-is-nonlinearity": _fig3_cause}


def numeric_results(requests: dict[str, NumericRequest], executor=None, cache=None,
                    progress=None) -> dict:
    """{claim id: answer} for the requests of an audit (``Audit.requests()``), by kind."""
    unanswerable = {cid: r.kind for cid, r in requests.items() if r.kind not in ANSWERS}
    if unanswerable:
        raise ValueError(f"no answer for requests of kind {unanswerable}")
    grid = sorted(_grid(requests))
    results = {}
    for N in sorted({g[2] for g in grid}):
        for v_i in sorted({g[1] for g in grid if g[2] == N}):
            ps = sorted(g[0] for g in grid if g[1:] == (v_i, N))
            for r in sweep(ps, (v_i,), N, executor=executor, cache=cache, progress=progress):
                results[(r["scene"]["p"], v_i)] = r
    return {cid: ANSWERS[req.kind](req, results) for cid, req in requests.items()}
