"""Work-precision study of every registered integrator (issue 6).

Each scheme runs the study scenes on their common grid (verification/precision/common_grid.py) at
its ladder of steps dt omega_max (relative tolerances for dop853), from the integrator
registry (numerics/integrators.py ``ladders``), and is compared with a converged
reference, pefrl at its registered "reference" step (verification/precision/trajectory_error.py).
The reference's own error is estimated by Richardson from the finest pefrl ladder point,
err_ref ~ err(finest) / ((dt_finest/dt_ref)^4 - 1), and is reported with the study.
Orders: the least-squares slope of log err_traj on log dt over the points above the
reference's floor (FLOOR_FACTOR err_ref) and below SATURATED.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from numerics.integrators import INTEGRATORS
from numerics.trajectory import NumericalFailure, Trajectory
from verification.precision.common_grid import Grid, StudyScene, common_grid, run_point
from verification.precision.trajectory_error import Reference, errors

REFERENCE_DT_OMEGA = INTEGRATORS["pefrl"].steps["reference"]
FLOOR_FACTOR = 30.0  # points within 30x of the reference's error estimate are not fitted
SATURATED = 0.1  # relative errors above 10% are outside the asymptotic regime

SCENES = (
    StudyScene("paper", 1.5, 0.1, 2000, "the paper's scene: Hertz, v_i = 0.1, N = 2000"),
    StudyScene("p4_weak", 4.0, 1e-3, 2000, "p = 4 at v_i = 1e-3: stiff law, weak impulse"),
    StudyScene("p1.5_open", 1.5, 1.0, 2000, "p = 3/2 at v_i = 1: contacts open"),
)
QUICK_N = 200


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
    """The study scene's reference run: pefrl at its registered "reference" step."""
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
        which = "quick" if quick else "full" if study.name == "paper" else "hard"
        ladders = {name: scheme.ladder(which) for name, scheme in INTEGRATORS.items()}
        rows += study_scene(study, ladders, repeat if study.name == "paper" else 1,
                            QUICK_N if quick else None, progress)
    return rows

