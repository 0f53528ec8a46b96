"""The synthesis's arrangement (report/synthesis.py): worth per p, counts of final verdicts."""

from types import SimpleNamespace

from report.synthesis import counts, worth
from theory.verdict import Z_BUDGET


def _row(p, obs, z):
    return {"p": p, "observable": obs, "exponent": 0.0, "err": 0.01,
            "theory": {"paper": 0.0, "leading_pulse": 0.01},
            "z": {"paper": z, "leading_pulse": 0.0}}


def test_worth_splits_p_by_the_paper_laws_z():
    rows = [_row(1.5, "A_max", 0.5), _row(6.0, "A_max", Z_BUDGET + 1), _row(2.0, "A_max",
                                                                         float("nan"))]
    (w,) = worth(rows)
    assert w["agree"] == [1.5] and w["undecided"] == [2.0]
    assert [r[0] for r in w["reject"]] == [6.0] and w["reject"][0][2] == "leading-pulse"


def test_counts_read_the_final_summary_beside_the_paper_depth_one():
    audit = {"summary": {"holds": 3, "fails": 2}, "summary_at_depth": {"holds": 5}}
    rows = {r["verdict"]: r for r in counts(SimpleNamespace(audit=audit))}
    assert (rows["holds"]["final"], rows["holds"]["at_depth"]) == (3, 5)
    assert (rows["fails"]["final"], rows["fails"]["at_depth"]) == (2, 0)


def test_counts_carry_the_derivation_invalid_flag_per_final_verdict():
    audit = {"summary": {"regime-limited": 4}, "summary_derivation_invalid": {"regime-limited": 3}}
    rows = {r["verdict"]: r for r in counts(SimpleNamespace(audit=audit))}
    assert rows["regime-limited"]["derivation_invalid"] == 3
    assert rows["holds"]["derivation_invalid"] == 0
