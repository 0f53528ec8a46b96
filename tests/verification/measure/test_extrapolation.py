"""verification/measure/extrapolation.py: running exponents and the free correction fit, tested
on synthetic series with a known X_inf and two correction terms before they are trusted on the
chain."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from numerics.deep_study import depth_grid
from verification.measure.extrapolation import (
    FIT_RANGE,
    correction_fit,
    running_exponents,
    two_power_fit,
)


def synthetic(x_inf, c1, w1, c2, w2, noise=0.0, seed=0):
    """Running exponents of X = h^x_inf exp(-(c1/w1) h^-w1 - (c2/w2) h^-w2) on the grid."""
    h = depth_grid(1e12).astype(float)
    lnx = x_inf * np.log(h) - c1 / w1 * h**-w1 - c2 / w2 * h**-w2
    rng = np.random.default_rng(seed)
    x = np.exp(lnx) * (1 + noise * rng.standard_normal(h.size))
    return running_exponents(h, x)


def test_running_exponent_of_a_pure_power_law():
    h = depth_grid(1e12).astype(float)
    _, k, _ = running_exponents(h, 3.0 * h**-0.1)
    assert np.max(np.abs(k + 0.1)) < 1e-12  # exact up to roundoff in ln


@pytest.mark.parametrize("x_inf, c1, w1, c2, w2", [
    (-0.1, 0.05, 0.5, -0.3, 1.0),  # p = 1.5-like: w = 1/2
    (-4 / 15, 0.02, 0.36, 0.4, 0.72),  # the measured w of the chain, a second term at 2 w
    (-0.15, -0.08, 0.25, 0.2, 0.6),  # opposite signs, slow
])
def test_free_w_fit_recovers_a_known_limit(x_inf, c1, w1, c2, w2):
    h, k, _ = synthetic(x_inf, c1, w1, c2, w2)
    fit = correction_fit(h, k)
    assert abs(fit.x_inf - x_inf) <= fit.err  # the error covers the truth
    assert fit.err < 1e-4  # and is useful at the target (+-2e-4)
    assert abs(fit.w - w1) < 0.1 * w1  # the leading correction exponent is measured
    assert fit.respects_trend is not False


@given(st.floats(-0.3, -0.05), st.floats(0.01, 0.1), st.floats(0.2, 0.7),
       st.floats(-0.3, 0.3))
def test_free_w_fit_property(x_inf, c1, w1, c2):
    h, k, _ = synthetic(x_inf, c1, w1, c2, 2 * w1, noise=1e-9)
    fit = correction_fit(h, k)
    assert abs(fit.x_inf - x_inf) <= max(fit.err, 1e-7)


def test_the_estimate_respects_the_monotone_trend():
    """The issue's counter-example: a monotone falling series whose limit lies below its
    deepest point; the fit must not land above it."""
    h, k, _ = synthetic(-0.1, 0.02, 0.3, 0.0, 0.6)
    fit = correction_fit(h, k)
    assert fit.respects_trend is True
    assert fit.x_inf <= k[h <= FIT_RANGE[1]][-1] + fit.err


def test_logarithmic_correction_is_reported_at_p3():
    h = depth_grid(1e12).astype(float)
    k = -0.2 + 0.3 / np.log(h)
    hh, kk = h[1:-1], k[1:-1]
    fit = correction_fit(hh, kk, logarithmic=True)
    assert abs(fit.log_fit + 0.2) < 1e-10
    assert "logarithmic" in fit.shifts


def two_power_series(x_inf, c1, w1, c2, w2, h_max=1e12):
    """k = X_inf + C1 h^-w1 + C2 h^-w2 on the deep study's grid up to h_max."""
    h = depth_grid(h_max).astype(float)
    return h, x_inf + c1 * h**-w1 + c2 * h**-w2


def test_two_power_fit_recovers_both_exponents():
    h, k = two_power_series(-0.14, 0.03, 0.13, -0.2, 0.36)
    sel = h >= 1e4
    x, ws = two_power_fit(h[sel], k[sel])
    assert abs(x + 0.14) < 1e-7
    assert abs(ws[0] - 0.13) < 0.005 and abs(ws[1] - 0.36) < 0.02


def test_error_covers_a_turn_beyond_the_deepest_point():
    """T_max at p = 17/8 (module doc): two corrections of opposite sign, their sum turning at
    h ~ 1.3e12, just past the study.  Parameters: the two-power fit to the deep propagator's
    running T_max exponents over h = 1e6 .. 1e15.  A single free power misses the limit by
    about five of its own errors; the two-power variant's shift must cover it."""
    x_true = 0.0686493
    h, k = two_power_series(x_true, -0.00301, 0.0955, 0.0639, 0.2383, h_max=1e15)
    assert h[np.argmin(k)] > 1e12  # the turn lies beyond the fitted range
    keep = h <= 1e12
    fit = correction_fit(h[keep], k[keep])
    assert abs(fit.x_inf - x_true) <= fit.err
    without = np.sqrt(fit.err**2 - fit.shifts["two_powers"] ** 2)
    assert abs(fit.x_inf - x_true) > 3 * without  # the single power alone would mislead
