"""numerics/deep_study.py: the grid, running exponents and the free-w correction fit, tested on
synthetic series with a known X_inf and two correction terms before it is trusted on the chain."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from numerics.deep_study import (
    FIT_RANGE,
    analyse,
    check_h_max,
    correction_fit,
    deep_series,
    depth_grid,
    running_exponents,
)


def synthetic(x_inf, c1, w1, c2, w2, noise=0.0, seed=0):
    """Running exponents of X = h^x_inf exp(-(c1/w1) h^-w1 - (c2/w2) h^-w2) on the grid."""
    h = depth_grid(1e12).astype(float)
    lnx = x_inf * np.log(h) - c1 / w1 * h**-w1 - c2 / w2 * h**-w2
    rng = np.random.default_rng(seed)
    x = np.exp(lnx) * (1 + noise * rng.standard_normal(h.size))
    return running_exponents(h, x)


def test_grid_has_ten_points_per_decade():
    h = depth_grid(1e12)
    assert h[0] == 10 and h[-1] == 10**12
    per = np.histogram(np.log10(h), bins=np.arange(1, 13))[0]
    assert np.all(per >= 10)  # >= 10 per decade (integer depths: rounding at the top)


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


@pytest.mark.parametrize("bad, match", [(100.0, "below"), (1e17, "beyond"),
                                        (math.inf, "finite"), ("1e12", "finite")])
def test_h_max_refused(bad, match):
    with pytest.raises(ValueError, match=match):
        check_h_max(bad)


def test_deep_series_small_study():
    s = deep_series(1.5, 1e4, per_decade=4)
    assert s.h[0] == 10 and s.h[-1] == 10**4
    assert np.all(np.diff(s.A_max) < 0) and np.all(np.diff(s.v_max) < 0)
    assert np.all(np.diff(s.T_max) > 0)
    for name in ("A_max", "v_max"):
        assert np.all(s.err[name] < 1e-8)  # the peaks' budget
    doc = s.to_dict()
    assert set(doc["peaks"]) == {"A_max", "v_max", "T_max", "N_lead"}
    assert np.all(np.diff(s.N_lead) >= 0) and s.lobe_h[0] >= 10


def test_analyse_document():
    s = deep_series(2.0, 1e4, per_decade=10)
    doc = analyse(s, h_range=(100, 1e4))
    assert set(doc) == {"A_max", "v_max", "T_max", "N_lead"}
    fit = doc["v_max"]["asymptotic"]
    assert fit["err"] > 0 and fit["shifts"]["propagator"] > 0
    assert all(r["err"] > 0 for r in doc["A_max"]["local"])
    short = analyse(deep_series(2.0, 1e3, per_decade=3))  # no point in 1e6..1e12: a reason
    assert "reason" in short["A_max"]["asymptotic"]


def test_matching_study_reports_small_shifts():
    from numerics.deep_study import matching_shift

    out = matching_shift(1.5, h0s=(25_000, 100_000), depths=(10**11,))
    # third-order outgoing wave: h0 x 1/4 moves the peaks at 1e11 by ~6e-8 (measured), the
    # running exponent by ~3e-8; first order would move them by ~1e-3 (the warning)
    assert out[25_000]["A_max"] < 3e-7 and out[25_000]["k_A"] < 3e-7
    first = matching_shift(1.5, h0s=(25_000, 100_000), depths=(10**11,), order=1)
    assert first[25_000]["A_max"] > 1e-4  # the test can fail: the first order visibly drifts
