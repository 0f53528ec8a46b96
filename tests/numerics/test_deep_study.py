"""numerics/deep_study.py: the depth grid, the refused depths, a small series and the
matching-depth study that bounds the propagator's own error."""

import math

import numpy as np
import pytest

from numerics.deep_study import check_h_max, deep_series, depth_grid, matching_shift


def test_grid_has_ten_points_per_decade():
    h = depth_grid(1e12)
    assert h[0] == 10 and h[-1] == 10**12
    per = np.histogram(np.log10(h), bins=np.arange(1, 13))[0]
    assert np.all(per >= 10)  # >= 10 per decade (integer depths: rounding at the top)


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


def test_matching_study_reports_small_shifts():
    out = matching_shift(1.5, h0s=(25_000, 100_000), depths=(10**11,))
    # third-order outgoing wave: h0 x 1/4 moves the peaks at 1e11 by ~6e-8 (measured), the
    # running exponent by ~3e-8; first order would move them by ~1e-3 (the warning)
    assert out[25_000]["A_max"] < 3e-7 and out[25_000]["k_A"] < 3e-7
    first = matching_shift(1.5, h0s=(25_000, 100_000), depths=(10**11,), order=1)
    assert first[25_000]["A_max"] > 1e-4  # the test can fail: the first order visibly drifts
