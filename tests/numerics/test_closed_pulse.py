"""numerics/closed_pulse.py: the closed form's numbers at p = 1 (Airy), D_h, p >= 3."""

import math

import mpmath as mp
import numpy as np
import pytest

from numerics.closed_pulse import ClosedPulse
from numerics.propagator import Propagator

AI_MAX = 0.53565665601569996  # Ai(a'_1), DLMF Table 9.9.1 (17 digits)


@pytest.fixture(scope="module")
def p1():
    return ClosedPulse.of(1.0)


def test_p1_is_the_airy_limit(p1):
    """v = 2 v_i h^(-1/3) Ai(x) and u = (v_i/c) int_x^oo Ai: the Bessel solution's Airy limit
    (J_nu(nu + z nu^(1/3)) ~ (2/nu)^(1/3) Ai(-2^(1/3) z), DLMF 10.19.8)."""
    c1 = math.sqrt(p1.eta / p1.m)
    assert p1.X_A == 0 and abs(p1.X_v + 1 / 3) < 1e-15
    assert abs(p1.C_v / (2 * AI_MAX) - 1) < 1e-14
    step = float(mp.quad(mp.airyai, [p1.x_u, 0, mp.inf])) / c1
    assert abs(p1.C_A / step - 1) < 1e-12


def test_dispersion_is_the_propagators_sum():
    for p in (1.25, 2.0, 4.0):
        cp, prop = ClosedPulse.of(p), Propagator.of(p, h0=5000)
        for h in (2, 37, 4000):
            assert abs(cp.dispersion(h) / prop.dispersion(h) - 1) < 1e-12  # both exact sums


def test_shape_ratio_is_the_peaks(p1):
    pk = p1.peaks(1e9)
    ratio = pk["A_max"] / (pk["v_max"] * (pk["s_u_max"] - pk["s_v_max"]))
    assert abs(ratio / p1.shape_ratio - 1) < 1e-13


def test_power_law_is_the_finite_depth_form_deep_down():
    cp = ClosedPulse.of(1.5)
    for h in (1e8, 1e12):
        law, finite = cp.power_law(h), cp.peaks(h)
        # the two differ by the first grains' constant zeta(s) in D_h: relative O(h^-g)
        tol = 3 * abs(float(mp.zeta(1 - cp.g))) * cp.g * h ** -cp.g
        assert abs(law["A_max"] / finite["A_max"] - 1) < tol
        assert abs(law["A_max"] / finite["A_max"] - 1) > tol / 100  # and do differ


def test_beyond_p3_no_prefactor():
    cp = ClosedPulse.of(4.0)
    assert not cp.applies and cp.C_A is None and cp.C_v is None
    assert cp.X_A == cp.X_v == pytest.approx(-(1 - 1 / 4) / 4, abs=1e-15)
    eps = [cp.epsilon(h) for h in (1e6, 1e12)]
    assert eps[1] > 1 and np.isclose(eps[0], eps[1], rtol=0.2)  # does not fall with h
    # towards the derivation's limit (24/zeta(9/8))^(2/3): D_h's remainder ~ h^-1/8, 2% at 1e12
    assert eps[1] == pytest.approx(float((24 / mp.zeta(9 / 8)) ** (2 / 3)), rel=0.05)
    with pytest.raises(ValueError):
        cp.power_law(1e8)


@pytest.mark.parametrize("p", [0.5, float("nan"), True])
def test_bad_p(p):
    with pytest.raises(ValueError):
        ClosedPulse.of(p)


def test_p1_front_offset_is_half_a_grain(p1):
    """p = 1: tau(h) - tau_h = -zeta(0)/c = 1/(2c) (the continuum front leaves from h = 0, the
    lattice's from grain 1 half a grain later)."""
    sc = p1.scales(1e6)
    assert abs(sc["offset"] * math.sqrt(p1.eta / p1.m) - 0.5) < 1e-15


def test_quintic_correction_at_p1_is_the_airy_identity(p1):
    """At x_v = a'_1, A_5/A_0 = -Ai^(5)/Ai = -4 x_v (Ai'' = x Ai, Ai'(a'_1) = 0), and with
    E_h = (3/640) (h - 1)/c^5, 3 D_h = (h - 1)/(8 c^3): E_h (3 D_h)^(-5/3) = (3/20)
    (h - 1)^(-2/3)."""
    h = 1e9
    expected = -(3 / 20) * (h - 1) ** (-2 / 3) * (-4 * p1.x_v)
    assert p1.quintic(h)["v_max"] == pytest.approx(expected, rel=1e-12)
