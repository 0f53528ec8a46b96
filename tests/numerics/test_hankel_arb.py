"""numerics/hankel_arb.py: rigorous Arb balls for H^(1)_nu and the normal mode [HJK eq. 7]."""

import flint
import mpmath as mp
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from numerics.hankel import psi_zeta
from numerics.hankel_arb import (
    hankel1_certified,
    hankel1_via_jy,
    hankel1_via_k,
    normal_mode_grid,
)


def to_mpc(z):
    return mp.mpc(z.real.mid().str(60, radius=False), z.imag.mid().str(60, radius=False))


def rel_diff(ball, value) -> float:
    with mp.workdps(60):
        ref = to_mpc(ball)
        return float(abs(mp.mpc(value) - ref) / abs(ref))


@given(nu=st.floats(min_value=1e-6, max_value=0.5),
       log_x=st.floats(min_value=-10, max_value=15))
def test_two_routes_overlap_and_meet_digits(nu, log_x):
    x = 10.0**log_x
    k = hankel1_certified(nu, x, 30)
    jy = hankel1_certified(nu, x, 30, route=hankel1_via_jy)
    assert k.digits >= 30 and jy.digits >= 30
    assert k.value.overlaps(jy.value)  # two algorithms, both rigorous: the balls must meet


@pytest.mark.parametrize("nu,x", [(0.4, 2.0), (0.5 - 2.5e-9, 1e-10), (1e-6, 1e-10),
                                  (1e-6, 30.0), (0.25, 1e15)])
def test_against_mpmath(nu, x):
    ball = hankel1_certified(nu, x, 35)
    with mp.workdps(45):
        ref = mp.hankel1(mp.mpf(nu), mp.mpf(x))
    assert rel_diff(ball.value, ref) < 1e-34  # both good to >= 35 digits


def test_p1_closed_form_contained():
    # H_{1/2}(x) = -i sqrt(2/(pi x)) e^{ix} (DLMF 10.16.1): the exact value lies in the ball
    old = flint.ctx.prec
    flint.ctx.prec = 120
    try:
        x = flint.arb(7)
        exact = flint.acb(0, -1) * (2 / (flint.arb.pi() * x)).sqrt() * flint.acb(0, x).exp()
        assert hankel1_via_k(0.5, 7).overlaps(exact)
        assert hankel1_via_jy(0.5, 7).overlaps(exact)
    finally:
        flint.ctx.prec = old


def test_grid_matches_mpmath_and_certifies():
    depths = [1e-10, 0.37, 1.0, 8.0, 123.0, 1e6, 1e12]
    balls = normal_mode_grid(depths, 1.3, 2.5, digits=30, t=0.7, c1=1.5, a=0.8)
    for h, b in zip(depths, balls, strict=True):
        assert b.digits >= 30
        ref = psi_zeta(h, 0.7, 1.3, 2.5, c1=1.5, a=0.8, dps=45)
        assert rel_diff(b.value, ref) < 1e-30  # certified to 30 digits; mpmath at 45


def test_grid_precision_restored_and_adapts():
    old = flint.ctx.prec
    balls = normal_mode_grid(np.linspace(5.0, 60.0, 12), 1.0, 1e6, digits=30)
    assert flint.ctx.prec == old
    assert max(b.prec for b in balls) > min(b.prec for b in balls)  # x ~ 10..50 needs more bits


def test_certified_digits_of_a_ball():
    from numerics.hankel_arb import certified_digits

    old = flint.ctx.prec
    flint.ctx.prec = 200
    try:
        z = flint.acb(flint.arb(1, flint.arb("1e-20")), 0)  # 1 +/- 1e-20
        assert 19.5 < certified_digits(z) < 20.5  # rel radius 1e-20
    finally:
        flint.ctx.prec = old
