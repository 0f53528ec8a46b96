"""Findings several claims share (theory/findings.py): named once, decided by the checks."""

import dataclasses

import pytest
import sympy as sp

from theory import model as M
from theory.audit import check_claim, run_audit
from theory.claims import by_id
from theory.findings import FINDINGS, findings_json
from theory.verdict import Verdict


def test_the_contact_off_by_one_is_one_finding_of_eqs_2_and_3():
    groups = {f["name"]: f["claims"] for f in run_audit().to_json(latex=False)["findings"]}
    assert groups["contact-indexing"] == ["eq2", "eq3"]
    assert "text:beta-relation" in groups["exponent-algebra"]


def test_a_corrected_eq2_no_longer_shows_the_finding():
    c = by_id()["eq2"]
    l = sp.Symbol("l", integer=True, positive=True)
    n = M.n
    free_top = M.z(n) - n * M.Delta0 + sp.Sum((M.m * M.g * l / M.eta) ** (1 / M.p), (l, 1, n - 1))
    fixed = dataclasses.replace(c, asserted=dict(c.asserted, psi_n=free_top))
    assert check_claim(c).finding == "contact-indexing"
    assert check_claim(fixed).finding is None


def test_unknown_findings_are_refused():
    with pytest.raises(ValueError):
        Verdict("x", "holds", "", finding="no-such-finding")
    assert findings_json([Verdict("x", "fails", "", finding="contact-indexing")])[0]["claims"] \
        == ["x"]
    assert set(FINDINGS) >= {"contact-indexing", "exponent-algebra"}
