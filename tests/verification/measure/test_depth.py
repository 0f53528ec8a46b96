"""The depth study (verification/measure/depth.py): running exponents and the extrapolation on
synthetic power laws with known corrections, p = 1 against the closed form, and the quoted
error against a chain four times longer."""

import math

import numpy as np
import pytest
import scipy.special as sc
from hypothesis import given
from hypothesis import strategies as st
from scipy.optimize import minimize_scalar

from numerics.linear import harmonic_closed_form
from numerics.scene import Scene
from theory.leading_pulse import correction_exponent
from verification.measure.depth import study
from verification.measure.fits import FitError
from verification.measure.scaling import (
    H_MIN,
    MIN_WINDOWS,
    TOP,
    asymptotic,
    correction_fit,
    running_exponents,
    windows,
)

N_SYN = 100_000
H = np.unique(np.round(np.geomspace(1, N_SYN, 81))).astype(float)  # 16 per decade, as recorded


@pytest.mark.parametrize("N", [200, 2000, 8000, 10**6])
def test_windows_are_decades_from_h_min_to_half_the_chain(N):
    ws = windows(N)
    assert len(ws) >= MIN_WINDOWS
    assert ws[0][0] == pytest.approx(H_MIN) and ws[-1][1] == pytest.approx(TOP * N)
    assert all(hi == pytest.approx(10 * lo) for lo, hi in ws)


@pytest.mark.parametrize("N", [199, 0, 2.5])
def test_too_short_a_chain_is_refused(N):
    with pytest.raises(ValueError, match="N must be"):
        windows(N)


@given(k=st.floats(-0.5, 0.5), w=st.floats(0.2, 1.0), b=st.floats(-2.0, 2.0))
def test_exact_correction_model_is_recovered(k, w, b):
    # ln X = a + k ln h + b h^-w lies in the fitted family: only round-off remains
    y = np.exp(0.3 + k * np.log(H) + b * H ** -w)
    fit = asymptotic((H, y), (), w, TOP * N_SYN)
    assert abs(fit.exponent - k) < 1e-9  # double-precision least squares on ~60 points


def test_running_exponent_follows_the_effective_exponent():
    # X = h^k (1 + c h^-w): d ln X / d ln h = k - c w h^-w / (1 + c h^-w)
    k, c, w = -0.1, 0.8, 0.5
    y = H**k * (1 + c * H**-w)
    local = running_exponents("X", windows(N_SYN), (H, y))
    assert len(local) >= MIN_WINDOWS
    for r in local:
        lo, hi = (k - c * w * x**-w / (1 + c * x**-w) for x in (r.h_lo, r.h_hi))
        assert min(lo, hi) <= r.exponent <= max(lo, hi)  # a window averages its range
    slopes = [r.exponent for r in local]
    assert all(b > a for a, b in zip(slopes, slopes[1:], strict=False))  # heads up to k


def test_extrapolation_covers_a_correction_outside_the_model():
    # 1 + c h^-w is not exp(b h^-w): the quoted error must still cover the true k
    k, c, w = -0.1, 0.8, 0.5
    y = H**k * (1 + c * H**-w) * (1 + 0.3 * H**-1.0)
    fit = asymptotic((H, y), (), w, TOP * N_SYN)
    assert abs(fit.exponent - k) <= fit.err
    assert fit.err < 0.02  # and says something: the spread of the variants is small


def test_noise_enters_the_local_error():
    rng = np.random.default_rng(1999)
    k = 0.25
    y = H**k * np.exp(rng.normal(0, 1e-3, len(H)))
    for r in running_exponents("X", windows(N_SYN), (H, y)):
        assert abs(r.exponent - k) < 4 * r.stat_err
        assert 0 < r.stat_err < 0.01


def test_logarithmic_correction_at_p_three():
    assert correction_exponent(3) == 0
    k, c = -1 / 6, 0.2
    y = H**k * np.log(H) ** c  # X_eff = k + c / ln h
    fit = asymptotic((H, y), (), 0.0, TOP * N_SYN)
    assert fit.method.startswith("logarithmic")
    assert abs(fit.exponent - k) < 1e-9


def test_too_few_points_is_a_fit_error():
    with pytest.raises(FitError):
        correction_fit(H[:5], H[:5], 0.5)


# ---- p = 1: the closed form v_n(t) = v_i (2n - 1) J_{2n-1}(tau)/(omega0 t) (numerics/linear.py)

def closed_form_v_max(n: int) -> float:
    """Leading maximum of (2n-1) J_{2n-1}(tau)/tau * 2 (v_i = omega0 = 1): near tau = 2n-1."""
    order = 2 * n - 1
    res = minimize_scalar(lambda tau: -2 * order * sc.jv(order, tau) / tau,
                          bounds=(order, order + 4 * order ** (1 / 3) + 2), method="bounded",
                          options={"xatol": 1e-10})
    return -res.fun


def test_closed_form_formula_is_numerics_linear():
    scene = Scene(p=1.0, N=400, v_i=1.0)
    w0 = math.sqrt(scene.eta / scene.m)
    for n in (5, 40):
        t = np.linspace(0.9, 1.2, 50) * (2 * n - 1) / (2 * w0)
        _, v = harmonic_closed_form(scene, [n], t, images=False)
        ours = (2 * n - 1) * sc.jv(2 * n - 1, 2 * w0 * t) / (w0 * t)
        assert np.max(np.abs(v[:, 0] - ours)) < 1e-12  # same Bessel values, round-off apart


def test_p_one_extrapolates_to_the_exact_minus_one_third():
    N = 200_000
    h = np.unique(np.round(np.geomspace(1, TOP * N, 70))).astype(int)
    y = np.array([closed_form_v_max(int(n)) for n in h])
    w = float(correction_exponent(1))
    local = running_exponents("v_max", windows(N), (h.astype(float), y))
    fit = asymptotic((h.astype(float), y), (), w, TOP * N)
    assert abs(fit.exponent + 1 / 3) <= fit.err, (fit.exponent, fit.err)
    assert fit.err < 0.01  # five decades pin it
    # the running exponent approaches -1/3 from above, monotonically
    slopes = [r.exponent for r in local]
    assert all(b < a for a, b in zip(slopes, slopes[1:], strict=False))
    assert abs(slopes[-1] + 1 / 3) < abs(slopes[0] + 1 / 3)


# ---- the chain four times longer: the quoted error covers the move

def _asymptotic(p, N):
    return study(p, 1e-3, N)["asymptotic"]


def _four_times_longer(p):
    short, long = _asymptotic(p, 2000), _asymptotic(p, 8000)
    for name, fit in short.items():
        move = abs(long[name]["exponent"] - fit["exponent"])
        assert move <= fit["err"], (p, name, fit["exponent"], long[name]["exponent"], fit["err"])


def test_quoted_error_covers_a_four_times_longer_chain_p_three_halves():
    _four_times_longer(1.5)


@pytest.mark.slow
@pytest.mark.parametrize("p", [1.0, 2.0, 3.0, 6.0])
def test_quoted_error_covers_a_four_times_longer_chain(p):
    _four_times_longer(p)
