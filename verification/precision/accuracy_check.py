"""Does the frontier's choice keep its promise on a fresh run?  (numerics/frontier.json)"""

from __future__ import annotations

import dataclasses

from numerics.integrators import INTEGRATORS
from numerics.planner import make_plan
from verification.precision.common_grid import Grid, StudyScene, common_grid, run_point
from verification.precision.integrator_study import SCENES, make_reference
from verification.precision.trajectory_error import Reference, errors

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
