"""The audit: every claim of the paper checked on each run; nothing stored.

``run_audit(numeric_results)`` turns ``needs-numerics`` into a computed verdict when the
harness supplies ``{claim_id: {"value": x, "err": e}}`` (fits) or
``{claim_id: {"holds": bool, "evidence": str}}`` (sweeps).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from theory.checks import CHECKS
from theory.claims import CLAIMS, Claim, by_id
from theory.simulation import judge_numeric
from theory.verdict import VERDICTS, Verdict


@dataclass
class Audit:
    """The verdicts on all claims, in the paper's order, and their counts."""

    claims: list[Claim]
    verdicts: list[Verdict]
    seconds: float = 0.0
    summary: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.summary = {v: sum(1 for x in self.verdicts if x.verdict == v) for v in VERDICTS}

    def not_holding(self) -> list[Verdict]:
        return [v for v in self.verdicts if v.verdict != "holds"]

    def closing_note(self) -> str:
        """Every claim that is not ``holds``, one line each: verdict and reason."""
        lines = []
        for v in self.not_holding():
            reason = v.correction or v.summary_line
            lines.append(f"- {v.claim_id} ({v.verdict}): {reason}")
        return "\n".join(lines)

    def to_json(self) -> dict:
        by = {c.id: c for c in self.claims}
        rows = [{"id": v.claim_id, "paper_ref": by[v.claim_id].paper_ref,
                 "quote": by[v.claim_id].quote, "verdict": v.verdict, "evidence": v.evidence,
                 "correction": v.correction, "rules": list(v.rules), "dimensions": v.dimensions,
                 "numeric_check": v.numeric_check} for v in self.verdicts]
        return {"claims": rows, "summary": self.summary, "seconds": round(self.seconds, 2)}


def check_claim(claim: Claim, claims: dict[str, Claim] | None = None) -> Verdict:
    """The verdict on one claim; ``claims`` supplies the other claims it builds on."""
    claims = dict(by_id() if claims is None else claims)
    claims[claim.id] = claim
    if claim.id not in CHECKS:
        raise KeyError(f"no check for claim {claim.id!r}")
    return CHECKS[claim.id](claim, claims)


def _apply_numeric(verdict: Verdict, result: dict) -> Verdict:
    if "holds" in result:
        ok, ev = bool(result["holds"]), str(result.get("evidence", ""))
    else:
        ok, ev = judge_numeric(verdict.numeric_check, result)
    return Verdict(verdict.claim_id, "holds" if ok else "fails", f"{ev}; {verdict.evidence}",
                   verdict.correction, verdict.rules + ("compare",), verdict.dimensions,
                   verdict.numeric_check)


def run_audit(numeric_results: dict | None = None, claims=None) -> Audit:
    """Check every claim; needs-numerics stays so unless ``numeric_results`` decides it."""
    start = time.perf_counter()
    claims = list(CLAIMS if claims is None else claims)
    table = {c.id: c for c in claims}
    verdicts = []
    for claim in claims:
        v = check_claim(claim, table)
        if v.verdict == "needs-numerics" and numeric_results and claim.id in numeric_results:
            v = _apply_numeric(v, numeric_results[claim.id])
        verdicts.append(v)
    return Audit(claims, verdicts, time.perf_counter() - start)
