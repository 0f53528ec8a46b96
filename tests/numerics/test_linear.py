"""numerics/linear.py: the linearized chain [HJK eq. 3] by modes, the p = 1 closed form, and
the nonlinear simulator [HJK eq. 1] converging to them as v_i -> 0."""

import math

import mpmath as mp
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from numerics.chain import contact_stiffness
from numerics.linear import LinearChain, harmonic_closed_form, impulse_response, wall_echo_time
from numerics.plan import front_time
from numerics.scene import Scene
from numerics.trajectory import simulate


def scaled_max_err(a, b, scale) -> float:
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))) / scale)


@pytest.fixture(scope="module")
def harmonic():
    s = Scene(p=1.0, N=60, v_i=1e-3)
    return s, LinearChain.of(s)


def test_modes_against_closed_form_all_times(harmonic):
    # six transits of the chain: every wall and top reflection is in both
    s, lc = harmonic
    w0 = math.sqrt(s.eta / s.m)
    grains, t = [1, 2, 17, 59, 60], np.linspace(0, 6 * s.N / w0, 500)
    u, v = lc.response(grains, t)
    uc, vc = harmonic_closed_form(s, grains, t)
    assert scaled_max_err(u, uc, s.v_i / w0) < 1e-12  # measured 2e-13: N-term sums, eps each
    assert scaled_max_err(v, vc, s.v_i) < 1e-12  # measured 3e-14


def test_semi_infinite_before_the_echo(harmonic):
    s, lc = harmonic
    w0 = math.sqrt(s.eta / s.m)
    for n in (1, 5, 20):
        t = np.linspace(0, wall_echo_time(s, n), 120)
        u, v = lc.response([n], t)
        us, vs = harmonic_closed_form(s, [n], t, images=False)
        assert scaled_max_err(u, us, s.v_i / w0) < 1e-12  # echo below 1e-25 by construction
        assert scaled_max_err(v, vs, s.v_i) < 1e-12


@pytest.mark.parametrize("n,t", [(1, 0.01), (3, 0.05), (20, 0.3)])
def test_closed_form_against_mpmath(n, t):
    # v_n = v_i (2n-1) J_{2n-1}(2 w0 t)/(w0 t), u_n = v_i/w0 [J_{2n-1} + 2 sum_j J_{2n-1+2j}]
    s = Scene(p=1.0, N=200, v_i=0.1)
    u, v = harmonic_closed_form(s, [n], [t], images=False)
    with mp.workdps(30):
        w0 = mp.sqrt(mp.mpf(s.eta) / s.m)
        tau = 2 * w0 * t
        v_ref = s.v_i * (2 * n - 1) * mp.besselj(2 * n - 1, tau) / (w0 * t)
        u_ref = s.v_i / w0 * (mp.besselj(2 * n - 1, tau) + 2 * mp.nsum(
            lambda j: mp.besselj(2 * n - 1 + 2 * j, tau), [1, mp.inf]))
    assert abs(v[0, 0] - float(v_ref)) < 1e-14 * s.v_i  # double Bessel sums
    assert abs(u[0, 0] - float(u_ref)) < 1e-14 * s.v_i / float(w0)


def test_closed_form_initial_state_and_velocity(harmonic):
    s, _ = harmonic
    u, v = harmonic_closed_form(s, list(range(1, 61)), [0.0])
    assert np.all(u == 0) and v[0, 0] == s.v_i and np.all(v[0, 1:] == 0)  # J_k(0) = delta_k0
    # du/dt = v, by a 4th-order central difference (truncation ~ (w0 h)^4 ~ 1e-12)
    w0 = math.sqrt(s.eta / s.m)
    h, t0 = 1e-3 / w0, 0.4
    ts = t0 + h * np.array([-2, -1, 1, 2])
    uu, _ = harmonic_closed_form(s, [1, 30], ts)
    du = (uu[0] - 8 * uu[1] + 8 * uu[2] - uu[3]) / (12 * h)
    _, v0 = harmonic_closed_form(s, [1, 30], [t0])
    assert np.max(np.abs(du - v0[0])) < 1e-9 * s.v_i  # difference quotient roundoff eps/(w0 h)


@given(p=st.floats(min_value=0.5, max_value=8.0), t=st.floats(min_value=0.0, max_value=50.0))
def test_modal_energy_conserved(p, t):
    # m sum v^2/2 + sum mu_n e_n^2/2 = m v_i^2/2 [HJK eq. 3]; e_n = u_n - u_{n+1}, u_{N+1} = 0
    s = Scene(p=p, N=40, v_i=0.1)
    u, v = impulse_response(s, list(range(1, 41)), [t])
    e = u[0] - np.append(u[0, 1:], 0.0)
    energy = 0.5 * s.m * np.sum(v[0] ** 2) + 0.5 * np.sum(contact_stiffness(s) * e**2)
    assert abs(energy / (0.5 * s.m * s.v_i**2) - 1) < 1e-12  # orthogonality of 40 modes


def test_modal_initial_state():
    s = Scene(p=1.5, N=300, v_i=0.1)
    u, v = impulse_response(s, [1, 2, 300], [0.0])
    assert np.max(np.abs(u)) == 0.0
    assert abs(v[0, 0] - s.v_i) < 1e-14 and np.max(np.abs(v[0, 1:])) < 1e-14  # phi orthonormal


def test_bad_input():
    s = Scene(p=1.5, N=10)
    with pytest.raises(ValueError):
        impulse_response(s, [0], [1.0])
    with pytest.raises(ValueError):
        impulse_response(s, [11], [1.0])
    with pytest.raises(ValueError):
        impulse_response(s, [1], [-1.0])
    with pytest.raises(ValueError):
        harmonic_closed_form(s, [1], [1.0])


def run(p, v_i, integrator="dop853", N=100, dt=None):
    s = Scene(p=p, N=N, v_i=v_i, record=(1, 10, 50, 100), integrator=integrator, dt=dt,
              t_end=1.5 * front_time(Scene(p=p, N=N), N))
    return s, simulate(s)


def closed_form_error(integrator, dt=None):
    s, tr = run(1.0, 1e-4, integrator, dt=dt)
    w0 = math.sqrt(s.eta / s.m)
    uc, vc = harmonic_closed_form(s, tr.grains, tr.t)
    return max(scaled_max_err(tr.u, uc, s.v_i / w0), scaled_max_err(tr.v, vc, s.v_i))


def test_simulator_matches_closed_form_at_p1():
    # p = 1 is exactly linear while no contact opens (strains ~ v_i/w0 << delta0_1 = 9e-5)
    assert closed_form_error("dop853") < 1e-10  # rtol 1e-12 over ~100 periods


def test_simulator_converges_to_closed_form_at_p1():
    # PEFRL (4th order) at two steps: the error against the closed form falls 16-fold
    e1, e2 = closed_form_error("pefrl", 2e-3), closed_form_error("pefrl", 1e-3)
    assert abs(math.log2(e1 / e2) - 4) < 0.3  # omega_max dt = 0.42 and 0.21: asymptotic
    assert e2 < 1e-5  # and small in absolute terms


@pytest.mark.parametrize("p", [1.5, 2.0, 3.0])
def test_simulator_converges_to_linear_like_v_i(p):
    # the nonlinear chain's relative departure from [HJK eq. 3] is O(v_i): fit the slope
    vis = np.array([1e-2, 3e-3, 1e-3, 3e-4, 1e-4])
    errs = []
    lc = None
    for vi in vis:
        s, tr = run(p, float(vi))
        lc = lc or LinearChain.of(Scene(p=p, N=s.N, v_i=1.0))
        u, v = lc.response(tr.grains, tr.t)
        errs.append(np.max(np.abs(tr.u / vi - u)) / np.max(np.abs(u)))
    slope = np.polyfit(np.log(vis), np.log(errs), 1)[0]
    assert abs(slope - 1) < 0.03  # measured 0.989 (p = 1.5) .. 0.996 (p = 3)
    assert errs[-1] > 1e3 * 1e-10  # the integrator's error (rtol 1e-12) is far below
