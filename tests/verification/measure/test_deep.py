"""verification/measure/deep.py: the deep series analysed into running exponents and X_inf."""

from numerics.deep_study import deep_series
from verification.measure.deep import analyse


def test_analyse_document():
    s = deep_series(2.0, 1e4, per_decade=10)
    doc = analyse(s, h_range=(100, 1e4))
    assert set(doc) == {"A_max", "v_max", "T_max", "N_lead"}
    fit = doc["v_max"]["asymptotic"]
    assert fit["err"] > 0 and fit["shifts"]["propagator"] > 0
    assert all(r["err"] > 0 for r in doc["A_max"]["local"])
    short = analyse(deep_series(2.0, 1e3, per_decade=3))  # no point in 1e6..1e12: a reason
    assert "reason" in short["A_max"]["asymptotic"]
