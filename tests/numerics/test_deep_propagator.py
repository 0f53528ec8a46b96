"""numerics/propagator.py, numerics/lattice_wkb.py, numerics/pulse_peaks.py: the deep
propagator against the exact solutions of the linearized chain [HJK eq. 3] (the p = 1 Bessel
solution, the modal solution), its outgoing wave against the exact recursion, and its refusals."""

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from numerics.bessel_uniform import besselj_uniform
from numerics.lattice_wkb import GradientTerms, asin_excess, log_ratio
from numerics.linear import LinearChain, harmonic_closed_form
from numerics.propagator import Propagator, TransformFailure
from numerics.pulse_peaks import leading_peaks
from numerics.scene import Scene
from theory.lattice_wkb import XS, A, power_law_orders

V_I = 1e-3


@pytest.fixture(scope="module")
def harmonic():
    return Propagator.of(1.0, v_i=V_I, h0=4000)


def window(pulse, count=12):
    """s from the precursor (1e-5 of the peak) to just past the first u maximum."""
    return np.linspace(-6.0, 4.5, count) / pulse.omega_h


@pytest.mark.parametrize("h", [10, 30, 100, 1000, 3000])
def test_p1_against_the_bessel_solution(harmonic, h):
    pulse = harmonic.pulse(h)
    s = window(pulse)
    t = harmonic.front_time(h) + s
    u_ref, v_ref = harmonic_closed_form(Scene(p=1.0, v_i=V_I, N=4 * h + 100), [h], t,
                                        images=False)
    for k, ref in ((0, u_ref[:, 0]), (1, v_ref[:, 0])):
        err = np.max(np.abs(pulse.series(s, k) - ref)) / np.max(np.abs(ref))
        assert err < 1e-8, (h, k, err)  # the bound (seen: <= 2e-12)


@pytest.mark.parametrize("h", [10**5, 10**7, 10**9])
def test_p1_deep_against_the_uniform_expansion(h):
    prop = Propagator.of(1.0, v_i=V_I, h0=2000)  # uniform chain: no matching error at all
    pulse = prop.pulse(h)
    w0 = math.sqrt(prop.scene.eta / prop.scene.m)
    s = np.linspace(-3.0, 4.5, 6) / pulse.omega_h
    v = pulse.series(s, 1)
    nu = 2 * h - 1
    ref = []
    for si in s:
        # t = (h - 1)/w0 + s; tau = 2 w0 t = nu - 1 + 2 w0 s, v = v_i nu J_nu(tau)/(w0 t)
        with mp.workdps(40):
            tau = mp.mpf(nu - 1) + 2 * w0 * mp.mpf(si)
            ref.append(float(V_I * nu * besselj_uniform(nu, tau) / (tau / 2)))
    ref = np.array(ref)
    err = np.max(np.abs(v - ref)) / np.max(np.abs(ref))
    assert err < 1e-8, (h, err)  # the bound (seen: ~1e-12)


def test_uniform_expansion_against_scipy():
    import scipy.special as sc

    for nu in (10001.0, 100001.0):
        for d in (-2.0, 0.5, 3.0):
            x = nu + d * nu ** (1 / 3)
            # DLMF 10.20.4 with A_0, B_0: relative O(nu^-2) = 4.4e-3 nu^-2 (A_1), measured
            assert abs(besselj_uniform(nu, x) / sc.jv(nu, x) - 1) < 1e-2 * nu**-2 + 1e-12


@pytest.mark.parametrize("p", [1.5, 2.0, 4.0])
def test_against_the_modal_solution(p):
    scene = Scene(p=p, v_i=V_I, N=2400)
    modes = LinearChain.of(scene)
    prop = Propagator.of(p, v_i=V_I)
    for h in (10, 100, 1000):
        pulse = prop.pulse(h)
        s = window(pulse)
        u_ref, v_ref = modes.response([h], prop.front_time(h) + s)
        for k, ref in ((0, u_ref[:, 0]), (1, v_ref[:, 0])):
            err = np.max(np.abs(pulse.series(s, k) - ref)) / np.max(np.abs(ref))
            assert err < 1e-9, (p, h, k, err)  # modal: ~N eps; seen <= 1e-11


def test_gradient_series_against_the_closed_form_in_mpmath():
    terms = GradientTerms.of(1 / 3, 3)
    fns = [sp.lambdify((XS, A), g, "mpmath") for g in power_law_orders()]
    for x in (1e-6 + 1e-7j, 1e-3 + 5e-4j, 0.05 + 0.02j, 0.2 + 0.1j):
        with mp.workdps(60):
            for j in range(3):
                ref = complex(fns[j](mp.mpc(x), mp.mpf(1) / 3))
                got = terms.g(j + 1, np.array([x]))[0]
                # g_3 is sampled from its unsimplified closed form (3e-14 on the circle):
                # 1e-11 of a term whose sum below h0 is < 1e-5 is 1e-16 absolute
                tol = 1e-14 if j < 2 else 1e-11
                assert abs(got / ref - 1) < tol, (x, j, got, ref)  # seen 1e-16 / 2.5e-12


def test_stored_orders_are_the_derivation():
    from theory.lattice_wkb_orders import ORDERS

    # regenerate with `python -m theory.lattice_wkb` when theory/lattice_wkb.py changes
    assert tuple(sp.srepr(g) for g in power_law_orders()) == ORDERS


def test_asin_excess_is_cancellation_free():
    x = np.array([1e-8 + 1e-9j, 1e-3j + 1e-3, 0.29 + 0.01j, 0.5 + 0.2j])
    with mp.workdps(50):
        ref = [complex(mp.asin(mp.mpc(v)) - mp.mpc(v)) for v in x]
    assert np.max(np.abs(asin_excess(x) / ref - 1)) < 1e-14  # series vs 50 digits


@pytest.mark.parametrize("n", [300, 3000])
def test_outgoing_wave_solves_the_recursion(n):
    """The third-order ratio at n against the exact recursion run back from 40 n."""
    prop = Propagator.of(1.5, v_i=1.0, h0=40 * n)
    omega = np.array([0.5, 2.0, 8.0]) * prop.scale(n) + 1j * prop.scale(n)
    r = np.exp(log_ratio(prop.lattice, prop.terms, 40.0 * n, omega))
    k, m = prop.k, prop.scene.m
    for j in range(40 * n, n, -1):  # r_{j-1} from r_j
        r = k[j - 2] / (k[j - 2] + k[j - 1] - m * omega**2 - k[j - 1] * r)
    wkb = np.exp(log_ratio(prop.lattice, prop.terms, float(n), omega))
    # neglected L4 ~ n^-4 q^-3: at n = 300, q ~ 0.05: 3e-7; the start's error decays upwards
    bound = 2e-6 if n == 300 else 1e-9
    assert np.max(np.abs(r / wkb - 1)) < bound


def test_matching_depth_moves_the_deep_exponents_little():
    """h0 x 1/2 changes A_max, v_max at h = 1e11..1e12 by < 1e-8 relative (the budget)."""
    hs = (10**11, 10**12)
    a, b = Propagator.of(1.5, h0=50_000), Propagator.of(1.5, h0=100_000)
    for h in hs:
        pa, pb = leading_peaks(a.pulse(h)), leading_peaks(b.pulse(h))
        assert abs(pa.A_max / pb.A_max - 1) < 3e-8  # measured 1.0e-8 (p = 1.5)
        assert abs(pa.v_max / pb.v_max - 1) < 3e-8  # measured 7e-9


def test_peaks_error_estimate_is_honest(harmonic):
    """The half rule's estimate bounds the true error against the Bessel solution."""
    pk = leading_peaks(harmonic.pulse(300))
    t = harmonic.front_time(300) + pk.s_v_max
    _, v_ref = harmonic_closed_form(Scene(p=1.0, v_i=V_I, N=2000), [300], [t], images=False)
    assert abs(pk.v_max - v_ref[0, 0]) <= max(pk.err_v, 1e-15 * abs(pk.v_max)) * 10


def test_transform_failure_is_raised_not_returned():
    prop = Propagator.of(1.5, v_i=1.0)
    pulse = prop.pulse(1000)
    with pytest.raises(TransformFailure, match="beyond the budget"):
        leading_peaks(pulse, budget=1e-30)


@pytest.mark.parametrize("kw, match", [
    (dict(p=0.9), "p must be >= 1"),
    (dict(p=1.5, v_i=0.0), "v_i must be > 0"),
    (dict(p=1.5, v_i=-1e-3), "v_i must be > 0"),
    (dict(p=1.5, g=0.0), "g = 0 has no grading"),
    (dict(p=float("nan")), "finite"),
])
def test_bad_input_refused(kw, match):
    with pytest.raises(ValueError, match=match):
        Propagator.of(**kw)
