"""Everything the report shows, gathered once: ``collect(quick, cache, progress) -> Bundle``.

The report (report/) computes nothing; this module runs the existing pieces and keeps their
results as plain JSON-able data: the audit, symbolic checks run once, with its needs-numerics
claims decided (theory/audit.py, verification/decide/verdicts.py) and each claim's transcription and
Derivation as theory rendered them; the exponent sweep over p and v_i
(verification/runs/sweep.py); the numerical jobs of verification/collect/report_jobs.py; and
provenance (verification/collect/provenance.py).
Every stage is cached (verification/collect/stages.py, store/cache.py, keyed by the code), so a
second report reads instead of computing.
"""

from __future__ import annotations

import multiprocessing
import os
import tempfile
import time
from collections.abc import Callable
from concurrent.futures import Executor, ProcessPoolExecutor
from dataclasses import asdict, dataclass, field

from store.cache import Cache, json_safe
from theory.request import NumericRequest, asymptotic_request
from theory.simulation import IMPULSE_SCAN
from verification.collect.provenance import provenance
from verification.collect.pulse_data import FULL as PULSE_FULL
from verification.collect.pulse_data import QUICK as PULSE_QUICK
from verification.collect.pulse_data import pulse_job
from verification.collect.report_jobs import (
    THEORY_CURVE_POINTS,
    definitions,
    exponent_formulas,
    figure12_job,
    front_job,
    hankel_job,
    lammps_job,
    precision_studies,
    spectrum_job,
    window_job,
)
from verification.collect.stages import Progress, Stages, background
from verification.decide.final import with_final
from verification.decide.regimes import beyond, map_against_claims, regime_runs
from verification.decide.verdicts import asymptotic_results, with_asymptotic
from verification.measure.lammps_check import engine_key
from verification.runs.depth_studies import cached_ladder, validations
from verification.runs.sweep import DEFAULT_P, DEFAULT_VI, sweep

FIG_P, FIG_VI = 1.5, 0.1  # the paper's Figs. 1 and 2: Hertzian chain, v_i = 0.1
# The sweep: {v_i: p values}.  v_i = 0.1 is the paper's impulse, on sweep's full p grid;
# v_i = 1e-3 (linear, verification/decide/verdicts.py's LINEAR_VI) on every second p, which
# holds the p of the Fig. 3 cause request (theory/checks/simulation.py), and 1.25, 1.75: the
# verdicts then reuse the sweep.
# Issue 13: the regime map over all four impulses of DEFAULT_VI (1e-2 and 1 on every p) and
# the impulse scan at p = 3/2 of the "regime of initial impulse" request.
_SCAN = {float(v): (FIG_P,) for v in IMPULSE_SCAN}
FULL = dict(grid=_SCAN | {v: DEFAULT_P[::2] for v in DEFAULT_VI} | {0.1: DEFAULT_P}
            | {1e-3: tuple(sorted(set(DEFAULT_P[::2]) | {1.25, 1.75}))}, N=2000)
QUICK = dict(grid={0.1: (1.0, 1.5, 2.0, 3.0), 1e-3: (1.0, 1.5, 2.0, 3.0)}, N=500)  # seconds
SPECTRUM_P = (1.0, 1.5, 3.0, 6.0)
FRONT_P = (1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 6.0)  # the front-speed test: a run each, < 1 s
QUICK_FRONT_P = (1.5, 3.0)
WINDOW_N, QUICK_WINDOW_N = 20_000, 6000  # the window against the full chain: ~15 s, ~1 s
# (at N = 1e5 the full chain alone takes 200-320 s of one core: README gives that check's numbers)
# the depth studies: the deep propagator to h = 1e12 in the full report (verification/measure/
# deep.py, ~4 s a p), to QUICK_H_MAX in a quick one (about 1 s a p)
QUICK_H_MAX = 1e5
VALIDATION_N = {False: 4000, True: 1000}  # (quick:) the time-domain chains the deep study is
VALIDATION_VI = (1e-3, 0.1)  # held against, at every recorded grain, at both impulses
LADDER = dict(p=1.5, v_i=0.1, depths=(10**5,), h0s=(128, 256, 512))  # the finite impulse
# carried below h0 by the linear transfer: how its error falls with h0 (about 4 s)
DEPTH_KEEP = ("scene", "method", "h_max", "correction_exponent", "local", "asymptotic", "theory",
              "verdicts", "peaks", "wall_s", "cached", "failed")  # of each study, for the report
HANKEL_P = (1.0, 1.0 + 1e-8, 1.5, 3.0, 10.0, 1e3, 1e6, 1e12)  # benchmarks/hankel_speed.py
HANKEL_X = tuple(10.0**k for k in range(-10, 17)) + (2.5e15,)


@dataclass
class Bundle:
    """The report's data; every field JSON-able.  ``timings``: stage -> (seconds, cached).

    ``audit`` is the Audit's JSON: each claim with its verdict, evidence, request,
    transcription and derivation steps as LaTeX.
    """

    settings: dict
    audit: dict
    numeric_results: dict
    exponents: dict
    sweep: list
    regimes: dict
    figure12: dict
    spectrum: dict
    hankel: dict
    precision: dict | None
    provenance: dict
    timings: dict = field(default_factory=dict)
    regime_claims: list = field(default_factory=list)  # verification/decide/regimes.py
    regime_beyond: dict = field(default_factory=dict)
    definitions: dict = field(default_factory=dict)  # the observables' and errors' numbers
    depth: dict | None = None  # the depth study's asymptotic verdicts, where it was run
    front: dict = field(default_factory=dict)  # the phase-velocity law from the front's speed
    window: dict = field(default_factory=dict)  # the moving window against the full chain
    pulse: dict | None = None  # the leading pulse in closed form (verification/collect/pulse_data)

    def to_dict(self) -> dict:
        return asdict(self)

    to_json = to_dict  # its first name, which other branches may call; one conversion


def audit_document(cache: Cache, decide: bool, wait: Callable[[], object] = lambda: None,
                   precision: Callable[[], dict | None] = lambda: None) -> dict:
    """The audit's JSON with needs-numerics decided by simulations (when ``decide``).

    The symbolic audit runs once; ``wait()`` returns once the sweep has filled ``cache`` with
    the scenes the requests need, ``precision()`` gives the work-precision document, and the
    answers are applied with ``Audit.with_numerics``.
    """
    from theory.audit import run_audit
    from verification.decide.verdicts import numeric_results

    audit = run_audit()
    results = {}
    if decide:
        wait()
        results = numeric_results(audit.requests(), cache=cache, precision=precision())
    return {"audit": audit.with_numerics(results).to_dict(), "numeric_results": results}


def asymptotic_requests_of(audit: dict) -> dict[str, NumericRequest]:
    """The asymptotic-exponent requests of the audit JSON's exponent claims."""
    out = {}
    for row in audit["claims"]:
        req = NumericRequest.from_json(row["request"]) if row.get("request") else None
        asym = asymptotic_request(row["id"], req)
        if asym is not None:
            out[row["id"]] = asym
    return out


def depth_document(audit: dict, quick: bool, executor: Executor, cache: Cache,
                   progress=None) -> dict:
    """The depth study behind the asymptotic verdicts: one deep study per p of the requests,
    to h_max (QUICK_H_MAX when ``quick``), in parallel, cached per study."""
    from verification.measure.deep import H_MAX

    requests = asymptotic_requests_of(audit)
    start = time.perf_counter()
    h_max = QUICK_H_MAX if quick else H_MAX
    answers, docs = asymptotic_results(requests, executor=executor, cache=cache,
                                       progress=progress, method="deep", h_max=h_max)
    checks = validations(sorted(docs), VALIDATION_VI, VALIDATION_N[quick], executor=executor,
                         cache=cache)
    ladder = cached_ladder(**LADDER, cache=cache)
    by_id = {r["id"]: r for r in audit["claims"]}
    return json_safe({
        "method": "deep", "h_max": h_max, "N": None, "v_i": 0.0, "validation": checks,
        "ladder": ladder,
        "p": sorted(docs), "claims": answers,
        "studies": {f"{p:g}": {k: d[k] for k in DEPTH_KEEP if k in d} for p, d in docs.items()},
        "changes": [{"id": cid, "at_depth": by_id[cid]["verdict"], "asymptotic": a["verdict"]}
                    for cid, a in answers.items()],
        "reused": sum(bool(d.get("cached")) for d in [*docs.values(), *checks]),
        "total": len(docs) + len(checks),
        "run_s": sum(d.get("wall_s", 0.0) for d in docs.values() if not d.get("cached")),
        "wall_s": time.perf_counter() - start})


def _sweep_all(plan: dict, executor: Executor, cache: Cache, progress=None) -> list:
    """verification/runs/sweep.py over ``plan["grid"]`` = {v_i: p values}, v_i ascending."""
    total = sum(len(ps) for ps in plan["grid"].values())
    out: list = []
    for v_i in sorted(plan["grid"]):
        offset = len(out)
        tick = (lambda d, _t, o=offset: progress(o + d, total)) if progress else None
        out += sweep(plan["grid"][v_i], (v_i,), plan["N"], executor=executor, cache=cache,
                     progress=tick)
    return out


def _sweep_stage(stages: Stages, plan: dict, executor: Executor) -> list:
    tick = lambda d, t: stages.tick("sweep", d, t)  # noqa: E731
    grid = {v: list(ps) for v, ps in plan["grid"].items()}
    return stages.run("sweep", lambda: _sweep_all(plan, executor, stages.point_cache, tick),
                      grid=grid, N=plan["N"])


def collect(quick: bool = False, cache: Cache | None = None, progress: Progress | None = None,
            workers: int | None = None, executor: Executor | None = None) -> Bundle:
    """Gather every result of the report; the simulations run in a process pool while the
    symbolic audit runs here.  ``quick``: a small grid at N = 500, needs-numerics undecided.
    The workers start from a forkserver: a calling script needs an ``if __name__`` guard.
    ``executor`` (e.g. a dask cluster's, verification/runs/cluster.py) runs them instead."""
    grid = QUICK if quick else FULL
    settings = {"quick": quick, "p": sorted({p for ps in grid["grid"].values() for p in ps}),
                "v_i": sorted(grid["grid"]), "N": grid["N"], "figure_p": FIG_P,
                "figure_v_i": FIG_VI,
                "grid": {f"{v:g}": list(ps) for v, ps in sorted(grid["grid"].items())}}
    start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="granaudit-") as tmp:
        point_cache = cache or Cache(tmp)  # without a cache, the sweep and verdicts share this
        stages = Stages(cache, progress, point_cache)
        bundle = _collect(stages, grid, settings, quick, workers, executor)
    bundle.timings["collect"] = [time.perf_counter() - start, False]
    return bundle


def _collect(stages: Stages, grid: dict, settings: dict, quick: bool, workers,
             executor: Executor | None) -> Bundle:
    point_cache = stages.point_cache
    # forkserver: workers never fork from this process while its threads hold locks
    pool = executor or ProcessPoolExecutor(max_workers=workers or os.cpu_count() or 1,
                                           mp_context=multiprocessing.get_context("forkserver"))
    try:
        ladder = (50, 100, 200, 400) if quick else (50, 100, 200, 400, 800, 1600, 3200)
        hp = HANKEL_P[::2] if quick else HANKEL_P
        hx = HANKEL_X[::3] if quick else HANKEL_X
        fp = QUICK_FRONT_P if quick else FRONT_P
        wn = QUICK_WINDOW_N if quick else WINDOW_N
        jobs = {
            "figure12": (figure12_job, (FIG_P, FIG_VI, grid["N"]),
                         dict(p=FIG_P, v_i=FIG_VI, N=grid["N"])),
            "spectrum": (spectrum_job, (SPECTRUM_P, ladder), dict(p=SPECTRUM_P, ladder=ladder)),
            "front": (front_job, (fp, FIG_VI, grid["N"]), dict(p=fp, v_i=FIG_VI, N=grid["N"])),
            "hankel": (hankel_job, (hp, hx), dict(p=hp, x=hx)),
            # keyed by the LAMMPS found: installing LAMMPS later is not hidden by the cache
            "lammps": (lammps_job, (), dict(lmp=engine_key())),
            "pulse": (pulse_job, tuple((PULSE_QUICK if quick else PULSE_FULL).values()),
                      PULSE_QUICK if quick else PULSE_FULL),
        }
        later = {name: background(lambda n=name, f=fn, a=args, k=key: stages.run(
            n, lambda: pool.submit(f, *a).result(), **k)) for name, (fn, args, key) in jobs.items()}
        swept = background(_sweep_stage, stages, grid, pool)
        once: dict = {}  # the precision document, computed on first need

        def precision():  # once, after the sweep (its wall times need a quiet machine)
            if "doc" not in once:
                swept()
                t0 = time.perf_counter()
                stages.tick("precision", 0, 1)
                once["doc"] = precision_studies(point_cache, quick)
                stages.timings["precision"] = [time.perf_counter() - t0, False]
                stages.tick("precision", 1, 1)
            return once["doc"]

        doc = stages.run("audit", lambda: audit_document(point_cache, not quick, swept, precision),
                         quick=quick, N=grid["N"])
        formulas = stages.run("exponents", exponent_formulas, points=THEORY_CURVE_POINTS)
        results = swept()
        done = {name: join() for name, join in later.items()}
        precision = precision()
        # after the precision study (its wall times need a quiet machine): the depth study,
        # and beside it the window against the full chain (WINDOW_N)
        window = background(lambda: stages.run(
            "window", lambda: pool.submit(window_job, wn).result(), N=wn))
        tick = lambda d, t: stages.tick("depth", d, t)  # noqa: E731
        depth = depth_document(doc["audit"], quick, pool, point_cache, tick)
        stages.timings["depth"] = [depth["wall_s"], depth["reused"] == depth["total"]]
        window = window()
        # one verdict per claim, after every study (verification/decide/final.py)
        doc = doc | {"audit": with_final(with_asymptotic(doc["audit"], depth["claims"]))}
    finally:
        if executor is None:  # a caller's executor is the caller's to close
            pool.shutdown(wait=False, cancel_futures=True)
    return Bundle(settings=settings, audit=doc["audit"], numeric_results=doc["numeric_results"],
                  exponents=formulas, sweep=results,
                  regimes=json_safe(regime_runs(results)),
                  regime_claims=json_safe(map_against_claims(results, doc["audit"])),
                  regime_beyond=json_safe(beyond(results, doc["audit"])),
                  definitions=definitions(), figure12=done["figure12"],
                  spectrum=done["spectrum"], hankel=done["hankel"], precision=precision,
                  provenance=provenance(settings) | {"lammps": done["lammps"]},
                  timings=stages.timings, depth=depth, front=done["front"],
                  window=window, pulse=done["pulse"])
