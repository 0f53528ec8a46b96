"""The common grid of a work-precision study: every run of a study scene on the same times.

All runs of one study scene share the end time t_end = K tau and sample at a multiple of
the grid t_j = j tau, tau = COMMON_TAU / omega_max (a whole number of dop853's default
steps), so runs and reference are compared at identical times, never through an
interpolant.  The plan (numerics/planner.py, purpose "work-precision point") shrinks a fixed
step to the nearest commensurate one, and the point records the step used.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from numerics.planner import make_plan
from numerics.purpose import DEPTH_FIT, WorkPrecisionPoint
from numerics.scene import Scene
from numerics.trajectory import Trajectory, simulate
from verification.measure.exponents import depth_scene
from verification.precision.wall_time import REPEAT_BELOW, best_of

# Steps dt omega_max = 0.25/j are sampled every j steps, at omega_max sample_dt = 0.25
# (the plan's every = round(0.2513 j/0.25) = j for j < 96); steps 1.5/m at every step.
# Both lie on the grid tau = COMMON_TAU/omega_max, also 3 of dop853's default steps (0.5).
COMMON_TAU = 1.5


@dataclass(frozen=True)
class StudyScene:
    """A scene of the study: the paper's, or a hard one."""

    name: str
    p: float
    v_i: float
    N: int
    why: str


@dataclass(frozen=True)
class Grid:
    """The study scene on its common grid: t_end = K tau, snapshots at multiples of tau."""

    scene: Scene
    K: int
    tau: float
    omega_max: float


def common_grid(study: StudyScene, N: int | None = None, span: int = 1) -> Grid:
    """The depth-fit plan of the study scene with t_end and snapshots on the common grid,
    tau = span COMMON_TAU/omega_max."""
    plan = make_plan(depth_scene(study.p, study.v_i, N or study.N), DEPTH_FIT)
    tau = span * COMMON_TAU / plan.omega_max
    K = int(math.ceil(plan.t_end / tau))
    snaps = tuple(sorted({round(t / tau) * tau for t in plan.snapshots}))
    scene = dataclasses.replace(plan.scene, record=plan.record, snapshots=snaps, t_end=K * tau)
    return Grid(scene=scene, K=K, tau=tau, omega_max=plan.omega_max)


def run_point(grid: Grid, method: str, knob: float, repeat: int = 1) -> Trajectory:
    """One run: ``knob`` is dt omega_max (dop853: rtol); wall_s is the best of ``repeat``."""
    plan = make_plan(dataclasses.replace(grid.scene, integrator=method),
                     WorkPrecisionPoint(knob, grid.K))
    wall, traj = best_of(lambda: simulate(plan), repeat, REPEAT_BELOW)
    if traj.plan.samples % grid.K:
        raise ValueError(f"{method} run not on the common grid ({traj.plan.samples} samples)")
    traj.wall_s = min(traj.wall_s, wall)
    return traj


def on_grid(traj: Trajectory, K: int) -> np.ndarray:
    """Recorded displacements at the K + 1 common times (rows), recorded grains (columns)."""
    return traj.u[:: traj.plan.samples // K]

