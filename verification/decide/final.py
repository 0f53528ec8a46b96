"""One final verdict per claim, computed after every study: the verdict at the paper's depth
(symbolic checks and simulations of its chain) combined with the verdict as h -> infinity
(the depth study, verification/decide/verdicts.py ``asymptotic_answer``).

The rule (``RULE``, printed in the report): a claim with no asymptotic verdict, or an undecided
one, keeps its verdict at the paper's depth; one undecided at the paper's depth takes the
asymptotic verdict; otherwise the final verdict is the more severe of the two in ``SEVERITY``
(the paper's laws are statements as h -> infinity, and a defect found at either depth stays a
defect).  ``rests_on`` says which verdict decided it.  A ``regime-limited`` final verdict always
names its regime: the p where the paper's law agrees as h -> infinity, or the regime the
symbolic check states in its correction.  ``derivation_invalid`` flags a claim whose paper's
derivation does not give its result (invalid-derivation at either depth) when the more severe
final verdict does not say so, so that the counts and the claim pages keep it.
"""

from __future__ import annotations

from theory.verdict import VERDICTS, Z_BUDGET

UNDECIDED = ("needs-numerics",)
# from least to most severe; not-checkable claims have no asymptotic verdict
SEVERITY = ("holds", "holds-with-tension", "holds-with-correction", "invalid-derivation",
            "regime-limited", "fails")
RULE = ("the verdict at the paper's depth where no depth study decides the claim; the "
        "asymptotic verdict where the paper's depth leaves it undecided; else the more severe "
        "of the two, in the order " + ", ".join(SEVERITY))
AT_DEPTH, ASYMPTOTIC, BOTH = "the paper's depth", "h to infinity", "both depths"
INVALID = "invalid-derivation"


def _by_p(answer: dict) -> dict[float, bool]:
    """Per p of the claim's points: whether every point there agrees with the paper's law as
    h -> oo."""
    by_p: dict[float, bool] = {}
    for pt in answer.get("points", []):
        z = pt["z"]["paper"]
        by_p[pt["p"]] = by_p.get(pt["p"], True) and abs(z) < Z_BUDGET
    return by_p


def _agreeing_p(answer: dict) -> list[float]:
    """The p at which every point of the claim agrees with the paper's law as h -> oo."""
    return sorted(p for p, ok in _by_p(answer).items() if ok)


def _ps(ps) -> str:
    return ", ".join(f"{p:g}" for p in sorted(ps))


def _deviating_p(answer: dict) -> list[float]:
    """The p at which the grain velocity deviates from the paper's law as h -> oo, more than
    the displacement (the claim "at large p the deviation occurs especially in v")."""
    z = {(pt["p"], pt["observable"]): abs(pt["z"]["paper"]) for pt in answer.get("points", [])}
    ps = sorted({p for p, _ in z})
    return [p for p in ps if z.get((p, "v_max"), 0.0) >= Z_BUDGET
            and z.get((p, "v_max"), 0.0) > z.get((p, "A_max"), 0.0)]


def regime_of(row: dict, verdict: str, rests_on: str) -> str | None:
    """The regime a regime-limited verdict holds in, in words; None for other verdicts."""
    if verdict != "regime-limited":
        return None
    answer = row.get("asymptotic") or {}
    deviation = (row.get("request") or {}).get("kind") == "deviation-at-large-p"
    if rests_on != AT_DEPTH and answer.get("verdict") == "regime-limited" and deviation:
        ps = _deviating_p(answer)
        return ("as h -> oo the grain velocity deviates (more than the displacement) at p = "
                + (", ".join(f"{p:g}" for p in ps) or "none") + " only")
    if rests_on != AT_DEPTH and answer.get("verdict") == "regime-limited":
        ps = _agreeing_p(answer)
        if ps:
            return (f"as h -> oo, of p = {_ps(_by_p(answer))}, the paper's law agrees at "
                    f"p = {_ps(ps)} only")
        return answer.get("summary") or answer.get("evidence", "")  # "... agrees at k/n points"
    return row.get("correction") or row.get("evidence") or None


def derivation_invalid(verdict: str, at_depth: str, asym: str | None) -> bool:
    """The paper's derivation is invalid at some depth and the final verdict hides it."""
    return verdict != INVALID and INVALID in (at_depth, asym)


def final_verdict(row: dict) -> dict:
    """{verdict, rests_on, regime, at_depth, asymptotic, derivation_invalid} of one claim row
    of the audit JSON."""
    at_depth = row["verdict"]
    asym = (row.get("asymptotic") or {}).get("verdict")
    if asym is None or asym in UNDECIDED:
        verdict, rests_on = at_depth, AT_DEPTH
    elif at_depth in UNDECIDED or at_depth not in SEVERITY:
        verdict, rests_on = asym, ASYMPTOTIC
    else:
        worse = max((at_depth, asym), key=SEVERITY.index)
        verdict = worse
        rests_on = BOTH if at_depth == asym else AT_DEPTH if worse == at_depth else ASYMPTOTIC
    return {"verdict": verdict, "rests_on": rests_on,
            "regime": regime_of(row, verdict, rests_on), "at_depth": at_depth,
            "asymptotic": asym, "derivation_invalid": derivation_invalid(verdict, at_depth, asym)}


def with_final(audit_doc: dict) -> dict:
    """The audit JSON with each claim's ``final`` verdict, ``summary`` counting the final
    verdicts, ``summary_at_depth`` the verdicts at the paper's depth,
    ``summary_derivation_invalid`` the flagged claims per final verdict, and the rule."""
    rows = [r | {"final": final_verdict(r)} for r in audit_doc["claims"]]
    at_depth = {v: sum(r["verdict"] == v for r in rows) for v in VERDICTS}
    final = {v: sum(r["final"]["verdict"] == v for r in rows) for v in VERDICTS}
    flagged = {v: sum(r["final"]["verdict"] == v and r["final"]["derivation_invalid"]
                      for r in rows) for v in VERDICTS}
    return audit_doc | {"claims": rows, "summary": final, "summary_at_depth": at_depth,
                        "summary_derivation_invalid": flagged, "final_rule": RULE}
