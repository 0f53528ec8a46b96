"""The harness's decisions on the audit's needs-numerics claims."""

import math

import pytest

from verification import verdicts


def fake(z_a, z_v):
    return {"observables": {"A_max": {"z": z_a}, "v_max": {"z": z_v}}}


def test_fig3_fit_holds_only_when_every_point_agrees():
    req = {"p_values": [1.0, 2.0], "observables": ["A_max", "v_max"], "v_i": 0.1}
    good = {(1.0, 0.1): fake(0.5, -1.0), (2.0, 0.1): fake(1.0, 2.9)}
    assert verdicts._fig3_fit(req, good)["holds"]
    bad = dict(good) | {(2.0, 0.1): fake(1.0, -3.5)}
    out = verdicts._fig3_fit(req, bad)
    assert not out["holds"] and "p = 2" in out["evidence"]
    nan = dict(good) | {(1.0, 0.1): fake(math.nan, 0.0)}
    assert not verdicts._fig3_fit(req, nan)["holds"]  # no signal is no agreement


def test_fig3_deviation_needs_velocity_to_deviate_more():
    req = {"p_values": [3.0, 6.0], "observables": ["A_max", "v_max"], "v_i": 0.1}
    res = {(3.0, 0.1): fake(1, 4), (6.0, 0.1): fake(2, 9)}
    assert verdicts._fig3_deviation(req, res)["holds"]
    res[(6.0, 0.1)] = fake(9, 4)
    assert not verdicts._fig3_deviation(req, res)["holds"]


def test_nonlinearity_as_the_cause_needs_the_deviation_to_vanish_when_linear():
    req = {"p_values": [3.0, 6.0], "observables": ["v_max"], "v_i": 0.1, "cause": "x"}
    lin = verdicts.LINEAR_VI
    res = {(3.0, 0.1): fake(1, 4), (6.0, 0.1): fake(2, 9), (3.0, lin): fake(0, 0.5),
           (6.0, lin): fake(0, 1.0)}
    out = verdicts._fig3_cause(req, res)
    assert out["holds"] and "vanishes" in out["evidence"]
    res[(6.0, lin)] = fake(0, 8.0)
    out = verdicts._fig3_cause(req, res)
    assert not out["holds"] and "persists" in out["evidence"]


@pytest.mark.slow
def test_every_needs_numerics_claim_gets_a_computed_verdict(tmp_path):
    from theory.audit import run_audit
    from verification.cache import Cache

    claims = run_audit().to_json()["claims"]
    results = verdicts.numeric_results(claims, cache=Cache(tmp_path))
    audited = run_audit(results).to_json()
    assert audited["summary"]["needs-numerics"] == 0
    assert {c["id"] for c in claims if c["verdict"] == "needs-numerics"} == set(results)
