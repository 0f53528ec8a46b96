"""One final verdict per claim (verification/decide/final.py): the rule, its regimes, counts."""

import pytest

from verification.decide.final import (
    ASYMPTOTIC,
    AT_DEPTH,
    BOTH,
    SEVERITY,
    final_verdict,
    with_final,
)


def _point(p, z):
    return {"p": p, "observable": "A_max", "z": {"paper": z}}


def _row(at_depth, asym=None, points=(), correction=None):
    row = {"id": "c", "verdict": at_depth, "evidence": "ev", "correction": correction}
    if asym:
        row["asymptotic"] = {"verdict": asym, "points": list(points), "evidence": "as h"}
    return row


def test_no_asymptotic_verdict_keeps_the_paper_depth_one():
    f = final_verdict(_row("holds-with-correction"))
    assert (f["verdict"], f["rests_on"]) == ("holds-with-correction", AT_DEPTH)


def test_undecided_at_depth_takes_the_asymptotic_verdict():
    f = final_verdict(_row("needs-numerics", "holds"))
    assert (f["verdict"], f["rests_on"]) == ("holds", ASYMPTOTIC)


def test_undecided_asymptotic_keeps_the_paper_depth_one():
    assert final_verdict(_row("fails", "needs-numerics"))["rests_on"] == AT_DEPTH


@pytest.mark.parametrize("a", SEVERITY)
@pytest.mark.parametrize("b", SEVERITY)
def test_the_more_severe_wins_and_says_which(a, b):
    f = final_verdict(_row(a, b, [_point(1.5, 0.0)]))
    assert f["verdict"] == max(a, b, key=SEVERITY.index)
    want = BOTH if a == b else AT_DEPTH if f["verdict"] == a else ASYMPTOTIC
    assert f["rests_on"] == want


def test_regime_limited_names_the_p_where_the_law_agrees():
    pts = [_point(1.5, 0.5), _point(3.0, 9.0), _point(6.0, 1.0)]
    f = final_verdict(_row("holds", "regime-limited", pts))
    assert f["verdict"] == "regime-limited"
    assert "p = 1.5, 6 only" in f["regime"]


def test_regime_limited_at_depth_names_the_checks_regime():
    f = final_verdict(_row("regime-limited", "holds", [_point(1.5, 0.0)], "p in [1, 3) only"))
    assert f["regime"] == "p in [1, 3) only" and f["rests_on"] == AT_DEPTH


def test_counts_are_of_the_final_verdicts():
    doc = with_final({"claims": [_row("holds", "fails", [_point(2, 9)]), _row("holds")]})
    assert doc["summary"]["fails"] == 1 and doc["summary"]["holds"] == 1
    assert doc["summary_at_depth"]["holds"] == 2
    assert all("final" in r for r in doc["claims"])


def test_a_deviation_claims_regime_is_where_the_velocity_deviates():
    pts = [{"p": 4.0, "observable": "v_max", "z": {"paper": 1.0}},
           {"p": 4.0, "observable": "A_max", "z": {"paper": 0.5}},
           {"p": 6.0, "observable": "v_max", "z": {"paper": 9.0}},
           {"p": 6.0, "observable": "A_max", "z": {"paper": 0.5}}]
    row = _row("holds", "regime-limited", pts) | {"request": {"kind": "deviation-at-large-p"}}
    assert "deviates" in final_verdict(row)["regime"] and "p = 6 only" in final_verdict(row)[
        "regime"]


@pytest.mark.parametrize("at_depth,asym,flag", [
    ("invalid-derivation", "regime-limited", True), ("regime-limited", "invalid-derivation", True),
    ("invalid-derivation", "fails", True), ("invalid-derivation", "holds", False),
    ("invalid-derivation", None, False), ("regime-limited", "holds", False)])
def test_a_hidden_invalid_derivation_is_flagged_beside_the_final_verdict(at_depth, asym, flag):
    f = final_verdict(_row(at_depth, asym, [_point(1.5, 0.0)]))
    assert f["derivation_invalid"] is flag
    assert (f["verdict"] == "invalid-derivation") is (not flag and "invalid-derivation" in
                                                      (at_depth, asym))


def test_the_flagged_claims_are_counted_per_final_verdict():
    doc = with_final({"claims": [_row("invalid-derivation", "regime-limited", [_point(2, 9)]),
                                 _row("regime-limited"), _row("invalid-derivation")]})
    assert doc["summary"]["regime-limited"] == 2
    assert doc["summary_derivation_invalid"]["regime-limited"] == 1
    assert doc["summary_derivation_invalid"]["invalid-derivation"] == 0


def test_regime_limited_says_which_p_were_tested():
    """'agrees at p = 1, 3, 4, 6 only' must not read as a rejection of a p never tested."""
    pts = [_point(1.5, 0.5), _point(3.0, 9.0), _point(6.0, 1.0)]
    assert "of p = 1.5, 3, 6," in final_verdict(_row("holds", "regime-limited", pts))["regime"]


def test_a_regime_without_an_agreeing_p_is_the_asymptotic_summary_once():
    row = _row("holds", "regime-limited", [_point(1.5, 9.0)])
    row["asymptotic"]["summary"] = "as h -> oo the paper's law agrees at 1/2 points"
    assert final_verdict(row)["regime"] == "as h -> oo the paper's law agrees at 1/2 points"
