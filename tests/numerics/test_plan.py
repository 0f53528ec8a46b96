"""numerics/planner.py: each purpose fills in what the scene leaves open, the scene's own
choices win, and a plan built once runs as it says (numerics/purpose.py)."""

import dataclasses

import numpy as np
import pytest

from numerics.integrators import INTEGRATORS
from numerics.plan import default_record, front_time
from numerics.planner import make_plan
from numerics.purpose import DEPTH_FIT, RUN, WorkPrecisionPoint
from numerics.scene import Scene
from numerics.trajectory import simulate


def test_a_depth_fit_records_down_to_its_deepest_grain_with_geometric_snapshots():
    scene = Scene(p=2.0, v_i=1e-2, N=600, integrator="pefrl")
    plan = make_plan(scene, DEPTH_FIT)
    assert plan.purpose == "depth fit"
    assert plan.record == tuple(n for n in default_record(600) if n <= DEPTH_FIT.deepest * 600)
    t = np.array(plan.snapshots)
    assert len(t) == DEPTH_FIT.snapshots
    assert np.isclose(t[0], front_time(scene, max(2.0, 600 * DEPTH_FIT.shallowest_fraction)),
                      rtol=1e-12)
    # geometric: equal log steps, to the roundoff of logs of ~1e1..1e3 (1e-9 relative)
    assert np.allclose(np.diff(np.log(t)), np.log(t[1] / t[0]), rtol=1e-9, atol=0)
    want = INTEGRATORS["pefrl"].steps["depth fit"] / plan.omega_max
    assert plan.dt == want  # bit for bit: the registry's step, nothing patched


def test_the_scenes_own_choices_win_over_the_purpose():
    scene = Scene(p=1.5, N=300, integrator="pefrl", record=(5, 50), snapshots=(1.0,), dt=1e-3)
    plan = make_plan(scene, DEPTH_FIT)
    assert plan.record == (5, 50) and plan.snapshots == (1.0,) and plan.dt == 1e-3


def test_a_depth_fit_plan_runs_as_the_same_scene_spelled_out():
    scene = Scene(p=1.5, N=200, v_i=0.05, integrator="pefrl")
    plan = make_plan(scene, DEPTH_FIT)
    spelled = dataclasses.replace(scene, record=plan.record, snapshots=plan.snapshots,
                                  dt=plan.dt)
    a, b = simulate(plan), simulate(make_plan(spelled, RUN))
    assert np.array_equal(a.u, b.u) and np.array_equal(a.snapshot_v, b.snapshot_v)


@pytest.mark.parametrize("knob", [1.3, 0.6, 0.11])
def test_a_work_precision_point_lands_on_the_common_grid(knob):
    K = 7
    scene = Scene(p=4.0, v_i=1e-3, N=50, integrator="verlet", t_end=3.0)
    plan = make_plan(scene, WorkPrecisionPoint(knob, K))
    assert plan.samples % K == 0
    assert plan.dt <= knob / plan.omega_max * (1 + 1e-12)  # shrunk, never enlarged
    assert plan.t_end == pytest.approx(3.0, rel=1e-12)  # fp: t_end = steps * (t_end/steps)


def test_dop853_tolerance_is_the_plans_choice_not_a_global():
    scene = Scene(N=30, integrator="dop853", t_end=1.0)
    assert make_plan(scene).rtol == INTEGRATORS["dop853"].rtol
    assert make_plan(scene, WorkPrecisionPoint(1e-7, 4)).rtol == 1e-7
    assert make_plan(scene).rtol == INTEGRATORS["dop853"].rtol  # nothing left behind
    with pytest.raises(ValueError, match="t_end"):
        make_plan(dataclasses.replace(scene, t_end=None), WorkPrecisionPoint(1e-7, 4))


def test_a_plan_carries_its_scene_and_law_and_reports_its_choices():
    scene = Scene(N=100)
    plan = make_plan(scene)
    assert plan.scene is scene and plan.law.load.shape == (100,)
    d = plan.to_dict()
    assert "scene" not in d and "law" not in d and d["purpose"] == "run"
    assert np.array_equal(simulate(plan).u, simulate(scene).u)


def test_g_zero_plans_absolute_overlaps_and_says_why():
    """The horizontal chain: the absolute-overlap model, omega_max from the impulse's own
    compression 2 sqrt(p eta delta_top^(p-1)/m), eta delta_top^(p+1)/(p+1) = m v_i^2/2."""
    scene = Scene(N=200, g=0.0, v_i=0.1)
    plan = make_plan(scene)
    assert plan.law.kind == 2 and "absolute-overlap" in plan.reasons[0]
    d_top = ((scene.p + 1) * scene.m * scene.v_i**2 / (2 * scene.eta)) ** (1 / (scene.p + 1))
    w = 2 * (scene.p * scene.eta * d_top ** (scene.p - 1) / scene.m) ** 0.5
    assert abs(plan.omega_max / w - 1) < 1e-12  # bisection to 80 halvings: roundoff
    assert plan.t_end > front_time(scene, 200) and plan.window


def test_g_zero_refuses_an_accuracy_measured_on_the_vertical_chain():
    with pytest.raises(ValueError, match="g = 0"):
        make_plan(Scene(N=50, g=0.0, accuracy=1e-6, integrator="auto"))
