"""The harness's decisions on the audit's needs-numerics claims."""

import math

import pytest

from theory.request import NumericRequest, Scenes
from verification import verdicts


def request(kind, p_values, observables, v_i=0.1, cause=None):
    return NumericRequest(kind, tuple(observables), Scenes(tuple(p_values), v_i, 2000),
                          cause=cause)


def fake(z_a, z_v):
    return {"observables": {"A_max": {"z": z_a}, "v_max": {"z": z_v}}}


def test_fig3_fit_holds_only_when_every_point_agrees():
    req = request("agreement-up-to", [1.0, 2.0], ["A_max", "v_max"])
    good = {(1.0, 0.1): fake(0.5, -1.0), (2.0, 0.1): fake(1.0, 2.9)}
    assert verdicts._fig3_fit(req, good)["holds"]
    bad = dict(good) | {(2.0, 0.1): fake(1.0, -3.5)}
    out = verdicts._fig3_fit(req, bad)
    assert not out["holds"] and "p = 2" in out["evidence"]
    nan = dict(good) | {(1.0, 0.1): fake(math.nan, 0.0)}
    assert not verdicts._fig3_fit(req, nan)["holds"]  # no signal is no agreement


def test_fig3_deviation_needs_velocity_to_deviate_more():
    req = request("deviation-at-large-p", [3.0, 6.0], ["A_max", "v_max"])
    res = {(3.0, 0.1): fake(1, 4), (6.0, 0.1): fake(2, 9)}
    assert verdicts._fig3_deviation(req, res)["holds"]
    res[(6.0, 0.1)] = fake(9, 4)
    assert not verdicts._fig3_deviation(req, res)["holds"]


def test_nonlinearity_as_the_cause_needs_the_deviation_to_vanish_when_linear():
    req = request("cause-is-nonlinearity", [3.0, 6.0], ["v_max"], cause="x")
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

    audit = run_audit()
    claims = audit.to_json(latex=False)["claims"]
    results = verdicts.numeric_results(audit.requests(), cache=Cache(tmp_path))
    audited = audit.with_numerics(results).to_json(latex=False)
    assert audited["summary"]["needs-numerics"] == 0
    assert {c["id"] for c in claims if c["verdict"] == "needs-numerics"} == set(results)


def test_requests_are_answered_by_kind_not_by_their_numbers():
    """An agreement request at large p is still judged as agreement (no p threshold)."""
    res = {(3.0, 0.1): fake(0.5, 1.0), (6.0, 0.1): fake(1.0, 2.0)}
    out = verdicts.ANSWERS["agreement-up-to"](request("agreement-up-to", [3.0, 6.0],
                                                      ["A_max", "v_max"]), res)
    assert out["holds"] and "4/4" in out["evidence"]
    out = verdicts.ANSWERS["deviation-at-large-p"](request("deviation-at-large-p", [3.0, 6.0],
                                                           ["A_max", "v_max"]), res)
    assert not out["holds"]


def test_only_a_cause_request_asks_for_linear_twins():
    fig = request("agreement-up-to", [1.0, 2.0], ["A_max"])
    cause = request("cause-is-nonlinearity", [3.0], ["v_max"], cause="x")
    assert verdicts._grid({"a": fig}) == {(1.0, 0.1, 2000), (2.0, 0.1, 2000)}
    assert verdicts._grid({"b": cause}) == {(3.0, 0.1, 2000), (3.0, verdicts.LINEAR_VI, 2000)}


def test_a_request_without_an_answer_is_refused():
    over = request("exponent-over-p", [1.5], ["v_max"])
    with pytest.raises(ValueError, match="exponent-over-p"):
        verdicts.numeric_results({"eq15": over})
