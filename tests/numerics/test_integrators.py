"""Every registered integrator against the exact solution of the harmonic chain.

p = 1 makes [HJK eq. 1] linear (uniform springs eta) while no contact opens, so the
normal modes give u(t) exactly; the order of each scheme is fitted from the error
slope against dt and asserted (Devito/Dedalus style: a new scheme needs no new test).
"""

import numpy as np
import pytest
from scipy.linalg import eigh_tridiagonal

from numerics.chain import ContactLaw, contact_stiffness
from numerics.integrators import INTEGRATORS
from numerics.planner import make_plan
from numerics.reference import gear_steps, splitting_steps
from numerics.scene import Scene
from numerics.trajectory import _gear_start, simulate

N, T, V_I = 20, 1.0, 1e-6


def harmonic_exact(scene: Scene, t: float) -> np.ndarray:
    """u(t) = Q diag(sin(w t)/w) Q^T v(0) for K = tridiag(-mu, mu_{n-1} + mu_n, -mu)."""
    mu = contact_stiffness(scene)
    w2, q = eigh_tridiagonal((mu + np.concatenate(([0.0], mu[:-1]))) / scene.m, -mu[:-1] / scene.m)
    v0 = np.zeros(scene.N)
    v0[0] = scene.v_i
    w = np.sqrt(w2)
    return q @ ((q.T @ v0) * np.sin(w * t) / w)


def error_at(name: str, dt: float) -> float:
    scene = Scene(p=1.0, N=N, v_i=V_I, t_end=T, integrator=name, dt=dt, snapshots=(T,),
                  record=(1,))
    traj = simulate(scene)
    exact = harmonic_exact(scene, traj.snapshot_t[-1])
    return float(np.max(np.abs(traj.snapshot_u[-1] - exact)) / np.max(np.abs(exact)))


@pytest.mark.parametrize("name", list(INTEGRATORS))
def test_order_from_the_error_slope_on_the_harmonic_chain(name):
    scheme = INTEGRATORS[name]
    w_max = make_plan(Scene(p=1.0, N=N, v_i=V_I)).omega_max
    dts, errs = [], []
    for k in range(6):
        dt = 2.0 * scheme.dt_factor / w_max / 2**k
        err = error_at(name, dt)
        if err < 1e-11:  # 40x above the ~3e-13 roundoff floor of the exact modal sum
            break
        dts.append(dt)
        errs.append(err)
    assert len(errs) >= 2, (name, errs)
    slope = np.polyfit(np.log(dts), np.log(errs), 1)[0]
    # +-0.35: the fitted slope of a clean power law wanders ~0.1 at the coarsest steps
    assert abs(slope - scheme.order) < 0.35, (name, slope, errs)


@pytest.mark.parametrize("name", [n for n, s in INTEGRATORS.items() if s.family != "dop853"])
def test_compiled_stepper_matches_the_numpy_reference(name):
    scheme = INTEGRATORS[name]
    scene = Scene(p=1.5, N=40, v_i=0.5, t_end=0.2, integrator=name, window=False,
                  snapshots=(0.2,), record=(1,))
    plan = make_plan(scene)
    law = ContactLaw.of(scene)
    traj = simulate(scene)
    u0, v0 = np.zeros(41), np.zeros(41)
    v0[0] = scene.v_i
    if scheme.family == "gear":
        r1, r2, r3 = _gear_start(plan, law, u0, v0)
        u, v = gear_steps(u0[:-1], r1[:-1], r2[:-1], r3[:-1], plan.dt, plan.steps, scheme, law)
    else:
        u, v = splitting_steps(u0[:-1], v0[:-1], plan.dt, plan.steps, scheme, law)
    scale = np.max(np.abs(u))
    # identical operation order; numpy may fuse differently: allow 1e-13 after ~1e3 steps
    assert np.max(np.abs(traj.snapshot_u[-1] - u)) < 1e-13 * scale
    assert np.max(np.abs(traj.snapshot_v[-1] - v)) < 1e-13 * np.max(np.abs(v))


@pytest.mark.parametrize("name", list(INTEGRATORS))
def test_the_registry_holds_every_step_of_the_scheme(name):
    """One table: the registered step, the purposes' steps, the study ladders."""
    scheme = INTEGRATORS[name]
    assert scheme.steps["run"] == scheme.dt_factor > 0
    assert all(v > 0 for v in scheme.steps.values())
    for which in ("full", "quick", "hard"):
        ladder = scheme.ladder(which)
        assert ladder and list(ladder) == sorted(ladder, reverse=True)  # coarse to fine
    assert (scheme.knob == "rtol") == (scheme.family == "dop853") == (scheme.rtol is not None)
