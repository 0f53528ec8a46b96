"""Speed against error of every numerical method (work-precision studies, issue 6).

Integrators.  Each registered scheme runs the harness scene (verification/exponents.py) at a
ladder of steps dt omega_max (relative tolerances for dop853) and is compared with a
converged reference, pefrl at REFERENCE_DT_OMEGA.  All runs of one study scene share the
end time t_end = K tau and sample at a multiple of the common grid t_j = j tau, tau =
COMMON_TAU / omega_max (a whole number of dop853's default steps), so runs and reference
are compared at identical times, never through an interpolant: a fixed step is shrunk to
the nearest commensurate one (``commensurate_dt``), and the point records the step used.
Errors of a run against the reference:

* err_traj - max over recorded grains at the common times and over all grains at the
  snapshots (on the grid) of |u - u_ref|, divided by max |u_ref|;
* err_obs  - max over recorded grains of the relative error of the leading peaks u_max,
  v_max (verification/observables.leading_peaks);
* err_exp  - max over A_max, v_max, T_max of |k - k_ref|, k the baseline exponent fitted
  over FIT_RANGE [HJK eq. 10] [HJK eq. 15] [HJK eq. 17]; N_lead (an integer count of grains, whose
  exponent moves in steps) is reported apart as err_exp_n_lead.

The reference's own error is estimated by Richardson from the finest pefrl ladder point,
err_ref ~ err(finest) / ((dt_finest/dt_ref)^4 - 1), and is reported with the study.
Orders: the least-squares slope of log err_traj on log dt over the points above the
reference's floor (FLOOR_FACTOR err_ref) and below SATURATED.

Exact-solution evaluators: cost per call against certified correct digits of
H^(1)_nu(x) [HJK eq. 7] (numerics/hankel_accuracy.py: its reference and digit bound).
Linear modal solution [HJK eq. 3] (numerics/linear.py) against nonlinear stepping of
[HJK eq. 1] for weak impulses: its cost and its (model) error.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

import numerics.plan as planning
from numerics.integrators import INTEGRATORS
from numerics.plan import make_plan
from numerics.scene import Scene
from numerics.trajectory import NumericalFailure, Trajectory, simulate
from verification.exponents import FIT_RANGE, harness_scene, reflection_times
from verification.fits import FitError, fit_power_law
from verification.observables import READINGS, leading_peaks, measure

# Steps dt omega_max = 0.25/j are sampled every j steps, at omega_max sample_dt = 0.25
# (the plan's every = round(0.2513 j/0.25) = j for j < 96); steps 1.5/m at every step.
# Both lie on the grid tau = COMMON_TAU/omega_max, also 3 of dop853's default steps (0.5).
COMMON_TAU = 1.5
REFERENCE_DT_OMEGA = 0.05  # pefrl, 0.25/5: 2.5x below the finest pefrl step, ~39x smaller error
FLOOR_FACTOR = 30.0  # points within 30x of the reference's error estimate are not fitted
SATURATED = 0.1  # relative errors above 10% are outside the asymptotic regime
CONTINUOUS = ("A_max", "v_max", "T_max")  # exponents that move continuously with the data


@dataclass(frozen=True)
class StudyScene:
    """A scene of the study: the paper's, or a hard one."""

    name: str
    p: float
    v_i: float
    N: int
    why: str


SCENES = (
    StudyScene("paper", 1.5, 0.1, 2000, "the paper's scene: Hertz, v_i = 0.1, N = 2000"),
    StudyScene("p4_weak", 4.0, 1e-3, 2000, "p = 4 at v_i = 1e-3: stiff law, weak impulse"),
    StudyScene("p1.5_open", 1.5, 1.0, 2000, "p = 3/2 at v_i = 1: contacts open"),
)
QUICK_N = 200

# ladders: dt omega_max per scheme (dop853: rtol), coarse to fine
LADDERS = {  # values 1.5/m or 0.25/j (COMMON_TAU); 0.05, 0.02: the registered steps
    "verlet": (0.5, 0.25, 0.125, 0.05),
    "forest_ruth": (0.75, 0.5, 0.25, 0.125),
    "pefrl": (1.5, 0.75, 0.5, 0.25, 0.125),
    "gear": (0.5, 0.25, 0.125, 0.0625, 0.02),
    "dop853": (1e-6, 1e-10),
}
HARD_DOP853 = (1e-6,)  # dop853 (scipy, whole chain) is ~10x dearer: one tolerance there
QUICK_LADDERS = {
    "verlet": (0.25, 0.125, 0.0625), "forest_ruth": (0.5, 0.25), "pefrl": (0.5, 0.25, 0.125),
    "gear": (0.25, 0.0625), "dop853": (1e-8,),
}
REPEAT_BELOW = 2.0  # s: shorter runs are timed best-of-repeat, longer ones once


def best_of(fn: Callable, repeat: int, below: float = math.inf):
    """(best wall time, last value) over ``repeat`` calls: timing noise only adds.  A call
    longer than ``below`` seconds is not repeated."""
    best, value = math.inf, None
    for _ in range(max(1, repeat)):
        t0 = time.perf_counter()
        value = fn()
        best = min(best, time.perf_counter() - t0)
        if best > below:
            break
    return best, value


# ---------------------------------------------------------------------------------------
# common times
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Grid:
    """The study scene on its common grid: t_end = K tau, snapshots at multiples of tau."""

    scene: Scene
    K: int
    tau: float
    omega_max: float


def common_grid(study: StudyScene, N: int | None = None, span: int = 1) -> Grid:
    """The harness scene (any integrator) with t_end and snapshots on the common grid,
    tau = span COMMON_TAU/omega_max."""
    base = harness_scene(study.p, study.v_i, N or study.N, "pefrl")
    plan = make_plan(base)
    tau = span * COMMON_TAU / plan.omega_max
    K = int(math.ceil(plan.t_end / tau))
    snaps = tuple(sorted({round(t / tau) * tau for t in base.snapshots}))
    scene = dataclasses.replace(base, dt=None, t_end=K * tau, snapshots=snaps)
    return Grid(scene=scene, K=K, tau=tau, omega_max=plan.omega_max)


def commensurate_dt(scene: Scene, dt: float, K: int) -> float:
    """The largest step <= dt whose planned sample count is a multiple of K."""
    for _ in range(8):
        plan = make_plan(dataclasses.replace(scene, dt=dt))
        if plan.samples % K == 0:
            return plan.dt
        dt = scene.t_end / (K * math.ceil(plan.samples / K) * plan.sample_every)
    raise ValueError(f"no step commensurate with {K} common intervals near dt = {dt:g}")


@contextlib.contextmanager
def dop853_rtol(rtol: float):
    """The plan's adaptive dop853 tolerance, set for the duration of a run."""
    old = planning.DOP853_RTOL
    planning.DOP853_RTOL = rtol
    try:
        yield
    finally:
        planning.DOP853_RTOL = old


def run_point(grid: Grid, method: str, knob: float, repeat: int = 1) -> Trajectory:
    """One run: ``knob`` is dt omega_max (dop853: rtol); wall_s is the best of ``repeat``."""
    scene = dataclasses.replace(grid.scene, integrator=method)
    if INTEGRATORS[method].family == "dop853":
        with dop853_rtol(knob):
            wall, traj = best_of(lambda: simulate(scene), repeat, REPEAT_BELOW)
    else:
        dt = commensurate_dt(scene, knob / grid.omega_max, grid.K)
        scene = dataclasses.replace(scene, dt=dt)
        wall, traj = best_of(lambda: simulate(scene), repeat, REPEAT_BELOW)
    if traj.plan.samples % grid.K:
        raise ValueError(f"{method} run not on the common grid ({traj.plan.samples} samples)")
    traj.wall_s = min(traj.wall_s, wall)
    return traj


# ---------------------------------------------------------------------------------------
# errors against the reference
# ---------------------------------------------------------------------------------------


def on_grid(traj: Trajectory, K: int) -> np.ndarray:
    """Recorded displacements at the K + 1 common times (rows), recorded grains (columns)."""
    return traj.u[:: traj.plan.samples // K]


def base_exponents(traj: Trajectory) -> dict[str, float]:
    """The baseline exponent per observable: first reading, FIT_RANGE [HJK eq. 10]
    [HJK eq. 15] [HJK eq. 17] [HJK eq. 18]."""
    obs = measure(traj, reflection_times(traj))
    N = traj.scene.N
    out = {}
    for name, readings in READINGS.items():
        try:
            h, y = obs.series(name, readings[0])
            out[name] = fit_power_law(h, y, FIT_RANGE[0] * N, FIT_RANGE[1] * N).exponent
        except FitError:
            out[name] = math.nan
    return out


@dataclass
class Reference:
    """What every run of a study scene is compared with."""

    traj: Trajectory
    u_grid: np.ndarray
    peaks: list[dict]
    exponents: dict[str, float]
    scale: float

    @classmethod
    def of(cls, traj: Trajectory, K: int) -> Reference:
        u = on_grid(traj, K)
        scale = max(float(np.max(np.abs(u))), float(np.max(np.abs(traj.snapshot_u))))
        return cls(traj, u, leading_peaks(traj), base_exponents(traj), scale)


def _rel(x: float, ref: float) -> float:
    return abs(x - ref) / abs(ref) if math.isfinite(x) else math.inf


def errors(traj: Trajectory, ref: Reference, K: int) -> dict[str, float]:
    """err_traj, err_obs, err_exp, err_exp_n_lead of one run (module docstring)."""
    du = float(np.max(np.abs(on_grid(traj, K) - ref.u_grid)))
    ds = float(np.max(np.abs(traj.snapshot_u - ref.traj.snapshot_u)))
    obs = 0.0
    for row, rr in zip(leading_peaks(traj), ref.peaks, strict=True):
        for key in ("u_max", "v_max"):
            if math.isfinite(rr[key]) and rr[key] != 0.0:
                obs = max(obs, _rel(row[key], rr[key]))
    k = base_exponents(traj)
    exp = max(abs(k[n] - ref.exponents[n]) for n in CONTINUOUS)
    return dict(err_traj=max(du, ds) / ref.scale, err_obs=obs,
                err_exp=exp if math.isfinite(exp) else math.inf,
                err_exp_n_lead=abs(k["N_lead"] - ref.exponents["N_lead"]))


# ---------------------------------------------------------------------------------------
# the integrator study
# ---------------------------------------------------------------------------------------


def observed_order(points: list[dict], floor: float, key: str = "dt") -> float:
    """Slope of log err_traj on log ``key`` over points in (floor, SATURATED) [Devito style]."""
    pts = [(pt[key], pt["err_traj"]) for pt in points
           if pt.get("err_traj") is not None and floor < pt["err_traj"] < SATURATED]
    if len(pts) < 2:
        return math.nan
    x, y = np.log([p[0] for p in pts]), np.log([p[1] for p in pts])
    return float(np.polyfit(x, y, 1)[0])


def point_of(method: str, knob: float, traj: Trajectory, ref: Reference, K: int) -> dict:
    plan = traj.plan
    pt = dict(knob=knob, dt=plan.dt, dt_omega=plan.dt * plan.omega_max, rtol=plan.rtol,
              wall_s=traj.wall_s, force_evals=traj.force_evals,
              grain_updates=traj.grain_updates)
    return pt | errors(traj, ref, K)


def failed_point(knob: float, exc: Exception) -> dict:
    """An unstable or failed step: kept in the study, never turned into a number."""
    return dict(knob=knob, failed=" ".join(str(exc).split()))


def make_reference(grid: Grid) -> tuple[Reference, Trajectory]:
    traj = run_point(grid, "pefrl", REFERENCE_DT_OMEGA)
    return Reference.of(traj, grid.K), traj


def study_scene(study: StudyScene, ladders: dict, repeat: int, N: int | None = None,
                progress: Callable[[str], None] | None = None) -> list[dict]:
    """Every scheme of ``ladders`` on one study scene: the studies' JSON rows."""
    grid = common_grid(study, N)
    ref, ref_traj = make_reference(grid)
    rows = []
    for method, ladder in ladders.items():
        points = []
        for knob in ladder:
            if progress:
                progress(f"{study.name}: {method} {knob:g}")
            try:
                traj = run_point(grid, method, knob, repeat)
            except (NumericalFailure, FloatingPointError) as exc:
                points.append(failed_point(knob, exc))
                continue
            points.append(point_of(method, knob, traj, ref, grid.K))
        rows.append(dict(scene=study.name, method=method, order=INTEGRATORS[method].order,
                         knob="rtol" if method == "dop853" else "dt_omega", points=points))
    err_ref = reference_error(rows)
    for row in rows:
        key = "rtol" if row["method"] == "dop853" else "dt"
        ok = [pt for pt in row["points"] if "failed" not in pt]
        row["observed_order"] = observed_order(ok, FLOOR_FACTOR * err_ref, key)
        row["reference"] = reference_note(study, grid, ref_traj, err_ref)
    return rows


def reference_error(rows: list[dict]) -> float:
    """Richardson estimate of the reference's err_traj from the finest pefrl ladder point,
    err(fine)/(r^q - 1), r the step ratio, q the local order of the two finest pefrl points
    (at most the nominal 4: where contacts open the order drops, and so does q)."""
    row = next(r for r in rows if r["method"] == "pefrl")
    ok = sorted((pt for pt in row["points"] if "failed" not in pt), key=lambda pt: pt["dt"])
    if not ok:
        return math.nan
    q = float(INTEGRATORS["pefrl"].order)
    if len(ok) >= 2 and ok[0]["err_traj"] > 0:
        q = min(q, math.log(ok[1]["err_traj"] / ok[0]["err_traj"]) / math.log(ok[1]["dt"]
                                                                           / ok[0]["dt"]))
    q = max(q, 1.0)  # a first-order floor: the estimate stays finite and conservative
    return ok[0]["err_traj"] / ((ok[0]["dt_omega"] / REFERENCE_DT_OMEGA) ** q - 1)


def reference_note(study: StudyScene, grid: Grid, traj: Trajectory, err_ref: float) -> dict:
    return dict(method="pefrl", dt_omega=traj.plan.dt * traj.plan.omega_max,
                dt=traj.plan.dt, wall_s=traj.wall_s, err_traj_estimate=err_ref,
                how=f"pefrl at dt omega_max = {REFERENCE_DT_OMEGA:g}; its error by Richardson "
                    "from the two finest pefrl ladder points (local order, at most 4)",
                p=study.p, v_i=study.v_i, N=grid.scene.N, t_end=grid.scene.t_end,
                common_times=grid.K + 1, tau=grid.tau)


def integrator_studies(quick: bool = False, repeat: int = 2,
                       progress: Callable[[str], None] | None = None) -> list[dict]:
    """The integrator studies on SCENES (quick: N = QUICK_N and short ladders)."""
    rows = []
    for study in SCENES:
        ladders = dict(QUICK_LADDERS if quick else LADDERS)
        if not quick and study.name != "paper":
            ladders["dop853"] = HARD_DOP853
        rows += study_scene(study, ladders, repeat if study.name == "paper" else 1,
                            QUICK_N if quick else None, progress)
    return rows


# ---------------------------------------------------------------------------------------
# speedup against Gear, for the exponents, on the paper's scene
# ---------------------------------------------------------------------------------------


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


# ---------------------------------------------------------------------------------------
# exact-solution evaluators: cost against certified digits
# ---------------------------------------------------------------------------------------

EVALUATOR_P = 1.5  # nu = 1/(1+p) = 0.4, the paper's Hertz chain
EVALUATOR_X = (1.0, 30.0, 1e4)  # small, cancelling (Arb's series), and asymptotic arguments
MPMATH_DPS = (10, 15, 30, 50)
ARB_BITS = (53, 110, 220)
ASYMPTOTIC_TERMS = (1, 2, 4, 8)


def evaluator_families() -> dict[str, list[tuple[float, int, Callable]]]:
    """{family: [(knob, nominal digits, value(nu, x))]}: the registry's evaluator builders
    (numerics/hankel_accuracy.py) over their precision knobs."""
    from numerics import hankel_accuracy as ha
    from numerics.hankel_arb import hankel1_via_k

    return {
        "mpmath": [(d, d, ha._mpmath(d)) for d in MPMATH_DPS],
        "arb K midpoint": [(b, int(b * math.log10(2)), ha._arb_fixed(b, hankel1_via_k))
                           for b in ARB_BITS],
        "scipy": [(53, 16, ha._scipy)],
        "asymptotic [HJK eq. 8]": [(t, 40, ha._asymptotic(t)) for t in ASYMPTOTIC_TERMS],
    }


def evaluator_study(xs=EVALUATOR_X, repeat: int = 3) -> list[dict]:
    """Microseconds per call (best of ``repeat``) and certified digits, per family and x."""
    from numerics.hankel_accuracy import correct_digits, reference

    nu = 1.0 / (1.0 + EVALUATOR_P)
    rows = []
    for x in xs:
        mid, rad = reference(nu, float(x))
        for family, members in evaluator_families().items():
            for knob, cap, fn in members:
                try:
                    sec, val = best_of(lambda fn=fn, x=x: fn(nu, float(x)), repeat)
                except (ValueError, ZeroDivisionError, OverflowError, ArithmeticError):
                    sec, val = math.nan, math.nan
                rows.append(dict(family=family, knob=knob, x=float(x), nu=nu,
                                 us_per_call=1e6 * sec,
                                 correct_digits=correct_digits(val, mid, rad, cap)))
    return rows


# ---------------------------------------------------------------------------------------
# linear modal solution against nonlinear stepping
# ---------------------------------------------------------------------------------------

LINEAR_VI = (1e-2, 1e-3, 1e-4)
LINEAR_STEP = 0.6  # pefrl dt omega_max of the stepping compared (the harness's step)
LINEAR_REFERENCE = 0.15  # pefrl: 256x below LINEAR_STEP's error, far below v_i-sized errors


def linear_study(quick: bool = False, repeat: int = 1) -> list[dict]:
    """Per weak impulse: modal solution [HJK eq. 3] and pefrl stepping [HJK eq. 1], each
    with wall time and err_traj at the common times against fine nonlinear stepping."""
    from numerics.linear import LinearChain

    rows = []
    for v_i in LINEAR_VI[::2] if quick else LINEAR_VI:
        study = StudyScene(f"paper v_i={v_i:g}", 1.5, v_i, 2000, "weak impulse")
        grid = common_grid(study, QUICK_N if quick else None)
        ref = Reference.of(run_point(grid, "pefrl", LINEAR_REFERENCE), grid.K)
        times = np.arange(grid.K + 1) * grid.tau
        grains = np.asarray(grid.scene.record)

        def modal(scene=grid.scene, times=times, grains=grains):
            return LinearChain.of(scene).response(grains, times)[0]

        wall, u_lin = best_of(modal, repeat)
        step = run_point(grid, "pefrl", LINEAR_STEP, repeat)
        rows.append(dict(
            v_i=v_i, N=grid.scene.N, common_times=grid.K + 1, grains=len(grains),
            linear=dict(wall_s=wall, err_traj=float(np.max(np.abs(u_lin - ref.u_grid)))
                        / float(np.max(np.abs(ref.u_grid)))),
            nonlinear=dict(method="pefrl", dt_omega=step.plan.dt * step.plan.omega_max,
                           wall_s=step.wall_s, force_evals=step.force_evals,
                           err_traj=float(np.max(np.abs(on_grid(step, grid.K) - ref.u_grid)))
                           / float(np.max(np.abs(ref.u_grid)))),
        ))
    return rows


# ---------------------------------------------------------------------------------------
# the whole study: the `granaudit precision` document
# ---------------------------------------------------------------------------------------


def precision_document(quick: bool = False, repeat: int = 2,
                       progress: Callable[[str], None] | None = None) -> dict:
    """Studies, speedup against Gear, evaluator and linear studies (issue 6's JSON)."""
    from verification import frontier

    start = time.perf_counter()
    studies = integrator_studies(quick, repeat, progress)
    if progress:
        progress("exact-solution evaluators")
    evals = evaluator_study(EVALUATOR_X[1:2] if quick else EVALUATOR_X, 1 if quick else 3)
    if progress:
        progress("linear modal solution against stepping")
    linear = linear_study(quick)
    tab = frontier.table(studies, "granaudit precision" + (" --quick" if quick else ""))
    if progress:
        progress("defaults checked on a fresh run")
    checked = check_defaults(tab, frontier.ACCURACIES, N=QUICK_N if quick else None)
    detail = speedup_vs_gear(studies)
    return dict(
        studies=studies,
        speedup_vs_gear=detail["ratio"],
        speedup_detail=detail,
        speedup_traj=speedup_vs_gear(studies, key="err_traj"),
        speedup_force_evals=speedup_vs_gear(studies, cost="force_evals"),
        orders={f"{r['scene']}/{r['method']}": r["observed_order"] for r in studies},
        defaults=frontier.defaults(tab) | dict(checked=checked),
        frontier=tab,
        evaluators=evals,
        linear_vs_nonlinear=linear,
        quick=quick,
        wall_s=time.perf_counter() - start,
    )


# ---------------------------------------------------------------------------------------
# does the frontier's choice keep its promise on a fresh run?
# ---------------------------------------------------------------------------------------


CHECK_SPAN = 10  # common grid 10x coarser for the check: the chosen step shrinks by < ~4%


def check_accuracy(study: StudyScene, accuracy: float, N: int | None = None) -> dict:
    """Run the plan's choice for ``accuracy`` (integrator "auto", numerics/frontier.json)
    on a fresh scene and measure its errors.

    The choice is run on a common grid CHECK_SPAN times coarser than the study's, so the
    commensurate step is within a few per cent of the chosen one (never larger); the
    result records both.
    """
    grid = common_grid(study, N, CHECK_SPAN)
    plan = make_plan(dataclasses.replace(grid.scene, accuracy=accuracy, integrator="auto",
                                         t_end=None))
    knob = plan.rtol if INTEGRATORS[plan.integrator].family == "dop853" else (
        plan.dt * plan.omega_max)
    ref, _ = make_reference(grid)
    return _checked(grid, ref, accuracy, plan.integrator, knob) | dict(reasons=plan.reasons)


def _checked(grid: Grid, ref: Reference, accuracy: float, method: str, knob: float) -> dict:
    traj = run_point(grid, method, knob)
    return dict(accuracy=accuracy, method=method, chosen=knob,
                run_dt_omega=traj.plan.dt * traj.plan.omega_max, rtol=traj.plan.rtol,
                wall_s=traj.wall_s, N=grid.scene.N, **errors(traj, ref, grid.K))


def check_defaults(tab: dict, accuracies, study: StudyScene = SCENES[0],
                   N: int | None = None) -> list[dict]:
    """The accuracy each default of ``tab`` reaches on a fresh run of ``study``."""
    from numerics.frontier import choose

    grid = common_grid(study, N, CHECK_SPAN)
    ref, _ = make_reference(grid)
    out = []
    for acc in accuracies:
        try:
            c = choose(acc, table=tab)
        except ValueError as exc:
            out.append(dict(accuracy=acc, method=None, reason=str(exc)))
            continue
        out.append(_checked(grid, ref, acc, c.method, c.value) | dict(scene=study.name))
    return out
