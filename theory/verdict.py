"""Verdicts: the outcome of checking one claim, always computed, never stored.

Values (issue 3): ``holds``, ``holds-with-correction``, ``fails``, ``regime-limited``,
``not-checkable`` (a definition or an ansatz), ``needs-numerics`` (the harness decides);
issue 13 grades two more: ``holds-with-tension`` (holds, but a point deviates at the paper's
impulse and the deviation goes away where the chain is linear) and ``invalid-derivation``
(the result is right where re-derived another way, but the paper's derivation does not give
it).

The one home of the shared vocabulary: the claim verdicts with their colours (terminal, report)
and the fit verdicts (``agrees``, ``tension``, ``disagrees``, ``no-signal``) of a measured
exponent against theory's, with their z thresholds and colours.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from theory.derivation import Derivation
    from theory.request import NumericRequest

VERDICTS = (
    "holds", "holds-with-tension", "holds-with-correction", "invalid-derivation", "fails",
    "regime-limited", "not-checkable", "needs-numerics",
)

STYLES = {
    "holds": "green",
    "holds-with-tension": "green",
    "invalid-derivation": "dark_orange",
    "holds-with-correction": "yellow",
    "fails": "bold red",
    "regime-limited": "magenta",
    "not-checkable": "dim",
    "needs-numerics": "cyan",
}
# the report's colour per verdict: (LaTeX colour name, HTML hex)
LATEX_COLOURS = {
    "holds": ("vholds", "1B7F3B"),
    "holds-with-tension": ("vtension", "5B8C1F"),
    "invalid-derivation": ("vinvalid", "D35400"),
    "holds-with-correction": ("vcorr", "B8860B"),
    "fails": ("vfails", "C0392B"),
    "regime-limited": ("vregime", "8E44AD"),
    "not-checkable": ("vnot", "707070"),
    "needs-numerics": ("vneeds", "1F77B4"),
}

FIT_VERDICTS = ("agrees", "tension", "disagrees", "no-signal")
# |z| below Z_AGREE: agrees (two standard errors, a two-sided 95 % band for a normal error);
# below Z_TENSION: tension; else disagrees; a z that is not finite: no-signal
Z_AGREE, Z_TENSION = 2, 4
# one budget for a family of points (a sweep over p): |z| beyond 3 at any of ~20 Gaussian
# points has a ~5 % family-wise chance
Z_BUDGET = 3.0
FIT_STYLES = {"agrees": "green", "tension": "yellow", "disagrees": "red", "no-signal": None}
FIT_HEX = {"agrees": "#2ca02c", "tension": "#ffbf00", "disagrees": "#d62728",
           "no-signal": "#bbbbbb"}


def fit_verdict(z: float) -> str:
    """The fit verdict of a z score (measured minus theory, over the error)."""
    if not math.isfinite(z):
        return "no-signal"
    return "agrees" if abs(z) < Z_AGREE else "tension" if abs(z) < Z_TENSION else "disagrees"


@dataclass
class Verdict:
    """The computed verdict on one claim with its whole story: what was compared, the
    residual, our Derivation of it and, where numbers must decide, the typed request."""

    claim_id: str
    verdict: str
    evidence: str
    correction: str | None = None
    rules: tuple[str, ...] = ()
    dimensions: str = "n/a"
    request: NumericRequest | None = None
    derivation: Derivation | None = None
    finding: str | None = None  # a finding several claims share (theory/findings.py)

    def __post_init__(self) -> None:
        if self.verdict not in VERDICTS:
            raise ValueError(f"verdict must be one of {VERDICTS}, got {self.verdict!r}")
        if self.finding is not None:
            from theory.findings import FINDINGS

            if self.finding not in FINDINGS:
                raise ValueError(f"unknown finding {self.finding!r}")

    SUMMARY_WIDTH = 160

    def to_dict(self, latex: bool = True) -> dict:
        """The verdict's part of its claim's row in the audit JSON; ``latex``: with the
        Derivation's steps rendered as LaTeX."""
        row = {"id": self.claim_id, "verdict": self.verdict, "evidence": self.evidence,
               "correction": self.correction, "rules": list(self.rules),
               "dimensions": self.dimensions, "finding": self.finding,
               "request": self.request.to_json() if self.request else None}
        if latex:
            row["derivation"] = self.derivation.to_json() if self.derivation else None
        return row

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


def decide(exact: bool, corrected: bool = False, regime: bool = False,
           derivation_ok: bool = True) -> str:
    """Map the outcome of comparisons to a verdict.

    ``exact``: the paper's form equals the re-derived one; ``corrected``: a named correction
    (index shift, typo, sign) makes it equal; ``regime``: it holds only in a stated regime;
    ``derivation_ok``: the paper's own derivation gives the result (else a right result is
    ``invalid-derivation``, the correction naming any regime where it is not right).
    """
    if exact and not derivation_ok:
        return "invalid-derivation"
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
