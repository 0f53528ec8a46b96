"""The whole audit and the ``granaudit audit`` command."""

import json

import pytest

from theory.audit import run_audit
from theory.claims import CLAIMS
from theory.request import KINDS


@pytest.fixture(scope="module")
def audit():
    return run_audit()


@pytest.mark.slow
def test_every_claim_has_a_computed_verdict(audit):
    assert [v.claim_id for v in audit.verdicts] == [c.id for c in CLAIMS]
    assert sum(audit.summary.values()) == len(CLAIMS)
    refs = {c.paper_ref for c in CLAIMS}
    assert {f"eq:{k}" for k in range(1, 20)} <= refs
    assert audit.seconds < 20


@pytest.mark.slow
def test_json_fields(audit):
    doc = audit.to_json()
    assert set(doc) >= {"claims", "summary"}
    for row in doc["claims"]:
        assert {"id", "paper_ref", "quote", "verdict", "evidence", "correction"} <= set(row)
    json.dumps(doc)


@pytest.mark.slow
def test_needs_numerics_carry_a_request(audit):
    for v in audit.verdicts:
        if v.verdict == "needs-numerics":
            assert v.request
            assert v.request.kind in KINDS and v.request.kind != "exponent-over-p"


def test_numeric_results_decide():
    fits = [c for c in CLAIMS if c.id in ("text:fit-displacement", "text:fit-period")]
    out = run_audit({"text:fit-displacement": {"value": -0.0834, "err": 0.0002},
                     "text:fit-period": {"value": 0.30, "err": 0.001}}, claims=fits)
    by = {v.claim_id: v.verdict for v in out.verdicts}
    assert by["text:fit-displacement"] == "holds" and by["text:fit-period"] == "fails"


def test_with_numerics_applies_answers_without_rerunning_the_checks(monkeypatch):
    from theory.checks import CHECKS

    fits = [c for c in CLAIMS if c.id in ("text:fit-displacement", "text:fit-period",
                                          "text:fig2-caption")]
    audit = run_audit(claims=fits)
    assert set(audit.requests()) == {"text:fit-displacement", "text:fit-period"}
    for cid in list(CHECKS):  # a re-run of any check would now raise
        monkeypatch.setitem(CHECKS, cid, None)
    answers = {"text:fit-displacement": {"value": -0.0834, "err": 0.0002},
               "text:fit-period": {"value": 0.30, "err": 0.001}}
    done = audit.with_numerics(answers)
    by = {v.claim_id: v for v in done.verdicts}
    assert by["text:fit-displacement"].verdict == "holds"
    assert by["text:fit-period"].verdict == "fails"
    assert by["text:fig2-caption"] is audit.verdicts[2]  # untouched
    assert by["text:fit-period"].request is audit.verdicts[1].request
    assert audit.summary["needs-numerics"] == 2 and done.summary["needs-numerics"] == 0
    assert done.requests() == {}


def test_claims_carry_their_derivations():
    """eqs. 12-14 have steps; the Bessel matching is one object shared by the claims on it."""
    ids = ("eq7", "text:xi", "text:gamma", "text:theta", "text:nu", "eq12", "eq13", "eq14",
           "text:continuum-definitions", "text:string-speed", "text:normal-mode", "eq5",
           "text:mu_n", "text:mu_1")
    audit = run_audit(claims=[c for c in CLAIMS if c.id in ids])
    by = {v.claim_id: v for v in audit.verdicts}
    shared = {id(by[cid].derivation) for cid in ("eq7", "text:xi", "text:gamma", "text:theta",
                                                 "text:nu")}
    assert len(shared) == 1
    rows = {r["id"]: r for r in audit.to_json()["claims"]}
    for cid in ("eq12", "eq13", "eq14"):
        steps = rows[cid]["derivation"]["steps"]
        assert steps and all(s["latex"] and s["rule"] for s in steps)
    assert rows["text:normal-mode"]["derivation"] is None


@pytest.mark.slow
def test_cli_json(capsys):
    from granaudit.cli import main

    assert main(["audit", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert len(doc["claims"]) == len(CLAIMS)


@pytest.mark.slow
def test_cli_table(capsys):
    from granaudit.cli import main

    assert main(["audit"]) == 0
    out = capsys.readouterr().out
    assert "eq19" in out and "needs-numerics" in out


@pytest.mark.slow
def test_closing_note_lists_every_claim_not_holding(audit):
    note = audit.closing_note().splitlines()
    assert len(note) == len(audit.not_holding()) == len(CLAIMS) - audit.summary["holds"]


def test_audit_cli_refuses_depth_options_without_what_they_set(capsys):
    """--asymptotic goes with --numerics, --depth-N with --asymptotic: one line, exit 2."""
    from granaudit.cli import main

    assert main(["audit", "--asymptotic"]) == 2
    assert "--asymptotic adds to what it decides: add --numerics" in capsys.readouterr().err
    assert main(["audit", "--numerics", "--depth-N", "8000"]) == 2
    assert "--depth-N sets the depth of --asymptotic" in capsys.readouterr().err


@pytest.mark.slow
def test_audit_asymptotic_puts_a_second_verdict_beside_each_exponent_claim(tmp_path, capsys):
    """audit --numerics --asymptotic --json: every exponent claim (theory/request.py) carries
    its verdict as h -> infinity beside the paper's-depth verdict (shallow: N = 400)."""
    import json

    from granaudit.cli import main
    from theory.request import EXPONENT_CLAIMS
    from theory.verdict import VERDICTS

    assert main(["audit", "--numerics", "--asymptotic", "--depth-N", "400", "--json",
                 "--cache-dir", str(tmp_path)]) == 0
    rows = {r["id"]: r for r in json.loads(capsys.readouterr().out)["claims"]}
    for cid in EXPONENT_CLAIMS:
        assert rows[cid]["asymptotic"]["verdict"] in VERDICTS, cid
        assert rows[cid]["verdict"] in VERDICTS, cid  # the paper's-depth verdict stays
