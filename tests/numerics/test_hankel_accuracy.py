"""numerics/hankel_accuracy.py: the accuracy map of the H^(1)_nu evaluators."""

import math

import mpmath as mp
import numpy as np

from numerics.hankel_accuracy import accuracy_map, correct_digits, reference


def test_correct_digits_is_a_lower_bound():
    with mp.workdps(60):
        ref = mp.mpc(1, 1)
        assert correct_digits(ref * (1 + mp.mpf("3e-12")), ref, mp.mpf(0), 40) == 11
        # the radius limits the claim: 1e-20 / sqrt(2) -> 20 digits
        assert correct_digits(ref, ref, mp.mpf("1e-20"), 40) == 20
        assert correct_digits(math.nan, ref, mp.mpf(0), 16) == 0
        assert correct_digits(ref, ref, mp.mpf(0), 16) == 16


def test_reference_certified():
    mid, rad = reference(0.4, 2.0)
    assert rad / abs(mid) < 1e-45


def test_map_claims():
    xs = [1e-10, 1e-3, 1.0, 10.0, 1e3, 1e8, 1e15, 4e15]
    m = accuracy_map([1.0, 1.5, 1e6], xs, ["scipy.hankel1", "mpmath dps=30",
                                          "eq.8 leading (DLMF 10.17.5, 1 term)"])
    sp = m["digits"]["scipy.hankel1"]
    assert sp[:, :-1].min() >= 13  # AMOS: within ~3 ulps of exact double inputs up to 1e15
    assert sp[:, -1].max() == 0  # beyond |x| ~ 2^51 AMOS returns NaN: no digit claimed
    assert m["digits"]["mpmath dps=30"].min() >= 29  # mpmath keeps its working precision
    lead = m["digits"]["eq.8 leading (DLMF 10.17.5, 1 term)"]
    assert lead[0].min() >= 39  # p = 1: the expansion terminates, eq. 8 exact
    # p = 1.5: one more digit per decade of x (error ~ |a_1|/x) between 10 and 1e15
    slope = np.polyfit(np.log10(xs[3:7]), lead[1, 3:7], 1)[0]
    assert abs(slope - 1) < 0.1  # integer floors of a line of slope 1
