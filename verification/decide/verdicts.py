"""The audit's ``needs-numerics`` claims, decided by the harness.

theory/ marks what only a simulation can decide and says what to simulate in each claim's
typed request (theory/request.py); here the scenes are run (through the cached sweep) and each
request is answered by its kind, in the form ``theory.audit.Audit.with_numerics`` takes:

* ``fit``: a fitted exponent of the paper (text after [HJK eq. 19]) -> ``{"value", "err"}``,
  our exponent and its total error (statistical and systematic in quadrature);
* ``agreement-up-to``: "a very nice fit to the theoretical curves up to p = 2" (Fig. 3) ->
  holds when every listed observable agrees with theory, |z| < Z_BUDGET, at every listed p;
  holds-with-tension when the points that do not agree at the paper's impulse agree at the
  linear impulse LINEAR_VI (the law holds; the paper's impulse moves those exponents);
* ``deviation-at-large-p``: "for large values of p, the deviation from theory occurs
  especially in grain velocity" -> holds when at every listed p the grain velocity deviates
  more than the displacement, |z_v| > |z_A|, and deviates, |z_v| >= Z_BUDGET, at the largest;
* ``cause-is-nonlinearity``: "this is understandable because nonlinearity becomes stronger as
  p increases" -> a deviation caused by nonlinearity vanishes as v_i -> 0: holds when at the
  weak impulse LINEAR_VI, where the chain is linear, the deviation at the largest p falls
  below Z_BUDGET (or to less than half of its size at the paper's impulse);
* ``impulse-regime``: "there is a regime of initial impulse in which the signal follows the
  same power-laws" -> holds when the impulses at which every observable agrees (|z| <
  Z_BUDGET) form a run of at least two consecutive scanned impulses; the evidence says where
  the run ends and which observable leaves first;
* ``integrator-error``: "the third-order Gear predictor-corrector" -> from the work-precision
  study (verification/precision/document.py): holds when the Gear scheme's exponent error at its
  coarsest studied step is below the paper's smallest quoted error;
* ``leading-signal``: "the leading amplitude of displacement corresponds to the leading part
  of each velocity signal" (Fig. 1) -> the displacement is the velocity integrated, so the
  leading peaks belong to one pulse when A_max ~ v_max T_max: holds when the fitted exponents
  satisfy e_A = e_v + e_T within Z_BUDGET combined errors;
* ``dispersive-conserving`` and ``horizontal-soliton`` (the conclusion): one study of the
  chain without gravity (g = 0) beside the vertical one (verification/measure/solitary_wave.py) ->
  the vertical pulse disperses while the horizontal one keeps speed and shape, energy is
  conserved, momentum only until the wall; V ~ v_m^q with Nesterenko's q;
* ``asymptotic-exponent`` (every exponent claim, beside its verdict at the paper's depth):
  from depth studies (verification/measure/depth.py), the exponents X_inf of the claim's observables
  at its p values, with z = (X_inf - law)/err per theory -> ``holds`` when the paper's law
  agrees, |z| < Z_BUDGET, at every point, ``regime-limited`` when at some, ``fails`` when at
  none; the evidence names the law each point follows (smallest |z|).  ``with_asymptotic``
  puts each answer on its claim's row (``asymptotic``) and adds the depth-coincidence finding.
"""

from __future__ import annotations

import functools
import math

from theory.exponents import BY_FIELD
from theory.findings import depth_coincidence
from theory.request import NumericRequest
from theory.verdict import Z_BUDGET
from verification.runs.sweep import sweep

LINEAR_VI = 1e-3  # response linear to ~1e-5 here (tests/numerics/test_trajectory.py)


SWEPT = ("fit", "agreement-up-to", "deviation-at-large-p", "cause-is-nonlinearity",
         "impulse-regime", "leading-signal")  # the kinds answered from sweeps


def _grid(requests: dict[str, NumericRequest]) -> set[tuple[float, float, int]]:
    """The scenes (p, v_i, N) the requests need; a cause or agreement request adds its linear
    twins, an impulse-regime request its scanned impulses."""
    grid = set()
    for req in requests.values():
        if req.kind not in SWEPT:
            continue
        s = req.scenes
        for p in s.p_values:
            grid.add((float(p), float(s.v_i), int(s.N)))
            if req.kind in ("cause-is-nonlinearity", "agreement-up-to"):
                grid.add((float(p), LINEAR_VI, int(s.N)))
            for v in req.impulses:
                grid.add((float(p), float(v), int(s.N)))
    return grid


def _z(results, p, v_i, name) -> float:
    return results[(p, v_i)]["observables"][name]["z"]


def _fit(req: NumericRequest, results) -> dict:
    p, v_i = req.scenes.p_values[0], req.scenes.v_i
    o = results[(p, v_i)]["observables"][req.observables[0]]
    return {"value": o["exponent"], "err": math.hypot(o["stat_err"], o["sys_err"])}


def _obs(results, p, v_i, name) -> dict:
    return results[(p, v_i)]["observables"][name]


def _fig3_fit(req: NumericRequest, results) -> dict:
    """Agreement up to the largest listed p, graded by the impulse dependence."""
    v_i = req.scenes.v_i
    rows = [(p, name, _z(results, p, v_i, name))
            for p in req.scenes.p_values for name in req.observables]
    bad = [r for r in rows if not abs(r[2]) < Z_BUDGET]
    worst = max(rows, key=lambda r: abs(r[2]) if math.isfinite(r[2]) else math.inf)
    ev = (f"z = (ours - paper's formula)/(our total error): |z| < {Z_BUDGET:g} at "
          f"{len(rows) - len(bad)}/{len(rows)} (p, observable) points at v_i = {v_i:g}; "
          f"worst {worst[1]} at p = {worst[0]:g}, z = {worst[2]:+.1f}")
    if not bad:
        return {"holds": True, "evidence": ev}
    linear = {(p, name): _z(results, p, LINEAR_VI, name) for p, name, _ in bad
              if (p, LINEAR_VI) in results}
    recovered = len(linear) == len(bad) and all(abs(z) < Z_BUDGET for z in linear.values())
    moved = ", ".join(
        f"{name} at p = {p:g}: z = {z:+.1f}, exponent off by "
        f"{_obs(results, p, v_i, name)['exponent'] - _obs(results, p, v_i, name)['theory']:+.4f}"
        f" (z = {linear[(p, name)]:+.1f} at v_i = {LINEAR_VI:g})" if (p, name) in linear else
        f"{name} at p = {p:g}: z = {z:+.1f} (no run at v_i = {LINEAR_VI:g})"
        for p, name, z in bad)
    words = ("every point beyond the claim's threshold agrees at the linear impulse: the law "
             "holds, the paper's impulse moves these exponents" if recovered else
             "the deviation does not go away at the linear impulse")
    return {"holds": recovered, "verdict": "holds-with-tension" if recovered else "fails",
            "evidence": f"{words}; {ev}; {moved}"}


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
        f"the deviation {'vanishes' if holds else 'persists'} without nonlinearity; {name} z "
        f"at v_i = {req.scenes.v_i:g} / at v_i = {LINEAR_VI:g} (linear): "
        + ", ".join(f"p={p:g}: {strong[p]:+.1f}/{weak[p]:+.1f}" for p in ps))}


def _impulse_regime(req: NumericRequest, results) -> dict:
    """The run of scanned impulses at which every observable follows the paper's laws."""
    p = req.scenes.p_values[0]
    vis = sorted(req.impulses)
    worst = {}
    for v in vis:
        zs = {name: _z(results, p, v, name) for name in req.observables}
        worst[v] = max(zs.items(), key=lambda kv: abs(kv[1]) if math.isfinite(kv[1])
                       else math.inf)
    ok = [abs(worst[v][1]) < Z_BUDGET for v in vis]
    runs, start = [], None
    for i, good in enumerate(ok + [False]):
        if good and start is None:
            start = i
        elif not good and start is not None:
            runs.append((start, i - 1))
            start = None
    longest = max(runs, key=lambda r: r[1] - r[0], default=None)
    holds = longest is not None and longest[1] > longest[0]
    ev = f"p = {p:g}, worst |z| (ours vs the paper's formula) per v_i: " + ", ".join(
        f"{v:g}: {worst[v][0]} {worst[v][1]:+.1f}" for v in vis)
    if holds:
        lo, hi = vis[longest[0]], vis[longest[1]]
        above = [v for v in vis if v > hi]
        top = vis[-1]
        moved = ", ".join(f"{name} {_obs(results, p, hi, name)['exponent']:+.3f} -> "
                          f"{_obs(results, p, top, name)['exponent']:+.3f}"
                          for name in req.observables)
        ev = (f"all four laws hold (|z| < {Z_BUDGET:g}) for v_i in [{lo:g}, {hi:g}]"
              + (f"; above it {worst[above[0]][0]} leaves first (z = "
                 f"{worst[above[0]][1]:+.1f} at v_i = {above[0]:g}); what takes over, the "
                 f"exponents from v_i = {hi:g} to {top:g}: {moved}" if above else "")
              + f"; {ev}")
    return {"holds": holds, "evidence": ev}


def _leading_signal(req: NumericRequest, results) -> dict:
    """e_A = e_v + e_T in the fitted exponents: A_max is the leading velocity pulse's area."""
    p, v_i = req.scenes.p_values[0], req.scenes.v_i
    o = {name: _obs(results, p, v_i, name) for name in ("A_max", "v_max", "T_max")}
    gap = o["A_max"]["exponent"] - o["v_max"]["exponent"] - o["T_max"]["exponent"]
    err = math.sqrt(sum(x["stat_err"] ** 2 + x["sys_err"] ** 2 for x in o.values()))
    z = gap / err if err > 0 else math.inf
    return {"holds": abs(z) < Z_BUDGET, "evidence": (
        f"p = {p:g}, v_i = {v_i:g}: e_A - (e_v + e_T) = {o['A_max']['exponent']:.4f} - "
        f"({o['v_max']['exponent']:.4f} + {o['T_max']['exponent']:.4f}) = {gap:+.4f} "
        f"+- {err:.4f} (z = {z:+.1f})")}


def _integrator_error(req: NumericRequest, precision: dict | None) -> dict:
    """The Gear scheme's exponent error in the work-precision study against the paper's."""
    if not precision or not precision.get("studies"):
        return {"undecided": "no work-precision study in this run (granaudit precision)"}
    smallest = req.paper_fit.err if req.paper_fit else None
    points = [(pt["dt_omega"], pt["err_exp"], r["scene"]) for r in precision["studies"]
              if r["method"] == "gear" for pt in r["points"]
              if pt.get("err_exp") is not None and not pt.get("failed")]
    if not points or smallest is None:
        return {"undecided": "the work-precision study has no Gear runs"}
    coarsest = max(p[0] for p in points)
    worst = max(p[1] for p in points if p[0] == coarsest)
    return {"holds": worst < smallest, "evidence": (
        f"Gear (4 values, corrector 1/6, 5/6, 1, 1/3) in the work-precision study: largest "
        f"exponent error {worst:.1e} at its coarsest step dt omega_max = {coarsest:.3g} "
        f"(all {len({p[2] for p in points})} scenes of the work-precision study), against "
        f"the paper's smallest quoted error {smallest:g}")}


@functools.lru_cache(maxsize=4)
def _solitary_wave_study(p: float, v_i: float) -> dict:
    """One g = 0 beside g = 1 study per (p, v_i), shared by the two conclusion claims."""
    from verification.measure.solitary_wave import solitary_wave_study

    return solitary_wave_study(p=p, v_i=v_i)


def _dispersive_conserving(req: NumericRequest, results) -> dict:
    from verification.measure.solitary_wave import dispersive_answer

    return dispersive_answer(_solitary_wave_study(req.scenes.p_values[0], req.scenes.v_i))


def _horizontal_soliton(req: NumericRequest, results) -> dict:
    from verification.measure.solitary_wave import no_soliton_answer

    return no_soliton_answer(_solitary_wave_study(req.scenes.p_values[0], req.scenes.v_i))


ANSWERS = {"fit": _fit, "agreement-up-to": _fig3_fit, "deviation-at-large-p": _fig3_deviation,
           "cause-is-nonlinearity": _fig3_cause, "impulse-regime": _impulse_regime,
           "dispersive-conserving": _dispersive_conserving,
           "horizontal-soliton": _horizontal_soliton, "leading-signal": _leading_signal}
NEEDS_PRECISION = {"integrator-error": _integrator_error}


def numeric_results(requests: dict[str, NumericRequest], executor=None, cache=None,
                    progress=None, precision: dict | None = None) -> dict:
    """{claim id: answer} for the requests of an audit (``Audit.requests()``), by kind;
    ``precision``: the work-precision document, for the integrator request."""
    known = ANSWERS.keys() | NEEDS_PRECISION.keys()
    unanswerable = {cid: r.kind for cid, r in requests.items() if r.kind not in known}
    if unanswerable:
        raise ValueError(f"no answer for requests of kind {unanswerable}")
    grid = sorted(_grid(requests))
    results = {}
    for N in sorted({g[2] for g in grid}):
        for v_i in sorted({g[1] for g in grid if g[2] == N}):
            ps = sorted(g[0] for g in grid if g[1:] == (v_i, N))
            for r in sweep(ps, (v_i,), N, executor=executor, cache=cache, progress=progress):
                results[(r["scene"]["p"], v_i)] = r
    return {cid: ANSWERS[req.kind](req, results) if req.kind in ANSWERS
            else NEEDS_PRECISION[req.kind](req, precision) for cid, req in requests.items()}


def _asymptotic_point(doc: dict, p: float, name: str) -> dict:
    fit = doc["asymptotic"][name]
    return {"p": p, "observable": name, "exponent": fit["exponent"], "err": fit["err"],
            "theory": {w: t[name] for w, t in doc["theory"].items()},
            "z": {w: v["z"] for w, v in doc["verdicts"][name].items()}}


def depth_words(studies: dict, v_i: float) -> str:
    """Where the asymptotic exponents come from, in words: the deep propagator's depth (the
    linear limit) or the time-domain chain's length and impulse."""
    doc = next(iter(studies.values()))
    if doc.get("method") == "deep":
        return f"deep propagator to h = {doc['h_max']:.3g}, linear limit v_i -> 0"
    return f"depth study, N = {doc['scene']['N']}, v_i = {v_i:g}"


def _asymptotic_deviation(req: NumericRequest, points: list, lost: str, where: str) -> dict:
    """The claim "at large p the grain velocity deviates": as _fig3_deviation, on the z of X_inf;
    regime-limited where it deviates at the largest p but not at every listed p."""
    z = {(pt["p"], pt["observable"]): abs(pt["z"]["paper"]) for pt in points}
    ps = sorted({pt["p"] for pt in points})
    zv = {p: z.get((p, "v_max"), math.nan) for p in ps}
    za = {p: z.get((p, "A_max"), math.nan) for p in ps}
    deviates = {p: zv[p] > za[p] and zv[p] >= Z_BUDGET for p in ps}
    holds = bool(ps) and all(zv[p] > za[p] for p in ps) and deviates[ps[-1]]
    # the deviation persists at the largest p but not at every listed one: limited in p
    verdict = "holds" if holds else "regime-limited" if ps and deviates[ps[-1]] else "fails"
    pairs = (f"|z_v| vs |z_A| of X_inf against the paper's law at p = "
             f"{', '.join(f'{p:g}' for p in ps)}: "
             + ", ".join(f"{zv[p]:.1f}/{za[p]:.1f}" for p in ps))
    where = [f"{p:g}" for p in ps if deviates[p]]
    pairs += f"; the velocity deviates (|z_v| >= {Z_BUDGET:g}, > |z_A|) at p = " + (
        ", ".join(where) or "none")
    return {"verdict": verdict, "points": points, "summary": f"as h -> oo, {pairs}",
            "evidence": f"as h -> oo ({where}): {pairs}"
                        + lost}


LAW_TIE = 1e-9  # laws closer than this at one p are one law there (they coincide for p < 3)


def nearest_laws(point: dict) -> list[str]:
    """The law of smallest |z| at one point, with every law that coincides with it there."""
    zs = {w: z for w, z in point["z"].items() if math.isfinite(z)}
    if not zs:
        return []
    best = min(zs, key=lambda w: abs(zs[w]))
    return [BY_FIELD[w].key for w in zs
            if abs(point["theory"][w] - point["theory"][best]) < LAW_TIE]


def asymptotic_answer(req: NumericRequest, studies: dict) -> dict:
    """The law of an exponent claim as h -> oo, from ``studies`` = {p: depth document}:
    {verdict, evidence, points: [{p, observable, exponent, err, theory, z per theory}]}."""
    failed = {float(p): studies[float(p)]["failed"] for p in req.scenes.p_values
              if "failed" in studies[float(p)]}
    points = [_asymptotic_point(studies[float(p)], float(p), name)
              for p in req.scenes.p_values if float(p) not in failed for name in req.observables]
    lost = "".join(f"; the study at p = {p:g} failed: {why}" for p, why in failed.items())
    total = len(points) + len(failed) * len(req.observables)
    finite = [pt for pt in points if math.isfinite(pt["z"]["paper"])]
    if not finite:
        return {"verdict": "needs-numerics", "points": points,
                "evidence": f"undecided: no asymptotic exponent with an error at these p{lost}"}
    if req.asserts == "deviation":
        return _asymptotic_deviation(req, points, lost, depth_words(studies, req.scenes.v_i))
    agree = [pt for pt in finite if abs(pt["z"]["paper"]) < Z_BUDGET]
    # a failed study leaves its points undecided (named in the evidence), not disagreeing
    verdict = ("holds" if len(agree) == len(points) else "regime-limited" if agree
               else "fails")

    where = ", ".join(f"{pt['observable']} p = {pt['p']:g}: "
                      f"{plus_minus(pt['exponent'], pt['err'])} ("
                      + ", ".join(f"{BY_FIELD[w].key} z = {z:+.1f}" for w, z in pt["z"].items())
                      + f"; nearest {' = '.join(nearest_laws(pt)) or 'none'})"
                      for pt in points)
    ev = (f"as h -> oo ({depth_words(studies, req.scenes.v_i)}): the paper's law "
          f"agrees (|z| < {Z_BUDGET:g}) at {len(agree)}/{total} (p, observable) points; "
          f"X_inf +- err: {where}{lost}")
    far = max(finite, key=lambda pt: abs(pt["z"]["paper"]))
    summary = (f"as h -> oo the paper's law agrees at {len(agree)}/{total} points; farthest "
               f"{far['observable']} at p = {far['p']:g}: X_inf = "
               f"{plus_minus(far['exponent'], far['err'])} against "
               f"{far['theory']['paper']:+.4f} (z = "
               f"{far['z']['paper']:+.1f}), nearest {' = '.join(nearest_laws(far))}")
    return {"verdict": verdict, "evidence": ev, "points": points, "summary": summary}


def plus_minus(x: float, err: float) -> str:
    """x +- err with the error to two significant digits and x to the error's last digit
    (at least four decimals): -0.099999 +- 3e-06, not -0.1000 +- 0.0000."""
    if not (math.isfinite(err) and err > 0):
        return f"{x:+.4f} +- {err:.4f}"
    decimals = max(4, 1 - math.floor(math.log10(err)))
    return f"{x:+.{decimals}f} +- {err:.2g}"


def depth_grid(requests: dict[str, NumericRequest]) -> list[float]:
    """The p values the asymptotic-exponent requests need, one depth study each."""
    return sorted({float(p) for r in requests.values() for p in r.scenes.p_values})


def asymptotic_results(requests: dict[str, NumericRequest], N: int | None = None,
                       executor=None, cache=None, progress=None, method: str = "deep",
                       h_max: float | None = None) -> tuple[dict, dict]:
    """({claim id: asymptotic answer}, {p: depth document}) for the asymptotic-exponent
    requests (theory/request.asymptotic_requests); the studies run once per p, in parallel
    through ``executor``, cached.  ``method`` "deep": the deep propagator to ``h_max``
    (default verification/measure/deep.H_MAX), the linear limit; "time": time-domain studies
    of ``N`` grains (default: the requests') at the requests' impulse."""
    from verification.measure import deep
    from verification.runs import depth_studies

    if not requests:
        return {}, {}
    bad = {cid: r.kind for cid, r in requests.items() if r.kind != "asymptotic-exponent"}
    if bad or len({(r.scenes.v_i, r.scenes.N) for r in requests.values()}) != 1:
        raise ValueError(f"asymptotic requests of one v_i and N only, got {bad or requests}")
    first = next(iter(requests.values())).scenes
    if method == "deep":
        docs = depth_studies.deep_studies(depth_grid(requests), h_max or deep.H_MAX, executor,
                                          cache, progress)
    elif method == "time":
        docs = depth_studies.studies(depth_grid(requests), first.v_i, int(N or first.N),
                                     executor, cache, progress)
    else:
        raise ValueError(f"method must be deep or time, got {method!r}")
    return {cid: asymptotic_answer(r, docs) for cid, r in requests.items()}, docs


def with_asymptotic(audit_doc: dict, answers: dict) -> dict:
    """The audit JSON with each exponent claim's ``asymptotic`` answer beside its verdict, and
    the depth-coincidence finding (theory/findings.py) computed from both verdicts."""
    rows = [r | {"asymptotic": answers[r["id"]]} if r["id"] in answers else r
            for r in audit_doc["claims"]]
    findings = [f for f in audit_doc.get("findings", []) if f["name"] != "depth-coincidence"]
    found = depth_coincidence(rows)
    return audit_doc | {"claims": rows, "findings": findings + ([found] if found else [])}
