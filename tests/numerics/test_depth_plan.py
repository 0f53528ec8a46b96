"""numerics/depth_plan.py: the model and the step a depth study runs, checked against the
nonlinear chain and against half the step; a million grains fit this machine's budget."""

import dataclasses

import numpy as np
import pytest

from numerics import budget
from numerics.depth_plan import nonlinearity
from numerics.planner import make_plan
from numerics.purpose import DEPTH_STUDY
from numerics.scene import Scene
from numerics.trajectory import simulate
from verification.measure.observables import leading_peaks, measure


@pytest.mark.parametrize("p", [1.5, 4.0])
def test_the_linearized_force_where_chosen_meets_the_accuracy(p):
    scene = Scene(p=p, v_i=1e-5, N=4000, integrator="pefrl", accuracy=1e-3)
    lin = make_plan(scene, DEPTH_STUDY)
    full = make_plan(dataclasses.replace(scene, accuracy=None), DEPTH_STUDY)
    assert lin.model == "linearized" and full.model == "nonlinear"
    assert any("linearized force [HJK eq. 3]" in r for r in lin.reasons)
    a, b = leading_peaks(simulate(lin)), leading_peaks(simulate(full))
    worst = max(abs(x[k] - y[k]) / abs(y[k]) for x, y in zip(a, b, strict=True)
                for k in ("u_max", "v_max"))
    assert 0 < worst <= scene.accuracy  # it is a different model, and close enough


def test_a_strong_impulse_keeps_the_nonlinear_force():
    scene = Scene(p=1.5, v_i=1e-2, N=500, integrator="pefrl", accuracy=1e-3)
    plan = make_plan(scene, DEPTH_STUDY)
    assert plan.model == "nonlinear" and nonlinearity(scene, plan.law) > 1e-3 / 4
    assert any("nonlinearity" in r for r in plan.reasons)


def deepest_slopes(traj, N):
    """d ln X / d ln h of the leading peaks over the deepest decade, h in [N/20, N/2]."""
    obs = measure(traj, np.full(len(traj.grains), np.inf))
    out = {}
    for name in ("A_max", "v_max"):
        h, y = obs.series(name, "first")
        sel = (h >= N / 20) & (h <= N / 2)
        out[name] = float(np.polyfit(np.log(h[sel]), np.log(y[sel]), 1)[0])
    return out


def test_halving_the_step_does_not_move_the_deepest_local_slopes():
    N = 20000
    plan = make_plan(Scene(p=1.5, v_i=1e-3, N=N, integrator="pefrl"), DEPTH_STUDY)
    half = make_plan(dataclasses.replace(plan.scene, dt=plan.dt / 2), DEPTH_STUDY)
    a, b = deepest_slopes(simulate(plan), N), deepest_slopes(simulate(half), N)
    for name in a:
        # measured 7e-9 (A_max), 3e-10 (v_max); a decade's fit error is ~1e-3
        assert abs(a[name] - b[name]) < 1e-6, (name, a[name], b[name])


def test_a_million_grains_are_planned_within_this_machines_budget():
    scene = Scene(p=1.5, v_i=1e-3, N=10**6, integrator="pefrl")
    plan = make_plan(scene, DEPTH_STUDY)
    est = budget.check(scene, plan)
    assert plan.front.w0 > 0 and est.seconds < 600 and est.bytes < 2 * 2**30
    assert plan.record[0] == 10 and plan.record[-1] <= scene.N // 2 and len(plan.record) > 70


def test_a_depth_study_at_g_zero_is_refused_with_its_reason():
    with pytest.raises(ValueError, match="no precompression|at g = 0") as info:
        make_plan(Scene(N=1000, g=0.0, integrator="pefrl"), DEPTH_STUDY)
    assert "\n" not in str(info.value)
