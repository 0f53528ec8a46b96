"""Everything the report shows, gathered once: ``collect(quick, cache, progress) -> Bundle``.

The report (report/) computes nothing; this module runs the existing pieces and keeps
their results as plain JSON-able data: the audit with its needs-numerics claims decided
(theory/audit.py, verification/verdicts.py), each claim's re-derivation as sympy LaTeX
(theory's Derivation steps), the exponent sweep over p and v_i (verification/sweep.py), the
Fig. 1/2 run at the Hertzian p = 3/2, the continuum-limit convergence (numerics/spectrum.py),
the Hankel accuracy map (numerics/hankel_accuracy.py), the work-precision studies where
verification/precision.py exists, and provenance.  Every stage is cached (verification/
cache.py, keyed by the code), so a second report reads instead of computing.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import multiprocessing
import os
import platform
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from concurrent.futures import Executor, ProcessPoolExecutor
from dataclasses import asdict, dataclass, field

import numpy as np

from verification.cache import ROOT, Cache, code_version, json_safe
from verification.sweep import DEFAULT_P, regime_summary, sweep

Progress = Callable[[str, int, int], None]

# The sweep: {v_i: p values}.  v_i = 0.1 is the paper's impulse, on sweep's full p grid;
# v_i = 1e-3 (linear, verification/verdicts.py's LINEAR_VI) on every second p and 1.25, 1.75,
# the p of the Fig. 3 claims' requests (theory/checks.py): the verdicts then reuse the sweep.
FULL = dict(grid={0.1: DEFAULT_P, 1e-3: tuple(sorted(set(DEFAULT_P[::2]) | {1.25, 1.75}))},
            N=2000)
QUICK = dict(grid={0.1: (1.0, 1.5, 2.0, 3.0), 1e-3: (1.0, 1.5, 2.0, 3.0)}, N=500)  # seconds
FIG_P, FIG_VI = 1.5, 0.1  # the paper's Figs. 1 and 2: Hertzian chain, v_i = 0.1
FIG1_DEPTHS = (0.1, 0.25, 0.4, 0.55, 0.7)  # of N: where the front is in each Fig. 1 snapshot
SPECTRUM_P = (1.0, 1.5, 3.0, 6.0)
HANKEL_P = (1.0, 1.0 + 1e-8, 1.5, 3.0, 10.0, 1e3, 1e6, 1e12)  # benchmarks/hankel_speed.py
HANKEL_X = tuple(10.0**k for k in range(-10, 17)) + (2.5e15,)
THEORY_CURVE_POINTS = 101
PRECISION_REPEAT = 2  # granaudit precision's default: its cached document is reused
PACKAGES = ("numpy", "scipy", "sympy", "mpmath", "numba", "matplotlib", "python-flint",
            "jinja2", "rich")


@dataclass
class Bundle:
    """The report's data; every field JSON-able.  ``timings``: stage -> (seconds, cached)."""

    settings: dict
    audit: dict
    numeric_results: dict
    derivations: dict
    exponents: dict
    sweep: list
    regimes: dict
    figure12: dict
    spectrum: dict
    hankel: dict
    precision: dict | None
    provenance: dict
    timings: dict = field(default_factory=dict)

    def to_json(self) -> dict:
        return asdict(self)


class _Stages:
    """Runs named stages through the cache, recording wall time and whether it was cached."""

    def __init__(self, cache: Cache | None, progress: Progress | None, scratch: Cache):
        self.cache, self.progress, self.timings = cache, progress, {}
        self.scratch = scratch  # the sweep's per-scene cache (a temporary one without cache)
        self.lock = threading.Lock()

    def tick(self, stage: str, done: int, total: int) -> None:
        if self.progress:
            with self.lock:
                self.progress(stage, done, total)

    def run(self, stage: str, fn: Callable[[], object], **key):
        start = time.perf_counter()
        self.tick(stage, 0, 1)
        hit = self.cache.get(f"report-{stage}", **key) if self.cache else None
        if hit is None:
            value = json_safe(fn())
            if self.cache:
                self.cache.put(f"report-{stage}", value, **key)
        else:
            value = hit
        self.timings[stage] = [time.perf_counter() - start, hit is not None]
        self.tick(stage, 1, 1)
        return value


# --- the audit and its derivations ----------------------------------------------------------

def audit_document(cache: Cache, decide: bool, wait: Callable[[], object] = lambda: None) -> dict:
    """The audit's JSON with needs-numerics decided by simulations (when ``decide``).

    ``wait()`` returns once the sweep has filled ``cache`` with the scenes the verdicts need.
    """
    from theory.audit import run_audit
    from verification.verdicts import numeric_results

    first = run_audit()
    results = {}
    if decide:
        wait()
        results = numeric_results(first.to_json()["claims"], cache=cache)
    audit = run_audit(results) if results else first
    return {"audit": audit.to_json(), "numeric_results": results}


def _symbol_names(expr) -> dict:
    """LaTeX for symbols named like ``psi_{n+1}``, which sympy prints without the backslash."""
    import sympy as sp

    out = {}
    for s in getattr(expr, "free_symbols", ()):
        if isinstance(s, sp.Symbol) and "{" in s.name and "_" in s.name:
            base, sub = s.name.split("_", 1)
            out[s] = f"{sp.latex(sp.Symbol(base))}_{sub}"
    return out


def _display(expr):
    """A cheap presentation form: powers merged, common factors pulled out."""
    import sympy as sp

    if not isinstance(expr, sp.Expr) or sp.count_ops(expr) > 300:
        return expr
    return sp.factor_terms(sp.powsimp(sp.powdenest(expr, force=True), force=True))


def _latex(expr) -> str:
    import sympy as sp

    if isinstance(expr, dict):
        return r",\quad ".join(f"{sp.latex(sp.Symbol(str(k)))} = {_latex(v)}"
                               for k, v in expr.items())
    if isinstance(expr, (list, tuple, set)):
        return r",\quad ".join(_latex(v) for v in expr)
    expr = _display(sp.sympify(expr))
    return sp.latex(expr, symbol_names=_symbol_names(expr))


def _steps(derivation, last: int | None = None) -> list[dict]:
    steps = derivation.steps if last is None else derivation.steps[-last:]
    return [{"rule": s.rule, "inputs": list(s.inputs), "latex": _latex(s.output), "note": s.note}
            for s in steps]


def _one(rule: str, inputs, expr, note: str = "") -> list[dict]:
    return [{"rule": rule, "inputs": list(inputs), "latex": _latex(expr), "note": note}]


def _derivation_table() -> dict[str, list[dict]]:
    """Claim id -> our derivation steps (theory's Derivation objects), for the claims that
    have a symbolic one; the others are unit conversions, parameters or numbers."""
    import sympy as sp

    from theory import model as M
    from theory.asymptotics import group_velocity
    from theory.bessel import eq6_coefficients, match_bessel, normal_mode
    from theory.claims import by_id
    from theory.continuum import continuum_limit, string_speed
    from theory.derivation import exponent_of
    from theory.exponents import lattice_dispersion_exponents, mode_chain, paper_exponents
    from theory.grain_velocity import frequency_relation, power_counting, solve_exponents
    from theory.linearization import (
        change_of_variable,
        force_constant,
        linearized_chain,
        second_to_first_ratio,
    )

    claims, chain = by_id(), mode_chain()
    pap, lat = paper_exponents(), lattice_dispersion_exponents()
    defs = claims["text:continuum-definitions"].asserted
    c1 = string_speed(defs, claims["text:string-speed"].asserted["c_1"])
    mode, phase = _steps(chain["mode"]), _steps(chain["phase"])
    bessel = _steps(match_bessel(eq6_coefficients(claims)))
    mu_exp = exponent_of(force_constant(M.n), M.n)
    solved = solve_exponents(claims["text:beta-relation"].asserted["beta"],
                             claims["text:alpha-relation"].asserted["alpha"])

    def exponent(name: str) -> list[dict]:
        return (_steps(solved)
                + _one("substitute", ["eq13", "eq14"], pap[name],
                       f"the {name.replace('_', ' ')} exponent as the paper derives it")
                + _one("dispersion relation", ["eq3"], lat[name],
                       "the same exponent from the lattice dispersion of eq. 3 "
                       "(theory/lattice_dispersion.py)"))

    out = {
        "eq1": _one("differentiate", ["V"], M.equation_of_motion(), "m z_n'' = -dV/dz_n"),
        "text:overlap": _one("definition", ["eq1"], M.overlap(M.z_n, M.z_next)),
        "eq2": _steps(change_of_variable(claims["eq2"].asserted["psi_n"], "free-top")),
        "eq3": _steps(linearized_chain("free-top"), last=2),
        "text:mu_n": _one("expand to first order", ["eq1"],
                          sp.simplify(force_constant(M.n) / force_constant(1)), "mu_n / mu_1"),
        "text:mu_1": _one("expand to first order", ["eq1"], force_constant(1)),
        "intro:elastic-constant": _one("power counting", ["eq3"], mu_exp, "exponent of mu_n"),
        "eq4": _one("expand to first order", ["eq1"], second_to_first_ratio(M.n),
                    "|2nd / 1st order| per unit strain"),
        "eq5": _steps(continuum_limit()),
        "text:string-speed": _one("substitute", ["text:continuum-definitions"], c1),
        "eq6": _steps(normal_mode(claims["text:normal-mode"].asserted["frequency"], c1)),
        "eq8": mode[:1], "eq9": mode[1:2], "eq10": mode[2:],
        "eq11": phase, "abstract:phase-velocity": phase[1:], "intro:sinkovits-sen": phase[1:],
        "abstract:displacement": mode[2:],
        "text:group-velocity": _steps(group_velocity(chain["mode"].phase)),
        "text:beta-relation": _steps(power_counting(pap["displacement"], mu_exp,
                                                    pap["phase_velocity"], M.omega / M.v_ph)),
        "text:alpha-relation": _one("power counting", ["eq13", "eq14"],
                                    frequency_relation(pap["displacement"]), "alpha = beta - a"),
        "eq15": exponent("grain_velocity"), "abstract:grain-velocity": exponent("grain_velocity"),
        "eq16": exponent("frequency"), "eq17": exponent("period"), "eq18": exponent("wavelength"),
        "text:wavelength-independent-of-p": _one("differentiate", ["eq18"],
                                                 sp.diff(lat["wavelength"], M.p),
                                                 "d/dp of the lattice-dispersion exponent"),
        "eq19": _one("equilibrium", ["eq1"], M.static_overlap(M.n), "delta_n at rest"),
    }
    for cid in ("eq7", "text:xi", "text:gamma", "text:theta", "text:nu"):
        out[cid] = bessel
    return out


def derivations() -> dict:
    """Per claim: the paper's assertion transcribed (sympy LaTeX) and our derivation steps."""
    from theory.claims import CLAIMS

    table = _derivation_table()
    out = {}
    for c in CLAIMS:
        asserted = [{"key": k, "latex": _latex(v)} for k, v in c.asserted.items()
                    if not isinstance(v, (str, bool, tuple))]
        out[c.id] = {"asserted": asserted, "steps": table.get(c.id, [])}
    return out


def exponent_formulas() -> dict:
    """The six exponents (paper's, lattice dispersion) as LaTeX, and curves over p for Fig. 3."""
    import sympy as sp

    from theory.exponents import OBSERVABLE_EXPONENTS, SETS, numeric

    latex = {which: {k: sp.latex(v) for k, v in fn().items()} for which, fn in SETS.items()}
    ps = np.linspace(1.0, 6.0, THEORY_CURVE_POINTS)
    curves = {obs: {which: [float(numeric(obs, which)(float(q))) for q in ps] for which in SETS}
              for obs in OBSERVABLE_EXPONENTS}
    return {"latex": latex, "observable_exponents": dict(OBSERVABLE_EXPONENTS),
            "curve_p": ps.tolist(), "curves": curves}


# --- numerical stages (run in worker processes) ---------------------------------------------

def figure12_job(p: float, v_i: float, N: int) -> dict:
    """The Fig. 1 snapshots and Fig. 2 leading peaks of the harness's baseline run."""
    from numerics.plan import front_time
    from numerics.trajectory import simulate
    from verification.exponents import harness_scene, reflection_times
    from verification.observables import measure

    traj = simulate(harness_scene(p, v_i, N))
    obs = measure(traj, reflection_times(traj))
    want = [front_time(traj.scene, f * N) for f in FIG1_DEPTHS]
    rows = sorted({int(np.argmin(np.abs(traj.snapshot_t - t))) for t in want})
    peaks = {name: dict(zip(("h", "value"), obs.series(name, "first"), strict=True))
             for name in ("A_max", "v_max")}
    return {"p": p, "v_i": v_i, "N": N, "grain": list(range(1, N + 1)),
            "snapshot_t": traj.snapshot_t[rows], "snapshot_u": traj.snapshot_u[rows],
            "snapshot_v": traj.snapshot_v[rows], "peaks": peaks,
            "energy_drift_rel": traj.energy_drift_rel}


def spectrum_job(ps, ladder) -> dict:
    """Continuum-limit error of the lowest mode against N (frequency and shape)."""
    from numerics.spectrum import convergence

    out = {}
    for p in ps:
        fits = {q: convergence(p, ladder, quantity=q) for q in ("omega", "shape")}
        out[f"{p:g}"] = {"p": p, "ladder": list(ladder),
                         **{q: {"errors": list(f.errors), "order": f.order,
                                "constant": f.constant} for q, f in fits.items()}}
    return out


def hankel_job(ps, xs) -> dict:
    """Certified correct digits of every H^(1)_nu evaluator on the (p, x) grid."""
    from numerics.hankel_accuracy import accuracy_map, evaluators

    m = accuracy_map(ps, xs)
    m["nominal"] = {name: e.nominal_digits for name, e in evaluators().items()}
    return m


def precision_studies(cache: Cache, quick: bool) -> dict | None:
    """The work-precision document of verification/precision.py (None where it is absent).

    The full study is used when ``granaudit precision`` has cached it; otherwise the quick
    study is run (after the sweep: its wall times need a quiet machine) and cached under the
    same key as ``granaudit precision --quick``.  A quick report runs none.
    """
    try:
        precision = importlib.import_module("verification.precision")
    except ImportError:
        return None
    for q in (True,) if quick else (False, True):
        hit = cache.get("precision", quick=q, repeat=PRECISION_REPEAT)
        if hit is not None:
            return hit
    if quick:  # the tests' report: seconds, so only a study computed before
        return {"skipped": "quick report: the work-precision study is not run (none cached)"}
    doc = json_safe(precision.precision_document(True, PRECISION_REPEAT))
    cache.put("precision", doc, quick=True, repeat=PRECISION_REPEAT)
    return doc


# --- provenance -------------------------------------------------------------------------------

def _git(*args: str) -> str:
    try:
        proc = subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True,
                              timeout=10)
    except (OSError, subprocess.SubprocessError):
        return ""
    return proc.stdout.strip() if proc.returncode == 0 else ""


def _cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def _version(package: str) -> str:
    try:
        return importlib.metadata.version(package)
    except importlib.metadata.PackageNotFoundError:
        return "not installed"


def provenance(settings: dict) -> dict:
    """Versions, commit, parameters and machine of this run."""
    dirty = _git("status", "--porcelain", "--untracked-files=no")
    return {
        "granaudit": _version("granaudit"), "python": sys.version.split()[0],
        "packages": {p: _version(p) for p in PACKAGES},
        "commit": _git("rev-parse", "HEAD") or "unknown (not a git checkout)",
        "commit_date": _git("log", "-1", "--format=%cI"), "dirty": bool(dirty),
        "code_version": code_version(), "settings": settings,
        "machine": {"platform": platform.platform(), "cpu": _cpu_model(),
                    "cores": os.cpu_count(), "hostname_hidden": True},
        "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
    }


# --- collect ----------------------------------------------------------------------------------

def _sweep_all(plan: dict, executor: Executor, cache: Cache, progress=None) -> list:
    """verification/sweep.py over ``plan["grid"]`` = {v_i: p values}, v_i ascending."""
    total = sum(len(ps) for ps in plan["grid"].values())
    out: list = []
    for v_i in sorted(plan["grid"]):
        offset = len(out)
        tick = (lambda d, _t, o=offset: progress(o + d, total)) if progress else None
        out += sweep(plan["grid"][v_i], (v_i,), plan["N"], executor=executor, cache=cache,
                     progress=tick)
    return out


def _sweep_stage(stages: _Stages, plan: dict, executor: Executor) -> list:
    tick = lambda d, t: stages.tick("sweep", d, t)  # noqa: E731
    grid = {v: list(ps) for v, ps in plan["grid"].items()}
    return stages.run("sweep", lambda: _sweep_all(plan, executor, stages.scratch, tick),
                      grid=grid, N=plan["N"])


def _background(fn, *args):
    """Run ``fn(*args)`` in a thread; returns a callable that joins and returns (or raises)."""
    box: dict = {}

    def target():
        try:
            box["value"] = fn(*args)
        except BaseException as exc:  # re-raised in the caller's thread
            box["error"] = exc

    thread = threading.Thread(target=target, daemon=True)
    thread.start()

    def join():
        while thread.is_alive():  # in steps, so that Ctrl-C reaches this thread
            thread.join(0.2)
        if "error" in box:
            raise box["error"]
        return box["value"]
    return join


def collect(quick: bool = False, cache: Cache | None = None, progress: Progress | None = None,
            workers: int | None = None) -> Bundle:
    """Gather every result of the report; the simulations run in a process pool while the
    symbolic audit runs here.  ``quick``: a small grid at N = 500, needs-numerics undecided.
    The workers start from a forkserver: a calling script needs an ``if __name__`` guard."""
    grid = QUICK if quick else FULL
    settings = {"quick": quick, "p": sorted({p for ps in grid["grid"].values() for p in ps}),
                "v_i": sorted(grid["grid"]), "N": grid["N"], "figure_p": FIG_P,
                "figure_v_i": FIG_VI,
                "grid": {f"{v:g}": list(ps) for v, ps in sorted(grid["grid"].items())}}
    start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="granaudit-") as tmp:
        scratch = cache or Cache(tmp)  # without a cache, the sweep and verdicts share this
        stages = _Stages(cache, progress, scratch)
        bundle = _collect(stages, grid, settings, quick, workers)
    bundle.timings["collect"] = [time.perf_counter() - start, False]
    return bundle


def _collect(stages: _Stages, grid: dict, settings: dict, quick: bool, workers) -> Bundle:
    scratch = stages.scratch
    # forkserver: workers never fork from this process while its threads hold locks
    pool = ProcessPoolExecutor(max_workers=workers or os.cpu_count() or 1,
                               mp_context=multiprocessing.get_context("forkserver"))
    try:
        ladder = (50, 100, 200, 400) if quick else (50, 100, 200, 400, 800, 1600, 3200)
        hp = HANKEL_P[::2] if quick else HANKEL_P
        hx = HANKEL_X[::3] if quick else HANKEL_X
        jobs = {
            "figure12": (figure12_job, (FIG_P, FIG_VI, grid["N"]),
                         dict(p=FIG_P, v_i=FIG_VI, N=grid["N"])),
            "spectrum": (spectrum_job, (SPECTRUM_P, ladder), dict(p=SPECTRUM_P, ladder=ladder)),
            "hankel": (hankel_job, (hp, hx), dict(p=hp, x=hx)),
        }
        later = {name: _background(lambda n=name, f=fn, a=args, k=key: stages.run(
            n, lambda: pool.submit(f, *a).result(), **k)) for name, (fn, args, key) in jobs.items()}
        swept = _background(_sweep_stage, stages, grid, pool)
        doc = stages.run("audit", lambda: audit_document(scratch, not quick, swept),
                         quick=quick, N=grid["N"])
        derived = stages.run("derivations", derivations)
        formulas = stages.run("exponents", exponent_formulas, points=THEORY_CURVE_POINTS)
        results = swept()
        done = {name: join() for name, join in later.items()}
        t0 = time.perf_counter()
        stages.tick("precision", 0, 1)
        precision = precision_studies(scratch, quick)
        stages.timings["precision"] = [time.perf_counter() - t0, False]
        stages.tick("precision", 1, 1)
    finally:
        pool.shutdown(wait=False, cancel_futures=True)
    return Bundle(settings=settings, audit=doc["audit"], numeric_results=doc["numeric_results"],
                  derivations=derived, exponents=formulas, sweep=results,
                  regimes=json_safe(regime_summary(results)), figure12=done["figure12"],
                  spectrum=done["spectrum"], hankel=done["hankel"], precision=precision,
                  provenance=provenance(settings), timings=stages.timings)
