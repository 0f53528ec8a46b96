"""Verdicts: the outcome of checking one claim, always computed, never stored.

Values (issue 3): ``holds``, ``holds-with-correction``, ``fails``, ``regime-limited``,
``not-checkable`` (a definition or an ansatz), ``needs-numerics`` (the harness decides).
"""

from __future__ import annotations

from dataclasses import dataclass, field

VERDICTS = (
    "holds", "holds-with-correction", "fails", "regime-limited", "not-checkable",
    "needs-numerics",
)

STYLES = {
    "holds": "green",
    "holds-with-correction": "yellow",
    "fails": "bold red",
    "regime-limited": "magenta",
    "not-checkable": "dim",
    "needs-numerics": "cyan",
}


@dataclass
class Verdict:
    """The computed verdict on one claim, with what was compared and the residual."""

    claim_id: str
    verdict: str
    evidence: str
    correction: str | None = None
    rules: tuple[str, ...] = ()
    dimensions: str = "n/a"
    numeric_check: dict | None = None

    def __post_init__(self) -> None:
        if self.verdict not in VERDICTS:
            raise ValueError(f"verdict must be one of {VERDICTS}, got {self.verdict!r}")

    SUMMARY_WIDTH = 160

    @property
    def summary_line(self) -> str:
        """The evidence, cut to ``SUMMARY_WIDTH`` characters at a clause boundary (table)."""
        width = self.SUMMARY_WIDTH
        if len(self.evidence) <= width:
            return self.evidence
        clauses, out = self.evidence.split("; "), ""
        for clause in clauses:
            if out and len(out) + len(clause) + 2 > width:
                break
            out = f"{out}; {clause}" if out else clause
        return out[:width]


def decide(exact: bool, corrected: bool = False, regime: bool = False) -> str:
    """Map the outcome of comparisons to a verdict.

    ``exact``: the paper's form equals the re-derived one; ``corrected``: a named correction
    (index shift, typo, sign) makes it equal; ``regime``: it holds only in a stated regime.
    """
    if exact and not regime:
        return "holds"
    if exact or (corrected and regime):
        return "regime-limited"
    if corrected:
        return "holds-with-correction"
    return "fails"


@dataclass
class Tally:
    """Counts of verdicts, in the order of ``VERDICTS``."""

    counts: dict = field(default_factory=lambda: dict.fromkeys(VERDICTS, 0))

    def add(self, verdict: str) -> None:
        self.counts[verdict] += 1
