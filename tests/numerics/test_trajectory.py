"""Runs of [HJK eq. 1]: exactness of the window, rest, linearity, hard cases, energy."""

import numpy as np
import pytest

from numerics.chain import ContactLaw, static_overlap
from numerics.integrators import INTEGRATORS
from numerics.planner import make_plan
from numerics.scene import Scene
from numerics.trajectory import simulate

COMPILED = [n for n, s in INTEGRATORS.items() if s.family != "dop853"]


@pytest.mark.parametrize("name", COMPILED)
def test_active_window_changes_no_bit(name):
    kw = dict(N=400, p=1.5, v_i=1.0, integrator=name, record=(1, 7, 50, 200, 400))
    a, b = simulate(Scene(**kw)), simulate(Scene(**kw, window=False))
    assert a.grain_updates < b.grain_updates  # the window did skip work
    for key in ("u", "v", "a", "energy", "snapshot_u", "snapshot_v"):
        assert np.array_equal(getattr(a, key), getattr(b, key)), key


@pytest.mark.parametrize("name", list(INTEGRATORS))
def test_zero_impulse_stays_exactly_at_rest(name):
    traj = simulate(Scene(N=50, v_i=0.0, integrator=name, t_end=0.5))
    for key in ("u", "v", "a", "energy", "snapshot_u", "snapshot_v"):
        assert not np.any(getattr(traj, key)), key


def test_runs_are_bit_reproducible():
    a, b = simulate(Scene(N=300, v_i=0.3)), simulate(Scene(N=300, v_i=0.3))
    assert np.array_equal(a.u, b.u) and np.array_equal(a.v, b.v)


@pytest.mark.parametrize("p", [1.0, 1.5, 1.7])
def test_response_is_linear_in_tiny_impulses(p):
    kw = dict(N=200, p=p, record=(1, 10, 50, 100, 200), t_end=3.0)
    base = simulate(Scene(v_i=1e-9, **kw))
    for v_i in (1e-8, 1e-7, 1e-6):
        traj = simulate(Scene(v_i=v_i, **kw))
        dev = np.max(np.abs(traj.u / v_i - base.u / 1e-9)) / np.max(np.abs(base.u / 1e-9))
        # 6 digits: the physical nonlinearity at v_i = 1e-6 is ~(p - 1) u/delta0_1 ~ 1e-5 at
        # the top grain, so the bound scales with v_i: 1e-7 per 1e-8 of impulse, 1e-7 floor
        assert dev < max(1e-7, 10.0 * v_i), (v_i, dev)


@pytest.mark.parametrize("p", [1.0, 1.01, 1.5, 6.0])
@pytest.mark.parametrize("v_i", [1e-9, 1e-3, 0.1, 1.0])
def test_hard_cases_run_finite_and_conserve_energy(p, v_i):
    traj = simulate(Scene(N=300, p=p, v_i=v_i, integrator="pefrl"))
    assert np.all(np.isfinite(traj.u)) and np.all(np.isfinite(traj.v))
    # PEFRL at its default dt conserves the energy to ~1e-5 even through contact opening
    assert traj.energy_drift_rel < 1e-3, traj.energy_drift_rel


@pytest.mark.parametrize(("p", "v_i"), [(1.5, 1.0), (1.0, 0.1)])
def test_contacts_open_and_close_again_near_the_top(p, v_i):
    scene = Scene(N=200, p=p, v_i=v_i, snapshots=tuple(np.linspace(0.01, 3.0, 300)))
    traj = simulate(scene)
    d0 = static_overlap(scene)
    u = traj.snapshot_u
    overlap = d0 + u - np.hstack([u[:, 1:], np.zeros((len(u), 1))])
    open_ = overlap[:, :20] < 0.0
    assert open_.any(), "some contact near the top opens"
    first = np.argmax(open_.any(axis=1))
    closed_later = ~open_[first + 1:].any(axis=1)
    assert closed_later.any(), "and the chain closes again"
    assert traj.energy_drift_rel < 1e-3


def test_paper_scene_dop853_agrees_with_verlet_on_a_short_chain():
    kw = dict(N=100, p=1.5, v_i=0.1, record=(1, 10, 50, 100), t_end=2.0)
    ref = simulate(Scene(integrator="dop853", **kw))
    fine = simulate(Scene(integrator="pefrl", **kw, dt=ref.plan.sample_dt / 4))
    rows = np.searchsorted(fine.t, ref.t[-1])
    err = abs(fine.u[rows, :] - ref.u[-1, :]).max() / abs(ref.u).max()
    assert err < 1e-8  # PEFRL at omega dt ~ 0.06 and DOP853 at rtol 1e-12 agree to 1e-9


def test_contact_law_kind_is_hertz_only_at_three_halves():
    assert ContactLaw.of(Scene(p=1.5, N=2)).kind == 1
    assert ContactLaw.of(Scene(p=1.7, N=2)).kind == 0


def _loglog_slope(x, y):
    return float(np.polyfit(np.log(x), np.log(y), 1)[0])


@pytest.mark.parametrize(("name", "order"), [("verlet", 1.8), ("pefrl", 2.0)])
def test_g_zero_energy_is_conserved_to_the_integrators_order(name, order):
    """Kinetic + eta delta^(p+1)/(p+1) at g = 0, before the pulse reaches the wall: the drift
    falls with dt at verlet's order 2 (bound 1.8: a fit over a pre-asymptotic ladder; measured
    2.4) and at >= 2 for pefrl, whose 4 drops to ~2.6 (measured) because eta max(delta, 0)^p
    is only C^1 where each contact starts touching."""
    kw = dict(N=300, p=1.5, v_i=0.1, g=0.0, integrator=name, record=(150,), t_end=8.0)
    w = make_plan(Scene(**kw)).omega_max
    knobs = np.array([0.4, 0.2, 0.1, 0.05])
    drift = np.array([simulate(Scene(**kw, dt=k / w)).energy_drift_rel for k in knobs])
    assert np.all(drift > 0) and drift[-1] < 1e-4
    assert _loglog_slope(knobs, drift) >= order, drift


def test_g_zero_window_changes_no_bit():
    kw = dict(N=200, g=0.0, record=(1, 50, 200))
    a, b = simulate(Scene(**kw)), simulate(Scene(**kw, window=False))
    assert a.grain_updates < b.grain_updates
    for key in ("u", "v", "energy", "snapshot_v"):
        assert np.array_equal(getattr(a, key), getattr(b, key)), key
