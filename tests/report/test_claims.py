"""The claims as the report shows them (report/claims.py): derivations once, findings grouped."""

from types import SimpleNamespace

from report.claims import claim_rows, finding_groups, holding_derivations


def claim(cid, verdict, derivation=None, finding=None):
    steps = [{"rule": "substitute", "inputs": ["eq6"], "latex": "x", "note": ""}]
    return {"id": cid, "paper_ref": "eq:7", "quote": "u = h", "verdict": verdict,
            "evidence": f"evidence of {cid}", "correction": None, "rules": [],
            "dimensions": "n/a", "finding": finding, "asserted": [],
            "derivation": {"name": derivation, "steps": steps} if derivation else None}


def test_a_shared_derivation_is_shown_once():
    audit = {"claims": [claim("a", "holds", "bessel"), claim("b", "holds", "bessel"),
                        claim("c", "fails", "algebra"), claim("d", "fails", "algebra"),
                        claim("e", "holds", "algebra")], "findings": []}
    rows = claim_rows(SimpleNamespace(audit=audit))
    assert rows[2]["steps"] and not rows[3]["steps"] and rows[3]["shared_with"] == 3
    shown = holding_derivations(rows)
    assert [d["name"] for d in shown] == ["bessel"]
    assert [c["id"] for c in shown[0]["claims"]] == ["a", "b"]
    assert rows[4]["derivation_ref"] == ("claim", 3)  # a holding claim points to the detail


def test_findings_group_their_claims():
    audit = {"claims": [claim("eq2", "holds-with-correction", finding="contact-indexing"),
                        claim("eq3", "holds-with-correction", finding="contact-indexing")],
             "findings": [{"name": "contact-indexing", "title": "t", "about": "a",
                           "claims": ["eq2", "eq3"]}]}
    bundle = SimpleNamespace(audit=audit)
    (group,) = finding_groups(bundle, claim_rows(bundle))
    assert [r["id"] for r in group["rows"]] == ["eq2", "eq3"]


def test_the_derivation_invalid_flag_reaches_the_claim_row_and_the_csv():
    from report.claims import verdict_table

    c = claim("eq15", "invalid-derivation") | {"final": {
        "verdict": "regime-limited", "rests_on": "h to infinity", "regime": "p = 1.5 only",
        "at_depth": "invalid-derivation", "asymptotic": "regime-limited",
        "derivation_invalid": True}}
    (row,) = claim_rows(SimpleNamespace(audit={"claims": [c], "findings": []}))
    assert row["verdict"] == "regime-limited" and row["derivation_invalid"] is True
    head, (line,) = verdict_table([c])
    assert line[head.index("verdict")] == "regime-limited"
    assert line[head.index("derivation_invalid")] is True
    plain = claim_rows(SimpleNamespace(audit={"claims": [claim("a", "holds")], "findings": []}))
    assert plain[0]["derivation_invalid"] is False


def test_transcription_keys_reach_the_page_typeset_never_as_identifiers():
    c = claim("text:group-velocity", "holds") | {"asserted": [
        {"key": "d2omega_dk2", "label": r"\partial^{2}\omega/\partial k^{2}", "latex": "0"},
        {"key": "old_key", "latex": "1"}]}  # a bundle from before the labels: words, escaped
    (row,) = claim_rows(SimpleNamespace(audit={"claims": [c], "findings": []}))
    labels = [key for line in row["asserted"] for key, _ in line]
    assert labels == [r"\partial^{2}\omega/\partial k^{2}", r"\text{old key}"]
