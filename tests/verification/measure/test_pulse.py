"""verification/measure/pulse.py: the closed form against the deep propagator and, at p = 1,
the exact Bessel solution; the stated correction form kappa eps_h; the document's keys."""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from numerics.closed_pulse import ClosedPulse
from verification.measure import pulse

DOC_KEYS = {"p", "X_A", "X_v", "C_A", "C_v", "shape_ratio", "deep", "rel_diff"}


def test_document_keys_and_bound_at_p15():
    doc = pulse.compare(1.5, 1e8)
    assert set(doc) >= DOC_KEYS
    assert set(doc["deep"]) >= {"h", "A_max", "v_max", "shape_ratio"}
    assert set(doc["rel_diff"]) == {"A_max", "v_max", "shape_ratio"}
    assert doc["within_bound"]
    # the arrival times with the first grains' delay: within eps_h of the width
    assert all(abs(d) < doc["bound"] for d in doc["arrival_diff"].values())
    # the difference is the correction the derivation names, not noise: above 1e-3 of eps_h
    assert all(abs(r) > 1e-3 * doc["bound"] for r in doc["rel_diff"].values())


def test_impulse_scales_the_peaks_not_the_differences():
    a, b = pulse.compare(1.5, 1e8), pulse.compare(1.5, 1e8, v_i=1e-3)
    assert b["deep"]["A_max"] == pytest.approx(1e-3 * a["deep"]["A_max"], rel=1e-14)
    assert b["rel_diff"] == pytest.approx(a["rel_diff"], abs=1e-14)


@pytest.mark.parametrize("h", [1e6, 1e10])
def test_p1_against_the_exact_bessel_solution(h):
    """The closed form at p = 1 is the Airy limit of v = v_i nu J_nu(tau)/(tau/2)."""
    check = pulse.bessel_check(h)
    assert 0 < check["rel_diff"] < check["epsilon"]


@pytest.mark.parametrize("h", [1e6, 1e9])
def test_p1_correction_is_the_quintic_dispersion(h):
    """p = 1: the top is exact (a pure phase), so the derived quintic term is the whole
    leading correction: with it the difference drops by more than 100 (seen: 380, 3700)."""
    check = pulse.bessel_check(h)
    assert abs(check["rel_diff_with_quintic"]) < abs(check["rel_diff"]) / 100


def test_bessel_difference_falls_as_eps():
    """The form the derivation states (relative O(eps_h)): slope 1 in eps, two decades apart."""
    a, b = pulse.bessel_check(1e6), pulse.bessel_check(1e9)
    q = math.log(b["rel_diff"] / a["rel_diff"]) / math.log(b["epsilon"] / a["epsilon"])
    assert abs(q - 1) < 0.05, q


def test_target_depth_inverts_eps():
    cp = ClosedPulse.of(2.0)
    h = pulse.target_depth(cp, 0.1)
    assert 0.1 * cp.epsilon(h) == pytest.approx(pulse.TARGET, rel=1e-3)  # large-h D_h form
    assert pulse.target_depth(ClosedPulse.of(3.0), 0.1) is None


@pytest.mark.parametrize("h", [100.0, 1e16, float("inf"), "1e8"])
def test_depth_outside_the_validated_range_is_refused(h):
    with pytest.raises(ValueError):
        pulse.check_depth(h)


@pytest.mark.slow
@settings(max_examples=6)  # each example: two deep-propagator depths and the closed form, ~8 s
@given(st.floats(min_value=1.0, max_value=2.95))
def test_random_p_within_the_stated_bound_and_form(p):
    """At random p in [1, 3): |rel| <= BOUND eps_h at two depths, and it falls as eps_h
    (slope q within 0.1 of 1 for A_max and v_max: the form, not just the size)."""
    tr = pulse.trend(p, (1e6, 1e9))
    for row in tr["rows"]:
        for k, r in row["rel_diff"].items():
            assert abs(r) <= pulse.BOUND * row["epsilon"], (p, row["h"], k, r)
    for k in ("A_max", "v_max"):
        assert tr["q"][k] is not None and abs(tr["q"][k] - 1) < 0.1, (p, k, tr["q"][k])


@pytest.mark.slow
@pytest.mark.parametrize("p", [1.0, 1.25, 1.5])
def test_within_the_issues_1e3_at_1e12(p):
    """The issue's 1e-3 at h = 1e12 where eps_h is small enough (seen: <= 3.9e-5); at p = 2
    and 2.5 it is not met there (kappa eps_h = 3.3e-3, 3.5e-2: the trend test's form, and
    ``trend``'s h_target says where it would be)."""
    doc = pulse.compare(p, 1e12)
    assert doc["within_target"], doc["rel_diff"]


@pytest.mark.parametrize("p", [1.5, 2.0, 2.5])
def test_derived_corrections_leave_less_and_it_falls_faster_than_eps(p):
    """The first grains' sigma omega^2 (sigma = -(m/K) zeta(a - 1)) and the quintic term: the
    remainder is several times smaller than the leading form's difference (seen: 8-16x at
    1e8) and falls faster than eps_h (seen q = 1.1-1.2), i.e. the coefficient is the leading
    one and not a fit."""
    tr = pulse.trend(p, (1e6, 1e8))
    last = tr["rows"][-1]
    for k in ("A_max", "v_max"):
        assert abs(last["rel_diff_corrected"][k]) < abs(last["rel_diff"][k]) / 5, (p, k)
        assert tr["corrected"][k]["q"] > 1.05, (p, k, tr["corrected"][k])
