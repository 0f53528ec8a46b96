"""The contact law and energy of [HJK eq. 1] in equilibrium coordinates, and the
compiled kernels against the numpy reference."""

import mpmath
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from numerics import chain, kernels
from numerics.chain import ContactLaw
from numerics.scene import Scene

P_VALUES = [1.0, 1.01, 1.5, 1.7, 2.0, 3.0, 6.0, 9.7]


def exact_f(r: float, p: float) -> float:
    """max(1+r, 0)^p - 1 in 40-digit arithmetic (the independent reference)."""
    with mpmath.workdps(40):
        x = 1 + mpmath.mpf(r)
        return float((x if x > 0 else 0) ** mpmath.mpf(p) - 1)


@pytest.mark.parametrize("p", P_VALUES)
def test_relative_force_is_exact_to_roundoff_from_1e_minus_12_to_beyond_opening(p):
    law = ContactLaw.of(Scene(p=p, N=2))
    r = np.concatenate([-np.logspace(-12, 0.5, 60), [0.0], np.logspace(-12, 1, 60)])
    got = chain.relative_force(r, law)
    ref = np.array([exact_f(x, p) for x in r])
    rel = np.abs(got - ref) / np.maximum(np.abs(ref), 1e-300)
    # f's condition number in r is p r/(1 + r) <= p (r itself is rounded), so 4 p ulp is
    # the best any double evaluation can promise; cancellation would cost far more
    assert rel.max() < 4 * max(1.0, p) * 2.2e-16, (r[np.argmax(rel)], rel.max())
    compiled = np.array([kernels.relative_force(x, law.kind, law.p, law.coef, law.radius)
                         for x in r])
    # the far branch may differ from numpy's libm by the same 4 p ulp
    assert np.all(np.abs(compiled - got) <= 4 * max(1.0, p) * 2.2e-16 * np.abs(got))


@pytest.mark.parametrize("p", [1.0, 1.5, 1.7, 6.0])
def test_equilibrium_is_exactly_at_rest(p):
    law = ContactLaw.of(Scene(p=p, N=50))
    u = np.zeros(50)
    assert np.array_equal(chain.accelerations(u, law), np.zeros(50))
    assert chain.energy(u, np.zeros(50), law) == 0.0


@pytest.mark.parametrize("p", P_VALUES)
def test_static_overlap_carries_the_weight_above(p):
    s = Scene(p=p, N=100)
    d0 = chain.static_overlap(s)
    n = np.arange(1, 101)
    # [HJK eq. 19]: eta delta_n^p = n m g, to roundoff of one pow
    assert np.max(np.abs(s.eta * d0**p / (n * s.m * s.g) - 1)) < 1e-14


@given(st.integers(0, 2**32 - 1), st.sampled_from(P_VALUES), st.sampled_from([1e-9, 1e-3, 0.3]))
def test_compiled_accelerations_and_energy_match_numpy(seed, p, scale):
    n = 64
    law = ContactLaw.of(Scene(p=p, N=n))
    rng = np.random.default_rng(seed)
    u = np.append(rng.normal(size=n) * scale * law.delta0, 0.0)
    v = np.append(rng.normal(size=n), 0.0)
    a, q = np.zeros(n + 1), np.zeros(n + 1)
    kernels.accelerations(u, n, a, q, law.kind, law.p, law.load, law.inv_delta0, law.coef,
                          law.radius)
    q_ref = law.load * chain.relative_force(chain.strains(u[:n]) * law.inv_delta0, law)
    # series: identical operations; far branch: numba's and numpy's libm expm1/log1p may
    # differ in the last bit, times the condition number p: 4 p ulp per contact force
    tol = 4 * max(1.0, p) * 2.2e-16
    assert np.all(np.abs(q[1:] - q_ref) <= tol * np.abs(q_ref))
    ref = chain.accelerations(u[:n], law)
    q_pad = np.abs(np.concatenate(([0.0], q_ref)))
    assert np.all(np.abs(a[:n] - ref) <= 2 * tol * (q_pad[:-1] + q_pad[1:]))
    e = kernels.energy(u, v, 1.0, n, law.m, law.kind, law.p, law.load, law.delta0,
                       law.inv_delta0, law.pcoef, law.radius)
    e_ref = chain.energy(u[:n], v[:n], law)
    assert abs(e - e_ref) <= 1e-13 * abs(e_ref)  # two summation orders of n = 64 terms


@pytest.mark.parametrize("p", [1.01, 1.5, 3.0])
def test_potential_is_the_integral_of_the_force(p):
    law = ContactLaw.of(Scene(p=p, N=2))
    for r in (-1.5, -0.7, -1e-3, 2e-3, 0.4, 3.0):
        with mpmath.workdps(30):
            nodes = [0, -1, r] if r < -1 else [0, r]
            ref = float(mpmath.quad(lambda s: exact_f(float(s), p), nodes))
        got = float(chain.relative_potential(np.array(r), law))
        assert abs(got - ref) <= 1e-12 * abs(ref)  # quadrature of a kinked integrand: 12 digits


@given(st.integers(0, 2**32 - 1), st.sampled_from([1.0, 1.5, 2.0, 3.7]))
def test_absolute_overlaps_at_g_zero_compiled_against_numpy(seed, p):
    """g = 0: q_n = (eta/m) max(e_n, 0)^p on the absolute overlap, open contacts exert
    nothing, and the compiled kernels give numpy's forces and energy."""
    n = 64
    scene = Scene(p=p, N=n, g=0.0)
    law = ContactLaw.of(scene)
    assert law.kind == chain.ABSOLUTE
    rng = np.random.default_rng(seed)
    u = np.append(rng.normal(size=n) * 1e-3, 0.0)
    v = np.append(rng.normal(size=n), 0.0)
    e = chain.strains(u[:n])
    q_ref = scene.eta / scene.m * np.where(e > 0, np.abs(e) ** p, 0.0)
    assert np.array_equal(law.load * chain.relative_force(e, law), q_ref)
    a, q = np.zeros(n + 1), np.zeros(n + 1)
    kernels.accelerations(u, n, a, q, law.kind, law.p, law.load, law.inv_delta0, law.coef,
                          law.radius)
    tol = 4 * p * 2.2e-16  # one pow (or x sqrt x) per force: a few ulp times the condition p
    assert np.all(np.abs(q[1:] - q_ref) <= tol * q_ref)
    e_k = kernels.energy(u, v, 1.0, n, law.m, law.kind, law.p, law.load, law.delta0,
                         law.inv_delta0, law.pcoef, law.radius)
    e_ref = 0.5 * scene.m * np.dot(v, v) + scene.eta * np.sum(
        np.where(e > 0, np.abs(e) ** (p + 1), 0.0)) / (p + 1)
    assert abs(e_k - e_ref) <= 1e-13 * e_ref  # two summation orders of 64 terms
    assert abs(chain.energy(u[:n], v[:n], law) - e_ref) <= 1e-13 * e_ref


def test_absolute_potential_is_the_integral_of_the_force():
    law = ContactLaw.of(Scene(p=1.5, N=2, g=0.0))
    for r in (-0.3, 0.0, 1e-6, 2e-3, 0.4):
        with mpmath.workdps(30):
            ref = float(mpmath.quad(lambda s: max(s, 0) ** mpmath.mpf(1.5), [0, r]))
        got = float(chain.relative_potential(np.array(r), law))
        assert abs(got - ref) <= 1e-14 * max(abs(ref), 1e-300)  # smooth integrand on [0, r]


def test_g_zero_has_no_static_stiffness():
    with pytest.raises(ValueError, match="g = 0"):
        chain.contact_stiffness(Scene(N=4, g=0.0))
