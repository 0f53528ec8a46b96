"""The frontier (numerics/frontier.py, verification/precision/frontier.py) and the plan's
--accuracy: interpolation inside the measured ladder only, the cheapest method wins, explicit
choices win, and the choice keeps its promise on a fresh run."""

import dataclasses
import math

import pytest

from numerics.frontier import choose, load, step_for
from numerics.planner import make_plan
from numerics.scene import Scene
from verification.precision.accuracy_check import check_accuracy
from verification.precision.frontier import accuracy_at, defaults, table
from verification.precision.integrator_study import SCENES


def synthetic(methods: dict) -> dict:
    """{name: (C, order, wall per unit 1/knob)}: err = C knob^order, wall = w / knob."""
    return {"date": "test", "methods": {
        name: {"knob": "dt_omega", "points": [
            dict(knob=k, err_traj=c * k ** q, wall_s=w / k) for k in (0.8, 0.4, 0.2, 0.1)]}
        for name, (c, q, w) in methods.items()}}


def test_step_meets_the_target_by_loglog_interpolation():
    tab = synthetic({"a": (1e-3, 4, 1.0)})
    knob, err, _ = step_for(tab["methods"]["a"]["points"], 1e-6)
    # err = 1e-3 knob^4 is a straight line in log-log: the interpolant is exact to roundoff
    assert math.isclose(1e-3 * knob**4, 1e-6, rel_tol=1e-12) and err == 1e-6


def test_no_extrapolation_beyond_the_ladder():
    tab = synthetic({"a": (1e-3, 4, 1.0)})
    assert step_for(tab["methods"]["a"]["points"], 1e-3 * 0.1**4 / 2) is None
    knob, _, _ = step_for(tab["methods"]["a"]["points"], 1.0)  # coarsest meets: no larger
    assert knob == 0.8
    with pytest.raises(ValueError, match="beyond the measured frontier"):
        choose(1e-12, table=tab)


def test_the_cheapest_method_is_chosen_and_an_explicit_one_wins():
    tab = synthetic({"cheap": (1e-3, 4, 1.0), "dear": (1e-3, 4, 3.0)})
    assert choose(1e-5, table=tab).method == "cheap"
    assert choose(1e-5, "dear", tab).method == "dear"
    assert "accuracy 1e-05 asked: cheap" in choose(1e-5, table=tab).reason


def test_table_keeps_the_worst_scene_and_drops_unstable_steps():
    rows = [dict(scene=s, method="m", knob="dt_omega", points=[
        dict(knob=0.5, dt_omega=0.5, wall_s=1.0, force_evals=10, err_traj=e),
        dict(knob=1.0, failed="unstable") if s == "hard" else
        dict(knob=1.0, dt_omega=1.0, wall_s=0.5, force_evals=5, err_traj=1e-3)])
        for s, e in (("paper", 1e-6), ("hard", 1e-4))]
    tab = table(rows, "test")
    assert tab["methods"]["m"]["points"] == [dict(knob=0.5, err_traj=1e-4, worst_scene="hard",
                                                  dt_omega=0.5, wall_s=1.0, force_evals=10)]
    assert math.isnan(accuracy_at(tab["methods"]["m"]["points"], 0.3))


@pytest.mark.parametrize("bad", [0.0, 1.0, -1e-3, math.nan, math.inf, "1e-3", True])
def test_accuracy_is_validated(bad):
    with pytest.raises(ValueError):
        Scene(N=20, accuracy=bad)


def test_auto_needs_an_accuracy():
    with pytest.raises(ValueError, match="auto"):
        Scene(N=20, integrator="auto")


def test_the_plan_says_what_it_chose_and_explicit_choices_win():
    frontier = load()
    acc = 1e-5
    plan = make_plan(Scene(N=200, accuracy=acc, integrator="auto"))
    choice = choose(acc)
    assert plan.integrator == choice.method
    assert any("accuracy 1e-05 asked" in r for r in plan.reasons)
    assert frontier["date"] in plan.reasons[0]
    named = make_plan(Scene(N=200, accuracy=acc, integrator="forest_ruth"))
    assert named.integrator == "forest_ruth" and "forest_ruth" in named.reasons[0]
    with pytest.raises(ValueError, match="beyond the measured frontier of verlet"):
        make_plan(Scene(N=200, accuracy=acc, integrator="verlet"))
    given = make_plan(Scene(N=200, accuracy=acc, integrator="pefrl", dt=1e-3))
    assert given.dt == 1e-3 and not any("accuracy" in r for r in given.reasons)
    assert make_plan(Scene(N=200, accuracy=None)).reasons == make_plan(Scene(N=200)).reasons


def test_defaults_report_every_accuracy_and_registered_step():
    d = defaults(load())
    assert set(d["registered_steps"]) >= {"verlet", "pefrl", "gear"}
    assert all("method" in c for c in d["by_accuracy"].values())


@pytest.mark.parametrize("accuracy", [1e-4, 1e-6])
def test_the_choice_meets_the_accuracy_on_a_fresh_run(accuracy):
    # the paper's scene at N = 200 (not in the table: a fresh scene); the frontier aims at
    # accuracy/2 on its worst studied scene, so the fresh run must stay within accuracy
    paper = dataclasses.replace(SCENES[0], N=200)
    got = check_accuracy(paper, accuracy)
    assert got["run_dt_omega"] >= 0.9 * got["chosen"] or got["method"] == "dop853", got
    assert got["err_traj"] <= accuracy, got
