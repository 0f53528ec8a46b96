"""Linear modal solution [HJK eq. 3] (numerics/linear.py) against nonlinear stepping of
[HJK eq. 1] for weak impulses: its cost and its (model) error."""

from __future__ import annotations

import numpy as np

from numerics.integrators import INTEGRATORS
from verification.precision.common_grid import StudyScene, common_grid, on_grid, run_point
from verification.precision.integrator_study import QUICK_N
from verification.precision.trajectory_error import Reference
from verification.precision.wall_time import best_of

LINEAR_VI = (1e-2, 1e-3, 1e-4)
LINEAR_STEP = INTEGRATORS["pefrl"].steps["depth fit"]  # the stepping the harness runs
LINEAR_REFERENCE = INTEGRATORS["pefrl"].steps["linear reference"]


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
