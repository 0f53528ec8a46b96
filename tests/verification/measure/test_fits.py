"""Power-law fits: exact recovery, the regression error, refusal of too few points."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from verification.measure.fits import FitError, fit_power_law


@given(st.floats(-2, 2), st.floats(1e-3, 1e3))
def test_exact_power_law_is_recovered(k, c):
    h = np.geomspace(1, 1000, 30)
    fit = fit_power_law(h, c * h**k, 1, 1000)
    assert abs(fit.exponent - k) < 1e-12 and fit.stat_err < 1e-12  # exact data: roundoff
    assert abs(fit.prefactor / c - 1) < 1e-10


def test_stat_err_matches_the_scatter():
    rng = np.random.default_rng(1)
    h = np.geomspace(10, 1000, 400)
    slopes = []
    for _ in range(200):
        y = h**-0.25 * np.exp(rng.normal(0, 0.01, h.size))
        slopes.append(fit_power_law(h, y, 10, 1000).exponent)
    fit = fit_power_law(h, y, 10, 1000)
    # the regression error predicts the spread of slopes over repeats to ~15% (200 repeats)
    assert abs(np.std(slopes) / fit.stat_err - 1) < 0.15


def test_too_few_points_is_an_error_not_a_number():
    with pytest.raises(FitError):
        fit_power_law(np.array([1.0, 2.0, 3.0]), np.array([1.0, 0.5, 0.3]), 1, 3)
    with pytest.raises(FitError):
        fit_power_law(np.geomspace(1, 10, 10), np.zeros(10), 1, 10)
