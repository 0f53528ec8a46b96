"""The audit: every claim of the paper checked on each run; nothing stored.

``run_audit()`` runs the symbolic checks once; ``Audit.requests()`` lists what the harness must
answer and ``Audit.with_numerics(results)`` applies its answers without re-running the checks:
``{claim_id: {"value": x, "err": e}}`` for a fit request, ``{claim_id: {"holds": bool,
"evidence": str}}`` for the others; a graded answer adds ``"verdict"`` (e.g.
``holds-with-tension``), and ``{"undecided": reason}`` leaves the claim needs-numerics, its
reason in the evidence.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass, field

from theory.checks import CHECKS
from theory.claims import CLAIMS, Claim, by_id
from theory.findings import findings_json
from theory.latex import markup, transcription
from theory.request import NumericRequest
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

    def requests(self) -> dict[str, NumericRequest]:
        """{claim id: request} for the claims the harness must decide (needs-numerics)."""
        return {v.claim_id: v.request for v in self.verdicts
                if v.verdict == "needs-numerics" and v.request is not None}

    def with_numerics(self, results: dict) -> Audit:
        """This audit with the harness's ``results`` applied; the checks are not re-run."""
        start = time.perf_counter()
        verdicts = [_apply_numeric(v, results[v.claim_id])
                    if v.verdict == "needs-numerics" and v.claim_id in results else v
                    for v in self.verdicts]
        return Audit(self.claims, verdicts, self.seconds + time.perf_counter() - start)

    def to_dict(self, latex: bool = True) -> dict:
        """The audit as JSON (``granaudit audit --json``); ``latex``: with each claim's
        transcription and derivation steps rendered as LaTeX (about a second)."""
        by = {c.id: c for c in self.claims}
        rows = []
        for v in self.verdicts:
            claim = by[v.claim_id]
            row = {"id": v.claim_id, "paper_ref": claim.paper_ref, "quote": claim.quote}
            row |= v.to_dict(latex)
            if latex:
                row["evidence_parts"] = markup(v.evidence)
                row["correction_parts"] = markup(v.correction)
                row["asserted"] = transcription(claim.asserted)
            rows.append(row)
        return {"claims": rows, "summary": self.summary, "seconds": round(self.seconds, 2),
                "findings": findings_json(self.verdicts)}

    to_json = to_dict  # its first name, which tests still call; one conversion


def check_claim(claim: Claim, claims: dict[str, Claim] | None = None) -> Verdict:
    """The verdict on one claim; ``claims`` supplies the other claims it builds on."""
    claims = dict(by_id() if claims is None else claims)
    claims[claim.id] = claim
    if claim.id not in CHECKS:
        raise KeyError(f"no check for claim {claim.id!r}")
    return CHECKS[claim.id](claim, claims)


def _apply_numeric(verdict: Verdict, result: dict) -> Verdict:
    if "undecided" in result:
        return dataclasses.replace(verdict, evidence=f"undecided: {result['undecided']}; "
                                                     f"{verdict.evidence}")
    if "holds" in result:
        ok, ev = bool(result["holds"]), str(result.get("evidence", ""))
    else:
        ok, ev = judge_numeric(verdict.request, result)
    graded = result.get("verdict") or ("holds" if ok else "fails")
    return dataclasses.replace(verdict, verdict=graded, evidence=f"{ev}; {verdict.evidence}",
                               correction=result.get("correction", verdict.correction),
                               rules=verdict.rules + ("compare",))


def run_audit(numeric_results: dict | None = None, claims=None) -> Audit:
    """Check every claim of ``claims`` (default: all) once; needs-numerics stays so unless
    ``numeric_results`` decides it (``Audit.with_numerics``)."""
    start = time.perf_counter()
    claims = list(CLAIMS if claims is None else claims)
    table = by_id() | {c.id: c for c in claims}  # claims not given: as the paper has them
    audit = Audit(claims, [check_claim(claim, table) for claim in claims],
                  time.perf_counter() - start)
    return audit.with_numerics(numeric_results) if numeric_results else audit
