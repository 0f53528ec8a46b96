"""numerics/front_window.py: the window that follows the front changes no leading-peak
observable, and is refused where it is not valid."""

import dataclasses
import math

import numpy as np
import pytest

from numerics.planner import make_plan
from numerics.purpose import DEPTH_STUDY
from numerics.scene import Scene
from numerics.trajectory import simulate
from verification.measure.observables import READINGS, measure

SCENE = Scene(p=1.5, v_i=1e-3, N=6000, integrator="pefrl")


def observables(plan):
    traj = simulate(plan)
    return traj, measure(traj, np.full(len(traj.grains), np.inf))  # no echo: t < t_front(N)


def with_front(plan, **change):
    return dataclasses.replace(plan, front=dataclasses.replace(plan.front, **change))


@pytest.fixture(scope="module")
def runs():
    plan = make_plan(SCENE, DEPTH_STUDY)
    f = plan.front
    return {"W": observables(plan),
            "2W": observables(with_front(plan, w0=2 * f.w0, w_min=2 * f.w_min)),
            "full": observables(with_front(plan, w0=0.0))}


@pytest.mark.parametrize("other", ["2W", "full"])
def test_the_trailing_cut_changes_no_leading_peak_observable(runs, other):
    (ta, a), (_, b) = runs["W"], runs[other]
    assert ta.grain_updates < 0.5 * runs["full"][0].grain_updates  # the cut does cut
    for name, readings in READINGS.items():
        for reading in readings:
            (ha, ya), (hb, yb) = a.series(name, reading), b.series(name, reading)
            assert len(ya) >= 20 and np.array_equal(ha, hb), (name, reading)
            rel = np.max(np.abs(ya - yb) / np.abs(yb))
            assert rel < 1e-10, (name, reading, rel)  # the bound


def test_a_window_over_the_whole_chain_is_bit_identical_to_the_full_kernel():
    """The following kernel, no trailing cut and the exact-rest front (tolerance 0), gives
    the plain kernel's samples bit for bit."""
    plan = make_plan(dataclasses.replace(SCENE, N=1500), DEPTH_STUDY)
    plan = with_front(plan, w0=0.0, tol_u=0.0, tol_v=0.0)
    follow = simulate(plan)
    deeper = plan.record + (plan.scene.N,)  # a deeper last grain: the plain run lasts longer
    plain = simulate(dataclasses.replace(plan.scene, dt=plan.dt, record=deeper, snapshots=()))
    assert plain.plan.sample_every == 1 and plain.plan.steps >= plan.steps
    for j in range(len(plan.record)):
        n = int(np.count_nonzero(np.isfinite(follow.u[:, j])))
        steps = plan.recording.start[j] + plan.recording.every[j] * np.arange(n)
        assert np.array_equal(follow.u[:n, j], plain.u[steps, j])
        assert np.array_equal(follow.v[:n, j], plain.v[steps, j])
        assert np.array_equal(follow.a[:n, j], plain.a[steps, j])


@pytest.mark.parametrize("change, why", [
    (dict(p=0.8), "p = 0.8 < 1"),
    (dict(v_i=-1e-3), "v_i <= 0"),
    (dict(snapshots=(1.0,)), "snapshots of the whole chain"),
    (dict(t_end=1e4), "reaches the wall"),
])
def test_the_trailing_cut_is_refused_where_it_is_not_valid(change, why):
    plan = make_plan(dataclasses.replace(SCENE, N=2000, **change), DEPTH_STUDY)
    assert plan.front.w0 == 0.0 and math.isinf(plan.front.width(100.0))
    assert any(why in r for r in plan.reasons), plan.reasons


def test_the_plan_says_what_it_chose_and_why():
    plan = make_plan(SCENE, DEPTH_STUDY)
    text = " ".join(plan.reasons)
    assert plan.front.w0 > 0 and "frozen" in text and "pulse width" in text
    assert plan.front.width(6000) >= 12 * 3.4 * 6000 ** (1 / 3) - 1e-9
