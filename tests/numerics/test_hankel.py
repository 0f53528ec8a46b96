"""numerics/hankel.py: the normal modes of [HJK eq. 5] [HJK eq. 6] [HJK eq. 7] [HJK eq. 8]
in mpmath."""

import math

import mpmath as mp
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from numerics.hankel import (
    ModeIndices,
    asymptotic_relative_error,
    hankel1_asymptotic,
    psi_zeta,
    residual_eq5,
    residual_eq6,
    u_zeta,
)

# H^(1)_{2/5}(2); source: Arb (python-flint 0.9, acb.bessel_k via DLMF 10.27.8, 200 bits),
# radius < 1e-26, equal to mpmath 1.3 hankel1 at 40 dps.
with mp.workdps(30):
    H1_04_2 = mp.mpc("0.4741922813342932096188558", "0.3010522036046757507858163")


def agree_digits(a, b) -> float:
    """Normwise agreement of two mpmath numbers in decimal digits (inf if equal)."""
    with mp.workdps(80):
        d = abs(a - b)
        return math.inf if d == 0 else float(-mp.log10(d / abs(b)))


def test_indices_as_printed():
    # text after [HJK eq. 7]: xi = 1/(2p), gamma = 1/2 + xi, nu = xi/gamma = 1/(1+p)
    with mp.workdps(40):
        ind = ModeIndices.of(mp.mpf(3) / 2)
        assert ind.xi == mp.mpf(1) / 3
        assert abs(ind.nu - mp.mpf(2) / 5) < mp.mpf(10) ** -39  # rounding of one division
        assert abs(ind.gamma - mp.mpf(5) / 6) < mp.mpf(10) ** -39


@given(st.floats(min_value=0.01, max_value=1e6))
def test_nu_is_one_over_one_plus_p(p):
    with mp.workdps(30):
        ind = ModeIndices.of(p)
        assert abs(ind.nu - 1 / (1 + mp.mpf(p))) < mp.mpf(10) ** -28  # 30 dps, 2 roundings


@pytest.mark.parametrize("bad", [0, -1.0, math.inf, math.nan])
def test_indices_reject_bad_p(bad):
    with pytest.raises(ValueError):
        ModeIndices.of(bad)


def test_reference_value():
    # at p with nu = 2/5 (p = 3/2), zeta = gamma theta: theta h^gamma = 2 at h = 1, zeta = 5/3
    with mp.workdps(30):
        u = u_zeta(1, mp.mpf(5) / 3, 1.5, dps=30)
    assert agree_digits(u, H1_04_2) > 24  # reference has 25 digits


def test_p1_closed_form():
    # p = 1: nu = 1/2, H_{1/2}(x) = -i sqrt(2/(pi x)) e^{ix} (DLMF 10.16.1), so
    # u(h) = -i sqrt(2/(pi zeta)) e^{i zeta h}
    for h in ("1e-9", "0.3", "7", "1e6"):
        with mp.workdps(40):
            exact = -1j * mp.sqrt(2 / (mp.pi * 2)) * mp.expj(2 * mp.mpf(h))
        assert agree_digits(u_zeta(h, 2, 1, dps=40), exact) > 38  # 40 dps, ~2 lost in rounding


@pytest.mark.parametrize("h", ["1e-6", "0.5", "3", "1e4", "1e15"])
@pytest.mark.parametrize("p", [1.5, 4.0])
def test_torture_two_precisions(h, p):
    a = u_zeta(h, 0.7, p, dps=30, derivative=2)
    b = u_zeta(h, 0.7, p, dps=60, derivative=2)
    assert agree_digits(a, b) > 29  # the 30-digit value must be right to its last digit or so


@pytest.mark.parametrize("k", [1, 2])
@pytest.mark.parametrize("h", ["0.01", "2.5", "300"])
def test_derivatives_against_numerical_differentiation(k, h):
    with mp.workdps(70):  # step 1e-20: central-difference truncation ~ 1e-40 relative
        num = mp.diff(lambda x: u_zeta(x, 1.1, 2.5, dps=90), mp.mpf(h), k, h=mp.mpf("1e-20"))
    assert agree_digits(u_zeta(h, 1.1, 2.5, dps=40, derivative=k), num) > 30  # mp.diff error


@given(p=st.floats(min_value=1.0, max_value=10.0), log_h=st.floats(min_value=-8, max_value=10),
       zeta=st.floats(min_value=0.1, max_value=10.0))
def test_residual_eq6_vanishes(p, log_h, zeta):
    # [HJK eq. 7] solves [HJK eq. 6]: the residual is at the working precision's rounding
    r = residual_eq6(mp.mpf(10) ** log_h, zeta, p, dps=30)
    assert r < mp.mpf(10) ** -27  # 30 dps, a few roundings in the three terms


def test_residual_detects_a_wrong_order():
    # negative control: h^xi H_{nu + 0.01}(theta h^gamma) is not a solution
    with mp.workdps(30):
        p, h, zeta = mp.mpf(2), mp.mpf(3), mp.mpf(1)
        ind = ModeIndices.of(p)

        def u(x):
            return x**ind.xi * mp.hankel1(ind.nu + mp.mpf("0.01"), zeta / ind.gamma * x**ind.gamma)

        s = 1 - 1 / p
        step = mp.mpf("1e-8")  # truncation ~ 1e-16, far below the residual looked for
        terms = (mp.diff(u, h, 2, h=step), s / h * mp.diff(u, h, 1, h=step),
                 zeta**2 * h**-s * u(h))
        r = abs(sum(terms)) / sum(abs(t) for t in terms)
    assert r > 1e-4  # an O(0.01) error in nu leaves an O(1e-3) residual
    assert residual_eq6(h, zeta, p, dps=30) < 1e-27  # while the true order leaves rounding


@pytest.mark.parametrize("p", [1.0, 1.5, 7.0])
def test_residual_eq5_vanishes(p):
    r = residual_eq5("12.5", "0.8", "1.3", p, c1=2.0, a=0.5, dps=30)
    assert r < 1e-27  # rounding only


@pytest.mark.parametrize("t", ["0.3", "1e12"])
def test_psi_torture_two_precisions(t):
    # the phase omega t and x = theta h^gamma get guard digits: no loss at large t or h
    assert agree_digits(psi_zeta("1e9", t, 1, 2.0, dps=30), psi_zeta("1e9", t, 1, 2.0, dps=60)) > 29


def test_psi_time_factor():
    # psi_t = -i omega psi with omega = c1 a^(1/(2p)-1/2) zeta (before [HJK eq. 6])
    with mp.workdps(30):
        p, c1, a, zeta = mp.mpf(3), mp.mpf(2), mp.mpf("0.25"), mp.mpf("1.5")
        omega = c1 * a ** (1 / (2 * p) - mp.mpf(1) / 2) * zeta
        psi = psi_zeta(2, "0.4", zeta, p, c1, a)
        assert agree_digits(psi_zeta(2, "0.4", zeta, p, c1, a, dt=1), -1j * omega * psi) > 28


def test_precision_restored():
    before = mp.mp.dps
    u_zeta("0.3", 1, 2.0, dps=55, derivative=2)
    residual_eq6("0.3", 1, 2.0, dps=45)
    hankel1_asymptotic(0.3, 100, 3, dps=50)
    assert mp.mp.dps == before


@pytest.mark.parametrize("bad", [0, "-1"])
def test_rejects_nonpositive_depth(bad):
    with pytest.raises(ValueError):
        u_zeta(bad, 1, 1.5)


def fitted_order(xs, errs) -> float:
    """Slope of log(err) against log(1/x): the error's order in 1/x."""
    return float(np.polyfit(np.log(1 / np.asarray(xs)), np.log(np.asarray(errs, float)), 1)[0])


@pytest.mark.parametrize("terms", [1, 2, 3])
@pytest.mark.parametrize("p", [1.5, 3.0])
def test_asymptotic_error_order(terms, p):
    # [HJK eq. 8] is the first term of DLMF 10.17.5: its error is O((theta h^gamma)^-1);
    # each next term lowers the order by one.  Here zeta = gamma so that x = h^gamma.
    gamma = (1 + 1 / p) / 2
    xs = np.logspace(2, 6, 5)
    errs = [asymptotic_relative_error(x ** (1 / gamma), gamma, p, terms) for x in xs]
    assert abs(fitted_order(xs, errs) - terms) < 0.02  # clean power law over 4 decades
    # and the error is the size of the first neglected term, |a_terms(nu)| / x^terms
    with mp.workdps(30):
        nu = 1 / (1 + mp.mpf(p))
        c = mp.fprod((4 * nu**2 - (2 * j - 1) ** 2) / (8 * j) for j in range(1, terms + 1))
    assert abs(errs[-1] * xs[-1] ** terms / abs(c) - 1) < 1e-3  # next-order correction ~1e-6


def test_asymptotic_exact_at_p1():
    # nu = 1/2: the expansion terminates, [HJK eq. 8] is exact
    assert asymptotic_relative_error("0.01", 1, 1.0, 1) < 1e-38  # 40 dps rounding


@pytest.mark.parametrize("p", [1.5, 6.0])
def test_top_limit(p):
    # h -> 0: h^xi (theta h^gamma)^-nu = theta^-nu, so u -> -(i/pi) Gamma(nu) (2/theta)^nu
    # (DLMF 10.7.7); the deviation is O(x^(2 nu)) = O(h^(2 nu gamma)) = O(h^(1/p)) (DLMF 10.8.1)
    hs = [mp.mpf(10) ** -k for k in (20, 30, 40, 50)]
    with mp.workdps(60):
        nu = 1 / (1 + mp.mpf(p))
        theta = 1 / ((1 + 1 / mp.mpf(p)) / 2)
        limit = -1j / mp.pi * mp.gamma(nu) * (2 / theta) ** nu
        devs = [abs(u_zeta(h, 1, p, dps=60) - limit) / abs(limit) for h in hs]
        slope = float(np.polyfit([float(mp.log(h)) for h in hs],
                                 [float(mp.log(d)) for d in devs], 1)[0])
    assert abs(slope - 1 / p) < 1e-3  # a clean power over 30 decades of h
