"""The whole audit and the ``granaudit audit`` command."""

import json

import pytest

from theory.audit import run_audit
from theory.claims import CLAIMS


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
            assert v.numeric_check


def test_numeric_results_decide():
    fits = [c for c in CLAIMS if c.id in ("text:fit-displacement", "text:fit-period")]
    out = run_audit({"text:fit-displacement": {"value": -0.0834, "err": 0.0002},
                     "text:fit-period": {"value": 0.30, "err": 0.001}}, claims=fits)
    by = {v.claim_id: v.verdict for v in out.verdicts}
    assert by["text:fit-displacement"] == "holds" and by["text:fit-period"] == "fails"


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
